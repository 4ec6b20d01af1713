// The scene as the flat tables both backends consume (layouts from shaders/shared/layout.h): triangles in
// BVH leaf order with their shading data, materials, the power-weighted light list and packed textures.
#pragma once
#include <string>
#include <vector>

#include "scene/bvh_build.h"
#include "shared/layout.h"
#include "scene/scene.h"

namespace hollow {

struct SceneTables {
    std::vector<gpu::BvhNode> bvhNodes;
    std::vector<gpu::WideBvhNode> wideBvhNodes;  // the same tree collapsed four-wide (wide_bvh.h)
    std::vector<gpu::Triangle> triangles;
    std::vector<gpu::TriangleShading> shading;
    std::vector<gpu::Material> materials;
    std::vector<gpu::Light> lights;
    std::vector<gpu::TextureInfo> textures;
    std::vector<std::uint32_t> texels;
    gpu::SceneLights lightSummary{};          // the list's length and its lights at infinity
    std::vector<glm::vec3> environmentRadiance;  // the map's texels (one black texel without one)
    std::vector<float> environmentCdf;        // its sampling tables (environment.h)
    std::vector<std::uint32_t> triangleOrder;  // table index -> scene triangle
    BvhBuildStats bvhStats;
    std::uint32_t emissiveTriangles = 0;
};

// A summary of `count` lights, none at infinity.
gpu::SceneLights finiteLights(std::uint32_t count);

// The tables' triangle corners, three per triangle in table order (what EmbreeScene takes: its hits then
// name table triangles).
std::vector<glm::vec3> tablePositions(const SceneTables& tables);

// Throws InputError when the scene has no light with positive power.
SceneTables buildSceneTables(const Scene& scene, std::vector<std::string>& warnings);

}  // namespace hollow
