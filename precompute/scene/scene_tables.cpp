#include "scene/scene_tables.h"

#include "scene/environment_distribution.h"
#include "scene/error.h"
#include "scene/wide_bvh.h"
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

gpu::Light infiniteLight(std::uint32_t type) {
    gpu::Light g{};
    g.type = type;
    g.triangle = HOLLOW_INVALID_INDEX;
    return g;
}

// The environment map and the sun: entries of the light list, and what the summary says of them. Their
// power is what they send through a disk the size of the scene, as for directional lights.
void addInfiniteLights(const Scene& scene, SceneTables& t, std::vector<float>& power) {
    float disk = HOLLOW_PI * sceneRadius(scene) * sceneRadius(scene);
    t.lightSummary.cameraSeesInfinite = scene.backgroundVisible ? 1u : 0u;
    if (scene.environment) {
        const EnvironmentMap& map = *scene.environment;
        double integral = environmentLuminanceIntegral(map);
        if (!(integral > 0.0)) {
            throw InputError(scene.sourceFile, map.source, "the environment is black everywhere: it emits nothing");
        }
        t.lightSummary.environment = std::uint32_t(t.lights.size());
        t.lightSummary.environmentSize = glm::uvec2(map.width, map.height);
        t.lightSummary.environmentRotation = map.rotation;
        t.environmentRadiance = map.radiance;
        t.environmentCdf = environmentCdfTables(map);
        t.lights.push_back(infiniteLight(HOLLOW_LIGHT_ENVIRONMENT));
        power.push_back(float(disk * integral));
    }
    if (scene.sun) {
        const SunLight& sun = *scene.sun;
        gpu::Light g = infiniteLight(HOLLOW_LIGHT_SUN);
        g.direction = sun.direction;
        g.cosOuter = std::cos(sun.angularRadius);
        // Uniform radiance L over the disk gives irradiance L x (its solid angle's projected area,
        // pi sin^2 of the angular radius) on a surface facing it.
        float s = std::sin(sun.angularRadius);
        g.intensity = sun.irradiance / (HOLLOW_PI * s * s);
        t.lightSummary.sun = std::uint32_t(t.lights.size());
        t.lights.push_back(g);
        power.push_back(disk * gpu::luminance(sun.irradiance));
    }
    if (t.environmentRadiance.empty()) {  // Vulkan buffers cannot be empty
        t.environmentRadiance.push_back(glm::vec3(0.0f));
        t.environmentCdf.push_back(0.0f);
    }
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
    addInfiniteLights(scene, t, power);
    double total = 0.0;
    for (float p : power) {
        total += p;
    }
    if (t.lights.empty() || !(total > 0.0)) {
        throw InputError(scene.sourceFile, "lights",
                         "the scene has no light (no emissive material, punctual light, environment or sun); "
                         "add one in a scene descriptor");
    }
    double acc = 0.0;
    for (std::size_t i = 0; i < t.lights.size(); ++i) {
        t.lights[i].pmf = float(power[i] / total);
        acc += power[i];
        t.lights[i].cdf = i + 1 == t.lights.size() ? 1.0f : float(acc / total);
    }
    t.lightSummary.count = std::uint32_t(t.lights.size());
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

gpu::SceneLights finiteLights(std::uint32_t count) {
    gpu::SceneLights l{};
    l.count = count;
    l.environment = HOLLOW_INVALID_INDEX;
    l.sun = HOLLOW_INVALID_INDEX;
    l.cameraSeesInfinite = 1u;
    return l;
}

SceneTables buildSceneTables(const Scene& scene, std::vector<std::string>& warnings) {
    Bvh bvh = buildBvh(scene);
    SceneTables t;
    t.lightSummary = finiteLights(0);
    t.bvhNodes = std::move(bvh.nodes);
    t.wideBvhNodes = collapseToWide(t.bvhNodes).nodes;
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

std::vector<glm::vec3> tablePositions(const SceneTables& tables) {
    std::vector<glm::vec3> p;
    p.reserve(3 * tables.triangles.size());
    for (const gpu::Triangle& tri : tables.triangles) {
        p.insert(p.end(), {tri.p0, tri.p1, tri.p2});
    }
    return p;
}

}  // namespace hollow
