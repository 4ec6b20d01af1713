// The host's BVH against Embree's builder on the same triangles (scene/embree_bvh_build.h): the SAH cost
// is the analytic one on a hand-made tree, Embree's flattened tree is a valid one (every triangle once,
// leaves within the size bound, each box holding its children and its triangles), and our binned SAH
// build is within 5 % of Embree's SAH cost (with 2 bins instead of 16 it is 6-9 % worse and fails).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "scene/embree_bvh_build.h"
#include "scene/scene_descriptor.h"
#include "support/random_triangles.h"

namespace hollow::test {
namespace {

gpu::BvhNode node(glm::vec3 lo, glm::vec3 hi, std::uint32_t first, std::uint32_t count) {
    gpu::BvhNode n{};
    n.boundsMin = lo;
    n.boundsMax = hi;
    n.firstChildOrTriangle = first;
    n.triangleCount = count;
    return n;
}

// A unit-cube root over two leaves: half the cube with 3 triangles, a quarter of it with 2. Areas 6, 4
// and 2.5 (a 1 x 1 x 0.5 box; a 1 x 0.5 x 0.5 box): 1 + (4 x 3 + 2.5 x 2) / 6.
TEST(BvhBuildQuality, SahCostOfAHandMadeTree) {
    const std::vector<gpu::BvhNode> nodes = {node(glm::vec3(0.0f), glm::vec3(1.0f), 1, 0),
                                             node(glm::vec3(0.0f), glm::vec3(1.0f, 1.0f, 0.5f), 0, 3),
                                             node(glm::vec3(0.0f, 0.0f, 0.5f), glm::vec3(1.0f, 0.5f, 1.0f), 3, 2)};
    EXPECT_NEAR(bvhSahCost(nodes), 1.0 + (4.0 * 3.0 + 2.5 * 2.0) / 6.0, 1e-6);
}

bool holds(const gpu::BvhNode& outer, glm::vec3 lo, glm::vec3 hi) {
    return glm::all(glm::lessThanEqual(outer.boundsMin, lo)) && glm::all(glm::greaterThanEqual(outer.boundsMax, hi));
}

void expectValidTree(const Scene& scene, const EmbreeBvh& bvh) {
    std::vector<int> seen(scene.triangleCount(), 0);
    for (const gpu::BvhNode& n : bvh.nodes) {
        if (n.triangleCount == 0) {
            ASSERT_LT(n.firstChildOrTriangle + 1, bvh.nodes.size());
            EXPECT_TRUE(holds(n, bvh.nodes[n.firstChildOrTriangle].boundsMin, bvh.nodes[n.firstChildOrTriangle].boundsMax));
            EXPECT_TRUE(holds(n, bvh.nodes[n.firstChildOrTriangle + 1].boundsMin, bvh.nodes[n.firstChildOrTriangle + 1].boundsMax));
            continue;
        }
        EXPECT_LE(n.triangleCount, kMaxLeafTriangles);
        for (std::uint32_t i = n.firstChildOrTriangle; i < n.firstChildOrTriangle + n.triangleCount; ++i) {
            const std::uint32_t t = bvh.triangleOrder[i];
            ASSERT_LT(t, scene.triangleCount());
            ++seen[t];
            for (int k = 0; k < 3; ++k) EXPECT_TRUE(holds(n, scene.positions[3 * t + k], scene.positions[3 * t + k]));
        }
    }
    EXPECT_EQ(bvh.triangleOrder.size(), scene.triangleCount());
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), std::ptrdiff_t(scene.triangleCount())) << "each triangle once";
}

void expectCloseToEmbree(const Scene& scene, const std::string& name) {
    const EmbreeBvh embree = buildBvhWithEmbree(scene, 1);
    expectValidTree(scene, embree);
    const double ours = buildBvh(scene).stats.sahCost, theirs = bvhSahCost(embree.nodes);
    EXPECT_LE(ours, 1.05 * theirs) << name << ": our SAH cost " << ours << ", Embree's " << theirs;
}

TEST(BvhBuildQuality, Within5PercentOfEmbreesSahOnARandomSoup) { expectCloseToEmbree(randomTriangleScene(20000, 7), "random soup"); }

TEST(BvhBuildQuality, Within5PercentOfEmbreesSahOnTheGeneratedScenes) {
    for (const char* name : {"cornell-box", "corridor-1", "door-ajar"}) {
        expectCloseToEmbree(loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/" + name + "/" + name + ".json"), name);
    }
}

}  // namespace
}  // namespace hollow::test
