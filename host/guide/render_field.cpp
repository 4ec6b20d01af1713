#include "guide/render_field.h"

#include "film/film.h"
#include "guide/field_roots.h"
#include "guide/sun_patch.h"
#include "scene/byte_archive.h"
#include "shared/field_record_share.h"

namespace hollow {

std::optional<GuideField> renderField(const IntegratorSettings& settings, const SceneTables& tables) {
    if (!settings.sampler.learnsField()) {
        return std::nullopt;
    }
    GuideFieldOptions options;
    options.directional = settings.sampler.samplesField();
    if (!settings.guided()) {
        return GuideField(sceneFieldRoot(tables), options);
    }
    FieldRoots roots = skeletonFieldRoots(*settings.guide.skeleton, settings.sampler.nee);
    // Where the skeleton's light is the outside, its cones lead through the openings to the sky, which
    // next-event estimation samples itself: with NEE they only duplicate it (sky-room: 0.52x of pt+nee
    // at 1 spp with them, ppg's uniform prior 0.90x; hotel-room 0.43x and 1.00x), so those cells start
    // uniform and learn where the bounced light is. The skeleton still shapes the cells.
    if (settings.guide.skeleton->light.outside && settings.sampler.nee) {
        for (FieldRoot& root : roots.roots) root.prior = FieldPrior{};
    }
    // With next-event estimation a window portal only duplicates the light samples through the window;
    // the patch the sun lights through it is where the room's bounced light comes from (sun_patch.h).
    if (settings.sampler.nee) giveRootsSceneSunPatches(roots.roots, settings.guide.skeleton->windows, tables);
    return GuideField(std::move(roots), options);
}

gpu::FrameUniforms withField(gpu::FrameUniforms f, const GuideField* field, bool offLeavesExplore) {
    if ((f.flags & HOLLOW_FLAG_GUIDE_FIELD) != 0u && offLeavesExplore) {
        f.flags |= HOLLOW_FLAG_FIELD_EXPLORE;
    }
    if (field && !field->rootGridWords().empty()) {
        f.flags |= HOLLOW_FLAG_FIELD_ROOT_GRID;
    }
    return f;
}

std::optional<FieldTrial> renderTrial(const IntegratorSettings& settings, double fieldVertexCost) {
    if (!settings.guided() || settings.sampler.sampler != Sampler::Guide) {
        return std::nullopt;
    }
    return FieldTrial(fieldVertexCost, std::uint64_t(settings.width) * settings.height, settings.seed);
}

std::string fieldLearnedState(const GuideField& field, const FieldTrial* trial) {
    if (!trial) return field.learnedState();
    ArchiveWriter w;
    w.field(field.learnedState());
    w.field(trial->state());
    return w.data();
}

namespace {

// The film's bytes as restoreLearned takes them: the field's, then the trial's.
struct FieldAndTrial {
    GuideField& field;
    FieldTrial& trial;
    void restore(const std::string& learned) {
        ArchiveReader r(learned);
        std::string fieldState, trialState;
        r.field(fieldState);
        r.field(trialState);
        if (!r.atEnd()) throw std::runtime_error("bytes after the field trial's state");
        FieldTrial restoredTrial = trial;
        restoredTrial.restore(trialState);
        field.restore(fieldState);
        trial = std::move(restoredTrial);
    }
};

}  // namespace

void restoreFieldLearned(GuideField& field, FieldTrial* trial, const std::string& learned) {
    if (!trial) {
        restoreLearned(field, learned);
        return;
    }
    FieldAndTrial both{field, *trial};
    restoreLearned(both, learned);
}

bool endsFieldPass(std::uint32_t sampleIndex) { return gpu::fieldPassOf(sampleIndex + 1u) != gpu::fieldPassOf(sampleIndex); }

double fieldRecordWeight(const IntegratorSettings& settings, const FieldTrial* trial, std::uint32_t sampleIndex) {
    const double trialWeight = trial ? trial->recordWeight(sampleIndex) : 1.0;
    return trialWeight / double(gpu::fieldRecordShare(settings.width * settings.height, sampleIndex));
}

}  // namespace hollow
