// The one file that knows which language it is compiled as. Every other header in shaders/shared is
// written in the common subset of GLSL 4.6 and C++20 and uses only the macros defined here.
#ifndef HOLLOW_GLSL_CPP_H
#define HOLLOW_GLSL_CPP_H

#ifdef __cplusplus
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

namespace hollow::gpu {
using namespace glm;
using uint = std::uint32_t;
}  // namespace hollow::gpu

#define HOLLOW_BEGIN namespace hollow::gpu {
#define HOLLOW_END }
#define HOLLOW_FN inline
#define HOLLOW_CONST constexpr
#define HOLLOW_OUT(T) T&
#define HOLLOW_INOUT(T) T&
#define HOLLOW_STATIC_ASSERT_SIZE(T, bytes) static_assert(sizeof(T) == (bytes), #T " layout changed")
#else
#define HOLLOW_BEGIN
#define HOLLOW_END
#define HOLLOW_FN
#define HOLLOW_CONST const
#define HOLLOW_OUT(T) out T
#define HOLLOW_INOUT(T) inout T
#define HOLLOW_STATIC_ASSERT_SIZE(T, bytes)
#endif

#endif
