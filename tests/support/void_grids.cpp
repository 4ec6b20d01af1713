#include "support/void_grids.h"

#include <queue>

#include <gtest/gtest.h>

#include "scene/scene_descriptor.h"
#include "skeleton/distance_transform.h"
#include "skeleton/simple_points.h"
#include "skeleton/skeleton_graph.h"

namespace hollow::test {

// A grid of the given size, all solid; carve() opens boxes of void (inclusive corners).
ByteGrid solidGrid(int x, int y, int z) {
    ByteGrid g;
    g.shape.size = {x, y, z};
    g.cells.assign(g.shape.cellCount(), 0);
    return g;
}

void carve(ByteGrid& g, glm::ivec3 lo, glm::ivec3 hi, std::uint8_t value) {
    for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
            for (int x = lo.x; x <= hi.x; ++x) g.at(x, y, z) = value;
}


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

Scene corridorOne() { return loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/corridor-1/corridor-1.json"); }

}  // namespace hollow::test
