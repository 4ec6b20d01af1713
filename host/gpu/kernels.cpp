#include "gpu/kernels.h"

#include "spirv/evaluate_materials_spv.h"
#include "spirv/generate_camera_rays_spv.h"
#include "spirv/intersect_closest_spv.h"
#include "spirv/prepare_dispatch_spv.h"
#include "spirv/trace_shadow_rays_spv.h"
#include "spirv/trace_guide_rays_spv.h"
#include "spirv/trace_test_rays_spv.h"
#include "spirv/update_film_spv.h"

namespace hollow {

std::vector<vk::ShaderCode> wavefrontShaders() {
#define HOLLOW_SHADER(name) vk::ShaderCode{#name, name##_spv, sizeof(name##_spv)}
    // Order must match enum Kernel.
    return {HOLLOW_SHADER(generate_camera_rays), HOLLOW_SHADER(prepare_dispatch),
            HOLLOW_SHADER(intersect_closest),    HOLLOW_SHADER(evaluate_materials),
            HOLLOW_SHADER(trace_shadow_rays),    HOLLOW_SHADER(update_film),
            HOLLOW_SHADER(trace_test_rays),      HOLLOW_SHADER(trace_guide_rays)};
#undef HOLLOW_SHADER
}

}  // namespace hollow
