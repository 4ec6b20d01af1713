// Properties the generated scenes promise: the corridors' and door-ajar's light is invisible from every
// point of the camera's side, the furnace is closed, the Cornell box light faces down.
#include <random>

#include <gtest/gtest.h>

#include "scene/camera_check.h"
#include "scene/embree_scene.h"
#include "scene/scene_descriptor.h"

namespace hollow {
namespace {

struct Box {
    glm::vec3 min, max;
};

std::string scenePath(const std::string& name) {
    return std::string(HOLLOW_SOURCE_DIR) + "/scenes/" + name + "/" + name + ".json";
}

// Random (corridor point, light point) pairs; returns how many see each other.
std::size_t visiblePairs(const std::string& name, const std::vector<Box>& corridor, std::size_t pairs) {
    Scene scene = loadSceneFile(scenePath(name));
    EmbreeScene embree(scene);
    std::vector<std::size_t> lightTriangles;
    for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
        if (glm::length(scene.materials[scene.triangleMaterials[t]].emission) > 0.0f) {
            lightTriangles.push_back(t);
        }
    }
    EXPECT_FALSE(lightTriangles.empty());
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::size_t visible = 0;
    for (std::size_t i = 0; i < pairs; ++i) {
        const Box& b = corridor[i % corridor.size()];
        glm::vec3 p = b.min + (b.max - b.min) * glm::vec3(unit(rng), unit(rng), unit(rng));
        std::size_t t = lightTriangles[i % lightTriangles.size()];
        float u = unit(rng), v = unit(rng);
        if (u + v > 1.0f) {
            u = 1.0f - u;
            v = 1.0f - v;
        }
        glm::vec3 q = scene.positions[3 * t] * (1.0f - u - v) + scene.positions[3 * t + 1] * u +
                      scene.positions[3 * t + 2] * v;
        glm::vec3 d = q - p;
        float dist = glm::length(d);
        visible += !embree.occluded(p, d / dist, dist * (1.0f - 1e-4f));
    }
    return visible;
}

// Room cells of the floor plans in tools/make_scenes.cpp (0.5 m cells unless given), shrunk off the walls.
Box cells(int col0, int row0, int col1, int row1, float c = 0.5f) {
    const float e = 1e-3f;
    return {{col0 * c + e, e, row0 * c + e}, {(col1 + 1) * c - e, 2.5f - e, (row1 + 1) * c - e}};
}

TEST(GeneratedScenes, CorridorOneCannotSeeItsLight) {
    EXPECT_EQ(visiblePairs("corridor-1", {cells(1, 13, 4, 44)}, 200000), 0u);
}

TEST(GeneratedScenes, CorridorTwoCannotSeeItsLight) {
    EXPECT_EQ(visiblePairs("corridor-2", {cells(1, 26, 4, 50), cells(1, 26, 16, 29), cells(13, 13, 16, 29)}, 200000),
              0u);
}

// The check has power: from inside the side room the light is visible.
TEST(GeneratedScenes, SideRoomSeesTheLight) {
    EXPECT_GT(visiblePairs("corridor-1", {cells(6, 1, 15, 16)}, 20000), 1000u);
}

TEST(GeneratedScenes, DoorAjarCameraRoomCannotSeeItsLight) {
    EXPECT_EQ(visiblePairs("door-ajar", {cells(1, 1, 40, 40, 0.1f)}, 200000), 0u);
}

// The check has power there too: the lit room sees its light, and the slit is open (rays from the camera
// room pass it into the lit room).
TEST(GeneratedScenes, DoorAjarLitRoomSeesTheLightThroughAnOpenSlit) {
    EXPECT_GT(visiblePairs("door-ajar", {cells(43, 1, 82, 40, 0.1f)}, 20000), 1000u);
    Scene scene = loadSceneFile(scenePath("door-ajar"));
    EmbreeScene embree(scene);
    std::optional<EmbreeHit> h = embree.intersect(glm::vec3(2.0f, 1.0f, 2.05f), glm::vec3(1, 0, 0), 1e30f);
    ASSERT_TRUE(h.has_value());
    EXPECT_GT(2.0f + h->t, 8.2f) << "the ray through the slit must reach the lit room's far wall";
}

// Every ray from inside the furnace hits a wall: no leaks to the outside.
TEST(GeneratedScenes, FurnaceIsClosed) {
    Scene scene = loadSceneFile(scenePath("furnace"));
    EmbreeScene embree(scene);
    std::mt19937 rng(6);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (int i = 0; i < 100000; ++i) {
        glm::vec3 d = glm::normalize(glm::vec3(normal(rng), normal(rng), normal(rng)));
        ASSERT_TRUE(embree.intersect(glm::vec3(1.5f, 1.2f, 1.25f), d, 1e30f).has_value()) << "ray " << i;
    }
}

// The camera check warns outside the furnace (every wall faces inward) and inside corridor-1's wall,
// and stays quiet where the scenes' own cameras stand.
TEST(GeneratedScenes, CameraInsideGeometryIsNoticed) {
    for (const char* name : {"furnace", "corridor-1", "cornell-box", "door-ajar"}) {
        Scene scene = loadSceneFile(scenePath(name));
        EXPECT_FALSE(cameraInsideGeometry(scene, scene.camera.value_or(defaultCamera(scene))).has_value()) << name;
    }
    Scene furnace = loadSceneFile(scenePath("furnace"));
    Camera outside;
    outside.position = glm::vec3(-0.5f, 1.0f, 1.25f);  // just west of the box
    EXPECT_TRUE(cameraInsideGeometry(furnace, outside).has_value());
    Scene corridor = loadSceneFile(scenePath("corridor-1"));
    Camera inWall;
    inWall.position = glm::vec3(2.75f, 1.2f, 15.0f);  // inside the wall between the corridor and the room
    std::optional<std::string> message = cameraInsideGeometry(corridor, inWall);
    ASSERT_TRUE(message.has_value());
    EXPECT_NE(message->find("back of surfaces"), std::string::npos) << *message;
}

// Sky-room's window lets the sky in; the furnace, its walls' emission taken away and a sky added, is
// closed, and the check says nothing lights it.
TEST(GeneratedScenes, ClosedSceneLitOnlyFromInfinityIsNoticed) {
    Scene room = loadSceneFile(scenePath("sky-room"));
    EXPECT_FALSE(closedToLightsAtInfinity(room, *room.camera).has_value());
    Scene furnace = loadSceneFile(scenePath("furnace"));
    Camera inside = *furnace.camera;
    EXPECT_FALSE(closedToLightsAtInfinity(furnace, inside).has_value()) << "its walls emit";
    for (Material& m : furnace.materials) m.emission = glm::vec3(0.0f);
    EnvironmentMap sky;
    sky.width = sky.height = 1;
    sky.radiance = {glm::vec3(1.0f)};
    furnace.environment = sky;
    std::optional<std::string> message = closedToLightsAtInfinity(furnace, inside);
    ASSERT_TRUE(message.has_value());
    EXPECT_NE(message->find("nothing lights what the camera sees"), std::string::npos) << *message;
}

}  // namespace
}  // namespace hollow
