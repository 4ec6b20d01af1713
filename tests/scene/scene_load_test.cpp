// Loading real glTF files, and errors that name the file and the element for malformed ones.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/error.h"
#include "scene/scene_descriptor.h"
#include "scene/scene_tables.h"

namespace hollow {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string sharedScenes() { return std::string(HOLLOW_SOURCE_DIR) + "/../shared/scenes"; }

class TempDir {
public:
    TempDir() : path_(fs::temp_directory_path() / ("hollow_test_" + std::to_string(::getpid()) + "_" +
                                                  std::to_string(counter_++))) {
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path_ / name) << text;
        return (path_ / name).string();
    }

private:
    static inline int counter_ = 0;
    fs::path path_;
};

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= std::uint32_t(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= bytes[i + 2];
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[v & 63] : '=';
    }
    return out;
}

// A one-triangle glTF with an emissive material; positions and indices are written as given.
json triangleGltf(const std::vector<float>& positions, const std::vector<std::uint16_t>& indices, int mode = 4) {
    std::vector<unsigned char> bytes(positions.size() * 4 + indices.size() * 2);
    std::memcpy(bytes.data(), positions.data(), positions.size() * 4);
    std::memcpy(bytes.data() + positions.size() * 4, indices.data(), indices.size() * 2);
    json prim = {{"attributes", {{"POSITION", 0}}}, {"material", 0}, {"mode", mode}};
    json accessors = {{{"bufferView", 0}, {"componentType", 5126}, {"count", positions.size() / 3}, {"type", "VEC3"}}};
    json views = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positions.size() * 4}}};
    if (!indices.empty()) {
        prim["indices"] = 1;
        accessors.push_back({{"bufferView", 1}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}});
        views.push_back({{"buffer", 0}, {"byteOffset", positions.size() * 4}, {"byteLength", indices.size() * 2}});
    }
    return {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", {prim}}}}},
            {"materials", {{{"emissiveFactor", {1.0, 1.0, 1.0}}}}},
            {"accessors", accessors},
            {"bufferViews", views},
            {"buffers", {{{"byteLength", bytes.size()},
                          {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}}};
}

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// Runs the loader and the table builder; returns the error message, or "" when both succeed.
std::string loadError(const std::string& path) {
    try {
        Scene s = loadSceneFile(path);
        std::vector<std::string> warnings;
        buildSceneTables(s, warnings);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void expectError(const std::string& path, const std::string& element, const std::string& reason) {
    std::string message = loadError(path);
    EXPECT_NE(message.find(path), std::string::npos) << "message does not name the file: " << message;
    EXPECT_NE(message.find(element), std::string::npos) << "message does not name " << element << ": " << message;
    EXPECT_NE(message.find(reason), std::string::npos) << "message does not say '" << reason << "': " << message;
}

TEST(SceneLoad, ValidTriangle) {
    TempDir dir;
    std::string path = dir.write("ok.gltf", triangleGltf(kTriangle, {0, 1, 2}).dump());
    Scene s = loadSceneFile(path);
    ASSERT_EQ(s.triangleCount(), 1u);
    EXPECT_EQ(s.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(loadError(path), "");
}

TEST(SceneLoad, TriangleStripAndFanAreUnrolled) {
    TempDir dir;
    std::vector<float> quad = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    EXPECT_EQ(loadSceneFile(dir.write("strip.gltf", triangleGltf(quad, {}, 5).dump())).triangleCount(), 2u);
    EXPECT_EQ(loadSceneFile(dir.write("fan.gltf", triangleGltf(quad, {0, 1, 3, 2}, 6).dump())).triangleCount(), 2u);
}

TEST(SceneLoad, MissingFile) { expectError("/nonexistent/scene.gltf", "file", "does not exist"); }

TEST(SceneLoad, BrokenJson) {
    TempDir dir;
    expectError(dir.write("broken.json", "{\"gltf\": \"x.gltf\", "), "json", "parse error");
    expectError(dir.write("broken.gltf", "{\"asset\": {\"version\": "), "gltf", "");
}

TEST(SceneLoad, IndexOutOfRange) {
    TempDir dir;
    expectError(dir.write("index.gltf", triangleGltf(kTriangle, {0, 1, 7}).dump()), "meshes[0].primitives[0]",
                "index 7 at position 2 is out of range");
}

TEST(SceneLoad, NanPosition) {
    TempDir dir;
    std::vector<float> p = kTriangle;
    p[4] = std::nanf("");
    expectError(dir.write("nan.gltf", triangleGltf(p, {0, 1, 2}).dump()), "accessors[0]", "not finite");
}

TEST(SceneLoad, NoTriangles) {
    TempDir dir;
    expectError(dir.write("points.gltf", triangleGltf(kTriangle, {0, 1, 2}, 0).dump()), "meshes",
                "no triangles");
}

TEST(SceneLoad, NoLight) {
    TempDir dir;
    json g = triangleGltf(kTriangle, {0, 1, 2});
    g["materials"][0].erase("emissiveFactor");
    expectError(dir.write("dark.gltf", g.dump()), "lights", "no light");
}

TEST(SceneLoad, AccessorPastItsBuffer) {
    TempDir dir;
    json g = triangleGltf(kTriangle, {0, 1, 2});
    g["accessors"][0]["count"] = 1000;
    expectError(dir.write("short.gltf", g.dump()), "accessors[0]", "bytes but its bufferView has");
}

TEST(SceneLoad, UnsupportedRequiredExtension) {
    TempDir dir;
    json g = triangleGltf(kTriangle, {0, 1, 2});
    g["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    g["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    expectError(dir.write("draco.gltf", g.dump()), "extensionsRequired", "KHR_draco_mesh_compression");
}

TEST(SceneDescriptor, WrongTypesAndUnknownKeys) {
    TempDir dir;
    dir.write("tri.gltf", triangleGltf(kTriangle, {0, 1, 2}).dump());
    expectError(dir.write("a.json", R"({"gltf": "tri.gltf", "render": {"spp": "many"}})"), "render.spp",
                "expected an integer");
    expectError(dir.write("b.json", R"({"gltf": "tri.gltf", "camera": {"position": [0, 0], "look_at": [0, 0, -1]}})"),
                "camera.position", "3 numbers");
    expectError(dir.write("c.json", R"({"gltf": "tri.gltf", "lihgts": []})"), "descriptor.lihgts", "unknown key");
    expectError(dir.write("d.json", R"({"gltf": "tri.gltf", "lights": [{"type": "rect", "corner": [0,0,0],
        "edge_u": [1,0,0], "edge_v": [2,0,0], "radiance": [1,1,1]}]})"),
                "lights[0]", "zero area");
    expectError(dir.write("e.json", R"({"gltf": "missing.gltf"})"), "gltf", "missing.gltf' does not exist");
}

TEST(SceneDescriptor, AddsLightsCameraAndOverrides) {
    TempDir dir;
    json g = triangleGltf(kTriangle, {0, 1, 2});
    g["materials"][0].erase("emissiveFactor");
    dir.write("tri.gltf", g.dump());
    std::string path = dir.write("scene.json", R"({"gltf": "tri.gltf",
        "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "yfov_degrees": 30},
        "lights": [{"type": "rect", "corner": [0, 2, 0], "edge_u": [0, 0, 1], "edge_v": [1, 0, 0],
                    "radiance": [5, 5, 5]},
                   {"type": "point", "position": [0, 1, 1], "intensity": [2, 2, 2]}],
        "material_override": {"base_color": [0.7, 0.7, 0.7], "metallic": 0, "specular": 0},
        "render": {"width": 64, "height": 32, "spp": 4, "max_depth": 3, "nee": false}})");
    Scene s = loadSceneFile(path);
    ASSERT_TRUE(s.camera.has_value());
    EXPECT_NEAR(s.camera->yfov, glm::radians(30.0f), 1e-6f);
    EXPECT_EQ(s.triangleCount(), 3u);  // the triangle and the rectangle's two
    EXPECT_EQ(s.punctualLights.size(), 1u);
    EXPECT_EQ(s.materials[0].baseColor, glm::vec3(0.7f));
    EXPECT_EQ(s.materials[0].specularWeight, 0.0f);
    EXPECT_EQ(*s.settings.width, 64u);
    EXPECT_FALSE(*s.settings.nee);
    std::vector<std::string> warnings;
    SceneTables t = buildSceneTables(s, warnings);
    ASSERT_EQ(t.lights.size(), 3u);
    EXPECT_FLOAT_EQ(t.lights.back().cdf, 1.0f);
    float total = 0.0f;
    for (const gpu::Light& l : t.lights) {
        total += l.pmf;
    }
    EXPECT_NEAR(total, 1.0f, 1e-6f);
}

// The third-party scenes in ../shared/scenes, with the triangle counts their README lists.
TEST(SharedScenes, LoadWithExpectedTriangleCounts) {
    if (!fs::exists(sharedScenes())) {
        GTEST_SKIP() << sharedScenes() << " is absent";
    }
    const std::vector<std::pair<std::string, std::size_t>> scenes = {
        {"cornell_box_bitterli/cornell_box_core.gltf", 36},
        {"cornell_box_nvpro/cornellBox.gltf", 16732},  // 16,720 unique, one cube instanced twice
        {"veach_mis/veach_mis_core.gltf", 2932},
        {"hotel_room/hotel_room.gltf", 99029},
        {"dream_apartment/dream_apartment.gltf", 177934},
        {"sponza_lod4_decimated/sponza_s_lod4.glb", 187364},
        {"damaged_helmet/DamagedHelmet.gltf", 15452},
        {"box/Box.gltf", 12}};
    for (const auto& [file, triangles] : scenes) {
        std::string path = sharedScenes() + "/" + file;
        Scene s;
        ASSERT_NO_THROW(s = loadSceneFile(path)) << file;
        // Zero-area triangles are dropped and counted.
        EXPECT_EQ(s.triangleCount() + s.degenerateTriangles, triangles) << file;
    }
}

TEST(SharedScenes, DamagedHelmetTexturesDecode) {
    std::string path = sharedScenes() + "/damaged_helmet/DamagedHelmet.gltf";
    if (!fs::exists(path)) {
        GTEST_SKIP() << path << " is absent";
    }
    Scene s = loadSceneFile(path);
    ASSERT_FALSE(s.textures.empty());
    for (const Texture& t : s.textures) {
        EXPECT_EQ(t.rgba8.size(), std::size_t(t.width) * t.height) << t.name;
    }
    std::vector<std::string> warnings;
    EXPECT_NO_THROW(buildSceneTables(s, warnings)) << "its emissive texture makes it lit";
}

}  // namespace
}  // namespace hollow
