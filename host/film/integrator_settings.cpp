#include "film/integrator_settings.h"

#include <cmath>

namespace hollow {

SkeletonGuide skeletonGuide(const SkeletonPrecompute& skeleton, int dilation, float c, float s) {
    SkeletonGuide g;
    g.skeleton = &skeleton;
    g.probability = c;
    g.exponent = s;
    g.lookupOffset = (float(dilation) + 0.5f) * skeleton.grid.cellSize;
    return g;
}

gpu::FrameUniforms makeFrameUniforms(const IntegratorSettings& s, std::uint32_t lightCount) {
    gpu::FrameUniforms f{};
    const Camera& c = s.camera;
    glm::vec3 forward = glm::normalize(c.forward);
    glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
    f.cameraPosition = c.position;
    f.cameraForward = forward;
    f.cameraRight = right;
    f.cameraUp = glm::cross(right, forward);
    f.tanHalfFovY = std::tan(0.5f * c.yfov);
    f.aspect = float(s.width) / float(s.height);
    f.width = s.width;
    f.height = s.height;
    f.lightCount = lightCount;
    f.maxDepth = s.maxDepth;
    f.seed = s.seed;
    f.flags = s.nee ? HOLLOW_FLAG_NEE : 0u;
    f.rouletteDepth = s.rouletteDepth;
    if (s.guide.enabled()) {
        const SkeletonPrecompute& k = *s.guide.skeleton;
        f.flags |= HOLLOW_FLAG_GUIDE;
        f.skeletonNodeCount = std::uint32_t(k.graph.nodes.size());
        if (k.nearestNodeBricks.wideIds) {
            f.flags |= HOLLOW_FLAG_WIDE_NODE_IDS;
        }
        if (s.guide.adaptive) {
            f.flags |= HOLLOW_FLAG_ADAPTIVE_GUIDE;
            f.flags |= s.guide.startNodeGuides.empty() ? HOLLOW_FLAG_GUIDE_LEARNING : 0u;
        }
        f.guideProbability = s.guide.probability;
        f.guideExponent = s.guide.exponent;
        f.skeletonOrigin = k.grid.origin;
        f.skeletonCellSize = k.grid.cellSize;
        f.skeletonSize = glm::uvec3(k.grid.size);
        f.guideLookupOffset = s.guide.lookupOffset;
    }
    return f;
}

gpu::FrameUniforms withoutGuide(gpu::FrameUniforms frame) {
    frame.flags &= ~(HOLLOW_FLAG_GUIDE | HOLLOW_FLAG_ADAPTIVE_GUIDE | HOLLOW_FLAG_GUIDE_LEARNING);
    return frame;
}

}  // namespace hollow
