// Binned SAH BVH over the scene's triangles, flattened to the GPU's two-wide node layout.
#pragma once
#include <cstdint>
#include <vector>

#include "shared/layout.h"
#include "scene/scene.h"

namespace hollow {

// The surface area heuristic's costs, relative to one triangle test, and the largest leaf: shared with
// the Embree builder buildBvh is measured against (embree_bvh_build.h).
inline constexpr float kSahTraversalCost = 1.0f;
inline constexpr float kSahIntersectionCost = 1.0f;
inline constexpr std::uint32_t kMaxLeafTriangles = 8;
inline constexpr std::uint32_t kMaxBvhDepth = HOLLOW_BVH_STACK_SIZE - 2;

struct BvhBuildStats {
    std::uint32_t nodeCount = 0;
    std::uint32_t leafCount = 0;
    std::uint32_t maxDepth = 0;
    std::uint32_t maxLeafTriangles = 0;
    double sahCost = 0.0;
    double seconds = 0.0;
};

struct Bvh {
    std::vector<gpu::BvhNode> nodes;              // node 0 is the root
    std::vector<std::uint32_t> triangleOrder;     // leaf order -> scene triangle index
    BvhBuildStats stats;
};

// The tree's SAH cost: the expected cost of a ray through it, the root's box entered, as the sum over
// nodes of their area (relative to the root's) times their cost: a traversal step for inner nodes, a
// triangle test per triangle for leaves.
double bvhSahCost(const std::vector<gpu::BvhNode>& nodes);

// The depth never exceeds HOLLOW_BVH_STACK_SIZE - 1, so the GPU traversal stack cannot overflow.
Bvh buildBvh(const Scene& scene);

}  // namespace hollow
