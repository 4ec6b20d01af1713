#include "tools/gltf_writer.h"

#include <fstream>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

namespace hollow::tools {

using nlohmann::json;

std::uint32_t GltfWriter::addMaterial(const LambertMaterial& m) {
    materials_.push_back(m);
    return std::uint32_t(materials_.size() - 1);
}

void GltfWriter::addTriangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, std::uint32_t material) {
    auto& p = positions_[material];
    p.insert(p.end(), {a, b, c});
}

void GltfWriter::addQuad(glm::vec3 p, glm::vec3 u, glm::vec3 v, std::uint32_t material) {
    addTriangle(p, p + u, p + u + v, material);
    addTriangle(p, p + u + v, p + v, material);
}

void GltfWriter::setCamera(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfovDegrees, float aspect) {
    hasCamera_ = true;
    cameraWorld_ = glm::inverse(glm::lookAt(eye, target, up));
    yfov_ = glm::radians(yfovDegrees);
    aspect_ = aspect;
}

std::size_t GltfWriter::triangleCount() const {
    std::size_t n = 0;
    for (const auto& [m, p] : positions_) {
        n += p.size() / 3;
    }
    return n;
}

namespace {

json materialJson(const LambertMaterial& m) {
    json j = {{"name", m.name},
              {"pbrMetallicRoughness",
               {{"baseColorFactor", {m.albedo.x, m.albedo.y, m.albedo.z, 1.0}},
                {"metallicFactor", 0.0},
                {"roughnessFactor", 1.0}}},
              // Pure Lambert: no glTF dielectric specular layer.
              {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0.0}}}}}};
    float strength = std::max(m.emission.x, std::max(m.emission.y, m.emission.z));
    if (strength > 0.0f) {
        glm::vec3 factor = m.emission / strength;
        j["emissiveFactor"] = {factor.x, factor.y, factor.z};
        j["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", strength}};
    }
    return j;
}

}  // namespace

void GltfWriter::write(const std::string& dir, const std::string& name) const {
    std::vector<char> bin;
    json accessors = json::array(), views = json::array(), primitives = json::array();
    auto append = [&](const std::vector<glm::vec3>& data, bool withBounds) {
        std::size_t offset = bin.size();
        const char* bytes = reinterpret_cast<const char*>(data.data());
        bin.insert(bin.end(), bytes, bytes + data.size() * sizeof(glm::vec3));
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(glm::vec3)}});
        json acc = {{"bufferView", views.size() - 1}, {"componentType", 5126}, {"count", data.size()}, {"type", "VEC3"}};
        if (withBounds) {
            glm::vec3 lo(3.4e38f), hi(-3.4e38f);
            for (glm::vec3 p : data) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            acc["min"] = {lo.x, lo.y, lo.z};
            acc["max"] = {hi.x, hi.y, hi.z};
        }
        accessors.push_back(acc);
        return accessors.size() - 1;
    };
    for (const auto& [material, pos] : positions_) {
        std::vector<glm::vec3> normals(pos.size());
        for (std::size_t t = 0; t < pos.size(); t += 3) {
            glm::vec3 n = glm::normalize(glm::cross(pos[t + 1] - pos[t], pos[t + 2] - pos[t]));
            normals[t] = normals[t + 1] = normals[t + 2] = n;
        }
        std::size_t p = append(pos, true);
        std::size_t n = append(normals, false);
        primitives.push_back({{"attributes", {{"POSITION", p}, {"NORMAL", n}}}, {"material", material}, {"mode", 4}});
    }
    json materials = json::array();
    for (const LambertMaterial& m : materials_) {
        materials.push_back(materialJson(m));
    }
    json nodes = json::array({{{"name", name}, {"mesh", 0}}});
    json root = {{"asset", {{"version", "2.0"}, {"generator", "hollow tools/make_scenes"}}},
                 {"extensionsUsed", {"KHR_materials_specular", "KHR_materials_emissive_strength"}},
                 {"scene", 0},
                 {"buffers", {{{"uri", name + ".bin"}, {"byteLength", bin.size()}}}},
                 {"bufferViews", views},
                 {"accessors", accessors},
                 {"materials", materials},
                 {"meshes", {{{"name", name}, {"primitives", primitives}}}}};
    if (hasCamera_) {
        std::vector<float> m(16);
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                m[std::size_t(c * 4 + r)] = cameraWorld_[c][r];
            }
        }
        root["cameras"] = {{{"type", "perspective"},
                            {"perspective", {{"yfov", yfov_}, {"aspectRatio", aspect_}, {"znear", 0.01}}}}};
        nodes.push_back({{"name", "camera"}, {"camera", 0}, {"matrix", m}});
    }
    root["nodes"] = nodes;
    json sceneNodes = json::array();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        sceneNodes.push_back(i);
    }
    root["scenes"] = {{{"nodes", sceneNodes}}};
    std::ofstream gltf(dir + "/" + name + ".gltf");
    std::ofstream binFile(dir + "/" + name + ".bin", std::ios::binary);
    if (!gltf || !binFile) {
        throw std::runtime_error("cannot write " + dir + "/" + name + ".gltf/.bin");
    }
    gltf << root.dump(1) << "\n";
    binFile.write(bin.data(), std::streamsize(bin.size()));
}

}  // namespace hollow::tools
