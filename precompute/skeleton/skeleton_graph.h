// The curve skeleton as a graph: junction clusters, ends and isolated voxels become nodes, branches are
// traced between them and resampled every `spacing` cells of arc length, pure cycles get at least three
// nodes (design note section 4).
#pragma once
#include <cstdint>
#include <vector>

#include "skeleton/voxel_grid.h"

namespace hollow {

struct SkeletonNode {
    glm::vec3 position;    // world space, at a skeleton voxel's centre (so always in the void)
    std::uint32_t voxel;   // cell index
    float radius;          // distance to the walls, world units
};

struct SkeletonEdge {
    std::uint32_t a, b;
    float length;          // world units, along the skeleton
};

struct SkeletonGraph {
    std::vector<SkeletonNode> nodes;
    std::vector<SkeletonEdge> edges;
    std::uint32_t components = 0;
    // Independent cycles: edges - nodes + components.
    std::int64_t cycles() const { return std::int64_t(edges.size()) - std::int64_t(nodes.size()) + components; }
};

// distance2: squared distance to the walls in cells (for node radii).
SkeletonGraph buildSkeletonGraph(const ByteGrid& skeleton, const std::vector<float>& distance2, float spacing);

// Per node, the nodes its edges join it to.
std::vector<std::vector<std::uint32_t>> nodeNeighbours(const SkeletonGraph& graph);

}  // namespace hollow
