#include "scene/wide_bvh.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace hollow {
namespace {

float surfaceArea(const gpu::BvhNode& n) {
    glm::vec3 e = glm::max(n.boundsMax - n.boundsMin, glm::vec3(0.0f));
    return e.x * e.y + e.y * e.z + e.z * e.x;
}

class Collapser {
public:
    explicit Collapser(const std::vector<gpu::BvhNode>& binary) : binary_(binary) {}

    WideBvh run() {
        out_.nodes.push_back({});
        const gpu::BvhNode& root = binary_[0];
        if (root.triangleCount > 0) {  // a one-leaf tree: the root holds that leaf alone
            fill(0, {0u}, 1);
            out_.maxDepth = 1;
        } else {
            build(0, 0, 1);
        }
        // The stack holds at most three siblings per level (the fourth is taken) plus the one popped.
        if (3 * out_.maxDepth + 1 > HOLLOW_WIDE_BVH_STACK_SIZE) {
            throw std::runtime_error("four-wide BVH of depth " + std::to_string(out_.maxDepth) +
                                     " could overflow the kernels' traversal stack of " +
                                     std::to_string(HOLLOW_WIDE_BVH_STACK_SIZE));
        }
        return std::move(out_);
    }

private:
    // The wide node `wide` for the binary inner node `node`, and below it.
    void build(std::uint32_t wide, std::uint32_t node, std::uint32_t depth) {
        out_.maxDepth = std::max(out_.maxDepth, depth);
        std::array<std::uint32_t, 4> slots{};
        std::uint32_t count = 2;
        slots[0] = binary_[node].firstChildOrTriangle;
        slots[1] = slots[0] + 1;
        while (count < 4) {
            int widest = -1;
            for (std::uint32_t s = 0; s < count; ++s) {
                const gpu::BvhNode& c = binary_[slots[s]];
                if (c.triangleCount == 0 && (widest < 0 || surfaceArea(c) > surfaceArea(binary_[slots[std::size_t(widest)]]))) {
                    widest = int(s);
                }
            }
            if (widest < 0) break;
            std::uint32_t inner = slots[std::size_t(widest)];
            slots[std::size_t(widest)] = binary_[inner].firstChildOrTriangle;
            slots[count++] = binary_[inner].firstChildOrTriangle + 1;
        }
        fill(wide, slots, count);
        for (std::uint32_t s = 0; s < count; ++s) {
            const gpu::BvhNode& c = binary_[slots[s]];
            if (c.triangleCount > 0) continue;
            std::uint32_t child = std::uint32_t(out_.nodes.size());
            out_.nodes.push_back({});
            out_.nodes[wide].child[s] = child;
            build(child, slots[s], depth + 1);
        }
    }

    // The slots' boxes; leaves keep their triangle ranges, inner nodes get their index when built.
    void fill(std::uint32_t wide, const std::array<std::uint32_t, 4>& slots, std::uint32_t count) {
        gpu::WideBvhNode& w = out_.nodes[wide];
        for (std::uint32_t s = 0; s < 4; ++s) {
            if (s >= count) {
                w.childMin[s] = glm::vec3(0.0f);
                w.childMax[s] = glm::vec3(0.0f);
                w.child[s] = 0;
                w.count[s] = HOLLOW_WIDE_BVH_EMPTY;
                continue;
            }
            const gpu::BvhNode& c = binary_[slots[s]];
            w.childMin[s] = c.boundsMin;
            w.childMax[s] = c.boundsMax;
            w.child[s] = c.triangleCount > 0 ? c.firstChildOrTriangle : 0u;
            w.count[s] = c.triangleCount;
            // The traversal's stack entries pack a leaf as count - 1 in 4 bits and its first triangle in 27.
            if (c.triangleCount > 16 || (c.triangleCount > 0 && c.firstChildOrTriangle >= (1u << 27))) {
                throw std::runtime_error("four-wide BVH: a leaf of " + std::to_string(c.triangleCount) +
                                         " triangles from triangle " + std::to_string(c.firstChildOrTriangle) +
                                         " does not fit the traversal's stack entries (16 and 2^27)");
            }
        }
    }

    const std::vector<gpu::BvhNode>& binary_;
    WideBvh out_;
};

}  // namespace

WideBvh collapseToWide(const std::vector<gpu::BvhNode>& binary) { return Collapser(binary).run(); }

}  // namespace hollow
