#include "render_job.h"

#include <stdexcept>

#include "cpu_integrator.h"
#include "progress.h"
#include "wavefront.h"

namespace hollow {
namespace {

template <typename Integrator>
RenderResult runSamples(Integrator& integrator, const RenderJob& job) {
    RenderResult result;
    Progress progress(job.seconds > 0.0 ? 0 : job.spp, job.seconds, job.quiet);
    const double pixels = double(job.settings.width) * job.settings.height;
    while (job.seconds > 0.0 ? progress.elapsed() < job.seconds : result.samples < job.spp) {
        integrator.renderSample(result.samples);
        result.samples++;
        progress.update(result.samples, pixels * result.samples / progress.elapsed() * 1e-6);
    }
    progress.finish();
    result.seconds = progress.elapsed();
    result.film = integrator.readFilm();
    result.stats = integrator.stats();
    return result;
}

RenderResult renderGpu(vk::Context& ctx, const SceneTables& tables, const RenderJob& job) {
    GpuScene scene = uploadScene(ctx, tables);
    RenderResult result;
    try {
        WavefrontIntegrator integrator(ctx, scene, job.settings);
        result = runSamples(integrator, job);
    } catch (...) {
        destroyScene(ctx, scene);
        throw;
    }
    destroyScene(ctx, scene);
    return result;
}

}  // namespace

RenderResult renderScene(vk::Context* ctx, const SceneTables& tables, const RenderJob& job) {
    if (job.backend == Backend::Cpu) {
        CpuIntegrator integrator(tables, job.settings);
        return runSamples(integrator, job);
    }
    if (!ctx) {
        throw std::logic_error("the GPU backend needs a Vulkan context");
    }
    return renderGpu(*ctx, tables, job);
}

}  // namespace hollow
