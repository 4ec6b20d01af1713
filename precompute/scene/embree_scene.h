// The scene's triangles in an Embree 3 BVH: the CPU reference for closest-hit and occlusion queries.
#pragma once
#include <cstdint>
#include <optional>

#include "scene/scene.h"

typedef struct RTCDeviceTy* RTCDevice;
typedef struct RTCSceneTy* RTCScene;

namespace hollow {

struct EmbreeHit {
    std::uint32_t triangle;  // scene triangle index
    float t;
    glm::vec2 barycentrics;  // of the triangle's second and third vertex
};

class EmbreeScene {
public:
    explicit EmbreeScene(const Scene& scene) : EmbreeScene(scene.positions) {}
    // A triangle soup: three positions per triangle; hits report the triangle's index in it.
    explicit EmbreeScene(const std::vector<glm::vec3>& positions);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    std::optional<EmbreeHit> intersect(glm::vec3 origin, glm::vec3 direction, float tMax) const;
    bool occluded(glm::vec3 origin, glm::vec3 direction, float tMax) const;

private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
};

}  // namespace hollow
