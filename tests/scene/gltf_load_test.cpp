// Loading real glTF files, and errors that name the file and the element for malformed ones.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/scene_descriptor.h"
#include "scene/scene_tables.h"
#include "support/gltf_fixtures.h"

namespace hollow::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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
}  // namespace hollow::test
