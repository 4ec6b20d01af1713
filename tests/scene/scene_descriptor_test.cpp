// Scene descriptors: lights, camera and render settings over a glTF; errors that name the key.

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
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

// A 2 x 1 EXR whose R, G and B channels hold `type` values (given as floats, for FLOAT and HALF).
void writeTinyExr(const std::string& path, Imf::PixelType type, float value) {
    Imf::Header header(2, 1);
    for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(type));
    Imf::OutputFile file(path.c_str(), header);
    float f[2] = {value, value};
    unsigned u[2] = {7, 7};
    Imath::half h[2] = {Imath::half(value), Imath::half(value)};
    char* base = type == Imf::UINT ? reinterpret_cast<char*>(u)
                 : type == Imf::HALF ? reinterpret_cast<char*>(h)
                                     : reinterpret_cast<char*>(f);
    const std::size_t stride = type == Imf::HALF ? 2 : 4;
    Imf::FrameBuffer fb;
    for (const char* c : {"R", "G", "B"}) fb.insert(c, Imf::Slice(type, base, stride, 2 * stride));
    file.setFrameBuffer(fb);
    file.writePixels(1);
}

TEST(SceneDescriptor, LightsAtInfinityRefuseBadInputNamingTheKey) {
    TempDir dir;
    json g = triangleGltf(kTriangle, {0, 1, 2});
    g["materials"][0].erase("emissiveFactor");
    dir.write("tri.gltf", g.dump());
    auto scene = [&](const std::string& name, const std::string& lights) {
        return dir.write(name, R"({"gltf": "tri.gltf", )" + lights + "}");
    };
    expectError(scene("a.json", R"("environment": {"exr": "nowhere.exr"})"), "environment.exr", "does not exist");
    dir.write("png.exr", "\x89PNG not an EXR at all");
    expectError(scene("b.json", R"("environment": {"exr": "png.exr"})"), "environment.exr", "cannot read EXR");
    writeTinyExr(dir.write("uint.exr", ""), Imf::UINT, 0.0f);
    expectError(scene("c.json", R"("environment": {"exr": "uint.exr"})"), "environment.exr",
                "channel R holds integers; expected half or float");
    writeTinyExr(dir.write("negative.exr", ""), Imf::FLOAT, -1.0f);
    expectError(scene("d.json", R"("environment": {"exr": "negative.exr"})"), "environment.exr",
                "pixel (0, 0) is negative or not finite");
    expectError(scene("e.json", R"("environment": {"radiance": [0, 0, 0]})"), "environment",
                "black everywhere: it emits nothing");
    writeTinyExr(dir.write("black.exr", ""), Imf::HALF, 0.0f);
    expectError(scene("f.json", R"("environment": {"exr": "black.exr"})"), "environment", "black everywhere");
    expectError(scene("g.json", R"("environment": {"exr": "black.exr", "radiance": [1, 1, 1]})"), "environment",
                "either \"exr\"");
    expectError(scene("h.json", R"("sun": {"irradiance": [1, 1, 1]})"), "sun.direction", "missing required key");
    expectError(scene("i.json", R"("sun": {"direction": [0, 0, 0], "irradiance": [1, 1, 1]})"), "sun.direction",
                "non-zero direction");
    expectError(scene("j.json", R"("sun": {"direction": [0, -1, 0], "irradiance": [0, 0, 0]})"), "sun.irradiance",
                "zero irradiance");
    expectError(scene("k.json", R"("environment": {"radiance": [1, 1, 1], "background": 1})"),
                "environment.background", "expected true or false");
}

TEST(SceneDescriptor, ReadsLightsAtInfinity) {
    TempDir dir;
    json g = triangleGltf(kTriangle, {0, 1, 2});
    g["materials"][0].erase("emissiveFactor");
    dir.write("tri.gltf", g.dump());
    writeTinyExr(dir.write("sky.exr", ""), Imf::HALF, 2.0f);
    Scene s = loadSceneFile(dir.write("sky.json", R"({"gltf": "tri.gltf",
        "environment": {"exr": "sky.exr", "strength": 1.5, "rotation_degrees": 90, "background": false},
        "sun": {"direction": [0, -2, 0], "irradiance": [4, 4, 4], "angular_diameter_degrees": 1}})"));
    ASSERT_TRUE(s.environment && s.sun);
    EXPECT_EQ(s.environment->width, 2u);
    EXPECT_EQ(s.environment->height, 1u);
    EXPECT_FLOAT_EQ(s.environment->radiance[1].y, 3.0f);
    EXPECT_NEAR(s.environment->rotation, 0.5f * 3.14159265f, 1e-6f);
    EXPECT_FALSE(s.backgroundVisible);
    EXPECT_FLOAT_EQ(s.sun->direction.y, -1.0f);
    EXPECT_NEAR(s.sun->angularRadius, 0.5f * 3.14159265f / 180.0f, 1e-7f);
    std::vector<std::string> warnings;
    SceneTables t = buildSceneTables(s, warnings);
    EXPECT_EQ(t.lightSummary.count, 2u) << "the environment and the sun, the triangle emits nothing";
    EXPECT_EQ(t.lightSummary.cameraSeesInfinite, 0u);
}

}  // namespace
}  // namespace hollow::test
