// The skeleton precompute on synthetic voids with known answers: local topology, distance transform,
// and curve thinning that keeps the void's components and tunnels.
#include <queue>
#include <unistd.h>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "skeleton/distance_transform.h"
#include "skeleton/simple_points.h"
#include "skeleton/skeleton_graph.h"
#include "skeleton/thinning.h"
#include "scene/scene_descriptor.h"
#include "skeleton/voxelize.h"
#include "scene/error.h"
#include "skeleton/skeleton_precompute.h"
#include "skeleton/skeleton_cache.h"
#include <filesystem>
#include <fstream>

namespace hollow {
namespace {

// A grid of the given size, all solid; carve() opens boxes of void (inclusive corners).
ByteGrid solidGrid(int x, int y, int z) {
    ByteGrid g;
    g.shape.size = {x, y, z};
    g.cells.assign(g.shape.cellCount(), 0);
    return g;
}

void carve(ByteGrid& g, glm::ivec3 lo, glm::ivec3 hi, std::uint8_t value = 1) {
    for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
            for (int x = lo.x; x <= hi.x; ++x) g.at(x, y, z) = value;
}

struct Betti {
    int b0 = 0, b1 = 0, b2 = 0;
};

// Independent of the thinning: b0 from 26-components, b2 from 6-components of the complement that do not
// touch the border, b1 = b0 + b2 - chi with chi = V - E + F - C of the union of closed unit cubes.
Betti betti(const ByteGrid& g) {
    const GridShape& s = g.shape;
    auto on = [&](int x, int y, int z) { return s.contains({x, y, z}) && g.at(x, y, z); };
    auto components = [&](bool object, int connectivity, bool skipBorder) {
        std::vector<char> seen(s.cellCount(), 0);
        int count = 0;
        for (std::size_t i = 0; i < s.cellCount(); ++i) {
            if (seen[i] || bool(g.cells[i]) != object) continue;
            bool border = false;
            std::queue<std::size_t> q;
            q.push(i);
            seen[i] = 1;
            while (!q.empty()) {
                glm::ivec3 c = s.coords(q.front());
                q.pop();
                border |= c.x == 0 || c.y == 0 || c.z == 0 || c.x == s.size.x - 1 || c.y == s.size.y - 1 ||
                          c.z == s.size.z - 1;
                for (int dz = -1; dz <= 1; ++dz)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            int l1 = std::abs(dx) + std::abs(dy) + std::abs(dz);
                            if (l1 == 0 || (connectivity == 6 && l1 > 1)) continue;
                            glm::ivec3 n = c + glm::ivec3(dx, dy, dz);
                            if (!s.contains(n)) continue;
                            std::size_t ni = s.index(n.x, n.y, n.z);
                            if (!seen[ni] && bool(g.cells[ni]) == object) {
                                seen[ni] = 1;
                                q.push(ni);
                            }
                        }
            }
            count += !(skipBorder && border);
        }
        return count;
    };
    // chi of the cubical complex: count lattice vertices, edges, squares touched by object cubes.
    long long v = 0, e = 0, f = 0, c = 0;
    for (int z = 0; z <= s.size.z; ++z)
        for (int y = 0; y <= s.size.y; ++y)
            for (int x = 0; x <= s.size.x; ++x) {
                auto any = [&](int ax, int ay, int az) {  // cubes around the element, ranges of 1 or 2
                    for (int k = z - az; k <= z; ++k)
                        for (int j = y - ay; j <= y; ++j)
                            for (int i = x - ax; i <= x; ++i)
                                if (on(i, j, k)) return true;
                    return false;
                };
                v += any(1, 1, 1);
                e += any(0, 1, 1) + any(1, 0, 1) + any(1, 1, 0);
                f += any(0, 0, 1) + any(0, 1, 0) + any(1, 0, 0);
                c += on(x, y, z);
            }
    Betti b;
    b.b0 = components(true, 26, false);
    b.b2 = components(false, 6, true);
    b.b1 = int(b.b0 + b.b2 - (v - e + f - c));
    return b;
}

ThinningResult skeletonOf(const ByteGrid& v) {
    static SimplePointTable table;
    return thinToCurves(v, squaredDistanceToSolid(v), table, ThinningOptions{});
}

// Voxels by number of 26-neighbours in the skeleton.
struct Degrees {
    int ends = 0, regular = 0, junctions = 0, isolated = 0;
};

Degrees degrees(const ByteGrid& k) {
    Degrees d;
    for (std::size_t i = 0; i < k.cells.size(); ++i) {
        if (!k.cells[i]) continue;
        int n = __builtin_popcount(neighbourhoodMask(k, i));
        (n == 0 ? d.isolated : n == 1 ? d.ends : n == 2 ? d.regular : d.junctions)++;
    }
    return d;
}

// The skeleton and its graph have the void's components and independent cycles; nodes lie in the void.
void expectSameTopology(const ByteGrid& v, const ByteGrid& k) {
    Betti a = betti(v), b = betti(k);
    EXPECT_EQ(a.b0, b.b0);
    EXPECT_EQ(a.b1, b.b1);
    EXPECT_EQ(a.b2, b.b2);
    EXPECT_EQ(b.b2, 0) << "a curve skeleton has no cavities";
    SkeletonGraph g = buildSkeletonGraph(k, squaredDistanceToSolid(v), 4.0f);
    EXPECT_EQ(int(g.components), a.b0);
    EXPECT_EQ(g.cycles(), a.b1);
    for (const SkeletonNode& n : g.nodes) {
        EXPECT_TRUE(v.cells[n.voxel]) << "node inside geometry";
    }
}

TEST(SimplePoints, SpotChecks) {
    EXPECT_FALSE(localTopology(0).simple()) << "an isolated voxel is not simple";
    EXPECT_FALSE(localTopology(0x3ffffff).simple()) << "the inside of a block is not simple";
    std::uint32_t end = 1u << neighbourBit(1, 0, 0);
    EXPECT_TRUE(localTopology(end).simple()) << "the end of a line is simple";
    std::uint32_t middle = end | (1u << neighbourBit(-1, 0, 0));
    EXPECT_FALSE(localTopology(middle).simple());
    EXPECT_TRUE(localTopology(middle).isthmus()) << "the middle of a line is a 1-D isthmus";
    // A voxel of a flat 3x3 sheet's centre: removing it would open a hole (T6bar = 2).
    std::uint32_t sheet = 0;
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
            if (dx || dy) sheet |= 1u << neighbourBit(dx, dy, 0);
    EXPECT_EQ(localTopology(sheet).t6bar, 2);
}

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

// Corridor-1 at the given resolution: the void's Betti numbers equal the skeleton graph's.
void expectCorridorTopology(int gridMax) {
    Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/corridor-1/corridor-1.json");
    VoxelizeOptions vo;
    vo.gridMax = gridMax;
    GridShape shape = makeGridShape(scene, vo);
    PrimaryLight light = primaryLight(scene, 1.5f * shape.cellSize);
    ByteGrid solid = voxelizeSurfaces(scene, shape, 0);
    VoidInfo v = reachableVoid(solid, light.position, 4, scene.sourceFile);
    Betti b = betti(v.voidCells);
    std::printf("void at %d: b0 %d b1 %d b2 %d\n", gridMax, b.b0, b.b1, b.b2);
    ThinningResult k = skeletonOf(v.voidCells);
    Betti bk = betti(k.skeleton);
    std::printf("skeleton: b0 %d b1 %d b2 %d\n", bk.b0, bk.b1, bk.b2);
    expectSameTopology(v.voidCells, k.skeleton);
}

TEST(SkeletonPipeline, CorridorOneTopologyCoarse) { expectCorridorTopology(250); }
// At 500 cells the room's outer wall lies exactly on a cell boundary: a regression test for rounding in
// the conservative voxelization (it once opened a tunnel around the building).
TEST(SkeletonPipeline, CorridorOneTopologyFine) { expectCorridorTopology(500); }

Scene corridorOne() { return loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/corridor-1/corridor-1.json"); }

// The corridor runs along z from 22.5 down to its door at z in [7, 8]: every corridor node's importance
// point pulls toward the door.
class CorridorPipeline : public ::testing::TestWithParam<int> {};

// Both at full resolution and with the skeleton thinned at half resolution.
INSTANTIATE_TEST_SUITE_P(SkeletonScale, CorridorPipeline, ::testing::Values(1, 2));

TEST_P(CorridorPipeline, ImportancePointsLeadToTheDoor) {
    SkeletonOptions o;
    o.voxelize.gridMax = 250;
    o.skeletonScale = GetParam();
    SkeletonPrecompute r = precomputeSkeleton(corridorOne(), o);
    int checked = 0;
    for (std::size_t i = 0; i < r.graph.nodes.size(); ++i) {
        glm::vec3 p = r.graph.nodes[i].position;
        if (p.x < 2.5f && p.z > 8.5f) {
            ++checked;
            EXPECT_LT(std::abs(r.importance.points[i].z - 7.5f), std::abs(p.z - 7.5f)) << "node " << i;
        }
    }
    EXPECT_GT(checked, 5);
    EXPECT_EQ(r.graph.cycles(), 0);
    EXPECT_EQ(r.graph.components, 1u);
    // The nearest-node grid labels every cell, and a corridor cell maps to a corridor node.
    for (std::uint32_t n : r.nearestNode.node) {
        ASSERT_LT(n, r.graph.nodes.size());
    }
    glm::ivec3 c = r.grid.cellOf({1.5f, 1.2f, 15.0f});
    glm::vec3 nodeAt = r.graph.nodes[r.nearestNode.node[r.grid.index(c.x, c.y, c.z)]].position;
    EXPECT_LT(nodeAt.x, 2.5f) << "a corridor cell must not map to the room behind the wall";
}

TEST_P(CorridorPipeline, SameResultWithOneAndTwoThreads) {
    SkeletonOptions o;
    o.voxelize.gridMax = 160;
    o.skeletonScale = GetParam();
    SkeletonPrecompute a, b;
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        a = precomputeSkeleton(corridorOne(), o);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        b = precomputeSkeleton(corridorOne(), o);
    }
    ASSERT_EQ(a.graph.nodes.size(), b.graph.nodes.size());
    EXPECT_EQ(a.nearestNode.node, b.nearestNode.node);
    for (std::size_t i = 0; i < a.importance.points.size(); ++i) {
        EXPECT_EQ(a.importance.points[i], b.importance.points[i]);
    }
}

TEST(SkeletonPipeline, BadInputIsReported) {
    Scene scene = corridorOne();
    SkeletonOptions tooBig;
    tooBig.voxelize.gridMax = 4000;
    tooBig.voxelize.maxCells = 1u << 24;
    EXPECT_THROW(precomputeSkeleton(scene, tooBig), InputError) << "grid too large for memory";
    Scene outside = scene;
    for (Material& m : outside.materials) m.emission = glm::vec3(0.0f);
    PunctualLight far;
    far.position = glm::vec3(100.0f, 0.0f, 0.0f);
    outside.punctualLights = {far};
    SkeletonOptions o;
    o.voxelize.gridMax = 64;
    try {
        precomputeSkeleton(outside, o);
        ADD_FAILURE() << "a light outside the grid must be refused";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("outside the voxel grid"), std::string::npos) << e.what();
    }
    Scene dark = scene;
    for (Material& m : dark.materials) m.emission = glm::vec3(0.0f);
    EXPECT_THROW(precomputeSkeleton(dark, o), InputError) << "no light";
}

TEST(SkeletonCache, RoundTripStaleAndCorrupt) {
    Scene scene = corridorOne();
    SkeletonOptions o;
    o.voxelize.gridMax = 96;
    std::string dir = (std::filesystem::temp_directory_path() / ("hollow_cache_test_" + std::to_string(::getpid()))).string();
    std::filesystem::remove_all(dir);
    std::string status;
    SkeletonPrecompute first = cachedSkeleton(scene, o, dir, status);
    EXPECT_NE(status.find("computed (no cache file)"), std::string::npos) << status;
    SkeletonPrecompute second = cachedSkeleton(scene, o, dir, status);
    EXPECT_NE(status.find("loaded from cache"), std::string::npos) << status;
    EXPECT_EQ(first.nearestNode.node, second.nearestNode.node);
    EXPECT_EQ(first.importance.points, second.importance.points);
    EXPECT_EQ(first.graph.edges.size(), second.graph.edges.size());

    // Other parameters: another key, so another entry.
    SkeletonOptions other = o;
    other.nodeSpacing = 6.0f;
    EXPECT_NE(skeletonCacheKey(scene, o), skeletonCacheKey(scene, other));
    std::string why;
    std::uint64_t key = skeletonCacheKey(scene, o);
    char name[32];
    std::snprintf(name, sizeof(name), "%016llx.skel", static_cast<unsigned long long>(key));
    std::string path = dir + "/" + name;
    EXPECT_FALSE(readSkeletonCache(path, key + 1, why).has_value());
    EXPECT_NE(why.find("stale"), std::string::npos) << why;

    // A flipped byte in the payload and a truncated file are both detected, then rebuilt.
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(200);
        char c = 0;
        f.read(&c, 1);
        f.seekp(200);
        c = char(c ^ 0x5a);
        f.write(&c, 1);
    }
    EXPECT_FALSE(readSkeletonCache(path, key, why).has_value());
    EXPECT_NE(why.find("corrupt"), std::string::npos) << why;
    std::filesystem::resize_file(path, 20);
    EXPECT_FALSE(readSkeletonCache(path, key, why).has_value());
    cachedSkeleton(scene, o, dir, status);
    EXPECT_NE(status.find("computed"), std::string::npos) << status;
    EXPECT_TRUE(readSkeletonCache(path, key, why).has_value()) << why;
    std::filesystem::remove_all(dir);
}

// A light inside solid matter with no empty cell near it: no void to build a skeleton of.
TEST(SkeletonPipeline, NoVoidIsReported) {
    ByteGrid solid = solidGrid(12, 12, 12);
    for (auto& c : solid.cells) c = 1;
    EXPECT_THROW(reachableVoid(solid, glm::vec3(6.0f), 3, "test"), InputError);
}

}  // namespace
}  // namespace hollow
