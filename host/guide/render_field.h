// The guide field of one render (--sampler guide, ppg, or guided roulette), the same on both backends:
// on the skeleton's node regions where the sampler guides by the skeleton, else one root over the scene;
// it learns each sample's records in path order, and becomes the next pass's distribution at the end of
// every pass of doubling length.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "film/integrator_settings.h"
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

// The render's field, or none where its sampler learns none; guidedVertexCost: the backend's.
std::optional<GuideField> renderField(const IntegratorSettings& settings, const SceneTables& tables,
                                      float guidedVertexCost);

// Whether sample sampleIndex ends a field pass: pass k holds samples 2^k - 1 .. 2^(k+1) - 2.
bool endsFieldPass(std::uint32_t sampleIndex);

}  // namespace hollow
