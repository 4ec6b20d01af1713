// One importance point per skeleton node (Biri & Chaussard 2012; method.md section 2.6): Dijkstra from
// the node nearest the light, an edge costing its length times 1 if its far node is visible from that
// node, else 10; the importance point of n is the barycentre of the nodes on n's path to the light node
// that n can see (n included).
#pragma once
#include <functional>
#include <vector>

#include "skeleton/skeleton_graph.h"

namespace hollow {

// True when the segment between the two points is unoccluded.
using VisibilityTest = std::function<bool(glm::vec3, glm::vec3)>;

struct ImportancePoints {
    std::vector<glm::vec3> points;        // per node
    std::uint32_t lightNode = 0;
    std::vector<float> pathCost;          // Dijkstra cost to the light node (infinite if unreachable)
    std::vector<std::uint8_t> seesLight;  // per node: 1 when the light's position is visible from it
    std::size_t visibilityTests = 0;
};

ImportancePoints computeImportancePoints(const SkeletonGraph& graph, glm::vec3 lightPosition,
                                         const VisibilityTest& visible);

}  // namespace hollow
