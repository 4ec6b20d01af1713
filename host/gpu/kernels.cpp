#include "gpu/kernels.h"

#include "spirv/hollow_shaders_spv.h"

namespace hollow {

std::vector<vk::ShaderCode> wavefrontShaders() {
    return {
#define HOLLOW_KERNEL(Enum, file) vk::ShaderCode{#file, file##_spv, sizeof(file##_spv)},
#include "shared/kernel_list.h"
#undef HOLLOW_KERNEL
    };
}

}  // namespace hollow
