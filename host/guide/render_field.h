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

// The render's field, or none where its sampler learns none.
std::optional<GuideField> renderField(const IntegratorSettings& settings, const SceneTables& tables);

// Whether sample sampleIndex ends a field pass: pass k holds samples 2^k - 1 .. 2^(k+1) - 2.
bool endsFieldPass(std::uint32_t sampleIndex);

}  // namespace hollow
