#include "guide/sun_patch.h"

#include <algorithm>
#include <cmath>

#include "guide/field_roots.h"
#include "scene/embree_scene.h"

namespace hollow {
namespace {

// A sun grazing the surface it lands on spreads the window over a patch up to 1 / cosine times its
// cross-section, most of it dim: past 20x, none.
constexpr float kLeastLandingCosine = 0.05f;

glm::vec3 centreOf(const SkeletonPortal& p) { return p.corner + 0.5f * (p.edgeU + p.edgeV); }

// The rectangle on the plane of unit normal n that bounds corner + s u + t v (s, t in [0, 1]), its edges
// along the longer of u and v and across it.
SkeletonPortal boundingRectangle(glm::vec3 corner, glm::vec3 u, glm::vec3 v, glm::vec3 n) {
    const glm::vec3 along = glm::normalize(glm::dot(u, u) >= glm::dot(v, v) ? u : v);
    const glm::vec3 across = glm::normalize(glm::cross(n, along));
    glm::vec2 lo(0.0f), hi(0.0f);
    for (glm::vec3 c : {u, v, u + v}) {
        const glm::vec2 q(glm::dot(c, along), glm::dot(c, across));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    SkeletonPortal r;
    r.corner = corner + lo.x * along + lo.y * across;
    r.edgeU = (hi.x - lo.x) * along;
    r.edgeV = (hi.y - lo.y) * across;
    return r;
}

// The solid angle a rectangle subtends from x, to first order (area x cosine / distance^2).
float solidAngleFrom(const SkeletonPortal& p, glm::vec3 x) {
    const glm::vec3 areaNormal = glm::cross(p.edgeU, p.edgeV);
    const glm::vec3 d = centreOf(p) - x;
    const float d2 = glm::dot(d, d);
    return d2 > 0.0f ? std::abs(glm::dot(areaNormal, d)) / (d2 * std::sqrt(d2)) : 0.0f;
}

// Two landings lie on one plane where their normals are this close and each lies within 1 % of the
// window's size of the other's plane.
constexpr float kSamePlaneCosine = 0.995f;  // about 6 degrees

// The plane most of the window's sunlight lands on: of the rays from a 3 x 3 grid over the window that
// see the sun, the plane that most of them meet going on along it (the centre's where they tie), so that
// a chair under the centre does not take the patch off the floor. None where under half of the grid
// sees the sun.
std::optional<PlaneHit> landingPlane(const SkeletonPortal& window, glm::vec3 sunTravel, const ClosestPlaneHit& hit,
                                     const EscapeTest& escapes) {
    constexpr int kGrid = 3, kPoints = kGrid * kGrid;
    std::vector<PlaneHit> landings;
    int lit = 0;
    for (int k = 0; k < kPoints; ++k) {
        const int i = (k + kPoints / 2) % kPoints;  // the centre first
        const glm::vec3 x = window.corner + (float(i % kGrid) + 0.5f) / kGrid * window.edgeU +
                            (float(i / kGrid) + 0.5f) / kGrid * window.edgeV;
        if (!escapes(x, -sunTravel)) continue;
        ++lit;
        std::optional<PlaneHit> h = hit(x, sunTravel);
        if (h && glm::dot(h->normal, h->normal) > 0.0f) landings.push_back({h->point, glm::normalize(h->normal)});
    }
    if (2 * lit < kPoints || landings.empty()) return std::nullopt;
    const float tolerance = 0.01f * (glm::length(window.edgeU) + glm::length(window.edgeV));
    const auto samePlane = [&](const PlaneHit& a, const PlaneHit& b) {
        return std::abs(glm::dot(a.normal, b.normal)) >= kSamePlaneCosine &&
               std::abs(glm::dot(a.normal, b.point - a.point)) <= tolerance &&
               std::abs(glm::dot(b.normal, a.point - b.point)) <= tolerance;
    };
    std::size_t best = 0, bestCount = 0;
    for (std::size_t a = 0; a < landings.size(); ++a) {
        const std::size_t count = std::size_t(std::count_if(landings.begin(), landings.end(),
                                                            [&](const PlaneHit& b) { return samePlane(landings[a], b); }));
        if (count > bestCount) {
            best = a;
            bestCount = count;
        }
    }
    return landings[best];
}

}  // namespace

std::optional<SkeletonPortal> sunPatch(const SkeletonPortal& window, glm::vec3 sunTravel, const ClosestPlaneHit& hit,
                                       const EscapeTest& escapes) {
    if (!(glm::dot(glm::cross(window.edgeU, window.edgeV), sunTravel) < 0.0f)) return std::nullopt;
    const std::optional<PlaneHit> landing = landingPlane(window, sunTravel, hit, escapes);
    if (!landing) return std::nullopt;
    const glm::vec3 n = landing->normal;
    const float along = glm::dot(n, sunTravel);
    if (!(std::abs(along) > kLeastLandingCosine)) return std::nullopt;
    // x + s sunTravel lies on the plane for s = n . (landing - x) / (n . sunTravel); an edge loses its part
    // along the sun.
    const glm::vec3 corner = window.corner + (glm::dot(n, landing->point - window.corner) / along) * sunTravel;
    const auto carried = [&](glm::vec3 e) { return e - (glm::dot(n, e) / along) * sunTravel; };
    SkeletonPortal patch = boundingRectangle(corner, carried(window.edgeU), carried(window.edgeV), n);
    patch.openingNode = window.openingNode;
    return patch;
}

std::size_t giveRootsSunPatches(std::vector<FieldRoot>& roots, const std::vector<SkeletonPortal>& windows,
                                const std::vector<SkeletonPortal>& patches, const SegmentClear& clear) {
    std::size_t given = 0;
    for (FieldRoot& root : roots) {
        const bool window = std::any_of(windows.begin(), windows.end(), [&](const SkeletonPortal& w) {
            return w.openingNode == root.portalOpening;
        });
        if (root.portalOpening != HOLLOW_INVALID_INDEX && !window) continue;  // an inner door's
        const glm::vec3 centre = 0.5f * (root.lo + root.hi);
        const SkeletonPortal* best = nullptr;
        float bestSolidAngle = 0.0f;
        for (const SkeletonPortal& p : patches) {
            const float solidAngle = solidAngleFrom(p, centre);
            if (solidAngle > bestSolidAngle && clear(centre, centreOf(p))) {
                best = &p;
                bestSolidAngle = solidAngle;
            }
        }
        if (!best) continue;
        root.portal = guidePortal(*best);
        root.portalOpening = HOLLOW_INVALID_INDEX;
        root.portalIsSunPatch = true;
        ++given;
    }
    return given;
}

std::size_t giveRootsSceneSunPatches(std::vector<FieldRoot>& roots, const std::vector<SkeletonPortal>& windows,
                                     const SceneTables& tables) {
    const std::uint32_t sun = tables.lightSummary.sun;
    if (sun >= tables.lights.size() || windows.empty()) return 0;
    const EmbreeScene scene(tablePositions(tables));
    const ClosestPlaneHit hit = [&](glm::vec3 o, glm::vec3 d) -> std::optional<PlaneHit> {
        const std::optional<EmbreeHit> h = scene.intersect(o, d, 3.0e38f);
        if (!h || h->triangle >= tables.triangles.size()) return std::nullopt;
        const gpu::Triangle& t = tables.triangles[h->triangle];
        return PlaneHit{o + h->t * d, glm::cross(t.p1 - t.p0, t.p2 - t.p0)};
    };
    const EscapeTest escapes = [&](glm::vec3 o, glm::vec3 d) { return scene.escapes(o, d); };
    const SegmentClear clear = [&](glm::vec3 a, glm::vec3 b) { return scene.segmentClear(a, b); };
    const glm::vec3 sunTravel = glm::normalize(tables.lights[sun].direction);
    std::vector<SkeletonPortal> patches;
    for (const SkeletonPortal& w : windows) {
        if (std::optional<SkeletonPortal> p = sunPatch(w, sunTravel, hit, escapes)) patches.push_back(*p);
    }
    return giveRootsSunPatches(roots, windows, patches, clear);
}

}  // namespace hollow
