#include "guide/field_roots.h"

#include "scene/scene.h"

namespace hollow {

std::vector<FieldRoot> skeletonFieldRoots(const SkeletonPrecompute& k) {
    std::vector<FieldPrior> priors = skeletonFieldPriors(k);
    std::vector<Bounds> regions(priors.size());
    const GridShape& shape = k.nearestNode.shape;
    for (std::size_t c = 0; c < k.nearestNode.node.size(); ++c) {
        std::uint32_t n = k.nearestNode.node[c];
        if (n >= regions.size()) continue;
        glm::vec3 corner = shape.origin + glm::vec3(shape.coords(c)) * shape.cellSize;
        regions[n].extend(corner);
        regions[n].extend(corner + shape.cellSize);
    }
    std::vector<FieldRoot> roots;
    for (std::size_t n = 0; n < regions.size(); ++n) {
        if (regions[n].empty()) {  // a node no cell chose: a box around it
            regions[n].extend(k.graph.nodes[n].position - shape.cellSize);
            regions[n].extend(k.graph.nodes[n].position + shape.cellSize);
        }
        roots.push_back(FieldRoot{regions[n].min, regions[n].max, std::move(priors[n])});
    }
    return roots;
}

std::vector<FieldRoot> sceneFieldRoot(const SceneTables& tables) {
    Bounds bounds;
    for (const gpu::Triangle& t : tables.triangles) {
        bounds.extend(t.p0);
        bounds.extend(t.p1);
        bounds.extend(t.p2);
    }
    if (bounds.empty()) {
        bounds.extend(glm::vec3(-1.0f));
        bounds.extend(glm::vec3(1.0f));
    }
    return {FieldRoot{bounds.min, bounds.max, FieldPrior{}}};
}

}  // namespace hollow
