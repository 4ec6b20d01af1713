#include "scene/scene.h"

namespace hollow {

Bounds sceneBounds(const Scene& scene) {
    Bounds b;
    for (const glm::vec3& p : scene.positions) {
        b.extend(p);
    }
    return b;
}

Camera defaultCamera(const Scene& scene) {
    Bounds b = sceneBounds(scene);
    Camera c;
    float radius = 0.5f * glm::length(b.extent());
    c.yfov = glm::radians(45.0f);
    // Far enough back along +z that the bounding sphere fits the vertical field of view.
    c.position = b.center() + glm::vec3(0.0f, 0.0f, radius / std::tan(0.5f * c.yfov) + radius);
    c.forward = glm::vec3(0.0f, 0.0f, -1.0f);
    c.up = glm::vec3(0.0f, 1.0f, 0.0f);
    return c;
}

}  // namespace hollow
