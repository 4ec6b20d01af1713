#include "guide/render_field.h"

#include <stdexcept>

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

void restoreField(GuideField& field, const std::string& learned) {
    if (learned.empty()) {
        return;
    }
    try {
        field.restore(learned);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string("the film's guide field cannot be continued: ") + e.what());
    }
}

}  // namespace hollow
