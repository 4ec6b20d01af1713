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

// A cone from `from` to the disk of radius r around `to`; none when they coincide.
std::optional<PriorCone> coneToward(glm::vec3 from, glm::vec3 to, float radius, float weight) {
    glm::vec3 d = to - from;
    float distance = glm::length(d);
    if (!(distance > 1e-6f)) return std::nullopt;
    float halfAngle = std::clamp(std::atan2(radius, distance), kMinHalfAngle, kMaxHalfAngle);
    return PriorCone{d / distance, std::cos(halfAngle), weight};
}

}  // namespace

std::vector<FieldPrior> skeletonFieldPriors(const SkeletonPrecompute& k) {
    std::vector<FieldPrior> priors(k.graph.nodes.size());
    for (std::uint32_t n = 0; n < priors.size(); ++n) {
        const SkeletonNode& node = k.graph.nodes[n];
        std::vector<PriorCone> cones;
        if (auto c = coneToward(node.position, k.importance.points[n], node.radius, 1.0f)) cones.push_back(*c);
        std::uint32_t opening = k.portals.openingOfNode[n];
        if (opening != n) {
            const SkeletonNode& o = k.graph.nodes[opening];
            if (auto c = coneToward(node.position, o.position, o.radius, 1.0f)) cones.push_back(*c);
        }
        FieldPrior& p = priors[n];
        p.uniformWeight = cones.empty() ? 1.0f : 0.2f;
        for (PriorCone& c : cones) c.weight = 0.8f / float(cones.size());
        p.cones = std::move(cones);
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
