#include "skeleton/importance_points.h"

#include <algorithm>
#include <atomic>
#include <numeric>
#include <queue>

#include <tbb/parallel_for.h>

namespace hollow {
namespace {

constexpr float kInfiniteCost = 3.4e38f;
constexpr std::uint32_t kNoNode = 0xffffffffu;

// The node nearest the light that the light can see; the nearest one if none can.
std::uint32_t findLightNode(const SkeletonGraph& g, glm::vec3 light, const VisibilityTest& visible,
                            std::size_t& tests) {
    std::vector<std::uint32_t> order(g.nodes.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        float da = glm::length(g.nodes[a].position - light), db = glm::length(g.nodes[b].position - light);
        return da < db || (da == db && a < b);
    });
    for (std::uint32_t n : order) {
        ++tests;
        if (visible(light, g.nodes[n].position)) {
            return n;
        }
    }
    return order.front();
}

}  // namespace

ImportancePoints computeImportancePoints(const SkeletonGraph& g, glm::vec3 lightPosition, const VisibilityTest& visible) {
    ImportancePoints r;
    if (g.nodes.empty()) {
        return r;
    }
    const std::size_t n = g.nodes.size();
    r.lightNode = findLightNode(g, lightPosition, visible, r.visibilityTests);
    const glm::vec3 lightNodePos = g.nodes[r.lightNode].position;
    std::vector<char> seenFromLightNode(n);
    r.seesLight.resize(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
        seenFromLightNode[v] = v == r.lightNode || visible(lightNodePos, g.nodes[v].position);
        r.seesLight[v] = visible(lightPosition, g.nodes[v].position) ? 1 : 0;
    });
    r.visibilityTests += 2 * n;
    std::vector<std::vector<std::pair<std::uint32_t, float>>> adjacency(n);
    for (const SkeletonEdge& e : g.edges) {
        adjacency[e.a].push_back({e.b, e.length});
        adjacency[e.b].push_back({e.a, e.length});
    }
    // Dijkstra; ties broken by node index so the tree is deterministic.
    r.pathCost.assign(n, kInfiniteCost);
    std::vector<std::uint32_t> parent(n, kNoNode);
    using Entry = std::pair<float, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    r.pathCost[r.lightNode] = 0.0f;
    heap.push({0.0f, r.lightNode});
    while (!heap.empty()) {
        auto [cost, u] = heap.top();
        heap.pop();
        if (cost > r.pathCost[u]) continue;
        for (auto [v, length] : adjacency[u]) {
            float c = cost + length * (seenFromLightNode[v] ? 1.0f : 10.0f);
            if (c < r.pathCost[v] || (c == r.pathCost[v] && u < parent[v])) {
                r.pathCost[v] = c;
                parent[v] = u;
                heap.push({c, v});
            }
        }
    }
    // Barycentre of the path nodes each node sees; visibility along a path is not monotone, so every
    // node of the path is tested.
    r.points.resize(n);
    std::atomic<std::size_t> tests{0};
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t start) {
        glm::vec3 sum = g.nodes[start].position;
        float count = 1.0f;
        std::size_t local = 0;
        for (std::uint32_t m = parent[start]; m != kNoNode; m = parent[m]) {
            ++local;
            if (visible(g.nodes[start].position, g.nodes[m].position)) {
                sum += g.nodes[m].position;
                count += 1.0f;
            }
        }
        tests += local;
        r.points[start] = sum / count;
    });
    r.visibilityTests += tests.load();
    return r;
}

}  // namespace hollow
