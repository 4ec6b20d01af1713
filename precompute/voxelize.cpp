#include "voxelize.h"

#include <algorithm>
#include <atomic>
#include <deque>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "error.h"
#include "grid_neighbours.h"

namespace hollow {
namespace {

constexpr int kPadding = 2;

bool separatedOnAxis(glm::vec3 axis, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2, glm::vec3 halfSize) {
    float p0 = glm::dot(axis, v0), p1 = glm::dot(axis, v1), p2 = glm::dot(axis, v2);
    float r = glm::dot(halfSize, glm::abs(axis));
    // Strict: a triangle that only touches the closed box still counts as overlapping.
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

void markBorderSolid(ByteGrid& g) {
    const glm::ivec3 s = g.shape.size;
    for (int z = 0; z < s.z; ++z) {
        for (int y = 0; y < s.y; ++y) {
            for (int x = 0; x < s.x; ++x) {
                if (x == 0 || y == 0 || z == 0 || x == s.x - 1 || y == s.y - 1 || z == s.z - 1) {
                    g.at(x, y, z) = 1;
                }
            }
        }
    }
}

// One separable pass of a 3-cell max filter along `axis`; three passes make a 26-dilation.
void dilateAxis(ByteGrid& g, int axis) {
    std::vector<std::uint8_t> out = g.cells;
    const glm::ivec3 s = g.shape.size;
    tbb::parallel_for(0, s.z, [&](int z) {
        for (int y = 0; y < s.y; ++y) {
            for (int x = 0; x < s.x; ++x) {
                glm::ivec3 c(x, y, z);
                if (g.cells[g.shape.index(x, y, z)]) {
                    continue;
                }
                for (int d = -1; d <= 1; d += 2) {
                    glm::ivec3 n = c;
                    n[axis] += d;
                    if (g.shape.contains(n) && g.cells[g.shape.index(n.x, n.y, n.z)]) {
                        out[g.shape.index(x, y, z)] = 1;
                    }
                }
            }
        }
    });
    g.cells = std::move(out);
}

// 6-connected fill of value-0 cells of `solid` from `seed`, writing `label` into `labels`.
std::size_t floodFill(const ByteGrid& solid, const GridNeighbours& nb, std::vector<std::uint32_t>& labels,
                      std::size_t seed, std::uint32_t label, std::vector<std::uint32_t>& queue) {
    queue.clear();
    queue.push_back(std::uint32_t(seed));
    labels[seed] = label;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        nb.forEach6(queue[head], [&](std::size_t n) {
            if (!solid.cells[n] && labels[n] == 0) {
                labels[n] = label;
                queue.push_back(std::uint32_t(n));
            }
        });
    }
    return queue.size();
}

}  // namespace

bool triangleOverlapsBox(glm::vec3 center, glm::vec3 halfSize, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    glm::vec3 v0 = a - center, v1 = b - center, v2 = c - center;
    glm::vec3 edges[3] = {v1 - v0, v2 - v1, v0 - v2};
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const glm::vec3& e : edges) {
        for (const glm::vec3& u : axes) {
            glm::vec3 axis = glm::cross(u, e);
            if (glm::dot(axis, axis) > 0.0f && separatedOnAxis(axis, v0, v1, v2, halfSize)) {
                return false;
            }
        }
    }
    for (const glm::vec3& u : axes) {
        if (separatedOnAxis(u, v0, v1, v2, halfSize)) {
            return false;
        }
    }
    glm::vec3 normal = glm::cross(edges[0], edges[1]);
    return !separatedOnAxis(normal, v0, v1, v2, halfSize);
}

GridShape makeGridShape(const Scene& scene, const VoxelizeOptions& options) {
    Bounds b = sceneBounds(scene);
    glm::vec3 extent = glm::max(b.extent(), glm::vec3(1e-6f));
    float longest = std::max({extent.x, extent.y, extent.z});
    GridShape shape;
    shape.cellSize = options.voxelSize > 0.0f ? options.voxelSize : longest / float(options.gridMax);
    glm::dvec3 cells = glm::ceil(glm::dvec3(extent) / double(shape.cellSize)) + 2.0 * kPadding;
    double total = cells.x * cells.y * cells.z;
    if (total > double(options.maxCells)) {
        throw InputError(scene.sourceFile, "voxel grid",
                         std::to_string(std::size_t(cells.x)) + "x" + std::to_string(std::size_t(cells.y)) + "x" +
                             std::to_string(std::size_t(cells.z)) + " cells exceed the limit of " +
                             std::to_string(options.maxCells) + "; lower --grid-max or raise --voxel-size");
    }
    shape.size = glm::ivec3(cells);
    shape.origin = b.min - float(kPadding) * shape.cellSize;
    return shape;
}

ByteGrid voxelizeSurfaces(const Scene& scene, const GridShape& shape, int dilation) {
    ByteGrid g;
    g.shape = shape;
    g.cells.assign(shape.cellCount(), 0);
    // Slightly enlarged boxes: a surface lying exactly on a cell boundary (a scene's outer wall is on one by
    // construction of the padding) must mark a cell on at least one side despite rounding.
    const glm::vec3 half(0.5f * shape.cellSize * (1.0f + 1e-3f));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scene.triangleCount(), 512),
                      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t t = r.begin(); t != r.end(); ++t) {
            glm::vec3 a = scene.positions[3 * t], b = scene.positions[3 * t + 1], c = scene.positions[3 * t + 2];
            glm::ivec3 lo = glm::max(shape.cellOf(glm::min(a, glm::min(b, c))) - 1, glm::ivec3(0));
            glm::ivec3 hi = glm::min(shape.cellOf(glm::max(a, glm::max(b, c))) + 1, shape.size - 1);
            for (int z = lo.z; z <= hi.z; ++z) {
                for (int y = lo.y; y <= hi.y; ++y) {
                    for (int x = lo.x; x <= hi.x; ++x) {
                        if (triangleOverlapsBox(shape.center({x, y, z}), half, a, b, c)) {
                            std::atomic_ref<std::uint8_t>(g.cells[shape.index(x, y, z)])
                                .store(1, std::memory_order_relaxed);
                        }
                    }
                }
            }
        }
    });
    for (int i = 0; i < dilation; ++i) {
        for (int axis = 0; axis < 3; ++axis) {
            dilateAxis(g, axis);
        }
    }
    markBorderSolid(g);
    return g;
}

VoidInfo reachableVoid(const ByteGrid& solid, glm::vec3 seedPoint, int searchRadius, const std::string& file) {
    const GridShape& shape = solid.shape;
    glm::ivec3 cell = shape.cellOf(seedPoint);
    if (!shape.contains(cell)) {
        throw InputError(file, "light", "the light lies outside the voxel grid");
    }
    // Nearest empty cell to the seed point (lights sit on surfaces, whose cells are solid).
    float best = 3.4e38f;
    glm::ivec3 seed(-1);
    for (int dz = -searchRadius; dz <= searchRadius; ++dz) {
        for (int dy = -searchRadius; dy <= searchRadius; ++dy) {
            for (int dx = -searchRadius; dx <= searchRadius; ++dx) {
                glm::ivec3 c = cell + glm::ivec3(dx, dy, dz);
                if (!shape.contains(c) || solid.at(c.x, c.y, c.z)) {
                    continue;
                }
                float d = glm::length(shape.center(c) - seedPoint);
                if (d < best) {
                    best = d;
                    seed = c;
                }
            }
        }
    }
    if (seed.x < 0) {
        throw InputError(file, "void", "no empty cell within " + std::to_string(searchRadius) +
                                           " cells of the light: the scene has no void there");
    }
    std::vector<std::uint32_t> labels(shape.cellCount(), 0);
    std::vector<std::uint32_t> queue;
    GridNeighbours nb(shape);
    VoidInfo info;
    info.seed = seed;
    info.voidCount = floodFill(solid, nb, labels, shape.index(seed.x, seed.y, seed.z), 1, queue);
    std::uint32_t next = 2;
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (!solid.cells[i] && labels[i] == 0) {
            info.droppedCells += floodFill(solid, nb, labels, i, next++, queue);
            info.droppedComponents++;
        }
    }
    info.voidCells.shape = shape;
    info.voidCells.cells.resize(labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i) {
        info.voidCells.cells[i] = labels[i] == 1 ? 1 : 0;
    }
    return info;
}

}  // namespace hollow
