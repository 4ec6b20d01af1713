#include "scene/gltf_load.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/error.h"
#include "scene/gltf_accessors.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_prevalidate.h"

namespace hollow {
namespace {

// Extensions whose absence would change the picture: a file that requires any other is refused.
const std::set<std::string> kSupportedExtensions = {
    "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_specular",
    "KHR_materials_ior"};

// Deeper node chains than this are treated as malformed (and would otherwise risk the stack).
constexpr int kMaxNodeDepth = 256;

tinygltf::Model parseFile(const std::string& path) {
    if (!std::filesystem::exists(path)) {
        throw InputError(path, "file", "does not exist");
    }
    checkBufferViewsBeforeParsing(path);
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err;
    std::string warn;
    bool binary = std::filesystem::path(path).extension() == ".glb";
    bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                     : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok || !err.empty()) {
        std::string reason = err.empty() ? "tinygltf could not parse the file" : err;
        reason.erase(std::remove(reason.begin(), reason.end(), '\n'), reason.end());
        throw InputError(path, binary ? "glb" : "gltf", reason);
    }
    return model;
}

void checkExtensions(const tinygltf::Model& model, const std::string& file, Scene& scene) {
    for (const std::string& ext : model.extensionsRequired) {
        if (!kSupportedExtensions.count(ext)) {
            throw InputError(file, "extensionsRequired", "unsupported required extension " + ext);
        }
    }
    for (const std::string& ext : model.extensionsUsed) {
        if (!kSupportedExtensions.count(ext)) {
            scene.warnings.push_back(file + ": extensionsUsed: " + ext + " is ignored");
        }
    }
}

constexpr float kMaxCoordinate = 1e18f;

glm::mat4 localTransform(const tinygltf::Node& node, const std::string& file, const std::string& element) {
    glm::mat4 m(1.0f);
    if (node.matrix.size() == 16) {
        for (int i = 0; i < 16; ++i) {
            glm::value_ptr(m)[i] = float(node.matrix[std::size_t(i)]);  // both column-major
        }
    }
    if (node.matrix.size() != 16 && node.translation.size() == 3) {
        m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (node.matrix.size() != 16 && node.rotation.size() == 4) {
        glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                    float(node.rotation[2]));
        m = m * glm::mat4_cast(glm::normalize(q));
    }
    if (node.matrix.size() != 16 && node.scale.size() == 3) {
        m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    for (int i = 0; i < 16; ++i) {
        if (!std::isfinite(glm::value_ptr(m)[i])) {
            throw InputError(file, element, "transform is not finite");
        }
    }
    return m;
}

// Triangle corner indices of a primitive: its index accessor or 0..n-1, with strips and fans unrolled.
std::vector<std::uint32_t> triangleCorners(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                           std::size_t vertexCount, const std::string& file,
                                           const std::string& element) {
    std::vector<std::uint32_t> idx;
    if (prim.indices >= 0) {
        idx = readIndexAccessor(model, prim.indices, file);
    } else {
        idx.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) {
            idx[i] = std::uint32_t(i);
        }
    }
    for (std::size_t i = 0; i < idx.size(); ++i) {
        if (idx[i] >= vertexCount) {
            throw InputError(file, element, "index " + std::to_string(idx[i]) + " at position " +
                                                std::to_string(i) + " is out of range (" +
                                                std::to_string(vertexCount) + " vertices)");
        }
    }
    if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
        idx.resize(idx.size() - idx.size() % 3);
        return idx;
    }
    std::vector<std::uint32_t> out;
    for (std::size_t i = 2; i < idx.size(); ++i) {
        bool strip = prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP;
        std::uint32_t a = strip ? idx[i - 2] : idx[0];
        std::uint32_t b = strip && (i % 2 == 1) ? idx[i] : idx[i - 1];
        std::uint32_t c = strip && (i % 2 == 1) ? idx[i - 1] : idx[i];
        out.insert(out.end(), {a, b, c});
    }
    return out;
}

class SceneBuilder {
public:
    SceneBuilder(const tinygltf::Model& model, const std::string& file, Scene& scene)
        : model_(model), file_(file), scene_(scene) {
        defaultMaterial_ = convertMaterials(model, file, scene);
    }

    void visit(int nodeIndex, const glm::mat4& parent, int depth) {
        const std::string element = "nodes[" + std::to_string(nodeIndex) + "]";
        if (nodeIndex < 0 || static_cast<std::size_t>(nodeIndex) >= model_.nodes.size()) {
            throw InputError(file_, element, "node index out of range");
        }
        if (depth > kMaxNodeDepth || onPath_.count(nodeIndex)) {
            throw InputError(file_, element, "node hierarchy has a cycle or is deeper than " +
                                                 std::to_string(kMaxNodeDepth));
        }
        onPath_.insert(nodeIndex);
        const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(nodeIndex)];
        glm::mat4 world = parent * localTransform(node, file_, element);
        if (node.mesh >= 0) {
            addMesh(node.mesh, world);
        }
        if (node.camera >= 0 && !scene_.camera) {
            addCamera(node.camera, world);
        }
        addLight(node, world, element);
        for (int child : node.children) {
            visit(child, world, depth + 1);
        }
        onPath_.erase(nodeIndex);
    }

private:
    void addMesh(int meshIndex, const glm::mat4& world) {
        const std::string element = "meshes[" + std::to_string(meshIndex) + "]";
        if (static_cast<std::size_t>(meshIndex) >= model_.meshes.size()) {
            throw InputError(file_, element, "mesh index out of range");
        }
        const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(meshIndex)];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            addPrimitive(mesh.primitives[p], world, element + ".primitives[" + std::to_string(p) + "]");
        }
    }

    void addPrimitive(const tinygltf::Primitive& prim, const glm::mat4& world, const std::string& element) {
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            scene_.warnings.push_back(file_ + ": " + element + ": mode " + std::to_string(prim.mode) +
                                      " is not a triangle mode; skipped");
            return;
        }
        auto attr = [&](const char* name) {
            auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        if (attr("POSITION") < 0) {
            throw InputError(file_, element, "primitive has no POSITION attribute");
        }
        std::vector<glm::vec3> pos = readVec3Accessor(model_, attr("POSITION"), file_);
        std::vector<glm::vec3> nrm;
        std::vector<glm::vec2> uv;
        if (attr("NORMAL") >= 0) {
            nrm = readVec3Accessor(model_, attr("NORMAL"), file_);
        }
        if (attr("TEXCOORD_0") >= 0) {
            uv = readVec2Accessor(model_, attr("TEXCOORD_0"), file_);
        }
        if ((!nrm.empty() && nrm.size() != pos.size()) || (!uv.empty() && uv.size() != pos.size())) {
            throw InputError(file_, element, "attribute counts differ from POSITION's " +
                                                 std::to_string(pos.size()));
        }
        std::uint32_t material = defaultMaterial_;
        if (prim.material >= 0) {
            if (static_cast<std::size_t>(prim.material) >= model_.materials.size()) {
                throw InputError(file_, element, "material " + std::to_string(prim.material) + " out of range");
            }
            material = std::uint32_t(prim.material);
        }
        std::vector<std::uint32_t> corners = triangleCorners(model_, prim, pos.size(), file_, element);
        appendTriangles(pos, nrm, uv, corners, material, world);
    }

    void appendTriangles(const std::vector<glm::vec3>& pos, const std::vector<glm::vec3>& nrm,
                         const std::vector<glm::vec2>& uv, const std::vector<std::uint32_t>& corners,
                         std::uint32_t material, const glm::mat4& world) {
        glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
        // A mirroring transform flips the winding; glTF says the front face flips with it.
        bool mirrored = glm::determinant(glm::mat3(world)) < 0.0f;
        for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
            std::uint32_t c[3] = {corners[t], corners[t + 1], corners[t + 2]};
            if (mirrored) {
                std::swap(c[1], c[2]);
            }
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k) {
                p[k] = glm::vec3(world * glm::vec4(pos[c[k]], 1.0f));
                // Beyond this, centroids, bounds and ray offsets overflow float.
                if (!(glm::all(glm::lessThan(glm::abs(p[k]), glm::vec3(kMaxCoordinate))))) {
                    throw InputError(file_, "meshes", "a vertex lies at (" + std::to_string(p[k].x) + ", " +
                                                          std::to_string(p[k].y) + ", " + std::to_string(p[k].z) +
                                                          ") after its node transforms; expected |x| < 1e18");
                }
            }
            glm::vec3 flat = glm::cross(p[1] - p[0], p[2] - p[0]);
            if (!(glm::length(flat) > 0.0f)) {
                scene_.degenerateTriangles++;  // zero area: can never be hit
                continue;
            }
            for (int k = 0; k < 3; ++k) {
                scene_.positions.push_back(p[k]);
                glm::vec3 n = nrm.empty() ? flat : normalMatrix * nrm[c[k]];
                scene_.normals.push_back(glm::length(n) > 0.0f ? glm::normalize(n) : glm::normalize(flat));
                scene_.uvs.push_back(uv.empty() ? glm::vec2(0.0f) : uv[c[k]]);
            }
            scene_.triangleMaterials.push_back(material);
        }
    }

    void addCamera(int cameraIndex, const glm::mat4& world) {
        const std::string element = "cameras[" + std::to_string(cameraIndex) + "]";
        if (static_cast<std::size_t>(cameraIndex) >= model_.cameras.size()) {
            throw InputError(file_, element, "camera index out of range");
        }
        const tinygltf::Camera& cam = model_.cameras[static_cast<std::size_t>(cameraIndex)];
        if (cam.type != "perspective") {
            scene_.warnings.push_back(file_ + ": " + element + ": " + cam.type + " camera ignored");
            return;
        }
        if (!(cam.perspective.yfov > 0.0 && cam.perspective.yfov < 3.14159)) {
            throw InputError(file_, element, "yfov must be in (0, pi)");
        }
        Camera c;
        c.position = glm::vec3(world[3]);
        c.forward = glm::normalize(glm::vec3(world * glm::vec4(0, 0, -1, 0)));
        c.up = glm::normalize(glm::vec3(world * glm::vec4(0, 1, 0, 0)));
        c.yfov = float(cam.perspective.yfov);
        if (cam.perspective.aspectRatio > 0.0) {
            c.aspectRatio = float(cam.perspective.aspectRatio);
        }
        scene_.camera = c;
    }

    void addLight(const tinygltf::Node& node, const glm::mat4& world, const std::string& element) {
        auto ext = node.extensions.find("KHR_lights_punctual");
        if (ext == node.extensions.end() || !ext->second.Has("light")) {
            return;
        }
        int index = ext->second.Get("light").GetNumberAsInt();
        if (index < 0 || static_cast<std::size_t>(index) >= model_.lights.size()) {
            throw InputError(file_, element, "KHR_lights_punctual light " + std::to_string(index) +
                                                 " out of range");
        }
        const tinygltf::Light& gl = model_.lights[static_cast<std::size_t>(index)];
        PunctualLight l;
        l.name = gl.name;
        glm::vec3 color(1.0f);
        if (gl.color.size() == 3) {
            color = glm::vec3(gl.color[0], gl.color[1], gl.color[2]);
        }
        l.intensity = color * float(gl.intensity);
        l.position = glm::vec3(world[3]);
        l.direction = glm::normalize(glm::vec3(world * glm::vec4(0, 0, -1, 0)));
        if (gl.type == "point") {
            l.type = PunctualType::Point;
        } else if (gl.type == "spot") {
            l.type = PunctualType::Spot;
            l.innerConeAngle = float(gl.spot.innerConeAngle);
            l.outerConeAngle = float(gl.spot.outerConeAngle);
        } else if (gl.type == "directional") {
            l.type = PunctualType::Directional;
        } else {
            throw InputError(file_, "KHR_lights_punctual.lights[" + std::to_string(index) + "]",
                             "unknown light type '" + gl.type + "'");
        }
        scene_.punctualLights.push_back(l);
    }

    const tinygltf::Model& model_;
    const std::string& file_;
    Scene& scene_;
    std::uint32_t defaultMaterial_ = 0;
    std::set<int> onPath_;
};

std::vector<int> rootNodes(const tinygltf::Model& model, const std::string& file) {
    if (!model.scenes.empty()) {
        int s = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (static_cast<std::size_t>(s) >= model.scenes.size()) {
            throw InputError(file, "scene", "default scene " + std::to_string(s) + " out of range");
        }
        return model.scenes[static_cast<std::size_t>(s)].nodes;
    }
    // No scene: every node that is nobody's child is a root.
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const tinygltf::Node& n : model.nodes) {
        for (int c : n.children) {
            if (c >= 0 && static_cast<std::size_t>(c) < model.nodes.size()) {
                isChild[static_cast<std::size_t>(c)] = true;
            }
        }
    }
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        if (!isChild[i]) {
            roots.push_back(int(i));
        }
    }
    return roots;
}

}  // namespace

Scene loadGltf(const std::string& path) {
    tinygltf::Model model = parseFile(path);
    Scene scene;
    scene.sourceFile = path;
    checkExtensions(model, path, scene);
    SceneBuilder builder(model, path, scene);
    for (int root : rootNodes(model, path)) {
        builder.visit(root, glm::mat4(1.0f), 0);
    }
    if (scene.degenerateTriangles) {
        scene.warnings.push_back(path + ": " + std::to_string(scene.degenerateTriangles) +
                                 " zero-area triangles dropped");
    }
    if (scene.triangleCount() == 0) {
        throw InputError(path, "meshes", "the scene has no triangles");
    }
    return scene;
}

}  // namespace hollow
