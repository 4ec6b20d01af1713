// Binned SAH BVH over the scene's triangles, flattened to the GPU's two-wide node layout.
#pragma once
#include <cstdint>
#include <vector>

#include "shared/layout.h"
#include "scene/scene.h"

namespace hollow {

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

// The depth never exceeds HOLLOW_BVH_STACK_SIZE - 1, so the GPU traversal stack cannot overflow.
Bvh buildBvh(const Scene& scene);

}  // namespace hollow
