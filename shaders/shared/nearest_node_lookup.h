// Reading the nearest-node grid as uploaded: a two-level sparse grid. A node's region of the void is
// large, so most 16^3 blocks and most 4^3 bricks hold a single node and take one word,
// HOLLOW_UNIFORM_BRICK | node. A block that holds several nodes points at its 64 bricks' words; a brick
// that holds several (two or three where regions meet) points at a small palette: a header word with
// the bits per cell b in {1, 2, 4, 8}, then 64 b-bit palette indices (2b words), then the palette's node
// ids, 16 bits each (two per word) or 32 with HOLLOW_FLAG_WIDE_NODE_IDS. The Cornell box's grid is 16 KB
// instead of 32 MB dense, so the lookup at every path vertex stays in cache. The guide field's root grid
// (the same cells, labelled with the field root of their node) is packed the same way, with 32-bit ids.
// Reads word i of packed grid g through packedGridWord(g, i) (scene_access.h)
// (precompute/skeleton/nearest_node_bricks.h builds them).
#ifndef HOLLOW_NEAREST_NODE_LOOKUP_H
#define HOLLOW_NEAREST_NODE_LOOKUP_H
#include "shared/layout.h"
#include "shared/scene_access.h"

HOLLOW_BEGIN

// Blocks of `side` cells needed to cover `cells`.
HOLLOW_FN uvec3 nearestNodeBlockCounts(uvec3 cells, uint side) { return (cells + uvec3(side - 1u)) / side; }

// Linear index of a cell in a cube of HOLLOW_NODE_BRICK_SIZE^3 (bricks in a block, cells in a brick).
HOLLOW_FN uint nearestNodeLocalIndex(uvec3 local) {
    return (local.z * HOLLOW_NODE_BRICK_SIZE + local.y) * HOLLOW_NODE_BRICK_SIZE + local.x;
}

HOLLOW_FN bool isUniformBrick(uint entry) { return (entry & HOLLOW_UNIFORM_BRICK) != 0u; }

HOLLOW_FN uint uniformBrickNode(uint entry) {
    uint node = entry & ~HOLLOW_UNIFORM_BRICK;
    return node == (HOLLOW_INVALID_INDEX & ~HOLLOW_UNIFORM_BRICK) ? HOLLOW_INVALID_INDEX : node;
}

// Cell i of the mixed brick of grid g whose data starts at word `at`; wide: 32-bit ids.
HOLLOW_FN uint mixedBrickNode(uint g, bool wide, uint at, uint i) {
    uint bits = packedGridWord(g, at) & 0xffu;
    uint bitIndex = i * bits;
    uint slot = (packedGridWord(g, at + 1u + bitIndex / 32u) >> (bitIndex % 32u)) & ((1u << bits) - 1u);
    uint palette = at + 1u + 2u * bits;
    if (wide) {
        return packedGridWord(g, palette + slot);
    }
    uint id = (packedGridWord(g, palette + slot / 2u) >> ((slot & 1u) * 16u)) & 0xffffu;
    return id == 0xffffu ? HOLLOW_INVALID_INDEX : id;
}

// The id of a cell inside packed grid g of `size` cells; HOLLOW_INVALID_INDEX where there is none.
HOLLOW_FN uint packedGridCell(uint g, bool wide, uvec3 size, uvec3 cell) {
    const uint blockSide = HOLLOW_NODE_BRICK_SIZE * HOLLOW_NODE_BRICK_SIZE;
    uvec3 blocks = nearestNodeBlockCounts(size, blockSide);
    uvec3 block = cell / blockSide;
    uint entry = packedGridWord(g, (block.z * blocks.y + block.y) * blocks.x + block.x);
    if (isUniformBrick(entry)) {
        return uniformBrickNode(entry);
    }
    uvec3 brick = cell / HOLLOW_NODE_BRICK_SIZE;
    entry = packedGridWord(g, entry + nearestNodeLocalIndex(brick - block * HOLLOW_NODE_BRICK_SIZE));
    if (isUniformBrick(entry)) {
        return uniformBrickNode(entry);
    }
    return mixedBrickNode(g, wide, entry, nearestNodeLocalIndex(cell - brick * HOLLOW_NODE_BRICK_SIZE));
}

// The nearest node of a cell inside the grid; HOLLOW_INVALID_INDEX where there is none.
HOLLOW_FN uint nearestNodeOfCell(FrameUniforms frame, uvec3 cell) {
    return packedGridCell(HOLLOW_GRID_NEAREST_NODE, (frame.flags & HOLLOW_FLAG_WIDE_NODE_IDS) != 0u,
                          frame.skeletonSize, cell);
}

// The guide field root (its spatial node) of a cell inside the grid; HOLLOW_INVALID_INDEX where none.
HOLLOW_FN uint fieldRootOfCell(FrameUniforms frame, uvec3 cell) {
    return packedGridCell(HOLLOW_GRID_FIELD_ROOT, true, frame.skeletonSize, cell);
}

HOLLOW_END
#endif
