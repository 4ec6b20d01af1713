#include "support/gpu_ray_tracer.h"

#include <algorithm>

#include "spirv/hollow_test_shaders_spv.h"
#include "vk/pipelines.h"

namespace hollow::test {

std::vector<gpu::TestHit> traceRaysOnGpu(vk::Context& ctx, const GpuScene& scene, const std::vector<gpu::TestRay>& rays,
                                         bool wide) {
    const std::uint32_t push[2] = {std::uint32_t(rays.size()), wide ? 1u : 0u};
    const std::uint32_t count = push[0];
    std::vector<std::uint32_t> specialization(HOLLOW_SPEC_COUNT, 0u);
    specializeForScene(scene, specialization);
    // The BVH's and the triangles' uniform bindings after the test's storage ones, at the kernels' numbers
    // (the kernel reads no material nor light).
    static_assert(BINDING_UNIFORM_TRIANGLES == BINDING_UNIFORM_BVH_NODES + 1);
    const vk::Bindings bindingCounts{TEST_BINDING_COUNT, BINDING_UNIFORM_BVH_NODES, 2, BINDING_TEXEL_BVH_NODES,
                                     HOLLOW_SCENE_TEXEL_BINDING_COUNT};
    vk::PipelineSet pipelines =
        vk::createPipelineSet(ctx, bindingCounts, sizeof(push),
                              {{"trace_test_rays", trace_test_rays_spv, sizeof(trace_test_rays_spv)}}, specialization);
    vk::Buffer rayBuffer = vk::createBufferWith(ctx, "test rays", rays);
    vk::Buffer hitBuffer = vk::createBuffer(ctx, "test hits", sizeof(gpu::TestHit) * std::max<std::size_t>(1, rays.size()));
    std::vector<gpu::TestHit> hits(rays.size());
    auto release = [&] {
        vk::destroyBuffer(ctx, rayBuffer);
        vk::destroyBuffer(ctx, hitBuffer);
        vk::destroyPipelineSet(ctx, pipelines);
    };
    try {
        std::vector<const vk::Buffer*> bindings(bindingCounts.end(), nullptr);
        bindings[BINDING_SCENE_ARRAYS] = &scene.arrays;
        bindings[BINDING_BVH_NODES] = &scene.bvhNodes;
        bindings[BINDING_WIDE_BVH_NODES] = &scene.wideBvhNodes;
        bindings[BINDING_TRIANGLES] = &scene.triangles;
        bindings[TEST_BINDING_RAYS] = &rayBuffer;
        bindings[TEST_BINDING_HITS] = &hitBuffer;
        bindings[BINDING_UNIFORM_BVH_NODES] = &scene.uniformBvhNodes;
        bindings[BINDING_UNIFORM_TRIANGLES] = &scene.uniformTriangles;
        bindings[BINDING_TEXEL_BVH_NODES] = &scene.bvhNodes;
        bindings[BINDING_TEXEL_WIDE_BVH_NODES] = &scene.wideBvhNodes;
        bindings[BINDING_TEXEL_ENVIRONMENT_RADIANCE] = &scene.environmentRadiance;  // unread, as the kernels' layout has it
        bindings[BINDING_TEXEL_ENVIRONMENT_CDF] = &scene.environmentCdf;
        vk::bindBuffers(ctx, pipelines, bindings);
        vk::submitAndWait(ctx, [&](VkCommandBuffer cmd) {
            vk::bindPipeline(cmd, pipelines, 0);
            vk::pushConstants(cmd, pipelines, push, sizeof(push));
            vkCmdDispatch(cmd, vk::groupCount(count, HOLLOW_WORKGROUP_SIZE), 1, 1);
        });
        vk::downloadBuffer(ctx, hitBuffer, hits.data(), sizeof(gpu::TestHit) * rays.size());
    } catch (...) {
        release();
        throw;
    }
    release();
    return hits;
}

}  // namespace hollow::test
