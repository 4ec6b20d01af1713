// The packed nearest-node grid decodes, through the lookup the shaders use, to the dense grid it came
// from: uniform blocks, uniform and mixed bricks, every palette width, partial blocks at the grid's end,
// 16- and 32-bit ids.
#include <random>

#include <gtest/gtest.h>

#include "skeleton/nearest_node_bricks.h"

namespace hollow::gpu {
namespace {
const std::vector<std::uint32_t>* testWords = nullptr;
}
inline uint packedGridWord(uint, uint i) { return testWords->at(i); }
}  // namespace hollow::gpu

#include "shared/nearest_node_lookup.h"

namespace hollow {
namespace {

// Blocks of 3 cells (so most 4^3 bricks are mixed) each drawing from its own number of distinct ids, so
// bricks need 1, 2, 4 and 8 bits per cell; plus one region of a single id (uniform bricks).
NearestNodeGrid syntheticGrid(glm::ivec3 size, std::uint32_t nodeCount, std::uint32_t seed) {
    NearestNodeGrid g;
    g.shape.size = size;
    g.nodeCount = nodeCount;
    g.node.resize(g.shape.cellCount());
    std::mt19937 rng(seed);
    for (int z = 0; z < size.z; ++z) {
        for (int y = 0; y < size.y; ++y) {
            for (int x = 0; x < size.x; ++x) {
                std::uint32_t distinct = 1u << ((x / 3 + y / 3 + z / 3) % 7);  // 1 .. 64
                std::uint32_t id = x >= size.x / 2 && z >= size.z / 2 ? 7u : (nodeCount - 1 - rng() % distinct);
                g.node[g.shape.index(x, y, z)] = id;
            }
        }
    }
    return g;
}

void expectDecodesToDense(const NearestNodeGrid& dense) {
    NearestNodeBricks packed = packNearestNodeGrid(dense);
    gpu::testWords = &packed.words;
    gpu::FrameUniforms frame{};
    frame.skeletonSize = glm::uvec3(dense.shape.size);
    frame.flags = packed.wideIds ? HOLLOW_FLAG_WIDE_NODE_IDS : 0u;
    EXPECT_GT(packed.uniformBlocks, 0u);
    EXPECT_GT(packed.uniformBricks, 0u);
    EXPECT_GT(packed.mixedBricks, 0u);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < dense.node.size(); ++i) {
        glm::ivec3 c = dense.shape.coords(i);
        wrong += gpu::nearestNodeOfCell(frame, glm::uvec3(c)) != dense.node[i];
    }
    EXPECT_EQ(wrong, 0u) << "of " << dense.node.size() << " cells";
    EXPECT_LT(packed.bytes(), dense.node.size() * 4);
    gpu::testWords = nullptr;
}

TEST(NearestNodeBricks, SixteenBitIdsDecodeToTheDenseGrid) {
    expectDecodesToDense(syntheticGrid({37, 22, 29}, 3000, 1));
}

TEST(NearestNodeBricks, ThirtyTwoBitIdsDecodeToTheDenseGrid) {
    NearestNodeGrid g = syntheticGrid({25, 30, 18}, 100000, 2);
    ASSERT_EQ(g.bytesPerCell(), 4u);
    expectDecodesToDense(g);
}

// Relabelled (as the guide field packs its roots): each cell decodes to its node's label, 32-bit ids,
// and nodes past the labels' end to no label.
TEST(NearestNodeBricks, RelabelledGridDecodesToTheLabels) {
    const NearestNodeGrid dense = syntheticGrid({37, 22, 29}, 3000, 3);
    std::vector<std::uint32_t> relabel(2990);
    for (std::uint32_t n = 0; n < relabel.size(); ++n) relabel[n] = 70000u + n / 7u;  // past 16 bits
    NearestNodeBricks packed = packNearestNodeGrid(dense, relabel);
    EXPECT_TRUE(packed.wideIds);
    EXPECT_GT(packed.mixedBricks, 0u);
    gpu::testWords = &packed.words;
    std::size_t wrong = 0, unlabelled = 0;
    for (std::size_t i = 0; i < dense.node.size(); ++i) {
        const std::uint32_t n = dense.node[i];
        const std::uint32_t expected = n < relabel.size() ? relabel[n] : HOLLOW_INVALID_INDEX;
        unlabelled += expected == HOLLOW_INVALID_INDEX;
        wrong += gpu::packedGridCell(HOLLOW_GRID_FIELD_ROOT, true, glm::uvec3(dense.shape.size),
                                     glm::uvec3(dense.shape.coords(i))) != expected;
    }
    EXPECT_EQ(wrong, 0u) << "of " << dense.node.size() << " cells";
    EXPECT_GT(unlabelled, 0u) << "the grid must hold nodes past the labels";
    gpu::testWords = nullptr;
}

TEST(NearestNodeBricks, OneNodeEverywhereIsOneWordPerBlock) {
    NearestNodeGrid g;
    g.shape.size = {40, 41, 42};
    g.nodeCount = 1;
    g.node.assign(g.shape.cellCount(), 0u);
    NearestNodeBricks packed = packNearestNodeGrid(g);
    EXPECT_EQ(packed.mixedBricks, 0u);
    EXPECT_EQ(packed.words.size(), std::size_t(3 * 3 * 3));  // one word per 16^3 block
}

}  // namespace
}  // namespace hollow
