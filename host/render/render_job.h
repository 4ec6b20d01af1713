// One render from scene tables to film: uploads the scene, runs samples until the sample count or the
// time budget is reached, and reports progress.
#pragma once
#include "film_io.h"
#include "scene_tables.h"
#include "wavefront.h"

namespace hollow {

struct RenderJob {
    WavefrontSettings settings;
    std::uint32_t spp = 64;
    double seconds = 0.0;  // > 0: render whole samples until this much time has passed (spp is ignored)
    bool quiet = false;
};

struct RenderResult {
    FilmSums film;
    WavefrontStats stats;
    std::uint32_t samples = 0;
    double seconds = 0.0;
};

RenderResult renderScene(vk::Context& ctx, const SceneTables& tables, const RenderJob& job);

// Per-pixel mean radiance (sum / sample count).
Image filmMean(const FilmSums& film);

}  // namespace hollow
