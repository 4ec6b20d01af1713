// The patch of floor (or wall) the sun lights through a window, as a portal for the guide field. Where
// sunlight comes in, most of what the room's other surfaces receive comes one bounce off that patch:
// next-event estimation finds the sun only from the patch itself, and a leaf's quadtree sees the patch
// as a blob over one distribution for all of its points. A leaf drawing toward it by area (as toward a
// skeleton portal, guide_portal.h) finds it from every point, with parallax. With next-event estimation
// a window portal only duplicates the light samples through the window (window_sampling.h), so the
// patch takes its place; a portal to an inner door keeps its root.
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "guide/guide_field.h"
#include "scene/scene_tables.h"
#include "skeleton/windows.h"

namespace hollow {

// The first surface a ray meets: the point and its plane's normal (either way round).
struct PlaneHit {
    glm::vec3 point;
    glm::vec3 normal;
};
using ClosestPlaneHit = std::function<std::optional<PlaneHit>(glm::vec3 origin, glm::vec3 direction)>;

// The patch a window (edgeU x edgeV pointing out, as windows.h orients them) casts for sunlight
// travelling along sunTravel (unit): the window carried along the sun onto the plane most of its
// sunlight lands on (rays from points over it), a parallelogram, within the rectangle that bounds it
// along its longer edge (portals are rectangles: guide_portal.h's density tests a point against edges
// at right angles). None where the sun meets the window from inside, the sun does not reach most of the
// window from outside (escapes, toward the sun), or its rays land nowhere or graze the surface they
// land on (sun_patch.cpp).
std::optional<SkeletonPortal> sunPatch(const SkeletonPortal& window, glm::vec3 sunTravel, const ClosestPlaneHit& hit,
                                       const EscapeTest& escapes);

// True where the segment from a to b crosses no surface.
using SegmentClear = std::function<bool(glm::vec3 a, glm::vec3 b)>;

// Gives each root whose portal is one of the windows, or that has none, the sun patch of largest solid
// angle from its box's centre among those whose centre it sees (clear: a patch behind a wall would only
// waste the draws its leaves make before they learn to make none); returns how many took one.
std::size_t giveRootsSunPatches(std::vector<FieldRoot>& roots, const std::vector<SkeletonPortal>& windows,
                                const std::vector<SkeletonPortal>& patches, const SegmentClear& clear);

// Both with rays through the scene's triangles (Embree): the patches of the windows the sun comes in
// through, given to the roots; none without a sun. Returns how many roots took one.
std::size_t giveRootsSceneSunPatches(std::vector<FieldRoot>& roots, const std::vector<SkeletonPortal>& windows,
                                     const SceneTables& tables);

}  // namespace hollow
