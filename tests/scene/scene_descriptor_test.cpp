// Scene descriptors: lights, camera and render settings over a glTF; errors that name the key.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/scene_descriptor.h"
#include "scene/scene_tables.h"
#include "support/gltf_fixtures.h"

namespace hollow::test {
namespace {

using nlohmann::json;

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

}  // namespace
}  // namespace hollow::test
