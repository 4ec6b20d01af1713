// The guide field of one render (--sampler guide, ppg, or guided roulette), the same on both backends:
// on the skeleton's node regions where the sampler guides by the skeleton, else one root over the scene;
// it learns each sample's records in path order, and becomes the next pass's distribution at the end of
// every pass of doubling length.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "film/integrator_settings.h"
#include "guide/field_trial.h"
#include "guide/guide_field.h"
#include "scene/scene_tables.h"

namespace hollow {

// What a guided vertex costs relative to one whose field leaf is off, per backend
// (GuideFieldOptions::guidedVertexCost). Measured on the Cornell box at 64x64, guide+nee: on the CPU
// backend the field's walks and records are a third of the render (0.70 Mpaths/s with every leaf on,
// 1.03 with every leaf off); in lavapipe's wavefront they hide behind the kernels' fixed costs
// (guide+nee's samples per second hardly change when leaves turn off), so there a leaf turns off only
// where guiding does not cut the second moment at all.
inline constexpr float kCpuGuidedVertexCost = 1.25f;
inline constexpr float kGpuGuidedVertexCost = 1.0f;

// The frame f as a backend of that cost renders the field (none: null): where it has a root grid, vertices
// read it (HOLLOW_FLAG_FIELD_ROOT_GRID); where the cost can turn off leaves that
// guiding helps a little, off leaves explore (HOLLOW_FLAG_FIELD_EXPLORE), so that they can learn to turn
// on again (corridor-1, CPU: 2.18x of pt+nee without, 2.68x with); at cost 1 a leaf is off only where
// guiding measurably hurts, and exploring there only adds variance (door-ajar, lavapipe: 0.96x without,
// 0.54x with).
gpu::FrameUniforms withField(gpu::FrameUniforms f, const GuideField* field, float guidedVertexCost);

// The render's field, or none where its sampler learns none; guidedVertexCost: the backend's.
std::optional<GuideField> renderField(const IntegratorSettings& settings, const SceneTables& tables,
                                      float guidedVertexCost);

// The render's trial of its field (--sampler guide on the skeleton), or none; fieldVertexCost: the backend's
// (field_trial.h).
std::optional<FieldTrial> renderTrial(const IntegratorSettings& settings, double fieldVertexCost);

// What a render's field and its trial (may be null) learned, as a film's bytes; and back into them from a
// film's bytes (throws std::runtime_error, as restoreLearned does, where they are not theirs).
std::string fieldLearnedState(const GuideField& field, const FieldTrial* trial);
void restoreFieldLearned(GuideField& field, FieldTrial* trial, const std::string& learned);

// Before sample sampleIndex of a render with a field trial: the trial reads the film where it needs it
// (readFilm(): the film of the samples before it) and, where it ends, gives the render the film to go on
// from (loadFilm); then the stage the sample renders at (unguided where the trial says so, else fixed).
template <typename ReadFilm, typename LoadFilm>
GuideStage trialStage(FieldTrial& trial, std::uint32_t sampleIndex, ReadFilm readFilm, LoadFilm loadFilm) {
    if (trial.readsFilm(sampleIndex)) {
        if (std::optional<FilmSums> goOnFrom = trial.beforeSample(sampleIndex, readFilm())) loadFilm(*goOnFrom);
    }
    return trial.guided(sampleIndex) ? GuideStage::Fixed : GuideStage::Unguided;
}

// Whether sample sampleIndex ends a field pass: pass k holds samples 2^k - 1 .. 2^(k+1) - 2.
bool endsFieldPass(std::uint32_t sampleIndex);

}  // namespace hollow
