// The squared Euclidean distance transform against brute force.
#include <gtest/gtest.h>
#include "skeleton/distance_transform.h"
#include "support/void_grids.h"

namespace hollow::test {
namespace {

TEST(DistanceTransform, MatchesBruteForce) {
    ByteGrid g = solidGrid(14, 11, 9);
    carve(g, {1, 1, 1}, {12, 9, 7});
    carve(g, {5, 4, 3}, {6, 5, 4}, 0);
    std::vector<float> d2 = squaredDistanceToSolid(g);
    for (std::size_t i = 0; i < g.cells.size(); ++i) {
        float best = 1e30f;
        glm::ivec3 c = g.shape.coords(i);
        for (std::size_t j = 0; j < g.cells.size(); ++j) {
            if (!g.cells[j]) {
                glm::vec3 d = glm::vec3(g.shape.coords(j) - c);
                best = std::min(best, glm::dot(d, d));
            }
        }
        ASSERT_EQ(d2[i], g.cells[i] ? best : 0.0f) << "cell " << i;
    }
}

}  // namespace
}  // namespace hollow::test
