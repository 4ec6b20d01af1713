// One spatial leaf's distribution of incident flux over directions, as the host learns it: a quadtree
// over the equal-area square (shared/guide_field.h), in the node layout the kernels read. Müller et
// al. 2017's rules: records add their weight along their direction's path down the tree; the next
// pass's tree subdivides every quadrant holding more than a fraction of the flux and merges the rest.
#pragma once
#include <cstdint>
#include <vector>

#include "shared/layout.h"

namespace hollow {

class DirectionalQuadtree {
public:
    DirectionalQuadtree();  // one node, no flux

    // Adds weight to the quadrants holding square position s (directionToSquare), down to a leaf.
    void splat(glm::vec2 s, float weight);
    // Adds weight spread evenly over the sphere.
    void splatUniform(float weight);
    // Multiplies every flux by factor.
    void scale(float factor);
    float totalFlux() const;
    // Adds other's flux over each of this tree's quadrants, whatever either tree's structure (where
    // other is coarser, its leaf's even share of the quadrant's area).
    void addFluxOf(const DirectionalQuadtree& other);
    // The flux over the square of side `size` at `lo`, a quadrant of some level (size a power of 1/2).
    float fluxOver(glm::vec2 lo, float size) const;

    // An empty tree whose quadrants are subdivided where this tree holds more than splitFraction of
    // its flux (quadrants deeper than this tree's leaves count an even share of their leaf), at most
    // maxDepth levels and maxNodes nodes, breadth first.
    DirectionalQuadtree refined(float splitFraction, std::uint32_t maxDepth, std::uint32_t maxNodes) const;

    // Appends the nodes to `out` (children re-indexed) and returns the root's index there.
    std::uint32_t appendTo(std::vector<gpu::GuideQuadNode>& out) const;

    const std::vector<gpu::GuideQuadNode>& nodes() const { return nodes_; }
    // A tree of these nodes (as nodes() gave them: root first, children by index, 0 for a leaf).
    static DirectionalQuadtree fromNodes(std::vector<gpu::GuideQuadNode> nodes);
    std::uint32_t depth() const;

private:
    std::vector<gpu::GuideQuadNode> nodes_;
};

}  // namespace hollow
