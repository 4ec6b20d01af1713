// The wavefront path tracer: camera rays, then per depth extend -> shade -> shadow through queues in
// storage buffers, then the film update (pbrt-v4's wavefront integrator is the model).
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "film/adaptive_guide.h"
#include "guide/field_trial.h"
#include "film/film.h"
#include "film/integrator_settings.h"
#include "gpu/gpu_scene.h"
#include "gpu/kernels.h"
#include "guide/guide_field.h"
#include "scene/scene.h"
#include "vk/pipelines.h"
#include "vk/timestamps.h"

namespace hollow {

class WavefrontIntegrator {
public:
    // tables: what `scene` was uploaded from (the guide field's roots).
    WavefrontIntegrator(vk::Context& ctx, const SceneTables& tables, const GpuScene& scene,
                        const IntegratorSettings& settings);
    ~WavefrontIntegrator();
    WavefrontIntegrator(const WavefrontIntegrator&) = delete;
    WavefrontIntegrator& operator=(const WavefrontIntegrator&) = delete;

    // Traces one path through every pixel for each of samples first .. first + n - 1, n from 1 to
    // `most` (samplesInPass), in passes of at most maxPathsPerPass paths sized to take about a quarter
    // second each: several samples in one pass where the film is small, else one sample in one or more
    // passes. onPass(samples done so far, a fraction within a sample) after each; returns n. The image
    // does not depend on the pass sizes.
    std::uint32_t renderSamples(std::uint32_t first, std::uint32_t most, const std::function<void(double)>& onPass = {});
    // The film, with what the guide field learned (FilmSums::learned).
    FilmSums readFilm();
    // Continues from these sums (a resumed render; in float on the device), and the field from what it
    // had learned.
    void loadFilm(const FilmSums& film);
    const RenderStats& stats() const { return stats_; }
    // Adaptive guiding's learner (what every node's c and s are now, whether it retired); null without it.
    const AdaptiveGuide* adaptiveGuide() const { return adaptive_ ? &*adaptive_ : nullptr; }
    // The learned guide field (--sampler guide, ppg) as the next sample will read it; null without one.
    const GuideField* guideField() const { return field_ ? &*field_ : nullptr; }
    // The field's trial (guide/field_trial.h); null without one.
    const FieldTrial* fieldTrial() const { return trial_ ? &*trial_ : nullptr; }
    // The kernels traverse the four-wide BVH (settings' BvhWidth, Auto resolved for the scene).
    bool traversesWideBvh() const;
    // The kernels read the guide field's nodes through texel buffers.
    bool readsFieldThroughTexels() const;

private:
    void release();
    void createBuffers();
    void createSkeletonBuffers();
    void createAdaptiveGuideBuffers();
    void createFieldBuffers();
    VkDeviceSize copySlotCapacity() const;
    void uploadNodeGuides();
    void uploadAdaptiveFrame();
    gpu::FrameUniforms frameUniforms(GuideStage stage) const;
    void uploadFilm(const FilmSums& film);  // its sums and squares, as the device holds them
    FilmSums downloadFilm();                // ... and back, without what the render learned (readFilm)
    void uploadFrame(const gpu::FrameUniforms& f);
    void uploadField();
    void learnFieldFromPass(std::uint32_t firstSample, std::uint32_t pathCount);
    void destroyBuffers();
    bool fieldLearns() const;
    bool samplesUseField() const;
    std::uint32_t samplesInPass(std::uint32_t first, std::uint32_t most) const;
    std::uint32_t pathCapacity() const;
    std::uint32_t nextPassPaths() const { return std::min(passPaths_, pathCapacity()); }
    gpu::QueueCounters tracePass(std::uint32_t sampleIndex, std::uint32_t samples, std::uint32_t pixelOffset,
                                 std::uint32_t pixelCount);
    void submit(const std::function<void(VkCommandBuffer)>& record);
    void recordDepth(VkCommandBuffer cmd, gpu::PushConstants push);
    void dispatch(VkCommandBuffer cmd, Kernel kernel, const gpu::PushConstants& push, std::uint32_t threads);
    void prepareStages(VkCommandBuffer cmd, const gpu::PushConstants& push, int stage);
    void dispatchPrepared(VkCommandBuffer cmd, Kernel kernel, const gpu::PushConstants& push, int stage);
    void dispatchIndirect(VkCommandBuffer cmd, Kernel kernel, const gpu::PushConstants& push, int stage);
    void learnFromPass(std::uint32_t pathCount);
    bool hasLightsAtInfinity() const;
    std::vector<std::uint32_t> specialization() const;
    void respecialize();
    void bindAll();

    vk::Context& ctx_;
    const GpuScene& scene_;
    IntegratorSettings settings_;
    std::uint32_t passCapacity_;
    std::uint32_t passPaths_;  // paths in the next pass, adapted to the device's speed
    bool learningFrame_;       // the uploaded frame may still ask for records (until learning ends)
    vk::PipelineSet pipelines_;
    bool pipelinesHoldField_ = true;  // compiled with the field (HOLLOW_SPEC_GUIDE_FIELD), where it has one
    vk::Buffer frame_, counters_, countersReadback_, rayQueue_[2], hitQueue_, shadowQueue_, throughput_, radiance_, pathCopies_;
    vk::Buffer filmSum_, filmSquares_;
    vk::Buffer importancePoints_, nearestNodeGrid_, guidesOrSplitCopies_, nodeGuideBuffer_, guideRecords_;
    vk::Buffer guideSpatialNodes_, guideQuadNodes_, guideRootGrid_, fieldVertices_, pathFieldStates_;
    std::optional<AdaptiveGuide> adaptive_;
    std::optional<GuideField> field_;
    std::vector<gpu::GuideFieldRecord> passRecords_;  // the last pass's, kept for its capacity
    std::optional<FieldTrial> trial_;
    GuideStage fieldStage_ = GuideStage::Fixed;  // what the frame renders a field render's samples at
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    vk::KernelTimer timer_;
    RenderStats stats_;
};

}  // namespace hollow
