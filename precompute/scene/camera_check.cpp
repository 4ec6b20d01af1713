#include "scene/camera_check.h"

#include <cmath>
#include <random>

#include "scene/embree_scene.h"
#include "shared/sampling.h"

namespace hollow {

std::optional<std::string> cameraInsideGeometry(const Scene& scene, const Camera& camera) {
    EmbreeScene embree(scene);
    constexpr int kRays = 256;
    int hits = 0, backFaces = 0;
    for (int i = 0; i < kRays; ++i) {
        // Fibonacci sphere: evenly spread directions, deterministic.
        float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(kRays);
        float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        float phi = 2.39996323f * float(i);
        glm::vec3 d(r * std::cos(phi), r * std::sin(phi), z);
        std::optional<EmbreeHit> h = embree.intersect(camera.position, d, 3.0e38f);
        if (!h) continue;
        ++hits;
        const glm::vec3* p = &scene.positions[3 * std::size_t(h->triangle)];
        glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        backFaces += glm::dot(n, d) > 0.0f;
    }
    if (hits == 0 || backFaces * 10 < hits * 9) {
        return std::nullopt;
    }
    char text[256];
    std::snprintf(text, sizeof text,
                  "camera at (%g, %g, %g) sees mostly the back of surfaces (inside a closed object, or outside "
                  "a scene modelled from inside): %d of the %d rays from it that hit anything hit a back face",
                  camera.position.x, camera.position.y, camera.position.z, backFaces, hits);
    return std::string(text);
}

namespace {

bool onlyLightsAtInfinity(const Scene& scene) {
    for (std::uint32_t m : scene.triangleMaterials) {
        if (gpu::maxComponent(scene.materials[m].emission) > 0.0f) return false;
    }
    for (const PunctualLight& l : scene.punctualLights) {
        if (l.type != PunctualType::Directional) return false;
    }
    bool directional = !scene.punctualLights.empty();
    return scene.environment || scene.sun || directional;
}

}  // namespace

std::optional<std::string> closedToLightsAtInfinity(const Scene& scene, const Camera& camera) {
    if (!onlyLightsAtInfinity(scene)) {
        return std::nullopt;
    }
    EmbreeScene embree(scene);
    const float offset = 1e-4f * glm::length(sceneBounds(scene).extent());
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    constexpr int kWalks = 1024, kBounces = 16;
    for (int w = 0; w < kWalks; ++w) {
        glm::vec3 origin = camera.position;
        glm::vec3 d = glm::normalize(glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, unit(rng) - 0.5f) + 1e-6f);
        for (int b = 0; b <= kBounces; ++b) {
            std::optional<EmbreeHit> h = embree.intersect(origin, d, 3.0e38f);
            if (!h) {
                return std::nullopt;  // this walk reached the outside
            }
            const glm::vec3* p = &scene.positions[3 * std::size_t(h->triangle)];
            glm::vec3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
            if (glm::dot(n, d) > 0.0f) n = -n;  // the side the walk arrived on
            glm::vec3 t, bt;
            gpu::orthonormalBasis(n, t, bt);
            origin = origin + d * h->t + n * offset;
            d = gpu::toWorld(gpu::sampleCosineHemisphere(glm::vec2(unit(rng), unit(rng))), t, bt, n);
        }
    }
    return "every light is at infinity (environment, sun or directional), but none of " + std::to_string(kWalks) +
           " random walks of " + std::to_string(kBounces) +
           " bounces from the camera left the scene: it is closed, and nothing lights what the camera sees";
}

}  // namespace hollow
