#include "render_job.h"

#include "progress.h"

namespace hollow {

RenderResult renderScene(vk::Context& ctx, const SceneTables& tables, const RenderJob& job) {
    GpuScene scene = uploadScene(ctx, tables);
    RenderResult result;
    try {
        WavefrontIntegrator integrator(ctx, scene, job.settings);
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
    } catch (...) {
        destroyScene(ctx, scene);
        throw;
    }
    destroyScene(ctx, scene);
    return result;
}

Image filmMean(const FilmSums& film) {
    Image image;
    image.width = film.width;
    image.height = film.height;
    image.pixels.resize(film.sum.size());
    for (std::size_t i = 0; i < film.sum.size(); ++i) {
        float n = film.sum[i].w;
        image.pixels[i] = n > 0.0f ? glm::vec3(film.sum[i]) / n : glm::vec3(0.0f);
    }
    return image;
}

}  // namespace hollow
