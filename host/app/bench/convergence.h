// One sampler's convergence toward the reference: MSE after a geometric sequence of sample counts,
// against rendering time (checkpoint time excluded) and against spp.
#pragma once
#include <string>
#include <vector>

#include "app/bench/image_metrics.h"
#include "app/render_job.h"

namespace hollow {

// A sampler of a benchmark run, under the name of its column in the tables.
struct BenchSampler {
    std::string name;  // e.g. "pt", "pt+nee", "skeleton", "mis+nee"
    SamplerSpec spec;
};

struct ConvergencePoint {
    std::uint32_t samples = 0;
    double seconds = 0.0;
    double mse8Bit = 0.0;
    double relativeMse = 0.0;
};

struct SamplerRun {
    BenchSampler sampler;
    std::vector<ConvergencePoint> curve;
    // bench --repeat: the final points of the same sampler's further runs (seeds 1, 2, ...), in order.
    std::vector<ConvergencePoint> repeats;
    Image final;
    RenderStats stats;
};

struct ConvergenceSetup {
    const SceneTables* tables = nullptr;
    vk::Context* ctx = nullptr;
    Backend backend = Backend::Gpu;
    IntegratorSettings settings;         // resolution, camera, depth, seed
    const SkeletonPrecompute* skeleton = nullptr;
    double seconds = 10.0;               // per sampler: equal time
    const Image* reference = nullptr;
    Tonemap tonemap;
};

SamplerRun runConvergence(const ConvergenceSetup& setup, const BenchSampler& sampler);

// An untimed render of the sampler on a film of kWarmUpFilmSide^2 pixels (one sample, or for guide past
// the field's trial), so that every kernel specialization its timed runs dispatch is compiled before
// their clocks start: lavapipe compiles a pipeline at its first dispatch, and with Mesa's shader cache
// cold (a fresh machine, a new build) that took seconds of the first round's time (the Cornell box at
// 64x64 in 8 s: guide+nee drew 692 samples in the first round against 1027 in the second, 0.63x of
// pt+nee against 0.93x). The GPU backend's alone: the CPU backend compiles nothing at run time.
inline constexpr std::uint32_t kWarmUpFilmSide = 8;
void warmUpSampler(const ConvergenceSetup& setup, const BenchSampler& sampler);

// Rendering seconds when the curve first reaches `mse` (8-bit), interpolated log-log between checkpoints;
// negative when it never does within the run.
double secondsToReach(const std::vector<ConvergencePoint>& curve, double mse);

}  // namespace hollow
