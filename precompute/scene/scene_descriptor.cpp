#include "scene/scene_descriptor.h"

#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "scene/error.h"
#include "scene/exr_image.h"
#include "scene/gltf_load.h"
#include "scene/preetham_sky.h"
#include "shared/sampling.h"

namespace hollow {
namespace {

using nlohmann::json;

class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    void allowOnly(const json& obj, const std::string& element, std::set<std::string> keys) const {
        if (!obj.is_object()) {
            throw InputError(file_, element, "expected an object");
        }
        for (auto it = obj.begin(); it != obj.end(); ++it) {
            if (!keys.count(it.key())) {
                throw InputError(file_, element + "." + it.key(), "unknown key");
            }
        }
    }

    const json& required(const json& obj, const std::string& element, const char* key) const {
        if (!obj.contains(key)) {
            throw InputError(file_, element + "." + key, "missing required key");
        }
        return obj.at(key);
    }

    float number(const json& v, const std::string& element) const {
        if (!v.is_number()) {
            throw InputError(file_, element, "expected a number, got " + std::string(v.type_name()));
        }
        float f = v.get<float>();
        if (!std::isfinite(f)) {
            throw InputError(file_, element, "expected a finite number");
        }
        return f;
    }

    float positive(const json& v, const std::string& element) const {
        float f = number(v, element);
        if (!(f > 0.0f)) {
            throw InputError(file_, element, "expected a positive number");
        }
        return f;
    }

    std::uint32_t count(const json& v, const std::string& element, std::uint32_t minimum) const {
        if (!v.is_number_integer() || v.get<std::int64_t>() < minimum || v.get<std::int64_t>() > 1 << 30) {
            throw InputError(file_, element, "expected an integer >= " + std::to_string(minimum));
        }
        return v.get<std::uint32_t>();
    }

    glm::vec3 vec3(const json& v, const std::string& element) const {
        if (!v.is_array() || v.size() != 3) {
            throw InputError(file_, element, "expected an array of 3 numbers");
        }
        return {number(v[0], element + "[0]"), number(v[1], element + "[1]"), number(v[2], element + "[2]")};
    }

    glm::vec3 nonNegativeVec3(const json& v, const std::string& element) const {
        glm::vec3 c = vec3(v, element);
        if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f) {
            throw InputError(file_, element, "expected non-negative components");
        }
        return c;
    }

    glm::vec3 direction(const json& v, const std::string& element) const {
        glm::vec3 d = vec3(v, element);
        if (!(glm::length(d) > 0.0f)) {
            throw InputError(file_, element, "expected a non-zero direction");
        }
        return glm::normalize(d);
    }

    bool boolean(const json& v, const std::string& element) const {
        if (!v.is_boolean()) {
            throw InputError(file_, element, "expected true or false");
        }
        return v.get<bool>();
    }

    const std::string& file() const { return file_; }

private:
    std::string file_;
};

void readCamera(const Reader& r, const json& j, Scene& scene) {
    r.allowOnly(j, "camera", {"position", "look_at", "up", "yfov_degrees"});
    Camera c;
    c.position = r.vec3(r.required(j, "camera", "position"), "camera.position");
    glm::vec3 target = r.vec3(r.required(j, "camera", "look_at"), "camera.look_at");
    if (!(glm::length(target - c.position) > 0.0f)) {
        throw InputError(r.file(), "camera.look_at", "must differ from camera.position");
    }
    c.forward = glm::normalize(target - c.position);
    glm::vec3 up = j.contains("up") ? r.direction(j["up"], "camera.up") : glm::vec3(0, 1, 0);
    if (!(glm::length(glm::cross(c.forward, up)) > 1e-6f)) {
        throw InputError(r.file(), "camera.up", "must not be parallel to the view direction");
    }
    c.up = up;
    float fov = j.contains("yfov_degrees") ? r.positive(j["yfov_degrees"], "camera.yfov_degrees") : 45.0f;
    if (fov >= 180.0f) {
        throw InputError(r.file(), "camera.yfov_degrees", "must be below 180");
    }
    c.yfov = glm::radians(fov);
    scene.camera = c;
}

// A rectangle emitting on the side of cross(edge_u, edge_v), as two triangles of a new material.
void addRectLight(const Reader& r, const json& j, const std::string& element, Scene& scene) {
    r.allowOnly(j, element, {"type", "corner", "edge_u", "edge_v", "radiance", "two_sided"});
    glm::vec3 corner = r.vec3(r.required(j, element, "corner"), element + ".corner");
    glm::vec3 eu = r.vec3(r.required(j, element, "edge_u"), element + ".edge_u");
    glm::vec3 ev = r.vec3(r.required(j, element, "edge_v"), element + ".edge_v");
    glm::vec3 normal = glm::cross(eu, ev);
    if (!(glm::length(normal) > 0.0f)) {
        throw InputError(r.file(), element, "edge_u and edge_v span zero area");
    }
    Material m;
    m.name = element;
    m.baseColor = glm::vec3(0.0f);
    m.metallic = 0.0f;
    m.specularWeight = 0.0f;
    m.emission = r.nonNegativeVec3(r.required(j, element, "radiance"), element + ".radiance");
    if (!(m.emission.x + m.emission.y + m.emission.z > 0.0f)) {
        throw InputError(r.file(), element + ".radiance", "a light with zero radiance emits nothing");
    }
    if (j.contains("two_sided")) {
        m.doubleSided = r.boolean(j["two_sided"], element + ".two_sided");
    }
    std::uint32_t mat = static_cast<std::uint32_t>(scene.materials.size());
    scene.materials.push_back(m);
    glm::vec3 n = glm::normalize(normal);
    glm::vec3 quad[4] = {corner, corner + eu, corner + eu + ev, corner + ev};
    const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
    for (const auto& t : tris) {
        for (int k : t) {
            scene.positions.push_back(quad[k]);
            scene.normals.push_back(n);
            scene.uvs.push_back(glm::vec2(0.0f));
        }
        scene.triangleMaterials.push_back(mat);
    }
}

void addPunctualLight(const Reader& r, const json& j, const std::string& element, const std::string& type,
                      Scene& scene) {
    PunctualLight l;
    l.name = element;
    if (type == "point") {
        r.allowOnly(j, element, {"type", "position", "intensity"});
        l.type = PunctualType::Point;
    } else if (type == "spot") {
        r.allowOnly(j, element, {"type", "position", "direction", "intensity", "inner_cone_degrees",
                                 "outer_cone_degrees"});
        l.type = PunctualType::Spot;
        l.innerConeAngle = glm::radians(r.number(r.required(j, element, "inner_cone_degrees"),
                                                 element + ".inner_cone_degrees"));
        l.outerConeAngle = glm::radians(r.positive(r.required(j, element, "outer_cone_degrees"),
                                                   element + ".outer_cone_degrees"));
        if (l.innerConeAngle < 0.0f || l.innerConeAngle > l.outerConeAngle || l.outerConeAngle > 1.5708f) {
            throw InputError(r.file(), element, "expected 0 <= inner_cone_degrees <= outer_cone_degrees <= 90");
        }
    } else {
        r.allowOnly(j, element, {"type", "direction", "irradiance"});
        l.type = PunctualType::Directional;
    }
    if (l.type != PunctualType::Directional) {
        l.position = r.vec3(r.required(j, element, "position"), element + ".position");
        l.intensity = r.nonNegativeVec3(r.required(j, element, "intensity"), element + ".intensity");
    } else {
        l.intensity = r.nonNegativeVec3(r.required(j, element, "irradiance"), element + ".irradiance");
    }
    if (l.type != PunctualType::Point) {
        l.direction = r.direction(r.required(j, element, "direction"), element + ".direction");
    }
    if (!(l.intensity.x + l.intensity.y + l.intensity.z > 0.0f)) {
        throw InputError(r.file(), element, "a light with zero intensity emits nothing");
    }
    scene.punctualLights.push_back(l);
}

void readLights(const Reader& r, const json& j, Scene& scene) {
    if (!j.is_array()) {
        throw InputError(r.file(), "lights", "expected an array");
    }
    for (std::size_t i = 0; i < j.size(); ++i) {
        const std::string element = "lights[" + std::to_string(i) + "]";
        const json& type = r.required(j[i], element, "type");
        std::string t = type.is_string() ? type.get<std::string>() : "";
        if (t == "rect") {
            addRectLight(r, j[i], element, scene);
        } else if (t == "point" || t == "spot" || t == "directional") {
            addPunctualLight(r, j[i], element, t, scene);
        } else {
            throw InputError(r.file(), element + ".type", "expected \"rect\", \"point\", \"spot\" or \"directional\"");
        }
    }
}

// Applies the keys an environment map and a sky share: strength, rotation, background.
void readMapPlacement(const Reader& r, const json& j, const std::string& element, EnvironmentMap& map, Scene& scene) {
    float strength = j.contains("strength") ? r.number(j["strength"], element + ".strength") : 1.0f;
    if (strength < 0.0f) {
        throw InputError(r.file(), element + ".strength", "expected a number >= 0");
    }
    for (glm::vec3& l : map.radiance) l *= strength;
    if (j.contains("rotation_degrees")) {
        map.rotation = glm::radians(r.number(j["rotation_degrees"], element + ".rotation_degrees"));
    }
    if (j.contains("background")) {
        scene.backgroundVisible = r.boolean(j["background"], element + ".background");
    }
    map.source = element;
}

// An EXR beside the descriptor, checked texel by texel: radiance is finite and never negative.
EnvironmentMap readEnvironmentExr(const Reader& r, const json& v, const std::string& element) {
    if (!v.is_string()) {
        throw InputError(r.file(), element, "expected a file name");
    }
    std::filesystem::path path = std::filesystem::path(r.file()).parent_path() / v.get<std::string>();
    Image image;
    try {
        image = readExr(path.string());
    } catch (const std::runtime_error& e) {
        throw InputError(r.file(), element, e.what());
    }
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        glm::vec3 p = image.pixels[i];
        if (!(p.x >= 0.0f && p.y >= 0.0f && p.z >= 0.0f) || !std::isfinite(p.x + p.y + p.z)) {
            throw InputError(r.file(), element,
                             path.string() + ": pixel (" + std::to_string(i % image.width) + ", " +
                                 std::to_string(i / image.width) + ") is negative or not finite");
        }
    }
    EnvironmentMap map;
    map.width = image.width;
    map.height = image.height;
    map.radiance = std::move(image.pixels);
    return map;
}

// "environment": an equirectangular EXR, or one radiance from every direction.
void readEnvironment(const Reader& r, const json& j, Scene& scene) {
    r.allowOnly(j, "environment", {"exr", "radiance", "strength", "rotation_degrees", "background"});
    if (j.contains("exr") == j.contains("radiance")) {
        throw InputError(r.file(), "environment", "expected either \"exr\" (a file) or \"radiance\" (a colour)");
    }
    EnvironmentMap map;
    if (j.contains("exr")) {
        map = readEnvironmentExr(r, j["exr"], "environment.exr");
    } else {
        map.width = map.height = 1;
        map.radiance = {r.nonNegativeVec3(j["radiance"], "environment.radiance")};
    }
    readMapPlacement(r, j, "environment", map, scene);
    scene.environment = std::move(map);
}

// "sky": Preetham's clear sky for the sun's position (the sun's own, or sun_direction), baked to a map.
void readSky(const Reader& r, const json& j, const json& sun, Scene& scene) {
    r.allowOnly(j, "sky", {"model", "turbidity", "sun_direction", "strength", "rotation_degrees", "background",
                           "resolution"});
    const json& model = r.required(j, "sky", "model");
    if (!model.is_string() || model.get<std::string>() != "preetham") {
        throw InputError(r.file(), "sky.model", "expected \"preetham\"");
    }
    PreethamSky sky;
    if (j.contains("turbidity")) {
        sky.turbidity = r.number(j["turbidity"], "sky.turbidity");
        if (sky.turbidity < kPreethamMinTurbidity || sky.turbidity > kPreethamMaxTurbidity) {
            throw InputError(r.file(), "sky.turbidity", "expected a number in [2, 10], the model's fitted range");
        }
    }
    if (j.contains("sun_direction")) {
        sky.toSun = -r.direction(j["sun_direction"], "sky.sun_direction");
    } else if (sun.is_object() && sun.contains("direction")) {
        sky.toSun = -r.direction(sun["direction"], "sun.direction");
    } else {
        throw InputError(r.file(), "sky.sun_direction", "missing: give the sky a sun_direction or the scene a sun");
    }
    if (!(sky.toSun.y > 0.0f)) {
        throw InputError(r.file(), j.contains("sun_direction") ? "sky.sun_direction" : "sun.direction",
                         "the sun is at or below the horizon (the light must travel downward, y < 0)");
    }
    if (j.contains("resolution")) {
        const json& res = j["resolution"];
        if (!res.is_array() || res.size() != 2) {
            throw InputError(r.file(), "sky.resolution", "expected [width, height]");
        }
        sky.width = r.count(res[0], "sky.resolution[0]", 4);
        sky.height = r.count(res[1], "sky.resolution[1]", 2);
    }
    EnvironmentMap map = bakePreethamSky(sky);
    readMapPlacement(r, j, "sky", map, scene);
    scene.environment = std::move(map);
}

void readSun(const Reader& r, const json& j, Scene& scene) {
    r.allowOnly(j, "sun", {"direction", "angular_diameter_degrees", "irradiance"});
    SunLight sun;
    sun.direction = r.direction(r.required(j, "sun", "direction"), "sun.direction");
    sun.irradiance = r.nonNegativeVec3(r.required(j, "sun", "irradiance"), "sun.irradiance");
    if (!(gpu::luminance(sun.irradiance) > 0.0f)) {
        throw InputError(r.file(), "sun.irradiance", "a sun of zero irradiance emits nothing");
    }
    if (j.contains("angular_diameter_degrees")) {
        float d = r.positive(j["angular_diameter_degrees"], "sun.angular_diameter_degrees");
        if (d >= 180.0f) throw InputError(r.file(), "sun.angular_diameter_degrees", "must be below 180");
        sun.angularRadius = glm::radians(0.5f * d);
    }
    scene.sun = sun;
}

// Replaces every material of the glTF (Sponza ships none; the paper's scenes are diffuse).
void readMaterialOverride(const Reader& r, const json& j, Scene& scene, std::size_t gltfMaterials) {
    r.allowOnly(j, "material_override", {"base_color", "metallic", "roughness", "specular"});
    for (std::size_t i = 0; i < gltfMaterials; ++i) {
        Material& m = scene.materials[i];
        if (j.contains("base_color")) {
            m.baseColor = r.nonNegativeVec3(j["base_color"], "material_override.base_color");
            m.baseColorTexture = kNoTexture;
        }
        if (j.contains("metallic")) {
            m.metallic = r.number(j["metallic"], "material_override.metallic");
            m.metallicRoughnessTexture = kNoTexture;
        }
        if (j.contains("roughness")) {
            m.roughness = r.number(j["roughness"], "material_override.roughness");
            m.metallicRoughnessTexture = kNoTexture;
        }
        if (j.contains("specular")) {
            m.specularWeight = r.number(j["specular"], "material_override.specular");
        }
    }
}

void readRenderSettings(const Reader& r, const json& j, Scene& scene) {
    r.allowOnly(j, "render", {"width", "height", "spp", "max_depth", "seed", "nee", "c_skel", "skeleton_exponent"});
    RenderSettings& s = scene.settings;
    if (j.contains("width")) s.width = r.count(j["width"], "render.width", 1);
    if (j.contains("height")) s.height = r.count(j["height"], "render.height", 1);
    if (j.contains("spp")) s.spp = r.count(j["spp"], "render.spp", 1);
    if (j.contains("max_depth")) s.maxDepth = r.count(j["max_depth"], "render.max_depth", 0);
    if (j.contains("seed")) s.seed = r.count(j["seed"], "render.seed", 0);
    if (j.contains("c_skel")) {
        float c = r.number(j["c_skel"], "render.c_skel");
        if (c < 0.0f || c > 1.0f) throw InputError(r.file(), "render.c_skel", "expected a probability in [0, 1]");
        s.skeletonProbability = c;
    }
    if (j.contains("skeleton_exponent")) {
        s.skeletonExponent = r.number(j["skeleton_exponent"], "render.skeleton_exponent");
        if (*s.skeletonExponent < 0.0f) throw InputError(r.file(), "render.skeleton_exponent", "expected s >= 0");
    }
    if (j.contains("nee")) {
        s.nee = r.boolean(j["nee"], "render.nee");
    }
}

json parseJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw InputError(path, "file", std::filesystem::exists(path) ? "cannot be read" : "does not exist");
    }
    try {
        return json::parse(in);
    } catch (const json::parse_error& e) {
        throw InputError(path, "json", std::string("parse error: ") + e.what());
    }
}

Scene loadDescriptor(const std::string& path) {
    json j = parseJson(path);
    Reader r(path);
    r.allowOnly(j, "descriptor",
                {"gltf", "camera", "lights", "environment", "sky", "sun", "material_override", "render", "comment"});
    const json& gltf = r.required(j, "descriptor", "gltf");
    if (!gltf.is_string()) {
        throw InputError(path, "gltf", "expected a file name");
    }
    std::filesystem::path gltfPath = std::filesystem::path(path).parent_path() / gltf.get<std::string>();
    if (!std::filesystem::exists(gltfPath)) {
        throw InputError(path, "gltf", "'" + gltfPath.string() + "' does not exist");
    }
    Scene scene = loadGltf(gltfPath.string());
    std::size_t gltfMaterials = scene.materials.size();
    if (j.contains("material_override")) {
        readMaterialOverride(r, j["material_override"], scene, gltfMaterials);
    }
    if (j.contains("camera")) {
        readCamera(r, j["camera"], scene);
    }
    if (j.contains("lights")) {
        readLights(r, j["lights"], scene);
    }
    if (j.contains("environment") && j.contains("sky")) {
        throw InputError(path, "sky", "a scene has one map at infinity: give \"environment\" or \"sky\", not both");
    }
    if (j.contains("environment")) {
        readEnvironment(r, j["environment"], scene);
    }
    if (j.contains("sky")) {
        readSky(r, j["sky"], j.contains("sun") ? j["sun"] : json(), scene);
    }
    if (j.contains("sun")) {
        readSun(r, j["sun"], scene);
    }
    if (j.contains("render")) {
        readRenderSettings(r, j["render"], scene);
    }
    scene.sourceFile = path;
    return scene;
}

}  // namespace

Scene loadSceneFile(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".json") {
        return loadDescriptor(path);
    }
    if (ext == ".gltf" || ext == ".glb") {
        return loadGltf(path);
    }
    throw InputError(path, "file", "expected a .json scene descriptor, a .gltf or a .glb");
}

}  // namespace hollow
