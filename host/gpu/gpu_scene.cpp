#include "gpu/gpu_scene.h"

namespace hollow {

GpuScene uploadScene(vk::Context& ctx, const SceneTables& t) {
    GpuScene g;
    try {
        g.bvhNodes = vk::createBufferWith(ctx, "BVH nodes", t.bvhNodes);
        g.wideBvhNodes = vk::createBufferWith(ctx, "four-wide BVH nodes", t.wideBvhNodes);
        g.triangles = vk::createBufferWith(ctx, "triangles", t.triangles);
        g.shading = vk::createBufferWith(ctx, "triangle shading", t.shading);
        g.materials = vk::createBufferWith(ctx, "materials", t.materials);
        g.lights = vk::createBufferWith(ctx, "lights", t.lights);
        g.textures = vk::createBufferWith(ctx, "texture table", t.textures);
        g.texels = vk::createBufferWith(ctx, "texels", t.texels);
        g.environmentRadiance = vk::createBufferWith(ctx, "environment map", t.environmentRadiance);
        g.environmentCdf = vk::createBufferWith(ctx, "environment sampling tables", t.environmentCdf);
    } catch (...) {
        destroyScene(ctx, g);
        throw;
    }
    g.lightSummary = t.lightSummary;
    return g;
}

void destroyScene(vk::Context& ctx, GpuScene& g) {
    for (vk::Buffer* b : {&g.bvhNodes, &g.wideBvhNodes, &g.triangles, &g.shading, &g.materials, &g.lights, &g.textures, &g.texels,
                           &g.environmentRadiance, &g.environmentCdf}) {
        vk::destroyBuffer(ctx, *b);
    }
}

}  // namespace hollow
