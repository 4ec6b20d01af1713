// Curve thinning on synthetic voids: it keeps the void's components and tunnels, removes spurs, and
// gives the same skeleton on any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "skeleton/distance_transform.h"
#include "skeleton/simple_points.h"
#include "skeleton/thinning.h"
#include "support/void_grids.h"

namespace hollow::test {
namespace {

TEST(Thinning, StraightCorridorIsOneCentredChain) {
    ByteGrid v = solidGrid(104, 24, 24);
    carve(v, {2, 2, 2}, {101, 21, 21});  // 100 x 20 x 20, centre line y = z = 11.5
    ThinningResult k = skeletonOf(v);
    Degrees d = degrees(k.skeleton);
    EXPECT_EQ(d.ends, 2);
    EXPECT_EQ(d.junctions, 0);
    EXPECT_GT(d.regular, 40);
    for (std::size_t i = 0; i < k.skeleton.cells.size(); ++i) {
        if (k.skeleton.cells[i]) {
            glm::ivec3 c = k.skeleton.shape.coords(i);
            EXPECT_LE(std::abs(c.y - 11.5f), 1.0f);
            EXPECT_LE(std::abs(c.z - 11.5f), 1.0f);
        }
    }
    expectSameTopology(v, k.skeleton);
}

// Bumps on the walls make spurs; the lifetime filter removes them. Without it (every curve voxel locked
// as soon as it is born: an endpoint-preserving thinning) the spurs stay, which shows the test can fail.
TEST(Thinning, LifetimeFilterRemovesSpursFromBumpyWalls) {
    ByteGrid v = solidGrid(124, 44, 44);
    carve(v, {2, 2, 2}, {121, 41, 41});  // 120 x 40 x 40
    for (int i = 0; i < 12; ++i) {
        int x = 8 + 9 * i;
        carve(v, {x, 2, 2 + (i % 3) * 12}, {x + 3, 5, 5 + (i % 3) * 12}, 0);      // bumps on the floor
        carve(v, {x + 4, 38, 20}, {x + 7, 41, 23}, 0);                             // and the ceiling
    }
    SimplePointTable table;
    std::vector<float> d2 = squaredDistanceToSolid(v);
    ThinningResult filtered = thinToCurves(v, d2, table, ThinningOptions{});
    ThinningOptions keepAll;
    keepAll.beta = 0.0f;
    keepAll.minLifetime = 0;
    ThinningResult unfiltered = thinToCurves(v, d2, table, keepAll);
    EXPECT_EQ(degrees(filtered.skeleton).ends, 2);
    EXPECT_GT(degrees(unfiltered.skeleton).ends, 2) << "the bumps should make spurs without the filter";
    expectSameTopology(v, filtered.skeleton);
}

TEST(Thinning, LShapedCorridorIsOneChainWithABend) {
    ByteGrid v = solidGrid(64, 64, 16);
    carve(v, {2, 2, 2}, {61, 13, 13});
    carve(v, {2, 2, 2}, {13, 61, 13});
    ThinningResult k = skeletonOf(v);
    Degrees d = degrees(k.skeleton);
    EXPECT_EQ(d.ends, 2);
    EXPECT_EQ(d.junctions, 0) << "no spur toward the outer corner";
    expectSameTopology(v, k.skeleton);
}

TEST(Thinning, RoomWithPillarKeepsOneCycle) {
    ByteGrid v = solidGrid(44, 44, 16);
    carve(v, {2, 2, 2}, {41, 41, 13});
    carve(v, {18, 18, 2}, {25, 25, 13}, 0);  // floor-to-ceiling pillar
    ThinningResult k = skeletonOf(v);
    Betti b = betti(k.skeleton);
    EXPECT_EQ(b.b0, 1);
    EXPECT_EQ(b.b1, 1);
    expectSameTopology(v, k.skeleton);
    EXPECT_EQ(degrees(k.skeleton).ends, 0) << "spurs would end somewhere";
}

TEST(Thinning, TwoRoomsJoinedByTwoDoorsMakeOneCycle) {
    ByteGrid v = solidGrid(70, 34, 16);
    carve(v, {2, 2, 2}, {31, 31, 13});
    carve(v, {38, 2, 2}, {67, 31, 13});
    carve(v, {32, 6, 2}, {37, 10, 10});   // door 1
    carve(v, {32, 22, 2}, {37, 26, 10});  // door 2
    ThinningResult k = skeletonOf(v);
    EXPECT_EQ(betti(k.skeleton).b1, 1);
    expectSameTopology(v, k.skeleton);
}

// A floating cube makes a cavity; the shell around it is punctured once and thins to curves (b2 = 0).
TEST(Thinning, FloatingCubeIsPunctured) {
    ByteGrid v = solidGrid(40, 40, 40);
    carve(v, {2, 2, 2}, {37, 37, 37});
    carve(v, {16, 16, 16}, {23, 23, 23}, 0);
    Betti before = betti(v);
    EXPECT_EQ(before.b2, 1);
    ThinningResult k = skeletonOf(v);
    Betti after = betti(k.skeleton);
    EXPECT_EQ(after.b0, 1);
    EXPECT_EQ(after.b1, 0);
    EXPECT_EQ(after.b2, 0);
    EXPECT_EQ(k.punctures, 1u);
    EXPECT_LT(k.voxels, 200u) << "a shell would have thousands of voxels";
}

TEST(Thinning, SeparateVoidsStaySeparate) {
    ByteGrid v = solidGrid(40, 20, 20);
    carve(v, {2, 2, 2}, {17, 17, 17});
    carve(v, {22, 2, 2}, {37, 17, 17});
    ThinningResult k = skeletonOf(v);
    EXPECT_EQ(betti(k.skeleton).b0, 2);
}

TEST(Thinning, SameResultWithOneAndTwoThreads) {
    ByteGrid v = solidGrid(44, 44, 16);
    carve(v, {2, 2, 2}, {41, 41, 13});
    carve(v, {10, 18, 2}, {15, 25, 13}, 0);
    carve(v, {28, 8, 2}, {31, 30, 13}, 0);
    ThinningResult one, two;
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        one = skeletonOf(v);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        two = skeletonOf(v);
    }
    EXPECT_EQ(one.skeleton.cells, two.skeleton.cells);
    EXPECT_EQ(betti(one.skeleton).b1, 2);
}

}  // namespace
}  // namespace hollow::test
