#include "skeleton/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "skeleton/simple_points.h"

namespace hollow {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

class GraphBuilder {
public:
    GraphBuilder(const ByteGrid& k, const std::vector<float>& d2, float spacing)
        : k_(k), d2_(d2), spacing_(spacing), nodeOf_(k.cells.size(), kNone), visited_(k.cells.size(), 0) {
        for (std::size_t i = 0; i < k.cells.size(); ++i) {
            if (k.cells[i]) {
                voxels_.push_back(i);
            }
        }
    }

    SkeletonGraph build() {
        makeJunctionAndEndNodes();
        for (std::size_t i : voxels_) {
            if (nodeOf_[i] != kNone) {
                traceBranchesFrom(i);
            }
        }
        // Components made only of regular voxels are pure cycles.
        for (std::size_t i : voxels_) {
            if (!visited_[i] && nodeOf_[i] == kNone) {
                addNodeAt(i);
                traceBranchesFrom(i);
            }
        }
        removeDuplicateEdges();
        countComponents();
        return std::move(graph_);
    }

private:
    std::vector<std::size_t> neighbours(std::size_t i) const {
        std::vector<std::size_t> out;
        glm::ivec3 c = k_.shape.coords(i);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    glm::ivec3 n = c + glm::ivec3(dx, dy, dz);
                    if ((dx || dy || dz) && k_.shape.contains(n) && k_.at(n.x, n.y, n.z)) {
                        out.push_back(k_.shape.index(n.x, n.y, n.z));
                    }
                }
        return out;
    }

    float step(std::size_t a, std::size_t b) const {
        return glm::length(glm::vec3(k_.shape.coords(a) - k_.shape.coords(b)));
    }

    std::uint32_t addNodeAt(std::size_t voxel) {
        std::uint32_t id = std::uint32_t(graph_.nodes.size());
        graph_.nodes.push_back({k_.shape.center(k_.shape.coords(voxel)), std::uint32_t(voxel),
                                std::sqrt(d2_[voxel]) * k_.shape.cellSize});
        nodeOf_[voxel] = id;
        visited_[voxel] = 1;
        return id;
    }

    // Ends and isolated voxels are nodes; 26-connected junction voxels form one node at the member nearest
    // their centroid (all members map to it).
    void makeJunctionAndEndNodes() {
        for (std::size_t i : voxels_) {
            std::size_t degree = neighbours(i).size();
            if (degree <= 1) {
                addNodeAt(i);
            }
        }
        std::vector<char> inCluster(k_.cells.size(), 0);
        for (std::size_t i : voxels_) {
            if (inCluster[i] || neighbours(i).size() < 3) {
                continue;
            }
            std::vector<std::size_t> cluster = {i};
            inCluster[i] = 1;
            for (std::size_t h = 0; h < cluster.size(); ++h) {
                for (std::size_t n : neighbours(cluster[h])) {
                    if (!inCluster[n] && neighbours(n).size() >= 3) {
                        inCluster[n] = 1;
                        cluster.push_back(n);
                    }
                }
            }
            glm::vec3 centroid(0.0f);
            for (std::size_t c : cluster) centroid += glm::vec3(k_.shape.coords(c));
            centroid /= float(cluster.size());
            std::size_t best = *std::min_element(cluster.begin(), cluster.end(), [&](std::size_t a, std::size_t b) {
                float da = glm::length(glm::vec3(k_.shape.coords(a)) - centroid);
                float db = glm::length(glm::vec3(k_.shape.coords(b)) - centroid);
                return da < db || (da == db && a < b);
            });
            std::uint32_t id = addNodeAt(best);
            for (std::size_t c : cluster) {
                nodeOf_[c] = id;
                visited_[c] = 1;
            }
        }
    }

    void addEdge(std::uint32_t a, std::uint32_t b, float cells) {
        if (a != b) {
            graph_.edges.push_back({std::min(a, b), std::max(a, b), cells * k_.shape.cellSize});
        }
    }

    // Walks every unvisited branch leaving node voxel `start`, inserting a node every spacing cells.
    void traceBranchesFrom(std::size_t start) {
        std::uint32_t startNode = nodeOf_[start];
        for (std::size_t first : neighbours(start)) {
            if (nodeOf_[first] != kNone) {
                addEdge(startNode, nodeOf_[first], step(start, first));  // adjacent node voxels
                continue;
            }
            if (visited_[first]) {
                continue;
            }
            std::uint32_t last = startNode;
            float sinceLast = step(start, first);
            std::size_t prev = start, cur = first;
            visited_[cur] = 1;
            while (true) {
                std::size_t next = kNone;
                std::uint32_t reached = kNone;
                for (std::size_t n : neighbours(cur)) {
                    if (n == prev) continue;
                    if (nodeOf_[n] != kNone && !(nodeOf_[n] == startNode && last == startNode && sinceLast < 2.0f)) {
                        reached = nodeOf_[n];
                        next = n;
                        break;
                    }
                    if (!visited_[n] && nodeOf_[n] == kNone) next = n;
                }
                if (reached != kNone) {
                    addEdge(last, reached, sinceLast + step(cur, next));
                    break;
                }
                if (next == kNone) {
                    break;  // cannot happen on a thin skeleton: a regular voxel has two neighbours
                }
                if (sinceLast >= spacing_) {
                    std::uint32_t id = addNodeAt(cur);
                    addEdge(last, id, sinceLast);
                    last = id;
                    sinceLast = 0.0f;
                }
                sinceLast += step(cur, next);
                visited_[next] = 1;
                prev = cur;
                cur = next;
            }
        }
    }

    // Adjacent node voxels can be linked twice (once from each side); keep one such edge per pair.
    void removeDuplicateEdges() {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> seen;
        std::vector<SkeletonEdge> kept;
        for (const SkeletonEdge& e : graph_.edges) {
            auto key = std::make_pair(e.a, e.b);
            if (!seen.count(key)) {
                seen[key] = kept.size();
                kept.push_back(e);
            } else if (e.length > 1.8f * k_.shape.cellSize) {
                kept.push_back(e);  // a genuine second branch between the same two nodes (a cycle)
            }
        }
        graph_.edges = std::move(kept);
    }

    void countComponents() {
        std::vector<std::uint32_t> parent(graph_.nodes.size());
        std::iota(parent.begin(), parent.end(), 0u);
        auto find = [&](std::uint32_t x) {
            while (parent[x] != x) x = parent[x] = parent[parent[x]];
            return x;
        };
        for (const SkeletonEdge& e : graph_.edges) parent[find(e.a)] = find(e.b);
        graph_.components = 0;
        for (std::uint32_t i = 0; i < parent.size(); ++i) graph_.components += find(i) == i;
    }

    const ByteGrid& k_;
    const std::vector<float>& d2_;
    float spacing_;
    std::vector<std::size_t> voxels_;
    std::vector<std::uint32_t> nodeOf_;
    std::vector<char> visited_;
    SkeletonGraph graph_;
};

}  // namespace

SkeletonGraph buildSkeletonGraph(const ByteGrid& skeleton, const std::vector<float>& distance2, float spacing) {
    return GraphBuilder(skeleton, distance2, spacing).build();
}

std::vector<std::vector<std::uint32_t>> nodeNeighbours(const SkeletonGraph& graph) {
    std::vector<std::vector<std::uint32_t>> neighbours(graph.nodes.size());
    for (const SkeletonEdge& e : graph.edges) {
        neighbours[e.a].push_back(e.b);
        neighbours[e.b].push_back(e.a);
    }
    return neighbours;
}

}  // namespace hollow
