#include "nearest_node_grid.h"

#include "grid_neighbours.h"

namespace hollow {
namespace {

constexpr std::uint32_t kUnlabelled = 0xffffffffu;

// Breadth-first label propagation over 26-neighbours from `queue`, into cells where `allowed` holds.
template <typename Allowed>
void propagate(const GridShape& s, std::vector<std::uint32_t>& label, std::vector<std::uint32_t>& queue,
               Allowed allowed) {
    GridNeighbours nb(s);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        std::size_t i = queue[head];
        nb.forEach26(i, [&](std::size_t n) {
            if (label[n] == kUnlabelled && allowed(n)) {
                label[n] = label[i];
                queue.push_back(std::uint32_t(n));
            }
        });
    }
}

}  // namespace

std::uint32_t NearestNodeGrid::bytesPerCell() const { return nodeCount < 0xffffu ? 2u : 4u; }

NearestNodeGrid buildNearestNodeGrid(const ByteGrid& voidCells, const SkeletonGraph& graph) {
    const GridShape& s = voidCells.shape;
    NearestNodeGrid grid;
    grid.shape = s;
    grid.nodeCount = std::uint32_t(graph.nodes.size());
    grid.node.assign(s.cellCount(), kUnlabelled);
    std::vector<std::uint32_t> queue;
    for (std::uint32_t n = 0; n < graph.nodes.size(); ++n) {
        grid.node[graph.nodes[n].voxel] = n;
        queue.push_back(graph.nodes[n].voxel);
    }
    propagate(s, grid.node, queue, [&](std::size_t i) { return voidCells.cells[i] != 0; });
    // Then outward into the solid (and into void the light cannot reach), from every labelled cell.
    queue.clear();
    for (std::size_t i = 0; i < grid.node.size(); ++i) {
        if (grid.node[i] != kUnlabelled) queue.push_back(std::uint32_t(i));
    }
    propagate(s, grid.node, queue, [](std::size_t) { return true; });
    return grid;
}

}  // namespace hollow
