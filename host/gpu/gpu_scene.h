// The scene tables uploaded to the device as storage buffers, each checked against the device's limits.
// The large arrays are bound where each fits maxStorageBufferRange; else the kernels read them through
// their device addresses (listed in the `arrays` buffer, shared/layout.h SceneArrays). On a CPU device
// (lavapipe), a scene whose two-wide BVH and triangles each fit a uniform buffer is read from uniform
// copies of them, and so are its materials and lights where they fit one; both BVHs are read through
// uniform texel views of their buffers (layout.h says why).
#pragma once
#include "scene/scene_tables.h"
#include "vk/buffer.h"

namespace hollow {

struct GpuScene {
    // The large arrays: bound, or reached through `arrays` where byAddress.
    vk::Buffer bvhNodes, wideBvhNodes, triangles, shading, texels, environmentRadiance, environmentCdf;
    vk::Buffer arrays;  // gpu::SceneArrays: where the ones above are, bound at BINDING_SCENE_ARRAYS
    vk::Buffer materials, lights, textures;
    // Uniform copies of bvhNodes and triangles where inUniforms, of materials and lights where
    // tablesInUniforms, each padded with zeros to its block's size (layout.h HOLLOW_UNIFORM_*); else zeros.
    vk::Buffer uniformBvhNodes, uniformTriangles, uniformMaterials, uniformLights;
    gpu::SceneLights lightSummary{};
    bool byAddress = false;         // the kernels' HOLLOW_SPEC_SCENE_BY_ADDRESS
    bool inUniforms = false;        // ... HOLLOW_SPEC_SCENE_IN_UNIFORMS
    bool tablesInUniforms = false;  // ... HOLLOW_SPEC_TABLES_IN_UNIFORMS
    bool inTexels = false;          // ... HOLLOW_SPEC_SCENE_IN_TEXELS
    VkDeviceSize bytes = 0;  // all of it
};

enum class SceneReach {
    Fitting,    // by address only where an array is larger than maxStorageBufferRange; uniform copies
                // where the device is a CPU and they fit
    Bound,      // the same, but never the uniform copies (tests of the storage buffers' path)
    ByAddress,  // always by address (tests of that path on small scenes)
};

GpuScene uploadScene(vk::Context& ctx, const SceneTables& tables, SceneReach reach = SceneReach::Fitting);
// The scene's buffers at their BINDING_* numbers (bindings[BINDING_SCENE_ARRAYS .. BINDING_TEXTURES], the
// uniform copies at BINDING_UNIFORM_BVH_NODES .. BINDING_UNIFORM_LIGHTS and the texel ones at
// BINDING_TEXEL_BVH_NODES .. BINDING_TEXEL_ENVIRONMENT_CDF: `bindings` holds all of them).
void bindSceneBuffers(const GpuScene& scene, std::vector<const vk::Buffer*>& bindings);
void destroyScene(vk::Context& ctx, GpuScene& scene);
// The pipeline constants that say how the kernels reach the scene (HOLLOW_SPEC_SCENE_BY_ADDRESS, and
// whether they read the uniform copies), set in a specialization of HOLLOW_SPEC_COUNT values.
void specializeForScene(const GpuScene& scene, std::vector<std::uint32_t>& specialization);

}  // namespace hollow
