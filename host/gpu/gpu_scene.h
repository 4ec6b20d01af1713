// The scene tables uploaded as storage buffers, each checked against the device's limits.
#pragma once
#include "scene/scene_tables.h"
#include "vk/buffer.h"

namespace hollow {

struct GpuScene {
    vk::Buffer bvhNodes, wideBvhNodes, triangles, shading, materials, lights, textures, texels;
    vk::Buffer environmentRadiance, environmentCdf;
    gpu::SceneLights lightSummary{};
};

GpuScene uploadScene(vk::Context& ctx, const SceneTables& tables);
void destroyScene(vk::Context& ctx, GpuScene& scene);

}  // namespace hollow
