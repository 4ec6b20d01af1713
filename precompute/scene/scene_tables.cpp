#include "scene/scene_tables.h"

#include "scene/error.h"
#include "shared/lights.h"
#include "shared/sampling.h"

namespace hollow {
namespace {

gpu::Material toGpu(const Material& m) {
    gpu::Material g{};
    g.baseColor = m.baseColor;
    g.baseColorTexture = m.baseColorTexture;
    g.emission = m.emission;
    g.emissiveTexture = m.emissiveTexture;
    float f0 = (m.ior - 1.0f) / (m.ior + 1.0f);
    g.dielectricF0 = glm::min(glm::vec3(f0 * f0) * m.specularColor, glm::vec3(1.0f));
    g.specularWeight = m.specularWeight;
    g.metallic = m.metallic;
    g.roughness = m.roughness;
    g.metallicRoughnessTexture = m.metallicRoughnessTexture;
    g.doubleSided = m.doubleSided ? 1u : 0u;
    return g;
}

float sceneRadius(const Scene& scene) {
    Bounds b = sceneBounds(scene);
    return 0.5f * glm::length(b.extent());
}

// Emitted power (luminance) used to pick lights; it only shapes the sampling pdf, never the estimate.
float punctualPower(const PunctualLight& l, float radius) {
    float lum = gpu::luminance(l.intensity);
    switch (l.type) {
        case PunctualType::Point: return 4.0f * HOLLOW_PI * lum;
        case PunctualType::Spot:
            return 2.0f * HOLLOW_PI * (1.0f - std::cos(0.5f * (l.innerConeAngle + l.outerConeAngle))) * lum;
        case PunctualType::Directional: return HOLLOW_PI * radius * radius * lum;
    }
    return 0.0f;
}

gpu::Light punctualToGpu(const PunctualLight& l) {
    gpu::Light g{};
    g.type = l.type == PunctualType::Point ? HOLLOW_LIGHT_POINT
             : l.type == PunctualType::Spot ? HOLLOW_LIGHT_SPOT
                                            : HOLLOW_LIGHT_DIRECTIONAL;
    g.triangle = HOLLOW_INVALID_INDEX;
    g.position = l.position;
    g.direction = l.direction;
    g.intensity = l.intensity;
    g.cosOuter = std::cos(l.outerConeAngle);
    g.cosInner = std::cos(l.innerConeAngle);
    return g;
}

void buildLights(const Scene& scene, SceneTables& t, std::vector<std::string>& warnings) {
    std::vector<float> power;
    for (std::uint32_t i = 0; i < t.triangles.size(); ++i) {
        const Material& m = scene.materials[t.shading[i].material];
        float lum = gpu::luminance(m.emission);
        if (!(lum > 0.0f)) {
            continue;
        }
        const gpu::Triangle& tri = t.triangles[i];
        float area = gpu::triangleArea(tri.p0, tri.p1, tri.p2);
        gpu::Light g{};
        g.type = HOLLOW_LIGHT_TRIANGLE;
        g.triangle = i;
        t.shading[i].light = std::uint32_t(t.lights.size());
        t.lights.push_back(g);
        power.push_back(area * lum * HOLLOW_PI * (m.doubleSided ? 2.0f : 1.0f));
        t.emissiveTriangles++;
    }
    float radius = sceneRadius(scene);
    for (const PunctualLight& l : scene.punctualLights) {
        float p = punctualPower(l, radius);
        if (!(p > 0.0f)) {
            warnings.push_back(scene.sourceFile + ": light '" + l.name + "' has zero power; ignored");
            continue;
        }
        t.lights.push_back(punctualToGpu(l));
        power.push_back(p);
    }
    double total = 0.0;
    for (float p : power) {
        total += p;
    }
    if (t.lights.empty() || !(total > 0.0)) {
        throw InputError(scene.sourceFile, "lights",
                         "the scene has no light (no emissive material and no punctual light); add one in a "
                         "scene descriptor");
    }
    double acc = 0.0;
    for (std::size_t i = 0; i < t.lights.size(); ++i) {
        t.lights[i].pmf = float(power[i] / total);
        acc += power[i];
        t.lights[i].cdf = i + 1 == t.lights.size() ? 1.0f : float(acc / total);
    }
}

void packTextures(const Scene& scene, SceneTables& t) {
    for (const Texture& tex : scene.textures) {
        gpu::TextureInfo info{};
        info.offset = std::uint32_t(t.texels.size());
        info.width = tex.width;
        info.height = tex.height;
        info.srgb = tex.srgb ? 1u : 0u;
        t.textures.push_back(info);
        t.texels.insert(t.texels.end(), tex.rgba8.begin(), tex.rgba8.end());
    }
    if (t.textures.empty()) {
        t.textures.push_back({});  // Vulkan buffers cannot be empty
        t.texels.push_back(0);
    }
}

}  // namespace

SceneTables buildSceneTables(const Scene& scene, std::vector<std::string>& warnings) {
    Bvh bvh = buildBvh(scene);
    SceneTables t;
    t.bvhNodes = std::move(bvh.nodes);
    t.triangleOrder = std::move(bvh.triangleOrder);
    t.bvhStats = bvh.stats;
    t.triangles.resize(t.triangleOrder.size());
    t.shading.resize(t.triangleOrder.size());
    for (std::size_t i = 0; i < t.triangleOrder.size(); ++i) {
        std::size_t s = t.triangleOrder[i];
        t.triangles[i] = {scene.positions[3 * s], scene.positions[3 * s + 1], scene.positions[3 * s + 2]};
        gpu::TriangleShading& sh = t.shading[i];
        sh.n0 = scene.normals[3 * s];
        sh.n1 = scene.normals[3 * s + 1];
        sh.n2 = scene.normals[3 * s + 2];
        sh.uv0 = scene.uvs[3 * s];
        sh.uv1 = scene.uvs[3 * s + 1];
        sh.uv2 = scene.uvs[3 * s + 2];
        sh.material = scene.triangleMaterials[s];
        sh.light = HOLLOW_INVALID_INDEX;
    }
    for (const Material& m : scene.materials) {
        t.materials.push_back(toGpu(m));
    }
    buildLights(scene, t, warnings);
    packTextures(scene, t);
    return t;
}

}  // namespace hollow
