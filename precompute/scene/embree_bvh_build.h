// Embree's own BVH builder (rtcBuildBVH) over the scene's triangles, as the yardstick for buildBvh: the
// same kind of tree (binary, binned SAH: Embree's medium quality), the same SAH costs, leaf size and depth
// bound, flattened to the kernels' node layout so that both trees' SAH costs come from one function.
#pragma once
#include <vector>

#include "scene/bvh_build.h"

namespace hollow {

struct EmbreeBvh {
    std::vector<gpu::BvhNode> nodes;            // node 0 is the root; children adjacent, as buildBvh's
    std::vector<std::uint32_t> triangleOrder;   // leaf order -> scene triangle index
    double seconds = 0.0;                       // rtcBuildBVH alone, not the flattening
};

// `threads` Embree threads (0: all the machine's). Throws where Embree fails.
EmbreeBvh buildBvhWithEmbree(const Scene& scene, unsigned threads);

}  // namespace hollow
