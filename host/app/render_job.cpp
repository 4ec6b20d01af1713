#include "app/render_job.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "cpu/cpu_integrator.h"
#include "app/fault_injection.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "vk/check.h"
#include "gpu/wavefront.h"

namespace hollow {
namespace {

// The checkpoint schedule: when to call job.checkpoint, and the time spent in it, which is not rendering.
class CheckpointClock {
public:
    explicit CheckpointClock(const RenderJob& job) : job_(job) {}

    template <typename Integrator>
    // rendering: seconds of rendering so far (every pause already taken out).
    void after(Integrator& integrator, std::uint32_t samples, double rendering, bool last) {
        if (!job_.checkpoint || (samples < next_ && !last) || samples == lastCalled_) {
            return;
        }
        auto start = std::chrono::steady_clock::now();
        job_.checkpoint(samples, rendering, integrator.readFilm());
        paused_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        lastCalled_ = samples;
        // Growing by checkpointGrowth, and at every power of two too (the bench's equal-spp ratios).
        next_ = std::max(samples + 1, std::uint32_t(std::ceil(double(samples) * job_.checkpointGrowth)));
        next_ = std::min(next_, std::bit_ceil(samples + 1));
    }
    double paused() const { return paused_; }
    // Samples that may render before the next checkpoint is due, after `samples`.
    std::uint32_t samplesToNext(std::uint32_t samples) const {
        return job_.checkpoint ? next_ - samples : std::numeric_limits<std::uint32_t>::max();
    }

private:
    const RenderJob& job_;
    std::uint32_t next_ = 1;
    std::uint32_t lastCalled_ = 0;
    double paused_ = 0.0;
};

// The film kept on the host every job.safetyCopySeconds, what a render that hits a Vulkan error returns.
class SafetyCopies {
public:
    explicit SafetyCopies(const RenderJob& job) : job_(job) {
        if (job.startFilm) film_ = *job.startFilm;
    }

    template <typename Integrator>
    void after(Integrator& integrator, std::uint32_t samples, double rendering) {
        if (job_.safetyCopySeconds <= 0.0 || rendering - last_ < job_.safetyCopySeconds) {
            return;
        }
        auto start = std::chrono::steady_clock::now();
        film_ = integrator.readFilm();
        samples_ = samples;
        if (job_.onSafetyCopy) job_.onSafetyCopy(samples, *film_);
        paused_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        last_ = rendering;
        copies_++;
    }
    double paused() const { return paused_; }
    std::uint32_t copies() const { return copies_; }

    RenderResult rescue(const std::exception& error, double seconds) const {
        RenderResult r;
        r.deviceError = error.what();
        r.film = film_ ? *film_ : emptyFilm(job_.settings.width, job_.settings.height);
        r.samples = samples_;
        r.seconds = seconds;
        return r;
    }

private:
    const RenderJob& job_;
    std::optional<FilmSums> film_;
    std::uint32_t samples_ = 0;
    double last_ = 0.0;
    double paused_ = 0.0;
    std::uint32_t copies_ = 0;
};

template <typename Integrator>
RenderResult runSamples(Integrator& integrator, const RenderJob& job) {
    RenderResult result;
    Progress progress(job.seconds > 0.0 ? 0 : job.spp, job.seconds, job.quiet);
    CheckpointClock checkpoints(job);
    SafetyCopies safety(job);
    const double pixels = double(job.settings.width) * job.settings.height;
    auto rendering = [&] { return progress.elapsed() - checkpoints.paused() - safety.paused(); };
    auto done = [&] { return job.seconds > 0.0 ? rendering() >= job.seconds : result.samples >= job.spp; };
    // The samples still to render: the count's rest, or as many as the time left holds at the pace so far
    // (one to begin with), so that a pass of several samples does not run far past the budget.
    auto samplesLeft = [&]() -> std::uint32_t {
        if (job.seconds <= 0.0) return job.spp - result.samples;
        if (result.samples == 0) return 1;
        double perSample = rendering() / result.samples;
        return std::uint32_t(std::clamp((job.seconds - rendering()) / perSample, 1.0, 1e6));
    };
    if (job.startFilm) {
        integrator.loadFilm(*job.startFilm);
    }
    try {
        while (!done()) {
            if ((result.interruptedBy = interruptSignal()) != 0) {
                break;
            }
            injectFaultsBeforeSample(result.samples + 1);
            const std::uint32_t most = std::min({samplesLeft(), checkpoints.samplesToNext(result.samples),
                                                 samplesBeforeInjectedFault(result.samples + 1)});
            result.samples += integrator.renderSamples(job.firstSample + result.samples, most, [&](double rendered) {
                double samples = result.samples + rendered;  // the bar moves with every pass
                progress.update(samples, pixels * samples / rendering() * 1e-6);
            });
            checkpoints.after(integrator, result.samples, rendering(), done());
            safety.after(integrator, result.samples, rendering());
        }
    } catch (const vk::VulkanError& e) {
        progress.finish();
        return safety.rescue(e, rendering());
    }
    progress.finish();
    result.seconds = rendering();
    result.safetyCopies = safety.copies();
    result.safetyCopySeconds = safety.paused();
    result.film = integrator.readFilm();
    result.stats = integrator.stats();
    if (const AdaptiveGuide* guide = integrator.adaptiveGuide()) {
        result.nodeGuides = guide->nodeGuides();
        result.guideRetired = guide->retired();
        result.guideSettledAt = guide->settledAt();
    }
    if constexpr (requires { integrator.guideField(); }) {
        if (const GuideField* field = integrator.guideField()) {
            result.guideField = RenderResult::FieldSummary{field->leafCount(), field->bytes(), field->passes(),
                                                           field->rootCount(), field->sunPatchRootCount()};
        }
        if (const FieldTrial* trial = integrator.fieldTrial()) {
            result.fieldTrial = trial->verdict();
            result.pixelTrial = trial->pixelVerdict();
        }
    }
    return result;
}

RenderResult renderGpu(vk::Context& ctx, const SceneTables& tables, const RenderJob& job) {
    const SceneReach reach = job.settings.sceneByAddress    ? SceneReach::ByAddress
                             : job.settings.cpuDeviceReads ? SceneReach::Fitting
                                                            : SceneReach::Bound;
    GpuScene scene = uploadScene(ctx, tables, reach);
    RenderResult result;
    try {
        WavefrontIntegrator integrator(ctx, tables, scene, job.settings);
        result = runSamples(integrator, job);
        result.deviceScene = RenderResult::DeviceScene{scene.bytes,
                                                       scene.byAddress,
                                                       scene.inUniforms,
                                                       scene.tablesInUniforms,
                                                       scene.inTexels,
                                                       integrator.traversesWideBvh(),
                                                       integrator.readsFieldThroughTexels()};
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
