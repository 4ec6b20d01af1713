// One render from scene tables to film on either backend: runs samples until the sample count or the time
// budget is reached, and reports progress.
#pragma once
#include "film.h"
#include "integrator_settings.h"
#include "scene_tables.h"
#include "vk/context.h"

namespace hollow {

enum class Backend { Gpu, Cpu };

struct RenderJob {
    IntegratorSettings settings;
    Backend backend = Backend::Gpu;
    std::uint32_t spp = 64;
    double seconds = 0.0;  // > 0: render whole samples until this much time has passed (spp is ignored)
    bool quiet = false;
};

struct RenderResult {
    FilmSums film;
    RenderStats stats;
    std::uint32_t samples = 0;
    double seconds = 0.0;
};

// ctx is only used (and required) by the GPU backend.
RenderResult renderScene(vk::Context* ctx, const SceneTables& tables, const RenderJob& job);

}  // namespace hollow
