#include "scene/camera_check.h"

#include <cmath>

#include "scene/embree_scene.h"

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

}  // namespace hollow
