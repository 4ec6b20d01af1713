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

// Whether a backend's off leaves explore (HOLLOW_FLAG_FIELD_EXPLORE): on the CPU backend the field's
// walks and records are a third of a guided render (the Cornell box at 64x64, guide+nee: 0.70 Mpaths/s
// with every leaf on, 1.03 with every leaf off), so an off leaf's vertices skip them, but for a share
// that explore so that the leaf can learn to turn on again (corridor-1, CPU: 2.18x of pt+nee without,
// 2.68x with; without it, door-ajar drew a firefly in one of two rounds: 2.21x (1.28-3.82) against
// 4.07x). In lavapipe's wavefront the walks hide behind the kernels' fixed costs, so there an off
// leaf's vertices all walk and give records, and exploring would only add variance (door-ajar: 0.96x
// without, 0.54x with).
inline constexpr bool kCpuOffLeavesExplore = true;
inline constexpr bool kGpuOffLeavesExplore = false;

// The frame f as a backend renders the field (none: null): where it has a root grid, vertices read it
// (HOLLOW_FLAG_FIELD_ROOT_GRID); where the backend's off leaves explore, HOLLOW_FLAG_FIELD_EXPLORE.
gpu::FrameUniforms withField(gpu::FrameUniforms f, const GuideField* field, bool offLeavesExplore);

// The render's field, or none where its sampler learns none. Its leaves charge a guided vertex no more
// than an unguided one (GuideField's choice of c, guide_field.h) on either backend: on the CPU backend a
// charge of 1.25 (until stop 44) kept most of sky-room's leaves off although guiding cut their second
// moment by 10-20 % (64x64, 256 spp, the trial off: relative MSE 0.0051 against 0.0040 with leaves
// charged 1), and the CPU bench (64x64, 4 s, 2 rounds, guide+nee against pt+nee) went corridor-1
// 8.35x -> 9.96x, corridor-2 8.95x -> 10.44x, door-ajar 3.65x -> 3.95x, sky-room 1.85x -> 1.90x, the
// Cornell box, hotel-room and dream-apartment within 0.01, but Sponza and sponza-sky 0.95x -> 0.92x:
// their fields retire at the trial, and more leaves on made the samples before it dearer. The field
// trial still weighs what a guided sample costs.
std::optional<GuideField> renderField(const IntegratorSettings& settings, const SceneTables& tables);

// The render's trial of its field (--sampler guide on the skeleton), or none; fieldVertexCost: the backend's
// (field_trial.h).
std::optional<FieldTrial> renderTrial(const IntegratorSettings& settings, double fieldVertexCost);

// What a render's field and its trial (may be null) learned, as a film's bytes; and back into them from a
// film's bytes (throws std::runtime_error, as restoreLearned does, where they are not theirs).
std::string fieldLearnedState(const GuideField& field, const FieldTrial* trial);
void restoreFieldLearned(GuideField& field, FieldTrial* trial, const std::string& learned);

// Before sample sampleIndex of a render with a field trial: the trial reads the film where it needs it
// (readFilm(): the film of the samples before it) and, where it ends, gives the render the film to go on
// from (loadFilm); then the stage the sample renders at (FieldTrial::stage).
template <typename ReadFilm, typename LoadFilm>
GuideStage trialStage(FieldTrial& trial, std::uint32_t sampleIndex, ReadFilm readFilm, LoadFilm loadFilm) {
    if (trial.readsFilm(sampleIndex)) {
        if (std::optional<FilmSums> goOnFrom = trial.beforeSample(sampleIndex, readFilm())) loadFilm(*goOnFrom);
    }
    return trial.stage(sampleIndex);
}

// Whether sample sampleIndex ends a field pass (shared/field_record_share.h's fieldPassOf).
bool endsFieldPass(std::uint32_t sampleIndex);

// What each record of sample sampleIndex counts as when the field learns it (GuideField::add): 1 / the
// share of its field pass's camera paths that give records (shared/field_record_share.h's
// fieldRecordShare, and the field trial's: trial may be null).
double fieldRecordWeight(const IntegratorSettings& settings, const FieldTrial* trial, std::uint32_t sampleIndex);

}  // namespace hollow
