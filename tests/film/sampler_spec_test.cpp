// One sampler spec from the command line and the descriptor: the command line wins, then the
// descriptor's render block, then the defaults; meaningless combinations are refused naming the flag.
#include <gtest/gtest.h>

#include "film/integrator_settings.h"
#include "film/sampler_spec.h"

namespace hollow {
namespace {

TEST(SamplerSpec, CommandLineOverDescriptorOverDefaults) {
    RenderSettings descriptor;
    SamplerSpec defaults = resolveSamplerSpec({}, descriptor);
    EXPECT_EQ(defaults.sampler, Sampler::Mis);
    EXPECT_TRUE(defaults.nee);
    EXPECT_TRUE(defaults.adaptive) << "mis learns c and s per node unless given a c";
    EXPECT_FLOAT_EQ(defaults.exponent, 8.0f);
    descriptor.nee = false;
    descriptor.skeletonProbability = 0.25f;
    descriptor.skeletonExponent = 2.0f;
    SamplerSpec fromDescriptor = resolveSamplerSpec({}, descriptor);
    EXPECT_FALSE(fromDescriptor.adaptive) << "the descriptor's c fixes it";
    EXPECT_FALSE(fromDescriptor.nee);
    EXPECT_FLOAT_EQ(fromDescriptor.lobeProbability(), 0.25f);
    EXPECT_FLOAT_EQ(fromDescriptor.exponent, 2.0f);
    SamplerSpec fromFlags = resolveSamplerSpec({"mis", "0.75", 32.0f, "on"}, descriptor);
    EXPECT_FALSE(fromFlags.adaptive);
    EXPECT_TRUE(fromFlags.nee);
    EXPECT_FLOAT_EQ(fromFlags.lobeProbability(), 0.75f);
    EXPECT_FLOAT_EQ(fromFlags.exponent, 32.0f);
}

TEST(SamplerSpec, EachSamplerSetsTheLobeProbabilityTheKernelsUse) {
    RenderSettings descriptor;
    EXPECT_FLOAT_EQ(resolveSamplerSpec({"bsdf"}, descriptor).lobeProbability(), 0.0f);
    EXPECT_FLOAT_EQ(resolveSamplerSpec({"skeleton"}, descriptor).lobeProbability(), 1.0f);
    EXPECT_FLOAT_EQ(resolveSamplerSpec({"guide"}, descriptor).lobeProbability(), 0.0f) << "no lobe: a field";
    SamplerSpec adaptive = resolveSamplerSpec({"mis", "auto"}, descriptor);
    EXPECT_TRUE(adaptive.adaptive);
    EXPECT_TRUE(adaptive.guided()) << "c = 0 everywhere at first, but per node it is learned";
    EXPECT_FALSE(resolveSamplerSpec({"bsdf"}, descriptor).guided());
    EXPECT_FALSE(resolveSamplerSpec({"mis", "0"}, descriptor).guided()) << "c = 0 needs no lookups";
    for (const SamplerInfo& s : samplers()) {
        EXPECT_EQ(samplerNamed(s.name), s.sampler);
        EXPECT_STREQ(samplerInfo(s.sampler).name, s.name);
    }
}

TEST(SamplerSpec, RefusesWhatMeansNothing) {
    RenderSettings descriptor;
    EXPECT_THROW(resolveSamplerSpec({"skeleton", "auto"}, descriptor), std::invalid_argument);
    EXPECT_THROW(resolveSamplerSpec({"skeleton", "0.5"}, descriptor), std::invalid_argument) << "c is mis's";
    EXPECT_THROW(resolveSamplerSpec({"guide", "0.5"}, descriptor), std::invalid_argument);
    EXPECT_THROW(resolveSamplerSpec({"guide", "", 4.0f}, descriptor), std::invalid_argument) << "no lobe, no s";
    EXPECT_FLOAT_EQ(resolveSamplerSpec({"skeleton", "", 4.0f}, descriptor).exponent, 4.0f);
    EXPECT_THROW(resolveSamplerSpec({"mis", "1.5"}, descriptor), std::invalid_argument);
    EXPECT_THROW(resolveSamplerSpec({"cosine"}, descriptor), std::invalid_argument);
    EXPECT_THROW(resolveSamplerSpec({"mis", "", -1.0f, "", "guided"}, descriptor), std::invalid_argument)
        << "guided roulette reads a guide field, which the lobe's samplers do not learn";
    EXPECT_EQ(checkSkeletonProbability("0.3"), "");
    EXPECT_NE(checkSkeletonProbability("-0.1"), "");
}

// The frame flags come from the spec alone: no guide flags without a skeleton or a guided sampler.
TEST(SamplerSpec, FrameFlagsFollowTheSpec) {
    IntegratorSettings settings;
    settings.sampler = resolveSamplerSpec({"mis", "0.5", -1.0f, "off"}, RenderSettings{});
    EXPECT_EQ(makeFrameUniforms(settings, finiteLights(1)).flags, 0u) << "no skeleton: no guide";
    settings.sampler.nee = true;
    EXPECT_EQ(makeFrameUniforms(settings, finiteLights(1)).flags, HOLLOW_FLAG_NEE);
}

// The skeleton's windows serve the sky's light samples only where they cover at least half of the sky seen
// from inside (integrator_settings.h); else the frame has none and the map alone is sampled.
TEST(SamplerSpec, WindowsOnlyWhereTheyCoverEnoughOfTheSky) {
    SkeletonPrecompute skeleton;
    skeleton.windows = {SkeletonPortal{glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)}};
    IntegratorSettings settings;
    settings.sampler = resolveSamplerSpec({"guide"}, RenderSettings{});
    settings.guide.skeleton = &skeleton;
    gpu::SceneLights lights = finiteLights(1);
    lights.environment = 0;
    for (float coverage : {0.02f, 0.49f, 0.5f, 0.84f, 1.0f}) {
        skeleton.windowCoverage = coverage;
        const bool sampled = coverage >= kMinWindowCoverage;
        EXPECT_EQ(windowsCoverEnough(skeleton), sampled) << coverage;
        EXPECT_EQ(frameWindows(settings, lights).size(), sampled ? 1u : 0u) << coverage;
        const gpu::FrameUniforms f = makeFrameUniforms(settings, lights);
        EXPECT_EQ(f.lights.windowCount, sampled ? 1u : 0u) << coverage;
        EXPECT_FLOAT_EQ(f.lights.skyBesideWindows, sampled ? 1.0f - coverage : 1.0f) << coverage;
    }
    settings.sampler.windows = false;  // --windows off
    EXPECT_TRUE(frameWindows(settings, lights).empty());
}

TEST(SamplerSpec, GuidedRouletteWhereAFieldIsLearned) {
    RenderSettings descriptor;
    EXPECT_TRUE(resolveSamplerSpec({"ppg"}, descriptor).guidedRoulette) << "the default of the field samplers";
    EXPECT_FALSE(resolveSamplerSpec({"ppg", "", -1.0f, "", "throughput"}, descriptor).guidedRoulette);
    EXPECT_FALSE(resolveSamplerSpec({"mis"}, descriptor).guidedRoulette);
    EXPECT_FALSE(resolveSamplerSpec({"bsdf"}, descriptor).guidedRoulette) << "bsdf asks for it";
    IntegratorSettings settings;
    settings.sampler = resolveSamplerSpec({"ppg", "", -1.0f, "off"}, descriptor);
    EXPECT_EQ(makeFrameUniforms(settings, finiteLights(1)).flags,
              HOLLOW_FLAG_GUIDE_FIELD | HOLLOW_FLAG_FIELD_SAMPLING | HOLLOW_FLAG_GUIDED_ROULETTE);
    // bsdf learns a field for its L_o alone: looked up and learned, never sampled.
    settings.sampler = resolveSamplerSpec({"bsdf", "", -1.0f, "off", "guided"}, descriptor);
    EXPECT_TRUE(settings.sampler.learnsField());
    EXPECT_EQ(makeFrameUniforms(settings, finiteLights(1)).flags, HOLLOW_FLAG_GUIDE_FIELD | HOLLOW_FLAG_GUIDED_ROULETTE);
}

}  // namespace
}  // namespace hollow
