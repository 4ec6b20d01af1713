#include "guide/directional_quadtree.h"

#include <stdexcept>

#include <deque>

namespace hollow {
namespace {

gpu::GuideQuadNode emptyNode() { return {glm::vec4(0.0f), glm::uvec4(0u)}; }

// Which quadrant of the node covering [lo, lo + size] holds s, and that quadrant's corner.
std::uint32_t quadrantOf(glm::vec2 s, glm::vec2& lo, float& size) {
    const float h = 0.5f * size;
    std::uint32_t i = (s.x >= lo.x + h ? 1u : 0u) + (s.y >= lo.y + h ? 2u : 0u);
    lo += glm::vec2(float(i & 1u), float(i >> 1u)) * h;
    size = h;
    return i;
}

}  // namespace

DirectionalQuadtree::DirectionalQuadtree() : nodes_{emptyNode()} {}

DirectionalQuadtree DirectionalQuadtree::fromNodes(std::vector<gpu::GuideQuadNode> nodes) {
    if (nodes.empty()) throw std::runtime_error("learned state: a quadtree without a root");
    for (const gpu::GuideQuadNode& n : nodes) {
        for (int i = 0; i < 4; ++i) {
            if (n.child[i] >= nodes.size()) throw std::runtime_error("learned state: a quadtree child out of range");
        }
    }
    DirectionalQuadtree tree;
    tree.nodes_ = std::move(nodes);
    return tree;
}

void DirectionalQuadtree::splat(glm::vec2 s, float weight) {
    glm::vec2 lo(0.0f);
    float size = 1.0f;
    std::uint32_t node = 0;
    for (std::uint32_t level = 0; level < HOLLOW_GUIDE_MAX_QUAD_DEPTH; ++level) {
        std::uint32_t i = quadrantOf(s, lo, size);
        nodes_[node].flux[int(i)] += weight;
        node = nodes_[node].child[int(i)];
        if (node == 0u) return;
    }
}

void DirectionalQuadtree::splatUniform(float weight) {
    // Every node's quadrants get an even share of the weight reaching the node.
    std::vector<float> reaching(nodes_.size(), 0.0f);
    reaching[0] = weight;
    for (std::size_t n = 0; n < nodes_.size(); ++n) {  // children always come after their parents
        for (int i = 0; i < 4; ++i) {
            nodes_[n].flux[i] += 0.25f * reaching[n];
            if (nodes_[n].child[i] != 0u) reaching[nodes_[n].child[i]] += 0.25f * reaching[n];
        }
    }
}

void DirectionalQuadtree::scale(float factor) {
    for (gpu::GuideQuadNode& n : nodes_) n.flux *= factor;
}

float DirectionalQuadtree::totalFlux() const {
    const glm::vec4& f = nodes_[0].flux;
    return f.x + f.y + f.z + f.w;
}

float DirectionalQuadtree::fluxOver(glm::vec2 squareLo, float squareSize) const {
    const glm::vec2 middle = squareLo + 0.5f * squareSize;
    glm::vec2 lo(0.0f);
    float size = 1.0f;
    std::uint32_t node = 0;
    for (std::uint32_t level = 0; level < HOLLOW_GUIDE_MAX_QUAD_DEPTH; ++level) {
        const std::uint32_t i = quadrantOf(middle, lo, size);
        const float flux = nodes_[node].flux[int(i)];
        const std::uint32_t child = nodes_[node].child[int(i)];
        if (size <= squareSize || child == 0u) {
            const float share = squareSize / size;  // 1 where the quadrant is the square
            return flux * share * share;
        }
        node = child;
    }
    return 0.0f;  // unreachable: a square is at most HOLLOW_GUIDE_MAX_QUAD_DEPTH levels down
}

void DirectionalQuadtree::addFluxOf(const DirectionalQuadtree& other) {
    struct Square {
        std::uint32_t node;
        glm::vec2 lo;
        float size;
    };
    std::vector<Square> pending{{0u, glm::vec2(0.0f), 1.0f}};
    while (!pending.empty()) {
        const Square s = pending.back();
        pending.pop_back();
        const float h = 0.5f * s.size;
        for (int i = 0; i < 4; ++i) {
            const glm::vec2 lo = s.lo + glm::vec2(float(i & 1), float(i >> 1)) * h;
            nodes_[s.node].flux[i] += other.fluxOver(lo, h);
            if (nodes_[s.node].child[i] != 0u) pending.push_back({nodes_[s.node].child[i], lo, h});
        }
    }
}

DirectionalQuadtree DirectionalQuadtree::refined(float splitFraction, std::uint32_t maxDepth,
                                                 std::uint32_t maxNodes) const {
    DirectionalQuadtree out;
    const float total = totalFlux();
    if (!(total > 0.0f)) return out;
    // Breadth first, so that a node budget cuts the finest levels, not one side of the sphere.
    struct Pending {
        std::uint32_t newNode;
        std::int64_t oldNode;  // -1: below this tree's leaves
        float flux;            // of the node's region
        std::uint32_t depth;
    };
    std::deque<Pending> queue;
    queue.push_back(Pending{0u, 0, total, 1u});
    while (!queue.empty()) {
        Pending p = queue.front();
        queue.pop_front();
        for (int i = 0; i < 4; ++i) {
            const float f = p.oldNode >= 0 ? nodes_[std::size_t(p.oldNode)].flux[i] : 0.25f * p.flux;
            if (f <= splitFraction * total || p.depth >= maxDepth || out.nodes_.size() >= maxNodes) continue;
            const std::uint32_t child = std::uint32_t(out.nodes_.size());
            out.nodes_.push_back(emptyNode());
            out.nodes_[p.newNode].child[i] = child;
            std::int64_t oldChild = -1;
            if (p.oldNode >= 0 && nodes_[std::size_t(p.oldNode)].child[i] != 0u) {
                oldChild = std::int64_t(nodes_[std::size_t(p.oldNode)].child[i]);
            }
            queue.push_back({child, oldChild, f, p.depth + 1});
        }
    }
    return out;
}

std::uint32_t DirectionalQuadtree::appendTo(std::vector<gpu::GuideQuadNode>& out) const {
    const std::uint32_t base = std::uint32_t(out.size());
    for (gpu::GuideQuadNode n : nodes_) {
        for (int i = 0; i < 4; ++i) {
            if (n.child[i] != 0u) n.child[i] += base;
        }
        out.push_back(n);
    }
    return base;
}

std::uint32_t DirectionalQuadtree::depth() const {
    std::vector<std::uint32_t> level(nodes_.size(), 1u);
    std::uint32_t deepest = 1;
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
        for (int i = 0; i < 4; ++i) {
            if (nodes_[n].child[i] != 0u) {
                level[nodes_[n].child[i]] = level[n] + 1;
                deepest = std::max(deepest, level[n] + 1);
            }
        }
    }
    return deepest;
}

}  // namespace hollow
