// Reading the nearest-node grid as uploaded: a two-level sparse grid. A node's region of the void is
// large, so most 16^3 blocks and most 4^3 bricks hold a single node and take one word,
// HOLLOW_UNIFORM_BRICK | node. A block that holds several nodes points at its 64 bricks' words; a brick
// that holds several (two or three where regions meet) points at a small palette: a header word with
// the bits per cell b in {1, 2, 4, 8}, then 64 b-bit palette indices (2b words), then the palette's node
// ids, 16 bits each (two per word) or 32 with HOLLOW_FLAG_WIDE_NODE_IDS. The Cornell box's grid is 16 KB
// instead of 32 MB dense, so the lookup at every path vertex stays in cache. Reads word i of the packed array
// through skeletonGridWord(i) (scene_access.h) (precompute/skeleton/nearest_node_bricks.h builds it).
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

// Cell i of the mixed brick whose data starts at word `at`.
HOLLOW_FN uint mixedBrickNode(FrameUniforms frame, uint at, uint i) {
    uint bits = skeletonGridWord(at) & 0xffu;
    uint bitIndex = i * bits;
    uint slot = (skeletonGridWord(at + 1u + bitIndex / 32u) >> (bitIndex % 32u)) & ((1u << bits) - 1u);
    uint palette = at + 1u + 2u * bits;
    if ((frame.flags & HOLLOW_FLAG_WIDE_NODE_IDS) != 0u) {
        return skeletonGridWord(palette + slot);
    }
    uint id = (skeletonGridWord(palette + slot / 2u) >> ((slot & 1u) * 16u)) & 0xffffu;
    return id == 0xffffu ? HOLLOW_INVALID_INDEX : id;
}

// The nearest node of a cell inside the grid; HOLLOW_INVALID_INDEX where there is none.
HOLLOW_FN uint nearestNodeOfCell(FrameUniforms frame, uvec3 cell) {
    const uint blockSide = HOLLOW_NODE_BRICK_SIZE * HOLLOW_NODE_BRICK_SIZE;
    uvec3 blocks = nearestNodeBlockCounts(frame.skeletonSize, blockSide);
    uvec3 block = cell / blockSide;
    uint entry = skeletonGridWord((block.z * blocks.y + block.y) * blocks.x + block.x);
    if (isUniformBrick(entry)) {
        return uniformBrickNode(entry);
    }
    uvec3 brick = cell / HOLLOW_NODE_BRICK_SIZE;
    entry = skeletonGridWord(entry + nearestNodeLocalIndex(brick - block * HOLLOW_NODE_BRICK_SIZE));
    if (isUniformBrick(entry)) {
        return uniformBrickNode(entry);
    }
    return mixedBrickNode(frame, entry, nearestNodeLocalIndex(cell - brick * HOLLOW_NODE_BRICK_SIZE));
}

HOLLOW_END
#endif
