// The nearest-node grid packed the way both renderers read it (shaders/shared/nearest_node_lookup.h):
// one word per 16^3 block or 4^3 brick of a single node, a palette of nodes for the other bricks.
#pragma once
#include <cstdint>
#include <vector>

#include "skeleton/nearest_node_grid.h"

namespace hollow {

struct NearestNodeBricks {
    std::vector<std::uint32_t> words;  // brick table, then the bricks that hold several nodes
    bool wideIds = false;              // 32-bit ids (more than 65534 nodes), else two 16-bit ids per word
    std::size_t uniformBlocks = 0;  // 16^3 cells of one node
    std::size_t uniformBricks = 0;  // 4^3 cells of one node, in blocks of several
    std::size_t mixedBricks = 0;
    std::size_t bytes() const { return words.size() * sizeof(std::uint32_t); }
};

NearestNodeBricks packNearestNodeGrid(const NearestNodeGrid& grid);

// The same packing of another label per cell: relabel[node] where the grid holds node (nodes past its
// end, and cells of no node, become HOLLOW_INVALID_INDEX), always with 32-bit ids. Grouping nodes into
// fewer labels (the guide field's roots) makes most bricks and blocks uniform, so the lookup reads one
// or two words where the node grid reads four.
NearestNodeBricks packNearestNodeGrid(const NearestNodeGrid& grid, const std::vector<std::uint32_t>& relabel);

}  // namespace hollow
