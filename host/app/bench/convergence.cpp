#include "app/bench/convergence.h"

#include <cmath>

#include "guide/render_field.h"

namespace hollow {

namespace {

// The render of the sampler as the setup runs it, but for its length.
RenderJob samplerJob(const ConvergenceSetup& setup, const BenchSampler& sampler) {
    RenderJob job;
    job.settings = setup.settings;
    job.settings.sampler = sampler.spec;
    if (sampler.spec.usesSkeleton() && setup.skeleton) {
        job.settings.guide = skeletonGuide(*setup.skeleton);
    }
    job.backend = setup.backend;
    job.quiet = true;
    return job;
}

}  // namespace

void warmUpSampler(const ConvergenceSetup& setup, const BenchSampler& sampler) {
    if (setup.backend != Backend::Gpu) return;  // nothing is compiled at run time
    RenderJob job = samplerJob(setup, sampler);
    job.settings.width = job.settings.height = kWarmUpFilmSide;
    // The trial's end is where a render that tries its field compiles its kernels again, without it.
    const bool tries = renderTrial(job.settings, kGpuFieldVertexCost).has_value();
    job.spp = tries ? FieldTrial::endSample(std::uint64_t(kWarmUpFilmSide) * kWarmUpFilmSide) + 1u : 1u;
    renderScene(setup.ctx, *setup.tables, job);
}

SamplerRun runConvergence(const ConvergenceSetup& setup, const BenchSampler& sampler) {
    SamplerRun run;
    run.sampler = sampler;
    RenderJob job = samplerJob(setup, sampler);
    job.seconds = setup.seconds;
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
