#include "guide/render_field.h"

#include "guide/field_roots.h"

namespace hollow {

std::optional<GuideField> renderField(const IntegratorSettings& settings, const SceneTables& tables) {
    if (!settings.sampler.learnsField()) {
        return std::nullopt;
    }
    GuideFieldOptions options;
    options.directional = settings.sampler.samplesField();
    return GuideField(settings.guided() ? skeletonFieldRoots(*settings.guide.skeleton) : sceneFieldRoot(tables),
                      options);
}

bool endsFieldPass(std::uint32_t sampleIndex) { return ((sampleIndex + 2u) & (sampleIndex + 1u)) == 0u; }

}  // namespace hollow
