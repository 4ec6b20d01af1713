// One render from scene tables to film on either backend: runs samples until the sample count or the time
// budget is reached, and reports progress.
#pragma once
#include <functional>

#include "film.h"
#include "integrator_settings.h"
#include "scene_tables.h"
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
};

struct RenderResult {
    FilmSums film;
    RenderStats stats;
    std::vector<gpu::NodeGuide> nodeGuides;  // adaptive guiding: what every node ended with
    std::uint32_t samples = 0;  // rendered by this job (startFilm's not included)
    double seconds = 0.0;
    int interruptedBy = 0;      // the signal that stopped it early (interrupt.h), else 0
};

// ctx is only used (and required) by the GPU backend.
RenderResult renderScene(vk::Context* ctx, const SceneTables& tables, const RenderJob& job);

}  // namespace hollow
