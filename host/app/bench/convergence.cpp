#include "app/bench/convergence.h"

#include <cmath>

namespace hollow {

SamplerRun runConvergence(const ConvergenceSetup& setup, const BenchSampler& sampler) {
    SamplerRun run;
    run.sampler = sampler;
    RenderJob job;
    job.settings = setup.settings;
    job.settings.sampler = sampler.spec;
    if (sampler.spec.usesSkeleton() && setup.skeleton) {
        job.settings.guide = skeletonGuide(*setup.skeleton);
    }
    job.backend = setup.backend;
    job.seconds = setup.seconds;
    job.quiet = true;
    job.checkpoint = [&](std::uint32_t samples, double seconds, const FilmSums& film) {
        Image mean = filmMean(film);
        run.curve.push_back({samples, seconds, mse8Bit(mean, *setup.reference, setup.tonemap),
                             relativeMse(mean, *setup.reference, setup.tonemap)});
        run.final = std::move(mean);
    };
    RenderResult result = renderScene(setup.ctx, *setup.tables, job);
    run.stats = result.stats;
    return run;
}

double secondsToReach(const std::vector<ConvergencePoint>& curve, double mse) {
    for (std::size_t i = 0; i < curve.size(); ++i) {
        if (curve[i].mse8Bit > mse) {
            continue;
        }
        if (i == 0 || curve[i].mse8Bit <= 0.0) {
            return curve[i].seconds;
        }
        const ConvergencePoint& a = curve[i - 1];
        const ConvergencePoint& b = curve[i];
        double t = std::log(a.mse8Bit / mse) / std::log(a.mse8Bit / b.mse8Bit);
        return std::exp(std::log(a.seconds) + t * (std::log(b.seconds) - std::log(a.seconds)));
    }
    return -1.0;
}

}  // namespace hollow
