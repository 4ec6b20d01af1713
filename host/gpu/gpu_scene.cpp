#include "gpu/gpu_scene.h"

#include <array>
#include <vector>

namespace hollow {
namespace {

glm::uvec2 addressWords(const vk::Buffer& b) { return {std::uint32_t(b.address), std::uint32_t(b.address >> 32)}; }

gpu::SceneArrays arraysOf(const GpuScene& g) {
    gpu::SceneArrays a{};
    a.bvhNodes = addressWords(g.bvhNodes);
    a.wideBvhNodes = addressWords(g.wideBvhNodes);
    a.triangles = addressWords(g.triangles);
    a.shading = addressWords(g.shading);
    a.texels = addressWords(g.texels);
    a.environmentRadiance = addressWords(g.environmentRadiance);
    a.environmentCdf = addressWords(g.environmentCdf);
    return a;
}

std::array<vk::Buffer*, 7> largeArraysOf(GpuScene& g) {
    return {&g.bvhNodes, &g.wideBvhNodes, &g.triangles, &g.shading, &g.texels, &g.environmentRadiance,
            &g.environmentCdf};
}

// Every buffer of the scene: the large arrays, then the rest.
std::vector<vk::Buffer*> buffersOf(GpuScene& g) {
    const std::array<vk::Buffer*, 7> large = largeArraysOf(g);
    std::vector<vk::Buffer*> all(large.begin(), large.end());
    all.insert(all.end(), {&g.arrays, &g.materials, &g.lights, &g.textures});
    return all;
}

bool needsAddresses(const vk::Context& ctx, GpuScene& g) {
    for (const vk::Buffer* b : largeArraysOf(g)) {
        if (b->size > ctx.properties.limits.maxStorageBufferRange) {
            return true;
        }
    }
    return false;
}

}  // namespace

GpuScene uploadScene(vk::Context& ctx, const SceneTables& t, SceneReach reach) {
    GpuScene g;
    try {
        g.bvhNodes = vk::createAddressedBufferWith(ctx, "BVH nodes", t.bvhNodes);
        g.wideBvhNodes = vk::createAddressedBufferWith(ctx, "four-wide BVH nodes", t.wideBvhNodes);
        g.triangles = vk::createAddressedBufferWith(ctx, "triangles", t.triangles);
        g.shading = vk::createAddressedBufferWith(ctx, "triangle shading", t.shading);
        g.texels = vk::createAddressedBufferWith(ctx, "texels", t.texels);
        g.environmentRadiance = vk::createAddressedBufferWith(ctx, "environment map", t.environmentRadiance);
        g.environmentCdf = vk::createAddressedBufferWith(ctx, "environment sampling tables", t.environmentCdf);
        g.arrays = vk::createBufferWith(ctx, "scene array addresses", std::vector<gpu::SceneArrays>{arraysOf(g)});
        g.materials = vk::createBufferWith(ctx, "materials", t.materials);
        g.lights = vk::createBufferWith(ctx, "lights", t.lights);
        g.textures = vk::createBufferWith(ctx, "texture table", t.textures);
    } catch (...) {
        destroyScene(ctx, g);
        throw;
    }
    g.byAddress = reach == SceneReach::ByAddress || needsAddresses(ctx, g);
    for (vk::Buffer* b : buffersOf(g)) {
        g.bytes += b->size;
    }
    g.lightSummary = t.lightSummary;
    return g;
}

void bindSceneBuffers(const GpuScene& g, std::vector<const vk::Buffer*>& b) {
    b[BINDING_SCENE_ARRAYS] = &g.arrays;
    b[BINDING_BVH_NODES] = &g.bvhNodes;
    b[BINDING_WIDE_BVH_NODES] = &g.wideBvhNodes;
    b[BINDING_TRIANGLES] = &g.triangles;
    b[BINDING_TRIANGLE_SHADING] = &g.shading;
    b[BINDING_TEXELS] = &g.texels;
    b[BINDING_ENVIRONMENT_RADIANCE] = &g.environmentRadiance;
    b[BINDING_ENVIRONMENT_CDF] = &g.environmentCdf;
    b[BINDING_MATERIALS] = &g.materials;
    b[BINDING_LIGHTS] = &g.lights;
    b[BINDING_TEXTURES] = &g.textures;
}

void destroyScene(vk::Context& ctx, GpuScene& g) {
    for (vk::Buffer* b : buffersOf(g)) {
        vk::destroyBuffer(ctx, *b);
    }
}

}  // namespace hollow
