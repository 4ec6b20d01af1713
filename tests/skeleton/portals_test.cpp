// The portals the skeleton finds (precompute/skeleton/portals.h), on the generated scenes whose openings
// are known: door-ajar's 10 cm x 2 m slit through a 20 cm wall, and sky-room's 2 m x 1.2 m window in a
// wall of no thickness, lit from outside; a closed box has none.
#include <gtest/gtest.h>

#include <algorithm>

#include "scene/scene_descriptor.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow::test {
namespace {

SkeletonPrecompute precomputed(const std::string& name) {
    Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/" + name + "/" + name + ".json");
    SkeletonOptions o;
    o.voxelize.gridMax = 250;
    return precomputeSkeleton(scene, o);
}

glm::vec3 centre(const SkeletonPortal& p) { return p.corner + 0.5f * (p.edgeU + p.edgeV); }

// The rectangle's sides, shorter first.
glm::vec2 sides(const SkeletonPortal& p) {
    float u = glm::length(p.edgeU), v = glm::length(p.edgeV);
    return {std::min(u, v), std::max(u, v)};
}

// The portal nearest `where`, or null.
const SkeletonPortal* portalNear(const SkeletonPortals& portals, glm::vec3 where, float within) {
    for (const SkeletonPortal& p : portals.portals) {
        if (glm::length(centre(p) - where) < within) return &p;
    }
    return nullptr;
}

// Cells are 3.3 cm: the rectangle is the slit's void grown back by half a cell on each side.
TEST(SkeletonPortals, DoorAjarsSlitIsThePortalOfTheCamerasRoom) {
    SkeletonPrecompute k = precomputed("door-ajar");
    const SkeletonPortal* slit = portalNear(k.portals, glm::vec3(4.1f, 1.0f, 2.05f), 0.1f);
    ASSERT_NE(slit, nullptr) << k.portals.portals.size() << " portals, none at the slit";
    EXPECT_GE(centre(*slit).x, 4.0f);
    EXPECT_LE(centre(*slit).x, 4.2f);
    EXPECT_NEAR(sides(*slit).x, 0.1f, 0.04f);
    EXPECT_NEAR(sides(*slit).y, 2.0f, 0.1f);
    const std::uint32_t slitIndex = std::uint32_t(slit - k.portals.portals.data());
    std::size_t cameraRoomNodes = 0;
    for (std::size_t n = 0; n < k.graph.nodes.size(); ++n) {
        if (k.graph.nodes[n].position.x >= 4.0f) continue;
        ++cameraRoomNodes;
        EXPECT_EQ(k.portals.portalOfNode[n], slitIndex) << "camera-room node " << n;
    }
    EXPECT_GT(cameraRoomNodes, 2u);
}

// The descent leaves the scene through the window; the thin shell of void around the scene, narrower
// than the window, is not taken for the opening.
TEST(SkeletonPortals, SkyRoomsWindowIsItsPortal) {
    SkeletonPrecompute k = precomputed("sky-room");
    const SkeletonPortal* window = portalNear(k.portals, glm::vec3(6.0f, 1.6f, 2.5f), 0.1f);
    ASSERT_NE(window, nullptr) << k.portals.portals.size() << " portals, none at the window";
    EXPECT_NEAR(sides(*window).x, 1.2f, 0.08f);
    EXPECT_NEAR(sides(*window).y, 2.0f, 0.08f);
    const std::size_t served = std::count(k.portals.portalOfNode.begin(), k.portals.portalOfNode.end(),
                                          std::uint32_t(window - k.portals.portals.data()));
    EXPECT_GT(served, k.graph.nodes.size() / 10) << "of " << k.graph.nodes.size() << " nodes";
}

TEST(SkeletonPortals, AClosedBoxHasNone) {
    SkeletonPrecompute k = precomputed("cornell-box");
    EXPECT_TRUE(k.portals.portals.empty());
    for (std::uint32_t p : k.portals.portalOfNode) EXPECT_EQ(p, kNoPortal);
}

}  // namespace
}  // namespace hollow::test
