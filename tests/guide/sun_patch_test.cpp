// The sun's patch as a guide field portal (host/guide/sun_patch.h): a window in a room's x = 1 wall
// casts, for a sun coming down through it, a parallelogram on the floor y = 0; the portal is the
// rectangle on the floor that holds it, no larger than needed along its longer edge, on the plane most
// of the window's sunlight lands on. No patch where the
// sun meets the window from inside, where something outside shades the window, or where its ray lands
// nowhere or grazes the floor; the roots that take a patch are those with a window portal or none, each the patch it sees
// largest of those it sees at all.
#include <gtest/gtest.h>

#include <cmath>

#include "guide/field_roots.h"
#include "guide/sun_patch.h"

namespace hollow::test {
namespace {

SkeletonPortal rectangle(glm::vec3 corner, glm::vec3 edgeU, glm::vec3 edgeV, std::uint32_t opening) {
    SkeletonPortal p;
    p.corner = corner;
    p.edgeU = edgeU;
    p.edgeV = edgeV;
    p.openingNode = opening;
    return p;
}

// 0.6 m high, 0.8 m wide, its outside at x > 1.
const SkeletonPortal kWindow = rectangle(glm::vec3(1.0f, 0.5f, 0.2f), glm::vec3(0.0f, 0.6f, 0.0f), glm::vec3(0.0f, 0.0f, 0.8f), 7);
const glm::vec3 kSun = glm::normalize(glm::vec3(-1.0f, -1.2f, 0.4f));  // down through the window, sideways

const ClosestPlaneHit kFloor = [](glm::vec3 o, glm::vec3 d) -> std::optional<PlaneHit> {
    if (!(d.y < 0.0f) || !(o.y > 0.0f)) return std::nullopt;
    return PlaneHit{o + (-o.y / d.y) * d, glm::vec3(0.0f, 2.0f, 0.0f)};  // the normal need not be unit
};
const EscapeTest kOpenSky = [](glm::vec3, glm::vec3) { return true; };

// Where corner + s u + t v lies on a rectangle: (s, t).
glm::vec2 placeOn(const SkeletonPortal& r, glm::vec3 x) {
    const glm::vec3 d = x - r.corner;
    return glm::vec2(glm::dot(d, r.edgeU) / glm::dot(r.edgeU, r.edgeU), glm::dot(d, r.edgeV) / glm::dot(r.edgeV, r.edgeV));
}

TEST(SunPatch, IsTheRectangleOnTheFloorThatHoldsTheWindowCarriedAlongTheSun) {
    const std::optional<SkeletonPortal> patch = sunPatch(kWindow, kSun, kFloor, kOpenSky);
    ASSERT_TRUE(patch.has_value());
    EXPECT_EQ(patch->openingNode, kWindow.openingNode);
    EXPECT_NEAR(glm::dot(patch->edgeU, patch->edgeV), 0.0f, 1e-5f) << "portals are rectangles";
    for (glm::vec3 e : {patch->edgeU, patch->edgeV}) EXPECT_NEAR(e.y, 0.0f, 1e-5f) << "the edges lie on the floor";
    EXPECT_NEAR(patch->corner.y, 0.0f, 1e-5f);
    // Each window corner, followed along the sun to the floor, lies on the patch, and some lie on its
    // edges: the rectangle is no larger than it must be.
    int onAnEdge = 0;
    for (glm::vec2 st : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(1, 1)}) {
        const glm::vec3 w = kWindow.corner + st.x * kWindow.edgeU + st.y * kWindow.edgeV;
        const glm::vec3 lit = w + (-w.y / kSun.y) * kSun;
        const glm::vec2 at = placeOn(*patch, lit);
        EXPECT_GE(at.x, -1e-5f);
        EXPECT_LE(at.x, 1.0f + 1e-5f);
        EXPECT_GE(at.y, -1e-5f);
        EXPECT_LE(at.y, 1.0f + 1e-5f);
        for (float c : {at.x, at.y}) onAnEdge += std::abs(c) < 1e-4f || std::abs(c - 1.0f) < 1e-4f;
    }
    EXPECT_GE(onAnEdge, 4);
    // The lit parallelogram's area is the window's across the sun over the floor's: |n.w| / |n.s| A.
    const float litArea = 0.48f * std::abs(kSun.x) / std::abs(kSun.y);
    const float area = glm::length(glm::cross(patch->edgeU, patch->edgeV));
    EXPECT_GE(area, litArea * (1.0f - 1e-4f));
    EXPECT_LE(area, 2.0f * litArea);
}

// A chair under the window's centre: its seat (y = 0.3) takes the centre's ray, the floor the other
// eight of the window's grid. The patch stays on the floor.
TEST(SunPatch, LiesWhereMostOfTheSunlightLands) {
    const glm::vec3 centre = kWindow.corner + 0.5f * (kWindow.edgeU + kWindow.edgeV);
    const ClosestPlaneHit chairUnderTheCentre = [&](glm::vec3 o, glm::vec3 d) -> std::optional<PlaneHit> {
        if (glm::length(o - centre) > 1e-4f) return kFloor(o, d);
        return PlaneHit{o + ((0.3f - o.y) / d.y) * d, glm::vec3(0.0f, 1.0f, 0.0f)};
    };
    const std::optional<SkeletonPortal> patch = sunPatch(kWindow, kSun, chairUnderTheCentre, kOpenSky);
    ASSERT_TRUE(patch.has_value());
    EXPECT_NEAR(patch->corner.y, 0.0f, 1e-5f) << "on the floor, not the seat";
    // Most of the window in shade outside: no patch; the centre alone shaded: the same patch.
    const EscapeTest onlyTheCentreSeesTheSun = [&](glm::vec3 o, glm::vec3) { return glm::length(o - centre) < 1e-4f; };
    EXPECT_FALSE(sunPatch(kWindow, kSun, kFloor, onlyTheCentreSeesTheSun).has_value());
    const EscapeTest theCentreShaded = [&](glm::vec3 o, glm::vec3) { return glm::length(o - centre) >= 1e-4f; };
    const std::optional<SkeletonPortal> shadedCentre = sunPatch(kWindow, kSun, kFloor, theCentreShaded);
    ASSERT_TRUE(shadedCentre.has_value());
    EXPECT_NEAR(glm::length(shadedCentre->corner - sunPatch(kWindow, kSun, kFloor, kOpenSky)->corner), 0.0f, 1e-4f);
}

TEST(SunPatch, NoneWhereTheSunDoesNotComeInThroughTheWindow) {
    const glm::vec3 fromInside = glm::normalize(glm::vec3(1.0f, -1.0f, 0.0f));
    EXPECT_FALSE(sunPatch(kWindow, fromInside, kFloor, kOpenSky).has_value()) << "the sun shines on it from inside";
    const EscapeTest shaded = [](glm::vec3, glm::vec3) { return false; };
    EXPECT_FALSE(sunPatch(kWindow, kSun, kFloor, shaded).has_value()) << "something outside shades the window";
    const ClosestPlaneHit nothing = [](glm::vec3, glm::vec3) -> std::optional<PlaneHit> { return std::nullopt; };
    EXPECT_FALSE(sunPatch(kWindow, kSun, nothing, kOpenSky).has_value()) << "its ray lands nowhere";
    const glm::vec3 grazing = glm::normalize(glm::vec3(-1.0f, -0.02f, 0.0f));
    EXPECT_FALSE(sunPatch(kWindow, grazing, kFloor, kOpenSky).has_value()) << "it grazes the floor: 50x the window";
    const glm::vec3 low = glm::normalize(glm::vec3(-1.0f, -0.1f, 0.0f));
    EXPECT_TRUE(sunPatch(kWindow, low, kFloor, kOpenSky).has_value()) << "10x the window";
}

TEST(SunPatch, RootsWithAWindowPortalOrNoneTakeThePatchTheySeeLargest) {
    const SkeletonPortal near = rectangle(glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f), 7);
    const SkeletonPortal far = rectangle(glm::vec3(10.0f, 0.0f, 0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f), 8);
    std::vector<FieldRoot> roots(4);
    for (std::size_t r = 0; r < roots.size(); ++r) {
        roots[r].lo = glm::vec3(float(r == 3 ? 10 : 0), 1.0f, 0.0f);
        roots[r].hi = roots[r].lo + 1.0f;
    }
    roots[0].portal = guidePortal(kWindow);
    roots[0].portalOpening = kWindow.openingNode;  // a window's: replaced
    const SkeletonPortal door = rectangle(glm::vec3(0.0f, 5.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f), 99);
    roots[1].portal = guidePortal(door);
    roots[1].portalOpening = door.openingNode;  // an inner door's: kept
    // roots[2] near the first patch and roots[3] near the second have none.
    const SegmentClear clear = [](glm::vec3, glm::vec3) { return true; };
    std::vector<FieldRoot> given = roots;
    EXPECT_EQ(giveRootsSunPatches(given, {kWindow}, {near, far}, clear), 3u);
    EXPECT_EQ(given[0].portal.corner, near.corner);
    EXPECT_EQ(given[0].portal.share, kPriorPortalShare);
    EXPECT_EQ(given[1].portal.corner, door.corner);
    EXPECT_EQ(given[2].portal.corner, near.corner);
    EXPECT_EQ(given[3].portal.corner, far.corner);
    for (std::size_t r = 0; r < given.size(); ++r) EXPECT_EQ(given[r].portalIsSunPatch, r != 1) << "root " << r;
    // A wall at x = 5 between the roots near the first patch and the second: a root takes only a patch
    // it sees, and one that sees none keeps what it had.
    const SegmentClear wallAtFive = [](glm::vec3 a, glm::vec3 b) { return (a.x < 5.0f) == (b.x < 5.0f); };
    given = roots;
    given[3].lo.x = 4.0f;
    given[3].hi.x = 4.5f;  // on the first patch's side of the wall now
    EXPECT_EQ(giveRootsSunPatches(given, {kWindow}, {far}, wallAtFive), 0u) << "none sees the far patch";
    EXPECT_EQ(given[0].portal.corner, kWindow.corner);
    EXPECT_EQ(giveRootsSunPatches(given, {kWindow}, {near, far}, wallAtFive), 3u);
    EXPECT_EQ(given[3].portal.corner, near.corner);
    std::vector<FieldRoot> unchanged(1);
    EXPECT_EQ(giveRootsSunPatches(unchanged, {kWindow}, {}, clear), 0u) << "no patch, no change";
    EXPECT_EQ(unchanged[0].portal.share, 0.0f);
}

}  // namespace
}  // namespace hollow::test
