// Test only: closest or any hit of each ray through the renderer's GPU BVH traversal (trace_test_rays.comp),
// on its own pipeline, so the production integrator carries no test hooks.
#pragma once
#include <vector>

#include "gpu/gpu_scene.h"
#include "support/test_rays.h"
#include "vk/context.h"

namespace hollow::test {

// wide: through the four-wide BVH, else the two-wide one.
std::vector<gpu::TestHit> traceRaysOnGpu(vk::Context& ctx, const GpuScene& scene, const std::vector<gpu::TestRay>& rays,
                                         bool wide);

}  // namespace hollow::test
