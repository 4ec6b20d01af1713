#include "guide/field_prior.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "shared/equal_area.h"

namespace hollow {
namespace {

constexpr int kConeDirections = 64;
constexpr float kMinHalfAngle = 0.05f;  // radians: a cone narrower than the quadtree resolves is a spike
constexpr float kMaxHalfAngle = 1.0f;
// The importance point's cone takes half of a prior, the uniform share the other half. A second cone
// across the node's opening, with 0.8 of the prior in the two cones, was the prior before the portals
// (portals.h) gave cells behind a narrow opening their own way to it (sampled by area, with its own
// learned share). Measured at 128x128, guide, 10 seeds, geometric mean of relative MSE at 1 / 4 / 16
// spp, cones 0.4 + 0.4 and uniform 0.2 -> this: corridor-1 75 / 10.7 / 1.48 -> 79 / 10.2 / 1.41,
// corridor-2 714 / 59 / 5.6 -> 343 / 35 / 3.9, door-ajar 32 / 8.7 / 1.76 -> 36 / 8.4 / 1.69, Sponza
// 4.4 / 0.77 / 0.169 -> 3.5 / 0.70 / 0.163. Where the opening's cone stayed for nodes without a portal,
// corridor-1 (which has none) fell to 137 / 14.7 / 1.73; a uniform prior alone cost it as much (63 /
// 13.8 / 1.70), and an importance cone of 0.8 cost every scene but door-ajar.
constexpr float kImportanceConeShare = 0.5f;

// A cone from `from` to the disk of radius r around `to`; none when they coincide.
std::optional<PriorCone> coneToward(glm::vec3 from, glm::vec3 to, float radius, float weight) {
    glm::vec3 d = to - from;
    float distance = glm::length(d);
    if (!(distance > 1e-6f)) return std::nullopt;
    float halfAngle = std::clamp(std::atan2(radius, distance), kMinHalfAngle, kMaxHalfAngle);
    return PriorCone{d / distance, std::cos(halfAngle), weight};
}

}  // namespace

std::vector<FieldPrior> skeletonFieldPriors(const SkeletonPrecompute& k, bool nee) {
    std::vector<FieldPrior> priors(k.graph.nodes.size());
    for (std::uint32_t n = 0; n < priors.size(); ++n) {
        const SkeletonNode& node = k.graph.nodes[n];
        FieldPrior& p = priors[n];
        if (nee && k.importance.seesLight[n]) {
            p.guideProbability = 0.0f;
            continue;
        }
        if (auto c = coneToward(node.position, k.importance.points[n], node.radius, kImportanceConeShare)) {
            p.cones.push_back(*c);
            p.uniformWeight = 1.0f - kImportanceConeShare;
        }
    }
    return priors;
}

PriorSplats priorSplats(const FieldPrior& prior) {
    PriorSplats out;
    out.uniformWeight = prior.uniformWeight;
    const float golden = 2.39996323f;
    for (const PriorCone& c : prior.cones) {
        glm::vec3 t, b;
        gpu::orthonormalBasis(c.axis, t, b);
        // A Fibonacci spiral: even in solid angle over the cap.
        for (int j = 0; j < kConeDirections; ++j) {
            float z = 1.0f - (1.0f - c.cosHalfAngle) * (float(j) + 0.5f) / float(kConeDirections);
            float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
            float phi = golden * float(j);
            glm::vec3 w = t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + c.axis * z;
            out.squares.push_back(gpu::directionToSquare(glm::normalize(w)));
            out.shares.push_back(c.weight);
        }
    }
    return out;
}

void splatPrior(DirectionalQuadtree& tree, const PriorSplats& prior, float weight) {
    tree.splatUniform(weight * prior.uniformWeight);
    for (std::size_t i = 0; i < prior.squares.size(); ++i) {
        tree.splat(prior.squares[i], weight * prior.shares[i] / float(kConeDirections));
    }
}

DirectionalQuadtree priorTree(const PriorSplats& prior, float splitFraction, std::uint32_t maxDepth,
                              std::uint32_t maxNodes) {
    DirectionalQuadtree tree;
    splatPrior(tree, prior, 1.0f);
    for (std::uint32_t level = 1; level < maxDepth; ++level) {
        DirectionalQuadtree finer = tree.refined(splitFraction, maxDepth, maxNodes);
        splatPrior(finer, prior, 1.0f);
        if (finer.nodes().size() == tree.nodes().size()) return finer;
        tree = std::move(finer);
    }
    return tree;
}

}  // namespace hollow
