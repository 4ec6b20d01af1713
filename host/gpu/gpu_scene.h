// The scene tables uploaded to the device as storage buffers, each checked against the device's limits.
// The large arrays are bound where each fits maxStorageBufferRange; else the kernels read them through
// their device addresses (listed in the `arrays` buffer, shared/layout.h SceneArrays).
#pragma once
#include "scene/scene_tables.h"
#include "vk/buffer.h"

namespace hollow {

struct GpuScene {
    // The large arrays: bound, or reached through `arrays` where byAddress.
    vk::Buffer bvhNodes, wideBvhNodes, triangles, shading, texels, environmentRadiance, environmentCdf;
    vk::Buffer arrays;  // gpu::SceneArrays: where the ones above are, bound at BINDING_SCENE_ARRAYS
    vk::Buffer materials, lights, textures;
    gpu::SceneLights lightSummary{};
    bool byAddress = false;  // the kernels' HOLLOW_SPEC_SCENE_BY_ADDRESS
    VkDeviceSize bytes = 0;  // all of it
};

enum class SceneReach {
    Fitting,    // by address only where an array is larger than maxStorageBufferRange
    ByAddress,  // always by address (tests of that path on small scenes)
};

GpuScene uploadScene(vk::Context& ctx, const SceneTables& tables, SceneReach reach = SceneReach::Fitting);
// The scene's buffers at their BINDING_* numbers (bindings[BINDING_SCENE_ARRAYS .. BINDING_TEXTURES]).
void bindSceneBuffers(const GpuScene& scene, std::vector<const vk::Buffer*>& bindings);
void destroyScene(vk::Context& ctx, GpuScene& scene);

}  // namespace hollow
