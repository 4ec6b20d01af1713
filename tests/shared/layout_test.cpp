// Member offsets of every struct shared with GLSL (shared/layout.h), C++ against GLSL: at build time
// glslang compiles layout.h under the scalar block layout and reports where it puts every member of
// every struct (glsl_layout_offsets.cmake); here offsetof and sizeof must agree with each. A member
// reordered, resized or padded on either side fails the build, and a struct added to layout.h is
// checked without touching this file.
#include <cstddef>
#include <cstdio>

#include <gtest/gtest.h>

#include "shared/layout.h"

namespace hollow::gpu {

#define HOLLOW_GLSL_MEMBER(T, m, offset) \
    static_assert(offsetof(T, m) == (offset), #T "." #m ": C++ and GLSL put it at different offsets");
#define HOLLOW_GLSL_SIZE(T, bytes) static_assert(sizeof(T) == (bytes), #T ": C++ and GLSL sizes differ");
#include "generated/glsl_layout_offsets.h"
#undef HOLLOW_GLSL_MEMBER
#undef HOLLOW_GLSL_SIZE

// How many checks the reflection produced, so an empty header cannot pass unnoticed.
#define HOLLOW_GLSL_MEMBER(T, m, offset) +1
#define HOLLOW_GLSL_SIZE(T, bytes)
constexpr int kMembersChecked = 0
#include "generated/glsl_layout_offsets.h"
    ;
#undef HOLLOW_GLSL_MEMBER
#undef HOLLOW_GLSL_SIZE
#define HOLLOW_GLSL_MEMBER(T, m, offset)
#define HOLLOW_GLSL_SIZE(T, bytes) +1
constexpr int kStructsChecked = 0
#include "generated/glsl_layout_offsets.h"
    ;
#undef HOLLOW_GLSL_MEMBER
#undef HOLLOW_GLSL_SIZE

TEST(Layout, EveryMemberOfEverySharedStructMatchesGlsl) {
    EXPECT_GT(kStructsChecked, 0);
    EXPECT_GT(kMembersChecked, kStructsChecked) << "no struct has a single member";
    std::printf("%d members of %d structs at the offsets glslang gives them\n", kMembersChecked, kStructsChecked);
}

// Indirect dispatch arguments must be 4-byte aligned and laid out as VkDispatchIndirectCommand.
TEST(Layout, DispatchArgsMatchVulkan) {
    EXPECT_EQ(sizeof(DispatchArgs), 12u);
    EXPECT_EQ(offsetof(QueueCounters, dispatch) % 4, 0u);
}

}  // namespace hollow::gpu
