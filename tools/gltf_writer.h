// A minimal glTF 2.0 writer for the generated test scenes: one mesh primitive per material, flat
// triangles with normals, Lambert or emissive materials, and a perspective camera.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace hollow::tools {

struct LambertMaterial {
    std::string name;
    glm::vec3 albedo{0.8f};
    glm::vec3 emission{0.0f};  // radiance; written as emissiveFactor * KHR_materials_emissive_strength
};

class GltfWriter {
public:
    std::uint32_t addMaterial(const LambertMaterial& m);
    // Quad p, p+u, p+u+v, p+v; its front face is on the side of cross(u, v).
    void addQuad(glm::vec3 p, glm::vec3 u, glm::vec3 v, std::uint32_t material);
    void addTriangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, std::uint32_t material);
    void setCamera(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfovDegrees, float aspect);
    // Writes dir/name.gltf and dir/name.bin.
    void write(const std::string& dir, const std::string& name) const;
    std::size_t triangleCount() const;

private:
    std::vector<LambertMaterial> materials_;
    std::map<std::uint32_t, std::vector<glm::vec3>> positions_;  // per material, 3 per triangle
    bool hasCamera_ = false;
    glm::mat4 cameraWorld_{1.0f};
    float yfov_ = 0.7f;
    float aspect_ = 1.0f;
};

}  // namespace hollow::tools
