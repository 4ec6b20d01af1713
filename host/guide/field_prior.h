// What a guide field cell holds before any record: the skeleton's guess at where its light comes from
// (design/guiding.md section 3), or nothing but a uniform distribution (the PPG baseline). A prior is
// a few cones of directions and a uniform share; it is splatted into a cell's quadtree as pseudo-records.
#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "guide/directional_quadtree.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

struct PriorCone {
    glm::vec3 axis;
    float cosHalfAngle;
    float weight;  // share of the prior
};

inline constexpr float kPriorGuideProbability = 0.5f;

struct FieldPrior {
    std::vector<PriorCone> cones;
    float uniformWeight = 1.0f;  // the rest of the prior, spread over the sphere
    float guideProbability = kPriorGuideProbability;  // c of the cell's leaves until they learn their own
};

// Per skeleton node, seen from the node: a cone toward its importance point (the disk of the node's
// radius around it) with half of the prior, the other half uniform; uniform alone where the point is
// the node's own position. The opening on its way to the light enters as its root's portal instead
// (field_roots.h), where the skeleton finds one. With next-event estimation (nee) a node that sees the
// light starts uniform and off (c = 0): its light is what NEE samples, so the cone would only
// duplicate it.
std::vector<FieldPrior> skeletonFieldPriors(const SkeletonPrecompute& skeleton, bool nee);

// The prior as it is splatted: each cone as a fixed spiral of directions on the equal-area square, each
// with its cone's share. Made once per prior, since a field splats it into every leaf at every pass (a
// grouped root's prior has a hundred cones on Sponza).
struct PriorSplats {
    std::vector<glm::vec2> squares;
    std::vector<float> shares;
    float uniformWeight = 1.0f;
};
PriorSplats priorSplats(const FieldPrior& prior);

// Adds the prior, of total weight `weight`, to the tree.
void splatPrior(DirectionalQuadtree& tree, const PriorSplats& prior, float weight);

// A tree holding the prior alone, refined until its structure resolves it (splitFraction, maxDepth as
// DirectionalQuadtree::refined). Its total flux is 1.
DirectionalQuadtree priorTree(const PriorSplats& prior, float splitFraction, std::uint32_t maxDepth,
                              std::uint32_t maxNodes);

}  // namespace hollow
