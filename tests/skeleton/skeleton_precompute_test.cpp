// The whole skeleton precompute on corridor-1: topology at two resolutions, importance points that lead
// to the door, determinism, and bad input reported.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "scene/error.h"
#include "scene/scene_descriptor.h"
#include "skeleton/skeleton_precompute.h"
#include "skeleton/voxelize.h"
#include "support/void_grids.h"

namespace hollow::test {
namespace {

// Corridor-1 at the given resolution: the void's Betti numbers equal the skeleton graph's.
void expectCorridorTopology(int gridMax) {
    Scene scene = corridorOne();
    VoxelizeOptions vo;
    vo.gridMax = gridMax;
    GridShape shape = makeGridShape(scene, vo);
    PrimaryLight light = primaryLight(scene, 1.5f * shape.cellSize);
    ByteGrid solid = voxelizeSurfaces(scene, shape, 0);
    VoidInfo v = reachableVoid(solid, light.position, 4, scene.sourceFile);
    Betti b = betti(v.voidCells);
    std::printf("void at %d: b0 %d b1 %d b2 %d\n", gridMax, b.b0, b.b1, b.b2);
    ThinningResult k = skeletonOf(v.voidCells);
    Betti bk = betti(k.skeleton);
    std::printf("skeleton: b0 %d b1 %d b2 %d\n", bk.b0, bk.b1, bk.b2);
    expectSameTopology(v.voidCells, k.skeleton);
}

TEST(SkeletonPipeline, CorridorOneTopologyCoarse) { expectCorridorTopology(250); }
// At 500 cells the room's outer wall lies exactly on a cell boundary: a regression test for rounding in
// the conservative voxelization (it once opened a tunnel around the building).
TEST(SkeletonPipeline, CorridorOneTopologyFine) { expectCorridorTopology(500); }


// The corridor runs along z from 22.5 down to its door at z in [7, 8]: every corridor node's importance
// point pulls toward the door.
class CorridorPipeline : public ::testing::TestWithParam<int> {};

// Both at full resolution and with the skeleton thinned at half resolution.
INSTANTIATE_TEST_SUITE_P(SkeletonScale, CorridorPipeline, ::testing::Values(1, 2));

TEST_P(CorridorPipeline, ImportancePointsLeadToTheDoor) {
    SkeletonOptions o;
    o.voxelize.gridMax = 250;
    o.skeletonScale = GetParam();
    SkeletonPrecompute r = precomputeSkeleton(corridorOne(), o);
    int checked = 0;
    for (std::size_t i = 0; i < r.graph.nodes.size(); ++i) {
        glm::vec3 p = r.graph.nodes[i].position;
        if (p.x < 2.5f && p.z > 8.5f) {
            ++checked;
            EXPECT_LT(std::abs(r.importance.points[i].z - 7.5f), std::abs(p.z - 7.5f)) << "node " << i;
        }
    }
    EXPECT_GT(checked, 5);
    EXPECT_EQ(r.graph.cycles(), 0);
    EXPECT_EQ(r.graph.components, 1u);
    // The nearest-node grid labels every cell, and a corridor cell maps to a corridor node.
    for (std::uint32_t n : r.nearestNode.node) {
        ASSERT_LT(n, r.graph.nodes.size());
    }
    glm::ivec3 c = r.grid.cellOf({1.5f, 1.2f, 15.0f});
    glm::vec3 nodeAt = r.graph.nodes[r.nearestNode.node[r.grid.index(c.x, c.y, c.z)]].position;
    EXPECT_LT(nodeAt.x, 2.5f) << "a corridor cell must not map to the room behind the wall";
}

TEST_P(CorridorPipeline, SameResultWithOneAndTwoThreads) {
    SkeletonOptions o;
    o.voxelize.gridMax = 160;
    o.skeletonScale = GetParam();
    SkeletonPrecompute a, b;
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        a = precomputeSkeleton(corridorOne(), o);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        b = precomputeSkeleton(corridorOne(), o);
    }
    ASSERT_EQ(a.graph.nodes.size(), b.graph.nodes.size());
    EXPECT_EQ(a.nearestNode.node, b.nearestNode.node);
    for (std::size_t i = 0; i < a.importance.points.size(); ++i) {
        EXPECT_EQ(a.importance.points[i], b.importance.points[i]);
    }
}

TEST(SkeletonPipeline, BadInputIsReported) {
    Scene scene = corridorOne();
    SkeletonOptions tooBig;
    tooBig.voxelize.gridMax = 4000;
    tooBig.voxelize.maxCells = 1u << 24;
    EXPECT_THROW(precomputeSkeleton(scene, tooBig), InputError) << "grid too large for memory";
    Scene outside = scene;
    for (Material& m : outside.materials) m.emission = glm::vec3(0.0f);
    PunctualLight far;
    far.position = glm::vec3(100.0f, 0.0f, 0.0f);
    outside.punctualLights = {far};
    SkeletonOptions o;
    o.voxelize.gridMax = 64;
    try {
        precomputeSkeleton(outside, o);
        ADD_FAILURE() << "a light outside the grid must be refused";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("outside the voxel grid"), std::string::npos) << e.what();
    }
    Scene dark = scene;
    for (Material& m : dark.materials) m.emission = glm::vec3(0.0f);
    EXPECT_THROW(precomputeSkeleton(dark, o), InputError) << "no light";
}


// A light inside solid matter with no empty cell near it: no void to build a skeleton of.
TEST(SkeletonPipeline, NoVoidIsReported) {
    ByteGrid solid = solidGrid(12, 12, 12);
    for (auto& c : solid.cells) c = 1;
    EXPECT_THROW(reachableVoid(solid, glm::vec3(6.0f), 3, "test"), InputError);
}

// Sky-room is lit only from outside, through one window in its +x wall (x = 6, y in [1, 2.2], z in
// [1.5, 3.5]): the light is the outside, the skeleton runs from the room out through the window, and the
// importance points of the nodes in the room lie toward the window.
TEST(SkeletonPipeline, SkyLitRoomSkeletonLeadsOutThroughTheWindow) {
    Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/sky-room/sky-room.json");
    SkeletonOptions o;
    o.voxelize.gridMax = 200;
    SkeletonPrecompute k = precomputeSkeleton(scene, o);
    EXPECT_TRUE(k.light.outside) << k.light.description;
    auto inRoom = [](glm::vec3 p) { return p.x > 0.2f && p.x < 5.8f && p.y > 0.2f && p.y < 2.8f && p.z > 0.2f && p.z < 4.8f; };
    auto inWindow = [](glm::vec3 p) {
        return std::abs(p.x - 6.0f) < 0.3f && p.y > 1.0f && p.y < 2.2f && p.z > 1.5f && p.z < 3.5f;
    };
    bool throughWindow = false;
    std::size_t roomNodes = 0, towardWindow = 0;
    for (std::size_t n = 0; n < k.graph.nodes.size(); ++n) {
        glm::vec3 p = k.graph.nodes[n].position;
        throughWindow |= inWindow(p);
        if (!inRoom(p)) continue;
        ++roomNodes;
        towardWindow += k.importance.points[n].x > p.x ? 1 : 0;
        EXPECT_LT(k.importance.pathCost[n], 3.0e38f) << "node " << n << " reaches the outside";
    }
    EXPECT_TRUE(throughWindow) << "no skeleton node in the window";
    EXPECT_GT(roomNodes, 0u);
    EXPECT_EQ(towardWindow, roomNodes) << "every room node's importance point lies toward the window wall";
    EXPECT_FALSE(inRoom(k.graph.nodes[k.importance.lightNode].position)) << "the light node is outside";
}

// Door-ajar's rooms are joined by a 10 cm slit, three cells at 250 cells: the default dilation closes it,
// which would leave the camera's room out of the light's void and the skeleton one node in the lit room.
// The precompute takes dilation 0, which keeps the camera's room, and a skeleton running through the slit.
// A camera inside the dividing wall (a hollow of its own) is cut off at every dilation: it is reported,
// and the asked dilation stands.
TEST(SkeletonPipeline, DilationKeepsTheCamerasRoomInTheLightsVoid) {
    Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/door-ajar/door-ajar.json");
    ASSERT_TRUE(scene.camera.has_value());
    SkeletonOptions o;
    o.voxelize.gridMax = 250;
    SkeletonPrecompute k = precomputeSkeleton(scene, o);
    EXPECT_EQ(k.dilation, 0);
    EXPECT_FALSE(k.cameraCutOff);
    std::size_t cameraRoomNodes = 0, towardSlit = 0;
    for (std::size_t n = 0; n < k.graph.nodes.size(); ++n) {
        glm::vec3 p = k.graph.nodes[n].position;
        if (p.x > 4.0f) continue;
        ++cameraRoomNodes;
        towardSlit += k.importance.points[n].x > p.x ? 1 : 0;
    }
    EXPECT_GT(cameraRoomNodes, 2u) << k.graph.nodes.size() << " nodes";
    EXPECT_EQ(towardSlit, cameraRoomNodes) << "every camera-room node's importance point lies toward the slit";

    scene.camera->position = glm::vec3(4.2f, 1.0f, 1.0f);  // inside the dividing wall
    SkeletonPrecompute walled = precomputeSkeleton(scene, o);
    EXPECT_EQ(walled.dilation, 1);
    EXPECT_TRUE(walled.cameraCutOff);
}

}  // namespace
}  // namespace hollow::test
