#include "skeleton/nearest_node_bricks.h"

#include <algorithm>
#include <stdexcept>

#include "shared/layout.h"

namespace hollow {
namespace {

constexpr std::uint32_t kBrick = HOLLOW_NODE_BRICK_SIZE;
constexpr std::uint32_t kBrickCells = kBrick * kBrick * kBrick;

// Cube-local coordinates of index i (the inverse of nearestNodeLocalIndex): cells in a brick, bricks
// in a block.
glm::ivec3 localCoords(std::uint32_t i) { return glm::ivec3(i % kBrick, (i / kBrick) % kBrick, i / (kBrick * kBrick)); }

// A cell's id in the packed grid: its node, or the node's label where the grid is relabelled.
std::uint32_t packedId(std::uint32_t node, const std::vector<std::uint32_t>* relabel) {
    if (!relabel) return node;
    return node < relabel->size() ? (*relabel)[node] : HOLLOW_INVALID_INDEX;
}

// A brick's ids; cells past the grid's end repeat the nearest cell inside, so they make no brick mixed.
std::vector<std::uint32_t> brickIds(const NearestNodeGrid& grid, glm::ivec3 brick,
                                    const std::vector<std::uint32_t>* relabel) {
    std::vector<std::uint32_t> ids(kBrickCells);
    glm::ivec3 base = brick * int(kBrick);
    for (std::uint32_t i = 0; i < kBrickCells; ++i) {
        glm::ivec3 c = base + localCoords(i);
        c = glm::min(c, grid.shape.size - 1);
        ids[i] = packedId(grid.node[grid.shape.index(c.x, c.y, c.z)], relabel);
    }
    return ids;
}

bool allEqual(const std::vector<std::uint32_t>& ids) {
    return std::all_of(ids.begin(), ids.end(), [&](std::uint32_t id) { return id == ids[0]; });
}

std::uint32_t uniformEntry(std::uint32_t id) { return HOLLOW_UNIFORM_BRICK | (id & ~HOLLOW_UNIFORM_BRICK); }

// Header (bits per cell), the cells' palette indices, the palette (see nearest_node_lookup.h).
void appendMixedBrick(const std::vector<std::uint32_t>& ids, bool wide, std::vector<std::uint32_t>& words) {
    std::vector<std::uint32_t> palette;
    std::vector<std::uint32_t> slots(kBrickCells);
    for (std::uint32_t i = 0; i < kBrickCells; ++i) {
        auto it = std::find(palette.begin(), palette.end(), ids[i]);
        slots[i] = std::uint32_t(it - palette.begin());
        if (it == palette.end()) palette.push_back(ids[i]);
    }
    std::uint32_t bits = 1;
    while ((1u << bits) < palette.size()) bits *= 2;  // powers of two: an index never straddles two words
    words.push_back(bits);
    std::size_t first = words.size();
    words.resize(first + 2 * bits, 0u);
    for (std::uint32_t i = 0; i < kBrickCells; ++i) {
        words[first + i * bits / 32] |= slots[i] << (i * bits % 32);
    }
    if (wide) {
        words.insert(words.end(), palette.begin(), palette.end());
        return;
    }
    auto narrow = [](std::uint32_t id) { return id < 0xffffu ? id : 0xffffu; };
    for (std::size_t k = 0; k < palette.size(); k += 2) {
        words.push_back(narrow(palette[k]) | (k + 1 < palette.size() ? narrow(palette[k + 1]) << 16u : 0xffff0000u));
    }
}

// The words a block of several nodes points at: its 64 bricks' entries, then its mixed bricks.
void appendBlock(const std::vector<std::vector<std::uint32_t>>& bricks, NearestNodeBricks& out) {
    std::size_t table = out.words.size();
    out.words.resize(table + bricks.size());
    for (std::size_t k = 0; k < bricks.size(); ++k) {
        if (allEqual(bricks[k])) {
            out.words[table + k] = uniformEntry(bricks[k][0]);
            out.uniformBricks++;
            continue;
        }
        out.words[table + k] = std::uint32_t(out.words.size());
        appendMixedBrick(bricks[k], out.wideIds, out.words);
        out.mixedBricks++;
    }
}

NearestNodeBricks packGrid(const NearestNodeGrid& grid, const std::vector<std::uint32_t>* relabel) {
    NearestNodeBricks out;
    out.wideIds = relabel || grid.bytesPerCell() == 4;
    const int side = int(kBrick * kBrick);
    glm::ivec3 blocks = (grid.shape.size + glm::ivec3(side - 1)) / side;
    out.words.resize(std::size_t(blocks.x) * blocks.y * blocks.z);
    for (int z = 0; z < blocks.z; ++z) {
        for (int y = 0; y < blocks.y; ++y) {
            for (int x = 0; x < blocks.x; ++x) {
                std::vector<std::vector<std::uint32_t>> bricks(kBrickCells);
                bool uniform = true;
                for (std::uint32_t k = 0; k < kBrickCells; ++k) {
                    bricks[k] = brickIds(grid, glm::ivec3(x, y, z) * int(kBrick) + localCoords(k), relabel);
                    uniform = uniform && allEqual(bricks[k]) && bricks[k][0] == bricks[0][0];
                }
                std::size_t b = (std::size_t(z) * blocks.y + y) * blocks.x + x;
                if (uniform) {
                    out.words[b] = uniformEntry(bricks[0][0]);
                    out.uniformBlocks++;
                    continue;
                }
                if (out.words.size() + 64 * 80 >= HOLLOW_UNIFORM_BRICK) {
                    throw std::length_error("nearest-node grid too large to pack (2^31 words)");
                }
                out.words[b] = std::uint32_t(out.words.size());
                appendBlock(bricks, out);
            }
        }
    }
    return out;
}

}  // namespace

NearestNodeBricks packNearestNodeGrid(const NearestNodeGrid& grid) { return packGrid(grid, nullptr); }

NearestNodeBricks packNearestNodeGrid(const NearestNodeGrid& grid, const std::vector<std::uint32_t>& relabel) {
    return packGrid(grid, &relabel);
}

}  // namespace hollow
