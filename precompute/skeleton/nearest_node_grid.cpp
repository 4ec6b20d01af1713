#include "skeleton/nearest_node_grid.h"

#include <atomic>

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include "skeleton/grid_neighbours.h"

namespace hollow {
namespace {

constexpr std::uint32_t kUnlabelled = 0xffffffffu;

// Level-synchronous breadth-first propagation over 26-neighbours from the `done` cells in `frontier`,
// into cells where `allowed` holds. A cell reached at a level takes the smallest label among the cells
// that reach it at that level, so the result does not depend on the thread count or schedule.
// Cells that had a neighbour outside `allowed` are appended to `blocked` (the next phase's seeds).
template <typename Allowed>
void propagate(const GridShape& s, std::vector<std::uint32_t>& label, std::vector<std::uint8_t>& done,
               std::vector<std::uint32_t> frontier, Allowed allowed, std::vector<std::uint32_t>* blocked = nullptr) {
    GridNeighbours nb(s);
    while (!frontier.empty()) {
        tbb::combinable<std::vector<std::uint32_t>> next, stopped;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, frontier.size(), 1024),
                          [&](const tbb::blocked_range<std::size_t>& r) {
            std::vector<std::uint32_t>& out = next.local();
            for (std::size_t k = r.begin(); k != r.end(); ++k) {
                std::uint32_t mine = label[frontier[k]];
                bool stop = false;
                nb.forEach26(frontier[k], [&](std::size_t n) {
                    if (done[n]) return;
                    if (!allowed(n)) {
                        stop = true;
                        return;
                    }
                    std::atomic_ref<std::uint32_t> slot(label[n]);
                    std::uint32_t seen = kUnlabelled;
                    if (slot.compare_exchange_strong(seen, mine, std::memory_order_relaxed)) {
                        out.push_back(std::uint32_t(n));  // first to reach it this level
                        return;
                    }
                    while (mine < seen && !slot.compare_exchange_weak(seen, mine, std::memory_order_relaxed)) {
                    }
                });
                if (stop && blocked) {
                    stopped.local().push_back(frontier[k]);
                }
            }
        });
        if (blocked) {
            stopped.combine_each([&](const std::vector<std::uint32_t>& v) { blocked->insert(blocked->end(), v.begin(), v.end()); });
        }
        frontier.clear();
        next.combine_each([&](const std::vector<std::uint32_t>& v) { frontier.insert(frontier.end(), v.begin(), v.end()); });
        for (std::uint32_t n : frontier) done[n] = 1;
    }
}

}  // namespace

std::uint32_t NearestNodeGrid::bytesPerCell() const { return nodeCount < 0xffffu ? 2u : 4u; }

NearestNodeGrid buildNearestNodeGrid(const ByteGrid& voidCells, const SkeletonGraph& graph, const ByteGrid* coarseVoid,
                                     int scale) {
    const GridShape& s = voidCells.shape;
    NearestNodeGrid grid;
    grid.shape = s;
    grid.nodeCount = std::uint32_t(graph.nodes.size());
    grid.node.assign(s.cellCount(), kUnlabelled);
    std::vector<std::uint8_t> done(s.cellCount(), 0);
    std::vector<std::uint32_t> seeds;
    if (coarseVoid) {
        // Label the coarse void first (8x fewer cells; its paths are fine void paths), then hand the labels
        // down to the fine cells of labelled coarse cells; only the band along the walls is left.
        const GridShape& c = coarseVoid->shape;
        NearestNodeGrid coarse;
        coarse.node.assign(c.cellCount(), kUnlabelled);
        std::vector<std::uint8_t> coarseDone(c.cellCount(), 0);
        std::vector<std::uint32_t> coarseSeeds;
        for (std::uint32_t n = 0; n < graph.nodes.size(); ++n) {
            glm::ivec3 cc = s.coords(graph.nodes[n].voxel) / scale;
            std::size_t ci = c.index(cc.x, cc.y, cc.z);
            coarse.node[ci] = n;
            coarseDone[ci] = 1;
            coarseSeeds.push_back(std::uint32_t(ci));
        }
        propagate(c, coarse.node, coarseDone, coarseSeeds, [&](std::size_t i) { return coarseVoid->cells[i] != 0; });
        // Fine cells seed the next phase only where their coarse cell borders an unlabelled one.
        std::vector<std::uint8_t> coarseEdge(c.cellCount(), 0);
        GridNeighbours coarseNb(c);
        tbb::parallel_for(std::size_t(0), c.cellCount(), [&](std::size_t i) {
            if (coarseDone[i]) {
                coarseNb.forEach26(i, [&](std::size_t n) { coarseEdge[i] |= !coarseDone[n]; });
            }
        });
        for (std::size_t i = 0; i < s.cellCount(); ++i) {
            glm::ivec3 cc = s.coords(i) / scale;
            std::size_t ci = c.index(cc.x, cc.y, cc.z);
            if (voidCells.cells[i] && coarseDone[ci]) {
                grid.node[i] = coarse.node[ci];
                done[i] = 1;
                if (coarseEdge[ci]) seeds.push_back(std::uint32_t(i));
            }
        }
    } else {
        for (std::uint32_t n = 0; n < graph.nodes.size(); ++n) {
            grid.node[graph.nodes[n].voxel] = n;
            done[graph.nodes[n].voxel] = 1;
            seeds.push_back(graph.nodes[n].voxel);
        }
    }
    std::vector<std::uint32_t> wallSide;
    propagate(s, grid.node, done, seeds, [&](std::size_t i) { return voidCells.cells[i] != 0; }, &wallSide);
    // Then outward into the solid (and into void the light cannot reach), from the labelled cells next to it.
    propagate(s, grid.node, done, std::move(wallSide), [](std::size_t) { return true; });
    return grid;
}

}  // namespace hollow
