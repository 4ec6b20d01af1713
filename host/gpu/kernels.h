// The wavefront kernels, in the order of their pipelines. Each name matches shaders/<name>.comp.
#pragma once
#include <vector>

#include "vk/pipelines.h"

namespace hollow {

enum Kernel : std::size_t {
    kGenerateCameraRays,
    kPrepareDispatch,
    kIntersectClosest,
    kEvaluateMaterials,
    kTraceShadowRays,
    kUpdateFilm,
    kTraceTestRays,
    kTraceGuideRays,
    kKernelCount
};

std::vector<vk::ShaderCode> wavefrontShaders();

}  // namespace hollow
