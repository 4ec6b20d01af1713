#include "film/integrator_settings.h"

#include <algorithm>
#include <cmath>

#include "shared/guided_roulette.h"
#include "shared/trial_pixels.h"
#include "shared/window.h"

namespace hollow {
namespace {

std::uint32_t frameFlags(const IntegratorSettings& s, GuideStage stage) {
    std::uint32_t flags = s.sampler.nee ? HOLLOW_FLAG_NEE : 0u;
    if (stage == GuideStage::Unguided) {
        return flags;
    }
    if (s.sampler.learnsField()) {
        flags |= HOLLOW_FLAG_GUIDE_FIELD;
    }
    if (s.sampler.samplesField()) {
        flags |= HOLLOW_FLAG_FIELD_SAMPLING;
    }
    if (s.sampler.guidedRoulette) {
        flags |= HOLLOW_FLAG_GUIDED_ROULETTE;
    }
    if (!s.guided() || stage == GuideStage::Retired) {
        return flags;
    }
    if (s.guide.skeleton->nearestNodeBricks.wideIds) {
        flags |= HOLLOW_FLAG_WIDE_NODE_IDS;
    }
    if (s.sampler.learnsField()) {
        return flags | HOLLOW_FLAG_FIELD_ON_SKELETON;  // no lobe: the field replaces it
    }
    flags |= HOLLOW_FLAG_GUIDE;
    if (s.sampler.adaptive) {
        flags |= HOLLOW_FLAG_ADAPTIVE_GUIDE;
        flags |= stage == GuideStage::Learning ? HOLLOW_FLAG_GUIDE_LEARNING : 0u;
    }
    return flags;
}

}  // namespace

std::vector<gpu::Window> frameWindows(const IntegratorSettings& s, const gpu::SceneLights& lights) {
    std::vector<gpu::Window> windows;
    if (!s.guided() || !s.sampler.windows || lights.environment == HOLLOW_INVALID_INDEX ||
        !windowsCoverEnough(*s.guide.skeleton)) {
        return windows;
    }
    for (const SkeletonPortal& w : s.guide.skeleton->windows) {
        if (windows.size() == HOLLOW_MAX_WINDOWS) break;
        windows.push_back(gpu::makeWindow(w.corner, w.edgeU, w.edgeV));
    }
    return windows;
}

bool windowsCoverEnough(const SkeletonPrecompute& skeleton) { return skeleton.windowCoverage >= kMinWindowCoverage; }

gpu::FrameBlock frameBlock(const gpu::FrameUniforms& frame, const std::vector<gpu::Window>& windows) {
    gpu::FrameBlock b{};
    b.frame = frame;
    std::copy_n(windows.begin(), std::min<std::size_t>(windows.size(), HOLLOW_MAX_WINDOWS), b.windows);
    return b;
}

static_assert(kGuidedRouletteCopySlots == HOLLOW_MAX_PATH_SPLITS + 1u, "a slot per copy a camera path may split off");

std::uint32_t copySlots(const IntegratorSettings& settings) {
    return settings.sampler.guidedRoulette ? kGuidedRouletteCopySlots : 1u;
}

SkeletonGuide skeletonGuide(const SkeletonPrecompute& skeleton) {
    SkeletonGuide g;
    g.skeleton = &skeleton;
    g.lookupOffset = (float(skeleton.dilation) + 0.5f) * skeleton.grid.cellSize;
    return g;
}

GuideStage initialGuideStage(const IntegratorSettings& settings) {
    return settings.sampler.adaptive && settings.guide.startNodeGuides.empty() ? GuideStage::Learning
                                                                               : GuideStage::Fixed;
}

gpu::FrameUniforms makeFrameUniforms(const IntegratorSettings& settings, const gpu::SceneLights& lights) {
    return makeFrameUniforms(settings, lights, initialGuideStage(settings));
}

gpu::FrameUniforms makeFrameUniforms(const IntegratorSettings& s, const gpu::SceneLights& lights, GuideStage stage) {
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
    f.lights = lights;
    f.lights.windowCount = std::uint32_t(frameWindows(s, lights).size());
    f.lights.skyBesideWindows = f.lights.windowCount > 0u ? 1.0f - s.guide.skeleton->windowCoverage : 1.0f;
    f.maxDepth = s.maxDepth;
    f.seed = s.seed;
    f.flags = frameFlags(s, stage == GuideStage::PixelTrial ? GuideStage::Fixed : stage);
    if (stage == GuideStage::PixelTrial) {
        f.trialPixelShare = gpu::trialPixelShare(s.width * s.height);
        f.trialPixelFlags = frameFlags(s, GuideStage::Unguided);
    }
    f.rouletteDepth = s.rouletteDepth;
    f.rouletteFloor = s.rouletteFloor;
    f.rouletteFloorDepth = s.rouletteFloorDepth;
    f.copySlots = stage == GuideStage::Unguided ? 1u : copySlots(s);  // unguided samples never split
    // The skeleton's fields stay set when adaptive guiding retires: only the flags say it is off.
    if (s.guided()) {
        const SkeletonPrecompute& k = *s.guide.skeleton;
        f.skeletonNodeCount = std::uint32_t(k.graph.nodes.size());
        f.guideProbability = s.sampler.lobeProbability();
        f.guideExponent = s.sampler.exponent;
        f.skeletonOrigin = k.grid.origin;
        f.skeletonCellSize = k.grid.cellSize;
        f.skeletonSize = glm::uvec3(k.grid.size);
        f.guideLookupOffset = s.guide.lookupOffset;
    }
    return f;
}

}  // namespace hollow
