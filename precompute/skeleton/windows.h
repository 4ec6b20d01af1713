// The skeleton's portals that the sky shows through: windows. Next-event estimation samples the
// environment through them from inside (shaders/shared/window_sampling.h), where the environment map's
// own sampling would mostly draw directions that end on a wall.
#pragma once
#include <functional>
#include <vector>

#include "skeleton/portals.h"

namespace hollow {

// True where a ray from origin along direction leaves the scene, hitting nothing.
using EscapeTest = std::function<bool(glm::vec3 origin, glm::vec3 direction)>;

// Rays cast from each portal into either side, from points spread over it, and how many of them must
// leave the scene on its outer side: at least an eighth, and twice as many as on the other side (an
// inner door sees walls both ways).
inline constexpr int kWindowTestRays = 64;
inline constexpr int kWindowMinEscapes = kWindowTestRays / 8;

// The portals with the outside on one side, each oriented so that edgeU x edgeV points out, at most
// maxWindows of them, the largest first.
std::vector<SkeletonPortal> findWindows(const std::vector<SkeletonPortal>& portals, const EscapeTest& escapes,
                                        std::size_t maxWindows);

// Of the rays from the points inside that see a window from inside (kWindowTestRays from each, spread
// over the sphere) that leave the scene, the share that leaves through a window seen from inside: 1 where the windows are every way out
// (sky-room), less where the sky also shows through openings that are not windows (Sponza's atrium
// roof). 1 where no ray leaves. Light samples trust the windows by it (shared/light_groups.h).
float windowCoverage(const std::vector<SkeletonPortal>& windows, const std::vector<glm::vec3>& inside,
                     const EscapeTest& escapes);

}  // namespace hollow
