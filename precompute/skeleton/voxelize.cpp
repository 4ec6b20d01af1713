#include "skeleton/voxelize.h"

#include <algorithm>
#include <atomic>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "scene/error.h"

namespace hollow {
namespace {


bool separatedOnAxis(glm::vec3 axis, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2, glm::vec3 halfSize) {
    float p0 = glm::dot(axis, v0), p1 = glm::dot(axis, v1), p2 = glm::dot(axis, v2);
    float r = glm::dot(halfSize, glm::abs(axis));
    // Strict: a triangle that only touches the closed box still counts as overlapping.
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

void markBorderSolid(ByteGrid& g) {
    const glm::ivec3 n = g.shape.size;
    for (int z = 0; z < n.z; ++z) {
        for (int y = 0; y < n.y; ++y) {
            if (z == 0 || y == 0 || z == n.z - 1 || y == n.y - 1) {
                std::fill_n(&g.cells[g.shape.index(0, y, z)], std::size_t(n.x), std::uint8_t(1));
            } else {
                g.at(0, y, z) = 1;
                g.at(n.x - 1, y, z) = 1;
            }
        }
    }
}

// One pass of a 3-cell max filter along the axis of index stride `stride`; three passes make a
// 26-dilation. Neighbours that wrap across a row or slice only ever feed border cells, which are solid.
void dilateAxis(ByteGrid& g, std::size_t stride) {
    std::vector<std::uint8_t> out = g.cells;
    const std::size_t n = g.cells.size();
    if (n <= 2 * stride) {
        return;
    }
    const std::uint8_t* in = g.cells.data();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(stride, n - stride, 1 << 16),
                      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            out[i] = in[i - stride] | in[i] | in[i + stride];
        }
    });
    g.cells = std::move(out);
}

// 6-connected components of the empty cells, labelled through runs along x: runs in neighbouring rows
// (y +- 1 or z +- 1) that share an x are joined with union-find. Linear in cells, cache friendly.
class RunComponents {
public:
    explicit RunComponents(const ByteGrid& solid) : shape_(solid.shape) {
        const glm::ivec3 n = shape_.size;
        rowStart_.resize(std::size_t(n.y) * n.z + 1);
        for (int z = 0; z < n.z; ++z) {
            for (int y = 0; y < n.y; ++y) {
                rowStart_[std::size_t(z) * n.y + y] = std::uint32_t(runs_.size());
                const std::uint8_t* row = &solid.cells[shape_.index(0, y, z)];
                for (int x = 0; x < n.x;) {
                    if (row[x]) { ++x; continue; }
                    int x0 = x;
                    while (x < n.x && !row[x]) ++x;
                    runs_.push_back({x0, x});
                }
            }
        }
        rowStart_.back() = std::uint32_t(runs_.size());
        parent_.resize(runs_.size());
        std::iota(parent_.begin(), parent_.end(), 0u);
        for (int z = 0; z < n.z; ++z) {
            for (int y = 0; y < n.y; ++y) {
                if (y + 1 < n.y) joinRows(row(y, z), row(y + 1, z));
                if (z + 1 < n.z) joinRows(row(y, z), row(y, z + 1));
            }
        }
    }

    std::uint32_t runAt(glm::ivec3 c) const {
        std::size_t r = row(c.y, c.z);
        for (std::uint32_t k = rowStart_[r]; k < rowStart_[r + 1]; ++k) {
            if (runs_[k].x0 <= c.x && c.x < runs_[k].x1) return k;
        }
        return kNoRun;
    }

    std::uint32_t find(std::uint32_t x) {
        while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
        return x;
    }

    // Writes 1 into `out` for the cells of `root`'s component; counts the other components and cells.
    std::size_t extract(std::uint32_t root, ByteGrid& out, std::size_t& otherComponents, std::size_t& otherCells) {
        std::size_t count = 0;
        std::vector<char> seenRoot(runs_.size(), 0);
        for (std::size_t r = 0; r + 1 < rowStart_.size(); ++r) {
            int y = int(r % std::size_t(shape_.size.y)), z = int(r / std::size_t(shape_.size.y));
            for (std::uint32_t k = rowStart_[r]; k < rowStart_[r + 1]; ++k) {
                std::uint32_t kr = find(k);
                std::size_t len = std::size_t(runs_[k].x1 - runs_[k].x0);
                if (kr == root) {
                    std::fill_n(&out.cells[shape_.index(runs_[k].x0, y, z)], len, std::uint8_t(1));
                    count += len;
                    continue;
                }
                otherCells += len;
                if (!seenRoot[kr]) {
                    seenRoot[kr] = 1;
                    ++otherComponents;
                }
            }
        }
        return count;
    }

    static constexpr std::uint32_t kNoRun = 0xffffffffu;

private:
    struct Run {
        int x0, x1;  // [x0, x1)
    };

    std::size_t row(int y, int z) const { return std::size_t(z) * std::size_t(shape_.size.y) + std::size_t(y); }

    void joinRows(std::size_t a, std::size_t b) {
        std::uint32_t i = rowStart_[a], j = rowStart_[b];
        while (i < rowStart_[a + 1] && j < rowStart_[b + 1]) {
            if (runs_[i].x0 < runs_[j].x1 && runs_[j].x0 < runs_[i].x1) {
                parent_[find(i)] = find(j);
            }
            if (runs_[i].x1 < runs_[j].x1) ++i; else ++j;
        }
    }

    GridShape shape_;
    std::vector<Run> runs_;
    std::vector<std::uint32_t> rowStart_;
    std::vector<std::uint32_t> parent_;
};

}  // namespace

bool triangleOverlapsBox(glm::vec3 center, glm::vec3 halfSize, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    glm::vec3 v0 = a - center, v1 = b - center, v2 = c - center;
    glm::vec3 edges[3] = {v1 - v0, v2 - v1, v0 - v2};
    // The triangle's plane first: it rejects most cells of a large triangle's bounding box.
    if (separatedOnAxis(glm::cross(edges[0], edges[1]), v0, v1, v2, halfSize)) {
        return false;
    }
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const glm::vec3& u : axes) {
        if (separatedOnAxis(u, v0, v1, v2, halfSize)) {
            return false;
        }
    }
    for (const glm::vec3& e : edges) {
        for (const glm::vec3& u : axes) {
            glm::vec3 axis = glm::cross(u, e);
            if (glm::dot(axis, axis) > 0.0f && separatedOnAxis(axis, v0, v1, v2, halfSize)) {
                return false;
            }
        }
    }
    return true;
}

GridShape makeGridShape(const Scene& scene, const VoxelizeOptions& options) {
    Bounds b = sceneBounds(scene);
    glm::vec3 extent = glm::max(b.extent(), glm::vec3(1e-6f));
    float longest = std::max({extent.x, extent.y, extent.z});
    GridShape shape;
    shape.cellSize = options.voxelSize > 0.0f ? options.voxelSize : longest / float(options.gridMax);
    glm::dvec3 cells = glm::ceil(glm::dvec3(extent) / double(shape.cellSize)) + 2.0 * options.padding;
    double total = cells.x * cells.y * cells.z;
    if (options.cellBudget && total > double(options.cellBudget) && options.voxelSize <= 0.0f) {
        glm::ivec3 wanted(cells);
        while (total > double(options.cellBudget)) {
            shape.cellSize *= 1.02f;
            cells = glm::ceil(glm::dvec3(extent) / double(shape.cellSize)) + 2.0 * options.padding;
            total = cells.x * cells.y * cells.z;
        }
        shape.note = "grid coarsened from " + std::to_string(wanted.x) + "x" + std::to_string(wanted.y) + "x" +
                     std::to_string(wanted.z) + " to " + std::to_string(int(cells.x)) + "x" +
                     std::to_string(int(cells.y)) + "x" + std::to_string(int(cells.z)) + " to stay within " +
                     std::to_string(options.cellBudget) + " cells (the precompute's memory)";
    }
    if (total > double(options.maxCells)) {
        throw InputError(scene.sourceFile, "voxel grid",
                         std::to_string(std::size_t(cells.x)) + "x" + std::to_string(std::size_t(cells.y)) + "x" +
                             std::to_string(std::size_t(cells.z)) + " cells exceed the limit of " +
                             std::to_string(options.maxCells) + "; lower --grid-max or raise --voxel-size");
    }
    shape.size = glm::ivec3(cells);
    shape.origin = b.min - float(options.padding) * shape.cellSize;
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
    const std::size_t strides[3] = {1, std::size_t(shape.size.x), std::size_t(shape.size.x) * std::size_t(shape.size.y)};
    for (int i = 0; i < dilation; ++i) {
        for (std::size_t stride : strides) {
            dilateAxis(g, stride);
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
    const glm::ivec3 seed = nearestCellHolding(solid, seedPoint, searchRadius, 0);
    if (seed.x < 0) {
        throw InputError(file, "void", "no empty cell within " + std::to_string(searchRadius) +
                                           " cells of the light: the scene has no void there");
    }
    RunComponents components(solid);
    VoidInfo info;
    info.seed = seed;
    info.voidCells.shape = shape;
    info.voidCells.cells.assign(shape.cellCount(), 0);
    std::uint32_t root = components.find(components.runAt(seed));
    info.voidCount = components.extract(root, info.voidCells, info.droppedComponents, info.droppedCells);
    return info;
}

}  // namespace hollow
