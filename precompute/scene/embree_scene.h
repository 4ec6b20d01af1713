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
    // True where a ray from origin along direction meets nothing: it leaves the scene.
    bool escapes(glm::vec3 origin, glm::vec3 direction) const { return !occluded(origin, direction, 3.0e38f); }
    // True where nothing lies between a and b (their own surfaces aside: the segment stops short of b
    // by a 10^-4 of its length); a point sees itself.
    bool segmentClear(glm::vec3 a, glm::vec3 b) const;

private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
};

}  // namespace hollow
