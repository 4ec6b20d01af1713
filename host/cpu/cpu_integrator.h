// The reference backend: the same estimator as the wavefront kernels (shared/path_vertex.h), one path at a
// time per pixel on TBB threads, with Embree for closest-hit and occlusion rays.
#pragma once
#include <functional>
#include <memory>
#include <optional>

#include "film/adaptive_guide.h"

#include "scene/embree_scene.h"
#include "film/film.h"
#include "film/integrator_settings.h"
#include "scene/scene_tables.h"
#include "cpu/scene_binding.h"
#include "guide/field_trial.h"
#include "guide/guide_field.h"

namespace hollow {

// What the skeleton guide decided at the first vertex of one pixel's path (what `--aov` shows).
struct PrimaryGuide {
    std::uint32_t node = HOLLOW_INVALID_INDEX;  // nearest skeleton node, or none (also on a miss)
    glm::vec3 axis = glm::vec3(0.0f);                 // lobe axis toward the importance point; 0 if none
    float probability = 0.0f;                         // c after the visibility test
    float exponent = 0.0f;                            // s
    glm::vec3 position = glm::vec3(0.0f);             // the hit, and its geometric normal facing the ray
    glm::vec3 normal = glm::vec3(0.0f);
};

class CpuIntegrator {
public:
    CpuIntegrator(const SceneTables& tables, const IntegratorSettings& settings);
    CpuIntegrator(const CpuIntegrator&) = delete;
    CpuIntegrator& operator=(const CpuIntegrator&) = delete;

    // onPass(1.0) when the sample is done (one pass: a CPU sample is short).
    void renderSample(std::uint32_t sampleIndex, const std::function<void(double)>& onPass = {});
    // One sample at a time (WavefrontIntegrator's, whose passes may hold several): renders sample first.
    std::uint32_t renderSamples(std::uint32_t first, std::uint32_t, const std::function<void(double)>& onPass = {}) {
        renderSample(first, onPass);
        return 1;
    }
    // The film, with what the guide field learned (FilmSums::learned).
    FilmSums readFilm() const;
    // Continues a film: with its learned state, the field goes on as it was (else it learns again).
    void loadFilm(const FilmSums& film);
    const RenderStats& stats() const { return stats_; }
    // Adaptive guiding's learner (what every node's c and s are now, whether it retired); null without it.
    const AdaptiveGuide* adaptiveGuide() const { return adaptive_ ? &*adaptive_ : nullptr; }
    // The learned guide field (--sampler guide, ppg) as the next sample will read it; null without one.
    const GuideField* guideField() const { return field_ ? &*field_ : nullptr; }
    // The field's trial (guide/field_trial.h); null without one.
    const FieldTrial* fieldTrial() const { return trial_ ? &*trial_ : nullptr; }
    // The first vertex of sample sampleIndex's camera ray in every pixel, as tracePath sees it.
    std::vector<PrimaryGuide> primaryGuides(std::uint32_t sampleIndex) const;

private:
    struct PathCounts;
    struct PathState;
    glm::vec3 tracePath(std::uint32_t pixel, std::uint32_t sampleIndex, PathCounts& counts, gpu::GuideRecord* record,
                        std::vector<gpu::GuideFieldRecord>* fieldRecords) const;
    template <typename Call>
    auto timed(PathCounts& counts, Call call) const;
    void traceRay(PathState& path, gpu::PathHit hit, glm::vec3 origin, std::uint32_t spare) const;
    void scatter(PathState& path, const gpu::PathHit& hit, const gpu::Surface& surf, const gpu::GuideWorkItem& guide,
                 float survival, glm::vec3 emitted, std::uint32_t spare) const;
    void renderPixels(std::uint32_t first, std::uint32_t end, std::uint32_t sampleIndex, PathCounts& counts,
                      std::vector<gpu::GuideFieldRecord>* fieldRecords);
    void learnFromSample(std::uint32_t sampleIndex);
    gpu::FrameUniforms frameUniforms(GuideStage stage) const;
    gpu::GuideWorkItem guideAt(const gpu::FrameUniforms& frame, const gpu::Surface& surf, std::uint32_t depth,
                               std::uint32_t* node = nullptr) const;
    gpu::PathHit cameraHit(std::uint32_t pixel, std::uint32_t sampleIndex) const;

    const SceneTables& tables_;
    IntegratorSettings settings_;
    std::unique_ptr<EmbreeScene> embree_;
    std::optional<AdaptiveGuide> adaptive_;
    std::optional<GuideField> field_;
    std::optional<FieldTrial> trial_;
    GuideStage fieldStage_ = GuideStage::Fixed;  // what frame_ renders a field render's samples at
    gpu::FrameUniforms frame_;  // after field_: it says whether the field has a root grid
    std::vector<gpu::Window> windows_;  // frame_.lights.windowCount of them
    BoundScene scene_;  // what this render's tasks bind (scene_binding.h)
    FilmSums film_;
    RenderStats stats_;
    std::vector<gpu::GuideRecord> records_;  // per pixel, this sample's first bounces
    std::vector<std::vector<gpu::GuideFieldRecord>> fieldRecords_;  // per block of pixels, this sample's
    std::vector<gpu::GuideFieldRecord> sampleFieldRecords_;         // ... all of them, in block order
};

}  // namespace hollow
