// What both integrators need to know about a render, and its translation into the shared FrameUniforms:
// the one place where the kernels' frame flags come from.
#pragma once
#include <cstdint>
#include <vector>

#include "film/sampler_spec.h"
#include "scene/scene.h"
#include "scene/scene_tables.h"
#include "shared/layout.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

// Full transport by default: 64 bounces leave less than a 4096-spp render's noise of the light of a room
// lit through two doors (a depth of 8 cut 24 %). Russian roulette survives with at least 0.8 up to
// bounce 16, so the long, dim paths that carry indirect light are not thrown away, and by throughput
// alone after it, so the tail stays short (equal-time measurements in the issue 15 note).
inline constexpr std::uint32_t kDefaultMaxDepth = 64;
inline constexpr float kDefaultRouletteFloor = 0.8f;
inline constexpr std::uint32_t kDefaultRouletteFloorDepth = 16;

// GPU passes. A render that learns a guide field holds at most kFieldPassPaths camera paths a pass (its
// field vertices: 79 MB, under lavapipe's 128 MiB storage range), and guided roulette gives each camera
// path kGuidedRouletteCopySlots copy slots (copySlots). The default bound on a pass's slots holds that
// many camera paths: with 2^20 a pass held 61680 of them, a 64x64 film's 16-sample field passes took
// two (15 samples and 1), and the pass of one sample cost its bounces' fixed costs again (lavapipe,
// 64x64, 95 spp, guide: 13 passes -> 10, Sponza 3.12 -> 3.05 s, the Cornell box 0.95 -> 0.92 s).
inline constexpr std::uint32_t kFieldPassPaths = 65536;
inline constexpr std::uint32_t kGuidedRouletteCopySlots = 17;
inline constexpr std::uint32_t kDefaultMaxPathsPerPass = kFieldPassPaths * kGuidedRouletteCopySlots;

// Which BVH the GPU kernels traverse. Auto: the four-wide one where its nodes are read through texel
// buffers (a CPU device: gpu_scene.h), else the two-wide one.
enum class BvhWidth { Auto, Two, Four };

// The skeleton data a guided sampler reads.
struct SkeletonGuide {
    const SkeletonPrecompute* skeleton = nullptr;
    float lookupOffset = 0.0f;  // world distance off the surface where the nearest-node grid is read
    // Adaptive guiding starts from these per-node c and s when given (e.g. what a render learned, for
    // its AOVs) and learns nothing; else from the prior (adaptive_guide.h).
    std::vector<gpu::NodeGuide> startNodeGuides;
};

// The guide for a skeleton: the nearest-node grid is read half a cell beyond the surface as its voxelization
// thickened it (SkeletonPrecompute::dilation cells), in the void the surface point faces.
SkeletonGuide skeletonGuide(const SkeletonPrecompute& skeleton);

struct IntegratorSettings {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    std::uint32_t maxDepth = kDefaultMaxDepth;
    std::uint32_t seed = 0;
    std::uint32_t rouletteDepth = 3;           // Russian roulette from this bounce on
    float rouletteFloor = kDefaultRouletteFloor;  // ... surviving with at least this probability
    std::uint32_t rouletteFloorDepth = kDefaultRouletteFloorDepth;  // ... at bounces before this one
    std::uint32_t maxPathsPerPass = kDefaultMaxPathsPerPass;  // GPU: bounds the queue buffers
    bool timeTraversal = false;  // CPU: time every Embree call (RenderStats::traversalThreadSeconds)
    BvhWidth bvh = BvhWidth::Auto;  // GPU: the BVH the kernels traverse (--bvh)
    // GPU: read the scene's large arrays through device addresses even where they fit a binding (tests of
    // the path a scene past maxStorageBufferRange takes).
    bool sceneByAddress = false;
    // GPU: on a CPU device, read a small scene's BVH and triangles, and the materials and lights, from
    // uniform copies where they fit, and the BVHs of the rest through texel buffers (gpu_scene.h); false
    // for tests of the storage buffers' path.
    bool cpuDeviceReads = true;
    Camera camera;
    SamplerSpec sampler;
    SkeletonGuide guide;
    // The guide lookups run: a guided sampler with a skeleton.
    bool guided() const { return guide.skeleton != nullptr && sampler.guided(); }
};

// Path state slots per camera path in the kernels: one per copy guided roulette's splitting may make
// (shared/guided_roulette.h), else one.
std::uint32_t copySlots(const IntegratorSettings& settings);

// Where adaptive guiding is: learning writes records; fixed uses its node guides; retired is plain BSDF
// sampling with NEE (no lookups, no records). Unguided: a guide field render's samples without the
// field (guide/field_trial.h): BSDF sampling, NEE with the windows, roulette by throughput.
// PixelTrial: Fixed, but the guide field trial's unguided pixels render Unguided (shared/trial_pixels.h).
enum class GuideStage { Learning, Fixed, Retired, Unguided, PixelTrial };

// Where a render starts: learning from the prior, unless it was given its node guides.
GuideStage initialGuideStage(const IntegratorSettings& settings);

gpu::FrameUniforms makeFrameUniforms(const IntegratorSettings& settings, const gpu::SceneLights& lights,
                                     GuideStage stage);

// The windows the render's environment light samples go through (shared/window_sampling.h): the
// skeleton's, where it has one, they cover enough of the sky (windowsCoverEnough), the sampler takes
// them (--windows) and there is an environment map; makeFrameUniforms counts them in the frame's lights.
std::vector<gpu::Window> frameWindows(const IntegratorSettings& settings, const gpu::SceneLights& lights);

// Whether the skeleton's windows cover enough of the sky seen from inside to sample it through them:
// every light sample and every ray that leaves the scene tests each window, which only pays where they
// are most of the way out. Under Sponza's atrium, open above, its eight windows cover 2 %, and with them
// sponza-sky's guide+nee drew 0.87x the samples of --windows off in equal time (334 against 384 at
// 64x64 in 4 s, CPU), each no better.
inline constexpr float kMinWindowCoverage = 0.5f;
bool windowsCoverEnough(const SkeletonPrecompute& skeleton);

// The frame's storage buffer as the kernels read it: the frame and its windows.
gpu::FrameBlock frameBlock(const gpu::FrameUniforms& frame, const std::vector<gpu::Window>& windows);
// At the render's start (initialGuideStage).
gpu::FrameUniforms makeFrameUniforms(const IntegratorSettings& settings, const gpu::SceneLights& lights);

}  // namespace hollow
