// Müller et al. 2017's quadtree rules as guide/directional_quadtree.h applies them: splats keep the
// flux, refinement follows where the flux is, within its depth and node budgets.
#include <gtest/gtest.h>

#include "guide/directional_quadtree.h"

namespace hollow {
namespace {

// Refined and refilled with `fill` until the structure stops changing.
template <class Fill>
DirectionalQuadtree settled(Fill fill, float splitFraction, std::uint32_t maxDepth, std::uint32_t maxNodes) {
    DirectionalQuadtree tree;
    fill(tree);
    for (int i = 0; i < 32; ++i) {
        DirectionalQuadtree finer = tree.refined(splitFraction, maxDepth, maxNodes);
        fill(finer);
        if (finer.nodes().size() == tree.nodes().size()) return finer;
        tree = std::move(finer);
    }
    ADD_FAILURE() << "refinement did not settle";
    return tree;
}

TEST(DirectionalQuadtree, SplatsKeepTheFlux) {
    DirectionalQuadtree tree = settled([](DirectionalQuadtree& t) { t.splatUniform(1.0f); }, 0.01f, 10, 4096);
    tree.splat(glm::vec2(0.3f, 0.7f), 2.0f);
    tree.splatUniform(0.5f);
    EXPECT_NEAR(tree.totalFlux(), 1.0f + 2.0f + 0.5f, 1e-5f);
    tree.scale(2.0f);
    EXPECT_NEAR(tree.totalFlux(), 7.0f, 1e-5f);
    // Every node's quadrants hold what its children's quadrants hold.
    for (const gpu::GuideQuadNode& n : tree.nodes()) {
        for (int i = 0; i < 4; ++i) {
            if (n.child[i] == 0u) continue;
            const glm::vec4& c = tree.nodes()[n.child[i]].flux;
            EXPECT_NEAR(n.flux[i], c.x + c.y + c.z + c.w, 1e-5f * n.flux[i]);
        }
    }
}

// Uniform flux: quadrants at depth d hold 4^-d; with a 1 % threshold, depths 1 to 3 are subdivided.
TEST(DirectionalQuadtree, UniformFluxRefinesEvenly) {
    DirectionalQuadtree tree = settled([](DirectionalQuadtree& t) { t.splatUniform(1.0f); }, 0.01f, 10, 4096);
    EXPECT_EQ(tree.nodes().size(), 1u + 4u + 16u + 64u);
    EXPECT_EQ(tree.depth(), 4u);
}

TEST(DirectionalQuadtree, PointFluxRefinesToTheDepthLimitAlongItsPath) {
    auto fill = [](DirectionalQuadtree& t) { t.splat(glm::vec2(0.123f, 0.456f), 1.0f); };
    DirectionalQuadtree tree = settled(fill, 0.01f, 7, 4096);
    EXPECT_EQ(tree.depth(), 7u);
    EXPECT_EQ(tree.nodes().size(), 7u) << "only the quadrants holding the point are subdivided";
}

TEST(DirectionalQuadtree, NodeBudgetCutsTheFinestLevels) {
    DirectionalQuadtree tree = settled([](DirectionalQuadtree& t) { t.splatUniform(1.0f); }, 0.0001f, 10, 100);
    EXPECT_LE(tree.nodes().size(), 100u);
    EXPECT_EQ(tree.depth(), 5u) << "breadth first: levels 1 to 4 complete (85 nodes), the rest on level 5";
}

// How a pass's records are added to what the field learned before (guide_field.h): each quadrant of
// the receiving tree gains the other tree's flux over it, whether the other is finer there (its
// quadrants summed) or coarser (its leaf's share by area), so the total adds and nothing moves.
TEST(DirectionalQuadtree, AddingAnotherTreesFluxKeepsWhereItLies) {
    auto point = [](DirectionalQuadtree& t) { t.splat(glm::vec2(0.123f, 0.456f), 1.0f); };
    DirectionalQuadtree fine = settled(point, 0.01f, 7, 4096);  // a path 7 levels deep to the point
    DirectionalQuadtree coarse;  // one node: four quadrants of flux 1
    coarse.splatUniform(4.0f);
    DirectionalQuadtree sum = fine;
    sum.addFluxOf(coarse);
    EXPECT_NEAR(sum.totalFlux(), 1.0f + 4.0f, 1e-5f);
    // The point's leaf quadrant, 7 levels down (side 2^-7), gains the coarse tree's even share.
    const float side = 1.0f / 128.0f;
    const glm::vec2 lo = glm::floor(glm::vec2(0.123f, 0.456f) / side) * side;
    EXPECT_NEAR(sum.fluxOver(lo, side), 1.0f + 4.0f * side * side, 1e-5f);
    EXPECT_NEAR(sum.fluxOver(glm::vec2(0.5f, 0.5f), 0.5f), 1.0f, 1e-6f) << "a quadrant without the point";
    // Into the coarse tree, the fine one's flux lands in the quadrant holding the point.
    DirectionalQuadtree other = coarse;
    other.addFluxOf(fine);
    EXPECT_NEAR(other.fluxOver(glm::vec2(0.0f, 0.0f), 0.5f), 1.0f + 1.0f, 1e-5f);
    EXPECT_NEAR(other.fluxOver(glm::vec2(0.5f, 0.0f), 0.5f), 1.0f, 1e-6f);
}

}  // namespace
}  // namespace hollow
