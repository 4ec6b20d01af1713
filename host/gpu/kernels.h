// The wavefront kernels, from the one list in shaders/shared/kernel_list.h, in the order a pass runs them.
#pragma once
#include <vector>

#include "vk/pipelines.h"

namespace hollow {

enum Kernel : std::size_t {
#define HOLLOW_KERNEL(Enum, file) k##Enum,
#include "shared/kernel_list.h"
#undef HOLLOW_KERNEL
    kKernelCount
};

// The SPIR-V of every kernel, indexed by Kernel.
std::vector<vk::ShaderCode> wavefrontShaders();

}  // namespace hollow
