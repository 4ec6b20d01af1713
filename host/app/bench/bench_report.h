// What `hollow bench` writes per scene (CSV of the convergence curves, a gnuplot plot, the final images
// side by side) and for the whole run (report.md with the paper's Tables 1 and 2, ours beside theirs).
#pragma once
#include <string>
#include <vector>

#include "app/bench/convergence.h"
#include "app/bench/reference.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

struct SceneBench {
    std::string name;
    std::string path;
    Reference reference;
    SkeletonPrecompute skeleton;  // computed fresh, so Table 2's times are measured, not cached
    std::vector<SamplerRun> runs;
};

struct BenchSetup {
    std::string device;
    std::uint32_t width = 0, height = 0;
    double secondsPerSampler = 0.0;
    std::uint32_t referenceSpp = 0;
    std::string referenceBackend;
    int skeletonGrid = 0;
    std::uint32_t repeats = 1;  // runs of every sampler (bench --repeat)
};

// The paper's thresholds (Table 1).
inline constexpr double kMseThresholds[2] = {100.0, 40.0};

// <dir>/<scene>/convergence.csv: one row per checkpoint of every sampler.
void writeConvergenceCsv(const std::string& path, const SceneBench& scene);
// <dir>/<scene>/convergence.png (MSE vs time, log-log, a line per sampler) through gnuplot; false, with a
// warning, when gnuplot is missing or fails.
bool plotConvergence(const std::string& directory, const SceneBench& scene);
// The reference and each sampler's final image, tonemapped, left to right (the paper's Figure 5).
void writeFigure(const std::string& path, const SceneBench& scene);
// The scene's run of the sampler named `name`, or nullptr.
const SamplerRun* findRun(const SceneBench& scene, const std::string& name);
// The equal-time ratio of baseline's final error over run's in the metric `mse`, both against the truth
// (the reference's noise floor taken off), round by round (each against the baseline's run of the same
// seed): their geometric mean, and with repeats their range "(min-max)". A trailing * where some error
// is below the floor itself (the reference's noise is most of what was measured: raise the reference's
// spp); "— (floor)" where one is within it.
std::string equalTimeRatio(const SceneBench& scene, const SamplerRun* baseline, const SamplerRun& run,
                           double ConvergencePoint::*mse);

void writeReport(const std::string& path, const BenchSetup& setup, const std::vector<SceneBench>& scenes);

}  // namespace hollow
