// A soup of random triangles of very different sizes, one emissive material so the scene tables build:
// the BVH tests' scene with no structure to exploit.
#pragma once
#include <cmath>
#include <random>

#include "scene/scene.h"

namespace hollow::test {

inline Scene randomTriangleScene(std::uint32_t count, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    Scene s;
    s.sourceFile = "random triangles";
    Material emitter;
    emitter.emission = glm::vec3(1.0f);
    s.materials.push_back(emitter);
    for (std::uint32_t t = 0; t < count; ++t) {
        glm::vec3 center(unit(rng), unit(rng), unit(rng));
        float size = 0.3f * std::pow(unit(rng), 3.0f) + 1e-3f;
        for (int k = 0; k < 3; ++k) {
            glm::vec3 p = center + size * (glm::vec3(unit(rng), unit(rng), unit(rng)) - 0.5f);
            s.positions.push_back(p);
            s.normals.push_back(glm::vec3(0, 0, 1));
            s.uvs.push_back(glm::vec2(0.0f));
        }
        s.triangleMaterials.push_back(0);
    }
    return s;
}

}  // namespace hollow::test
