// The benchmark's reference image of a scene: rendered once at high spp with an unbiased sampler (BSDF
// sampling with NEE, on the reference backend), as two independent halves whose difference measures its
// noise floor, and cached in the output folder with its settings, keyed by the scene's content, so reruns
// reuse it and any change to the scene or settings renders it anew.
#pragma once
#include <string>

#include "app/bench/image_metrics.h"
#include "app/render_job.h"

namespace hollow {

struct ReferenceRequest {
    IntegratorSettings settings;  // the benchmark's resolution, camera and depth; NEE on, no guide
    Backend backend = Backend::Cpu;
    std::uint32_t spp = 1024;
    std::string directory;  // where <name>.exr, <name>.half-a.exr, <name>.half-b.exr and <name>.json live
    std::string name;
};

struct Reference {
    Image image;
    Tonemap tonemap;   // of every metric and figure of the scene (tonemapFor(image))
    NoiseFloor floor;  // with that tonemap
    std::uint32_t spp = 0;
    std::uint32_t seeds[2] = {0, 0};  // of the halves
    double seconds = 0.0;  // to render it (when it was rendered)
    bool fromCache = false;
};

// ctx may be null for the CPU backend.
Reference loadOrRenderReference(vk::Context* ctx, const SceneTables& tables, const ReferenceRequest& request);

}  // namespace hollow
