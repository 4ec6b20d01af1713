// For every cell, the skeleton node reachable through the void with the fewest 26-steps (so never the node
// of the next room through a wall: a conservative voxelization is 26-separating). Solid cells take the
// node of the nearest labelled cell, i.e. of the void next to them.
#pragma once
#include <cstdint>
#include <vector>

#include "skeleton/skeleton_graph.h"
#include "skeleton/voxel_grid.h"

namespace hollow {

struct NearestNodeGrid {
    GridShape shape;
    std::vector<std::uint32_t> node;  // per cell
    // Bytes per id when uploaded (nearest_node_bricks.h): 2 while node ids fit in 16 bits, else 4.
    std::uint32_t bytesPerCell() const;
    std::uint32_t nodeCount = 0;
};

// coarseVoid (optional): the void at 1/scale resolution the skeleton was computed on; labelling it first
// and then only the fine cells along the walls is much faster on large grids.
NearestNodeGrid buildNearestNodeGrid(const ByteGrid& voidCells, const SkeletonGraph& graph,
                                     const ByteGrid* coarseVoid = nullptr, int scale = 1);

}  // namespace hollow
