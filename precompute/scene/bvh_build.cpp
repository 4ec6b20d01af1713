#include "scene/bvh_build.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <numeric>

namespace hollow {
namespace {

constexpr int kBins = 16;

float surfaceArea(const Bounds& b) {
    if (b.empty()) {
        return 0.0f;
    }
    glm::vec3 e = b.extent();
    return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
}

struct Split {
    int axis = -1;
    float position = 0.0f;
    float cost = 3.4e38f;
};

class Builder {
public:
    explicit Builder(const Scene& scene) : order_(scene.triangleCount()) {
        std::size_t n = scene.triangleCount();
        triBounds_.resize(n);
        centroids_.resize(n);
        for (std::size_t t = 0; t < n; ++t) {
            for (int k = 0; k < 3; ++k) {
                triBounds_[t].extend(scene.positions[3 * t + std::size_t(k)]);
            }
            centroids_[t] = triBounds_[t].center();
        }
        std::iota(order_.begin(), order_.end(), 0u);
    }

    Bvh build() {
        Bvh bvh;
        nodes_.reserve(2 * order_.size());
        nodes_.push_back({});
        buildNode(0, 0, std::uint32_t(order_.size()), 0);
        bvh.nodes = std::move(nodes_);
        bvh.triangleOrder = std::move(order_);
        bvh.stats = stats_;
        bvh.stats.nodeCount = std::uint32_t(bvh.nodes.size());
        bvh.stats.sahCost = bvhSahCost(bvh.nodes);
        return bvh;
    }

private:
    Bounds bounds(std::uint32_t begin, std::uint32_t end) const {
        Bounds b;
        for (std::uint32_t i = begin; i < end; ++i) {
            b.extend(triBounds_[order_[i]]);
        }
        return b;
    }

    Split findSplit(std::uint32_t begin, std::uint32_t end, const Bounds& centroidBounds) const {
        Split best;
        for (int axis = 0; axis < 3; ++axis) {
            float lo = centroidBounds.min[axis];
            float extent = centroidBounds.max[axis] - lo;
            if (!(extent > 0.0f)) {
                continue;
            }
            std::array<Bounds, kBins> binBounds;
            std::array<std::uint32_t, kBins> binCounts{};
            float scale = kBins / extent;
            for (std::uint32_t i = begin; i < end; ++i) {
                int b = std::min(kBins - 1, int((centroids_[order_[i]][axis] - lo) * scale));
                binBounds[std::size_t(b)].extend(triBounds_[order_[i]]);
                binCounts[std::size_t(b)]++;
            }
            // Sweep from the right to get the right side of every plane, then from the left.
            std::array<float, kBins> rightArea{};
            std::array<std::uint32_t, kBins> rightCount{};
            Bounds acc;
            std::uint32_t count = 0;
            for (int b = kBins - 1; b > 0; --b) {
                acc.extend(binBounds[std::size_t(b)]);
                count += binCounts[std::size_t(b)];
                rightArea[std::size_t(b)] = surfaceArea(acc);
                rightCount[std::size_t(b)] = count;
            }
            acc = Bounds();
            count = 0;
            for (int b = 0; b < kBins - 1; ++b) {
                acc.extend(binBounds[std::size_t(b)]);
                count += binCounts[std::size_t(b)];
                std::uint32_t rc = rightCount[std::size_t(b) + 1];
                if (count == 0 || rc == 0) {
                    continue;
                }
                float cost = surfaceArea(acc) * float(count) + rightArea[std::size_t(b) + 1] * float(rc);
                if (cost < best.cost) {
                    best = {axis, lo + float(b + 1) / scale, cost};
                }
            }
        }
        return best;
    }

    void makeLeaf(std::uint32_t node, std::uint32_t begin, std::uint32_t end) {
        nodes_[node].firstChildOrTriangle = begin;
        nodes_[node].triangleCount = end - begin;
        stats_.leafCount++;
        stats_.maxLeafTriangles = std::max(stats_.maxLeafTriangles, end - begin);
    }

    void buildNode(std::uint32_t node, std::uint32_t begin, std::uint32_t end, std::uint32_t depth) {
        Bounds b = bounds(begin, end);
        nodes_[node].boundsMin = b.min;
        nodes_[node].boundsMax = b.max;
        stats_.maxDepth = std::max(stats_.maxDepth, depth);
        std::uint32_t count = end - begin;
        if (count <= 1 || depth >= kMaxBvhDepth) {
            makeLeaf(node, begin, end);
            return;
        }
        Bounds centroidBounds;
        for (std::uint32_t i = begin; i < end; ++i) {
            centroidBounds.extend(centroids_[order_[i]]);
        }
        Split split = findSplit(begin, end, centroidBounds);
        float area = surfaceArea(b);
        float splitCost = kSahTraversalCost + kSahIntersectionCost * split.cost / std::max(area, 1e-30f);
        float leafCost = kSahIntersectionCost * float(count);
        std::uint32_t mid;
        if (split.axis >= 0 && (splitCost < leafCost || count > kMaxLeafTriangles)) {
            auto it = std::partition(order_.begin() + begin, order_.begin() + end, [&](std::uint32_t t) {
                return centroids_[t][split.axis] < split.position;
            });
            mid = std::uint32_t(it - order_.begin());
        } else if (count > kMaxLeafTriangles) {
            mid = begin + count / 2;  // all centroids coincide: split the list in half
        } else {
            makeLeaf(node, begin, end);
            return;
        }
        if (mid == begin || mid == end) {
            mid = begin + count / 2;
        }
        std::uint32_t left = std::uint32_t(nodes_.size());
        nodes_.push_back({});
        nodes_.push_back({});
        nodes_[node].firstChildOrTriangle = left;
        nodes_[node].triangleCount = 0;
        buildNode(left, begin, mid, depth + 1);
        buildNode(left + 1, mid, end, depth + 1);
    }

    std::vector<Bounds> triBounds_;
    std::vector<glm::vec3> centroids_;
    std::vector<std::uint32_t> order_;
    std::vector<gpu::BvhNode> nodes_;
    BvhBuildStats stats_;
};

float nodeArea(const gpu::BvhNode& n) {
    Bounds b;
    b.extend(n.boundsMin);
    b.extend(n.boundsMax);
    return surfaceArea(b);
}

}  // namespace

double bvhSahCost(const std::vector<gpu::BvhNode>& nodes) {
    if (nodes.empty() || !(nodeArea(nodes[0]) > 0.0f)) {
        return 0.0;
    }
    double sum = 0.0;
    for (const gpu::BvhNode& n : nodes) {
        const double cost = n.triangleCount > 0 ? kSahIntersectionCost * double(n.triangleCount) : kSahTraversalCost;
        sum += double(nodeArea(n)) * cost;
    }
    return sum / double(nodeArea(nodes[0]));
}

Bvh buildBvh(const Scene& scene) {
    auto start = std::chrono::steady_clock::now();
    Bvh bvh = Builder(scene).build();
    bvh.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace hollow
