#include "guide/field_roots.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "scene/scene.h"

namespace hollow {
namespace {

// Per node: its region's box in the nearest-node grid and its cell count.
struct NodeRegion {
    Bounds box;
    double cells = 0.0;
};

std::vector<NodeRegion> nodeRegions(const SkeletonPrecompute& k) {
    std::vector<NodeRegion> regions(k.graph.nodes.size());
    const GridShape& shape = k.nearestNode.shape;
    for (std::size_t c = 0; c < k.nearestNode.node.size(); ++c) {
        std::uint32_t n = k.nearestNode.node[c];
        if (n >= regions.size()) continue;
        glm::vec3 corner = shape.origin + glm::vec3(shape.coords(c)) * shape.cellSize;
        regions[n].box.extend(corner);
        regions[n].box.extend(corner + shape.cellSize);
        regions[n].cells += 1.0;
    }
    for (std::size_t n = 0; n < regions.size(); ++n) {
        if (regions[n].box.empty()) {  // a node no cell chose: a box around it
            regions[n].box.extend(k.graph.nodes[n].position - shape.cellSize);
            regions[n].box.extend(k.graph.nodes[n].position + shape.cellSize);
        }
    }
    return regions;
}

// The nodes in depth-first preorder over the graph, component after component: consecutive nodes
// mostly neighbour along a branch, so runs of them are connected pieces of the void.
std::vector<std::uint32_t> depthFirstOrder(const SkeletonGraph& g) {
    const std::vector<std::vector<std::uint32_t>> neighbours = nodeNeighbours(g);
    std::vector<std::uint32_t> order, stack;
    std::vector<bool> seen(g.nodes.size(), false);
    for (std::uint32_t start = 0; start < g.nodes.size(); ++start) {
        if (seen[start]) continue;
        stack.push_back(start);
        seen[start] = true;
        while (!stack.empty()) {
            std::uint32_t n = stack.back();
            stack.pop_back();
            order.push_back(n);
            for (auto it = neighbours[n].rbegin(); it != neighbours[n].rend(); ++it) {
                if (!seen[*it]) {
                    seen[*it] = true;
                    stack.push_back(*it);
                }
            }
        }
    }
    return order;
}

// Adds node's prior to the root's, as the share `share` of the root's prior.
void mixPrior(FieldPrior& into, const FieldPrior& node, float share) {
    for (PriorCone c : node.cones) {
        c.weight *= share;
        into.cones.push_back(c);
    }
    into.uniformWeight += share * node.uniformWeight;
    into.guideProbability += share * node.guideProbability;
}

// The portal of most of the members' void (none where no portal holds half of it), as the root's.
void setRootPortal(FieldRoot& root, const SkeletonPrecompute& k, const std::vector<NodeRegion>& regions,
                   const std::vector<std::uint32_t>& members) {
    std::map<std::uint32_t, double> cellsOfPortal;
    double cells = 0.0;
    for (std::uint32_t n : members) {
        const double c = std::max(regions[n].cells, 1.0);
        cells += c;
        if (k.portals.portalOfNode[n] != kNoPortal) cellsOfPortal[k.portals.portalOfNode[n]] += c;
    }
    auto most = std::max_element(cellsOfPortal.begin(), cellsOfPortal.end(),
                                 [](const auto& a, const auto& b) { return a.second < b.second; });
    if (most == cellsOfPortal.end() || most->second < 0.5 * cells) return;
    const SkeletonPortal& p = k.portals.portals[most->first];
    root.portal = guidePortal(p);
    root.portalOpening = p.openingNode;
}

}  // namespace

gpu::GuidePortal guidePortal(const SkeletonPortal& p) {
    gpu::GuidePortal g{};
    g.corner = p.corner;
    g.edgeU = p.edgeU;
    g.edgeV = p.edgeV;
    g.share = kPriorPortalShare;
    return g;
}

FieldRoots skeletonFieldRoots(const SkeletonPrecompute& k, bool nee, std::size_t maxRoots) {
    std::vector<FieldPrior> priors = skeletonFieldPriors(k, nee);
    std::vector<NodeRegion> regions = nodeRegions(k);
    FieldRoots out;
    out.entryCells = &k.nearestNode;
    if (regions.size() <= maxRoots) {
        for (std::size_t n = 0; n < regions.size(); ++n) {
            out.roots.push_back(FieldRoot{regions[n].box.min, regions[n].box.max, std::move(priors[n])});
            setRootPortal(out.roots.back(), k, regions, {std::uint32_t(n)});
        }
        return out;
    }
    const double total = std::accumulate(regions.begin(), regions.end(), 0.0,
                                         [](double s, const NodeRegion& r) { return s + std::max(r.cells, 1.0); });
    const double perRoot = total / double(maxRoots);
    out.rootOfEntry.assign(regions.size(), 0u);
    std::vector<std::uint32_t> members;
    auto closeRoot = [&]() {
        double cells = 0.0;
        Bounds box;
        for (std::uint32_t n : members) {
            cells += std::max(regions[n].cells, 1.0);
            box.extend(regions[n].box.min);
            box.extend(regions[n].box.max);
        }
        FieldPrior prior;
        prior.uniformWeight = 0.0f;
        prior.guideProbability = 0.0f;
        for (std::uint32_t n : members) {
            mixPrior(prior, priors[n], float(std::max(regions[n].cells, 1.0) / cells));
            out.rootOfEntry[n] = std::uint32_t(out.roots.size());
        }
        out.roots.push_back(FieldRoot{box.min, box.max, std::move(prior)});
        setRootPortal(out.roots.back(), k, regions, members);
        members.clear();
    };
    double filled = 0.0;
    for (std::uint32_t n : depthFirstOrder(k.graph)) {
        members.push_back(n);
        filled += std::max(regions[n].cells, 1.0);
        if (out.roots.size() + 1 < maxRoots && filled >= perRoot * double(out.roots.size() + 1)) closeRoot();
    }
    if (!members.empty()) closeRoot();
    return out;
}

FieldRoots sceneFieldRoot(const SceneTables& tables) {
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
    FieldRoots out;
    out.roots = {FieldRoot{bounds.min, bounds.max, FieldPrior{}, gpu::GuidePortal{}}};
    return out;
}

}  // namespace hollow
