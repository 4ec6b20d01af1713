// The openings the skeleton's paths to the light pass through, as rectangles a renderer can sample
// from any point by solid angle (Bitterli et al. 2015's portals, found here by the skeleton instead of
// placed by hand). A node's opening is the node of least void radius on its descent to the light node;
// its portal is the narrowest cross-section of the void at that node, across the descent's main axis.
// A node far from its opening still sees it under the parallax a per-cell direction cannot capture.
#pragma once
#include <cstdint>
#include <vector>

#include "scene/scene.h"
#include "skeleton/importance_points.h"
#include "skeleton/skeleton_graph.h"

namespace hollow {

struct SkeletonPortal {
    glm::vec3 corner{0.0f};  // the rectangle is corner + u edgeU + v edgeV, u and v in [0, 1]
    glm::vec3 edgeU{0.0f};
    glm::vec3 edgeV{0.0f};
    std::uint32_t openingNode = 0;
};

struct SkeletonPortals {
    std::vector<SkeletonPortal> portals;
    // Per node: its opening, the node of least radius on its descent to the light node (always to the
    // neighbour of least path cost), itself and the light node excluded; itself where there is none.
    std::vector<std::uint32_t> openingOfNode;
    std::vector<std::uint32_t> portalOfNode;  // per node: an index into portals, or kNoPortal
};

inline constexpr std::uint32_t kNoPortal = 0xffffffffu;

// voidCells: the void the skeleton was found in, its surfaces dilated by `dilation` cells (the portal
// grows back by as much). A node gets a portal where its opening is less than half as wide as the widest
// place on its way there, and the void's cross-section at the opening is closed within a few cells.
// inside: where the light is the outside, the scene's bounds: a descent ends where it leaves them, since
// the thin shell of void around the scene is not an opening.
SkeletonPortals findPortals(const SkeletonGraph& graph, const ImportancePoints& importance,
                            const ByteGrid& voidCells, int dilation, const Bounds* inside);

}  // namespace hollow
