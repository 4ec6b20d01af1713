#include "gpu/gpu_scene.h"

#include <algorithm>
#include <array>
#include <cstring>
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
    all.insert(all.end(), {&g.arrays, &g.materials, &g.lights, &g.textures, &g.uniformBvhNodes, &g.uniformTriangles,
                           &g.uniformMaterials, &g.uniformLights});
    return all;
}

template <typename T>
std::vector<T> oneZeroed() {
    T zero;
    std::memset(&zero, 0, sizeof(T));
    return {zero};
}

// A uniform buffer holding `data` (at least one element).
template <typename T>
vk::Buffer createUniformBufferWith(vk::Context& ctx, const std::string& name, const std::vector<T>& data) {
    return vk::createFilled(ctx, name, data, [](vk::Context& c, const std::string& n, VkDeviceSize size) {
        return vk::createBuffer(c, n, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    });
}

// Whether the kernels may read uniform copies: on a CPU device, unless the test of the storage buffers'
// path says no.
bool takesUniformCopies(const vk::Context& ctx, SceneReach reach) {
    return reach != SceneReach::Bound && ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

// Whether these arrays each fit a uniform copy (within HOLLOW_UNIFORM_ARRAY_BYTES, a GPU's least range, so
// that a scene takes the same path on any CPU device).
template <typename... Arrays>
bool fitUniformCopies(const vk::Context& ctx, const Arrays&... arrays) {
    const VkDeviceSize most =
        std::min<VkDeviceSize>(HOLLOW_UNIFORM_ARRAY_BYTES, ctx.properties.limits.maxUniformBufferRange);
    return ((arrays.size() * sizeof(typename Arrays::value_type) <= most) && ...);
}

std::uint32_t uniformCount(std::size_t elements) { return std::uint32_t(std::max<std::size_t>(1, elements)); }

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
        const bool copies = takesUniformCopies(ctx, reach);
        g.inUniforms = copies && reach == SceneReach::Fitting && !needsAddresses(ctx, g) &&
                       fitUniformCopies(ctx, t.bvhNodes, t.triangles);
        g.tablesInUniforms = copies && fitUniformCopies(ctx, t.materials, t.lights);
        g.uniformBvhNodes =
            createUniformBufferWith(ctx, "BVH nodes (uniform)", g.inUniforms ? t.bvhNodes : oneZeroed<gpu::BvhNode>());
        g.uniformTriangles = createUniformBufferWith(ctx, "triangles (uniform)",
                                                     g.inUniforms ? t.triangles : oneZeroed<gpu::Triangle>());
        g.uniformMaterials = createUniformBufferWith(ctx, "materials (uniform)",
                                                     g.tablesInUniforms ? t.materials : oneZeroed<gpu::Material>());
        g.uniformLights =
            createUniformBufferWith(ctx, "lights (uniform)", g.tablesInUniforms ? t.lights : oneZeroed<gpu::Light>());
        if (g.inUniforms) {
            g.uniformBvhNodeCount = uniformCount(t.bvhNodes.size());
            g.uniformTriangleCount = uniformCount(t.triangles.size());
        }
        if (g.tablesInUniforms) {
            g.uniformMaterialCount = uniformCount(t.materials.size());
            g.uniformLightCount = uniformCount(t.lights.size());
        }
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
    b[BINDING_UNIFORM_BVH_NODES] = &g.uniformBvhNodes;
    b[BINDING_UNIFORM_TRIANGLES] = &g.uniformTriangles;
    b[BINDING_UNIFORM_MATERIALS] = &g.uniformMaterials;
    b[BINDING_UNIFORM_LIGHTS] = &g.uniformLights;
}

void specializeForScene(const GpuScene& g, std::vector<std::uint32_t>& s) {
    s[HOLLOW_SPEC_SCENE_BY_ADDRESS] = g.byAddress;
    s[HOLLOW_SPEC_SCENE_IN_UNIFORMS] = g.inUniforms;
    s[HOLLOW_SPEC_UNIFORM_BVH_NODES] = g.uniformBvhNodeCount;
    s[HOLLOW_SPEC_UNIFORM_TRIANGLES] = g.uniformTriangleCount;
    s[HOLLOW_SPEC_TABLES_IN_UNIFORMS] = g.tablesInUniforms;
    s[HOLLOW_SPEC_UNIFORM_MATERIALS] = g.uniformMaterialCount;
    s[HOLLOW_SPEC_UNIFORM_LIGHTS] = g.uniformLightCount;
}

void destroyScene(vk::Context& ctx, GpuScene& g) {
    for (vk::Buffer* b : buffersOf(g)) {
        vk::destroyBuffer(ctx, *b);
    }
}

}  // namespace hollow
