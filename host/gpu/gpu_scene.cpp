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

static_assert(sizeof(gpu::BvhNode) * HOLLOW_UNIFORM_BVH_NODES <= HOLLOW_UNIFORM_ARRAY_BYTES);
static_assert(sizeof(gpu::Triangle) * HOLLOW_UNIFORM_TRIANGLES <= HOLLOW_UNIFORM_ARRAY_BYTES);
static_assert(sizeof(gpu::Material) * HOLLOW_UNIFORM_MATERIALS <= HOLLOW_UNIFORM_ARRAY_BYTES);
static_assert(sizeof(gpu::Light) * HOLLOW_UNIFORM_LIGHTS <= HOLLOW_UNIFORM_ARRAY_BYTES);

// A uniform buffer of the copy's block size (elements of T), holding `data` where `used` and zeros
// after it (only `data` when unused: the kernels never read it then, and a GPU's uniform range may be
// below the block's; data.size() <= elements where used).
template <typename T>
vk::Buffer createUniformCopy(vk::Context& ctx, const std::string& name, const std::vector<T>& data, bool used,
                             std::uint32_t elements) {
    std::vector<T> padded(used ? elements : 1);
    std::memset(static_cast<void*>(padded.data()), 0, padded.size() * sizeof(T));
    if (used) std::copy(data.begin(), data.end(), padded.begin());
    return vk::createFilled(ctx, name, padded, [](vk::Context& c, const std::string& n, VkDeviceSize size) {
        return vk::createBuffer(c, n, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    });
}

// On a CPU device, unless the test of the storage buffers' path says no: the uniform copies and the
// texel views are read there.
bool readsAsCpuDevice(const vk::Context& ctx, SceneReach reach) {
    return reach != SceneReach::Bound && ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

// ... and where its uniform buffers hold HOLLOW_UNIFORM_ARRAY_BYTES.
bool takesUniformCopies(const vk::Context& ctx, SceneReach reach) {
    return readsAsCpuDevice(ctx, reach) && ctx.properties.limits.maxUniformBufferRange >= HOLLOW_UNIFORM_ARRAY_BYTES;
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
        g.byAddress = reach == SceneReach::ByAddress || needsAddresses(ctx, g);
        g.arrays = vk::createBufferWith(ctx, "scene array addresses", std::vector<gpu::SceneArrays>{arraysOf(g)});
        g.materials = vk::createBufferWith(ctx, "materials", t.materials);
        g.lights = vk::createBufferWith(ctx, "lights", t.lights);
        g.textures = vk::createBufferWith(ctx, "texture table", t.textures);
        const bool copies = takesUniformCopies(ctx, reach);
        g.inUniforms = copies && !g.byAddress && t.bvhNodes.size() <= HOLLOW_UNIFORM_BVH_NODES &&
                       t.triangles.size() <= HOLLOW_UNIFORM_TRIANGLES;
        g.tablesInUniforms =
            copies && t.materials.size() <= HOLLOW_UNIFORM_MATERIALS && t.lights.size() <= HOLLOW_UNIFORM_LIGHTS;
        g.uniformBvhNodes =
            createUniformCopy(ctx, "BVH nodes (uniform)", t.bvhNodes, g.inUniforms, HOLLOW_UNIFORM_BVH_NODES);
        g.uniformTriangles =
            createUniformCopy(ctx, "triangles (uniform)", t.triangles, g.inUniforms, HOLLOW_UNIFORM_TRIANGLES);
        g.uniformMaterials =
            createUniformCopy(ctx, "materials (uniform)", t.materials, g.tablesInUniforms, HOLLOW_UNIFORM_MATERIALS);
        g.uniformLights = createUniformCopy(ctx, "lights (uniform)", t.lights, g.tablesInUniforms, HOLLOW_UNIFORM_LIGHTS);
        // Every device gets every view (their bindings must be valid: `&`, not `&&`); a CPU device reads
        // through them.
        const bool viewed = vk::createTexelView(ctx, g.bvhNodes, VK_FORMAT_R32G32B32A32_UINT, 16) &
                            vk::createTexelView(ctx, g.wideBvhNodes, VK_FORMAT_R32G32B32A32_UINT, 16) &
                            vk::createTexelView(ctx, g.environmentRadiance, VK_FORMAT_R32_SFLOAT, 4) &
                            vk::createTexelView(ctx, g.environmentCdf, VK_FORMAT_R32_SFLOAT, 4);
        g.inTexels = readsAsCpuDevice(ctx, reach) && !g.byAddress && viewed;
    } catch (...) {
        destroyScene(ctx, g);
        throw;
    }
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
    b[BINDING_TEXEL_BVH_NODES] = &g.bvhNodes;
    b[BINDING_TEXEL_WIDE_BVH_NODES] = &g.wideBvhNodes;
    b[BINDING_TEXEL_ENVIRONMENT_RADIANCE] = &g.environmentRadiance;
    b[BINDING_TEXEL_ENVIRONMENT_CDF] = &g.environmentCdf;
}

void specializeForScene(const GpuScene& g, std::vector<std::uint32_t>& s) {
    s[HOLLOW_SPEC_SCENE_BY_ADDRESS] = g.byAddress;
    s[HOLLOW_SPEC_SCENE_IN_UNIFORMS] = g.inUniforms;
    s[HOLLOW_SPEC_TABLES_IN_UNIFORMS] = g.tablesInUniforms;
    s[HOLLOW_SPEC_SCENE_IN_TEXELS] = g.inTexels;
}

void destroyScene(vk::Context& ctx, GpuScene& g) {
    for (vk::Buffer* b : buffersOf(g)) {
        vk::destroyBuffer(ctx, *b);
    }
}

}  // namespace hollow
