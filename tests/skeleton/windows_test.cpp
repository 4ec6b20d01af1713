// The windows among the skeleton's portals (precompute/skeleton/windows.h): a portal with the outside on
// one side is one, oriented out, whichever way its edges ran; a door between two closed rooms is not;
// and sky-room's window is found by the precompute itself, pointing out of the room (+x).
#include <gtest/gtest.h>

#include "scene/scene_descriptor.h"
#include "shared/layout.h"
#include "skeleton/skeleton_precompute.h"
#include "skeleton/windows.h"

namespace hollow::test {
namespace {

SkeletonPortal rectangle(glm::vec3 corner, glm::vec3 edgeU, glm::vec3 edgeV) {
    SkeletonPortal p;
    p.corner = corner;
    p.edgeU = edgeU;
    p.edgeV = edgeV;
    return p;
}

// Portals in the plane x = 0, edges either way round; the outside lies at x > 0 (rays that go there
// leave the scene) except where `closed`.
TEST(Windows, OutsideOnOneSideMakesAWindowPointingOut) {
    const SkeletonPortal forward = rectangle(glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 0.0f, 2.0f));
    const SkeletonPortal reversed = rectangle(glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 2.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    EscapeTest outsideAtPositiveX = [](glm::vec3 o, glm::vec3 d) { return o.x > 0.0f && d.x > 0.0f; };
    std::vector<SkeletonPortal> w = findWindows({forward, reversed}, outsideAtPositiveX, 8);
    ASSERT_EQ(w.size(), 2u);
    for (const SkeletonPortal& p : w) EXPECT_GT(glm::cross(p.edgeU, p.edgeV).x, 0.0f);
    EscapeTest closed = [](glm::vec3, glm::vec3) { return false; };
    EXPECT_TRUE(findWindows({forward}, closed, 8).empty()) << "a door between closed rooms";
    EscapeTest bothSides = [](glm::vec3, glm::vec3) { return true; };
    EXPECT_TRUE(findWindows({forward}, bothSides, 8).empty()) << "no inside to sample it from";
}

TEST(Windows, TheLargestAreKept) {
    const SkeletonPortal small = rectangle(glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    const SkeletonPortal large = rectangle(glm::vec3(0.0f, 5.0f, 0.0f), glm::vec3(0.0f, 2.0f, 0.0f), glm::vec3(0.0f, 0.0f, 2.0f));
    EscapeTest outsideAtPositiveX = [](glm::vec3, glm::vec3 d) { return d.x > 0.0f; };
    std::vector<SkeletonPortal> w = findWindows({small, large}, outsideAtPositiveX, 1);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_FLOAT_EQ(w[0].corner.y, 5.0f);
}

// A unit room open through a 0.4 m window in its x = 1 wall and through its whole roof (y = 1). Of the
// rays from inside that leave, all leave through windows where both are windows; with the window alone,
// some do (a share bounded by the window's solid angle, under a fifth from these points), and a point on
// the window's outer side is not asked.
TEST(Windows, CoverageIsTheShareOfTheSkySeenThroughThem) {
    const SkeletonPortal window = rectangle(glm::vec3(1.0f, 0.3f, 0.3f), glm::vec3(0.0f, 0.4f, 0.0f), glm::vec3(0.0f, 0.0f, 0.4f));
    const SkeletonPortal roof = rectangle(glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    ASSERT_GT(glm::cross(window.edgeU, window.edgeV).x, 0.0f);
    ASSERT_GT(glm::cross(roof.edgeU, roof.edgeV).y, 0.0f);
    EscapeTest openings = [](glm::vec3 o, glm::vec3 d) {
        // The face the ray leaves the unit cube by: the nearest exit of the three axes.
        float best = 3.0e38f;
        int axis = 0;
        for (int a = 0; a < 3; ++a) {
            if (d[a] == 0.0f) continue;
            const float t = ((d[a] > 0.0f ? 1.0f : 0.0f) - o[a]) / d[a];
            if (t < best) best = t, axis = a;
        }
        const glm::vec3 exit = o + best * d;
        const bool throughWindow = axis == 0 && d.x > 0.0f && exit.y >= 0.3f && exit.y <= 0.7f && exit.z >= 0.3f &&
                                   exit.z <= 0.7f;
        return throughWindow || (axis == 1 && d.y > 0.0f);
    };
    const std::vector<glm::vec3> inside = {glm::vec3(0.5f), glm::vec3(0.3f, 0.4f, 0.6f), glm::vec3(0.7f, 0.2f, 0.5f)};
    EXPECT_FLOAT_EQ(windowCoverage({window, roof}, inside, openings), 1.0f);
    const float windowAlone = windowCoverage({window}, inside, openings);
    EXPECT_GT(windowAlone, 0.0f);
    EXPECT_LT(windowAlone, 0.2f);
    EXPECT_FLOAT_EQ(windowCoverage({window}, {glm::vec3(1.5f, 0.5f, 0.5f)}, openings), 1.0f)
        << "seen from outside: no point to measure from";
}

TEST(Windows, SkyRoomsWindowPointsOut) {
    Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/sky-room/sky-room.json");
    SkeletonOptions o;
    o.voxelize.gridMax = 250;
    SkeletonPrecompute k = precomputeSkeleton(scene, o);
    ASSERT_EQ(k.windows.size(), 1u) << "of " << k.portals.portals.size() << " portals";
    const SkeletonPortal& w = k.windows[0];
    const glm::vec3 centre = w.corner + 0.5f * (w.edgeU + w.edgeV);
    EXPECT_NEAR(centre.x, 6.0f, 0.1f);
    EXPECT_NEAR(centre.y, 1.6f, 0.1f);
    EXPECT_NEAR(centre.z, 2.5f, 0.1f);
    EXPECT_GT(glm::normalize(glm::cross(w.edgeU, w.edgeV)).x, 0.99f) << "out of the room, through its +x wall";
    EXPECT_GT(k.windowCoverage, 0.95f) << "the window is the room's only way out";
}

TEST(Windows, NoneWhereTheLightIsInside) {
    Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/door-ajar/door-ajar.json");
    SkeletonOptions o;
    o.voxelize.gridMax = 128;
    SkeletonPrecompute k = precomputeSkeleton(scene, o);
    EXPECT_FALSE(k.portals.portals.empty()) << "the slit is a portal";
    EXPECT_TRUE(k.windows.empty());
}

}  // namespace
}  // namespace hollow::test
