// What both integrators need to know about a render, and its translation into the shared FrameUniforms.
#pragma once
#include <cstdint>
#include <vector>

#include "shared/layout.h"
#include "scene/scene.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

// Skeleton guiding: off unless a skeleton is given and probability > 0 or adaptive.
struct SkeletonGuide {
    const SkeletonPrecompute* skeleton = nullptr;
    float probability = 0.0f;  // c; 1 is the paper's skeleton-only method
    float exponent = 8.0f;     // s
    float lookupOffset = 0.0f; // world distance off the surface where the nearest-node grid is read
    // --c-skel auto: c and s per node, learned during the render (adaptive_guide.h), starting from
    // startNodeGuides when given (e.g. what a render learned, for its AOVs), else from the prior.
    bool adaptive = false;
    std::vector<gpu::NodeGuide> startNodeGuides;
    bool enabled() const { return skeleton != nullptr && (probability > 0.0f || adaptive); }
};

// The guide for a skeleton whose voxelization thickened surfaces by `dilation` cells: the nearest-node
// grid is read half a cell beyond the thickened surface, in the void the surface point faces.
SkeletonGuide skeletonGuide(const SkeletonPrecompute& skeleton, int dilation, float c, float s);

struct IntegratorSettings {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    std::uint32_t maxDepth = 8;
    std::uint32_t seed = 0;
    bool nee = true;
    std::uint32_t rouletteDepth = 3;           // Russian roulette from this bounce on
    std::uint32_t maxPathsPerPass = 1u << 20;  // GPU: bounds the queue buffers
    Camera camera;
    SkeletonGuide guide;
};

gpu::FrameUniforms makeFrameUniforms(const IntegratorSettings& settings, std::uint32_t lightCount);
// The same frame with skeleton guiding off (adaptive guiding that retired: every node at c = 0).
gpu::FrameUniforms withoutGuide(gpu::FrameUniforms frame);

}  // namespace hollow
