#include "guide/field_roots.h"

#include <limits>

namespace hollow {

std::vector<FieldRoot> skeletonFieldRoots(const SkeletonPrecompute& k) {
    std::vector<FieldPrior> priors = skeletonFieldPriors(k);
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<FieldRoot> roots(priors.size(), FieldRoot{glm::vec3(inf), glm::vec3(-inf), {}});
    const GridShape& shape = k.nearestNode.shape;
    for (std::size_t c = 0; c < k.nearestNode.node.size(); ++c) {
        std::uint32_t n = k.nearestNode.node[c];
        if (n >= roots.size()) continue;
        glm::vec3 corner = shape.origin + glm::vec3(shape.coords(c)) * shape.cellSize;
        roots[n].lo = glm::min(roots[n].lo, corner);
        roots[n].hi = glm::max(roots[n].hi, corner + shape.cellSize);
    }
    for (std::size_t n = 0; n < roots.size(); ++n) {
        if (roots[n].lo.x > roots[n].hi.x) {  // a node no cell chose: a box around it
            roots[n].lo = k.graph.nodes[n].position - shape.cellSize;
            roots[n].hi = k.graph.nodes[n].position + shape.cellSize;
        }
        roots[n].prior = std::move(priors[n]);
    }
    return roots;
}

std::vector<FieldRoot> sceneFieldRoot(const SceneTables& tables) {
    const float inf = std::numeric_limits<float>::infinity();
    FieldRoot root{glm::vec3(inf), glm::vec3(-inf), FieldPrior{}};
    for (const gpu::Triangle& t : tables.triangles) {
        root.lo = glm::min(root.lo, glm::min(t.p0, glm::min(t.p1, t.p2)));
        root.hi = glm::max(root.hi, glm::max(t.p0, glm::max(t.p1, t.p2)));
    }
    if (tables.triangles.empty()) {
        root.lo = glm::vec3(-1.0f);
        root.hi = glm::vec3(1.0f);
    }
    return {root};
}

}  // namespace hollow
