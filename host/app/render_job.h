// One render from scene tables to film on either backend: runs samples until the sample count or the time
// budget is reached, and reports progress.
#pragma once
#include <optional>
#include <functional>

#include "film/film.h"
#include "guide/field_trial.h"
#include "film/integrator_settings.h"
#include "scene/scene_tables.h"
#include "vk/context.h"

namespace hollow {

enum class Backend { Gpu, Cpu };

// The film after `samples` whole samples and `seconds` of rendering. The time a checkpoint takes (the
// film read-back included) is not counted as rendering time.
using Checkpoint = std::function<void(std::uint32_t samples, double seconds, const FilmSums& film)>;

struct RenderJob {
    IntegratorSettings settings;
    Backend backend = Backend::Gpu;
    std::uint32_t spp = 64;
    double seconds = 0.0;  // > 0: render whole samples until this much time has passed (spp is ignored)
    bool quiet = false;
    std::uint32_t firstSample = 0;        // sample indices firstSample, firstSample + 1, ... are rendered
    const FilmSums* startFilm = nullptr;  // continue these sums (a resumed render) instead of an empty film
    // Called after sample counts growing geometrically by checkpointGrowth (1, 2, 3, 4, 5, 7, 9, ... for
    // 1.25) and after the last sample.
    Checkpoint checkpoint;
    double checkpointGrowth = 1.25;
    // Every this many seconds of rendering, the film is read back to the host and handed to
    // onSafetyCopy (e.g. to write a .film file): a Vulkan error (device lost, out of memory) then ends the
    // render with that film, not with nothing. 0: never. The copies' time is not rendering time.
    double safetyCopySeconds = 0.0;
    std::function<void(std::uint32_t samples, const FilmSums& film)> onSafetyCopy;
};

struct RenderResult {
    FilmSums film;
    RenderStats stats;
    std::vector<gpu::NodeGuide> nodeGuides;  // adaptive guiding: what every node ended with
    bool guideRetired = false;               // adaptive guiding retired: plain bsdf + NEE since
    std::uint32_t guideSettledAt = 0;        // the sample of this job after which it learned no more; 0: never
    struct FieldSummary {
        std::size_t leaves = 0;
        std::size_t bytes = 0;  // what the kernels read: spatial and quadtree nodes
        std::uint32_t passes = 0;
        std::uint32_t roots = 0;
        std::size_t sunPatchRoots = 0;  // roots drawing toward the sun's patch (guide/sun_patch.h)
    };
    std::optional<FieldSummary> guideField;  // --sampler guide, ppg: the learned field at the end
    std::optional<TrialVerdict> fieldTrial;  // --sampler guide: the field trial's verdict, once it has one ...
    std::optional<TrialVerdict> pixelTrial;  // ... and what its pixel trial measured
    struct DeviceScene {
        std::uint64_t bytes = 0;  // the scene's buffers on the device
        bool byAddress = false;   // its large arrays read through device addresses (gpu_scene.h)
        bool inUniforms = false;        // its BVH and triangles read from uniform copies (gpu_scene.h)
        bool tablesInUniforms = false;  // its materials and lights read from uniform copies
        bool inTexels = false;          // its BVHs read through texel buffers
        bool wideBvh = false;           // the kernels traversed the four-wide BVH
        bool fieldInTexels = false;     // they read the guide field's nodes through texel buffers
    };
    std::optional<DeviceScene> deviceScene;  // GPU only
    std::uint32_t samples = 0;  // rendered by this job (startFilm's not included)
    double seconds = 0.0;
    int interruptedBy = 0;      // the signal that stopped it early (interrupt.h), else 0
    // A Vulkan error that stopped it; film and samples are then the last safety copy (or the start film).
    std::string deviceError;
    std::uint32_t safetyCopies = 0;    // film copies to the host (RenderJob::safetyCopySeconds)
    double safetyCopySeconds = 0.0;    // their time (onSafetyCopy's included), not in `seconds`
};

// ctx is only used (and required) by the GPU backend.
RenderResult renderScene(vk::Context* ctx, const SceneTables& tables, const RenderJob& job);

}  // namespace hollow
