// Adaptive guiding's learner on synthetic vertices with known best strategies: where all the light
// comes from a narrow cone around the lobe's axis it picks the narrowest lobe at the highest c; where the
// integrand is exactly the BSDF's cosine density it picks c = 0. Also: the prior, the record threshold
// and the update schedule.
#include <random>

#include <gtest/gtest.h>

#include "film/adaptive_guide.h"
#include "cpu/scene_binding.h"  // the shared headers, with their CPU scene accessors
#include "shared/skeleton_sampling.h"

namespace hollow {
namespace {

// A graph of `n` nodes in a chain; node 0 sees the light.
SkeletonPrecompute chain(std::uint32_t n) {
    SkeletonPrecompute k;
    for (std::uint32_t i = 0; i < n; ++i) {
        k.graph.nodes.push_back({glm::vec3(float(i), 0.0f, 0.0f), i, 1.0f});
        if (i > 0) k.graph.edges.push_back({i - 1, i, 1.0f});
    }
    k.importance.seesLight.assign(n, 0);
    k.importance.seesLight[0] = 1;
    return k;
}

// Records of `count` first bounces at node 0 drawn from its current guide, around normal = axis = +z,
// with the BSDF a cosine lobe; the light gathered through w is integrand(w) / p(w).
template <typename Integrand>
std::vector<gpu::GuideRecord> records(const gpu::NodeGuide& guide, std::size_t count, Integrand integrand,
                                      std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const glm::vec3 axis(0.0f, 0.0f, 1.0f);
    const glm::vec3 s = gpu::guideExponentCandidates();
    std::vector<gpu::GuideRecord> out;
    for (std::size_t i = 0; i < count; ++i) {
        glm::vec3 w = u(rng) < guide.probability ? gpu::sampleSkeletonLobe(axis, guide.exponent, {u(rng), u(rng)})
                                                 : gpu::sampleCosineHemisphere({u(rng), u(rng)});
        gpu::GuideRecord r = gpu::noGuideRecord();
        r.node = 0;
        r.bsdfPdf = gpu::cosineHemispherePdf(w.z);
        r.lobePdf = {gpu::skeletonLobePdf(axis, s.x, w), gpu::skeletonLobePdf(axis, s.y, w),
                     gpu::skeletonLobePdf(axis, s.z, w)};
        r.mixturePdf = gpu::skeletonMixturePdf(guide.probability, gpu::skeletonLobePdf(axis, guide.exponent, w),
                                               r.bsdfPdf);
        r.contribution = r.mixturePdf > 0.0f ? integrand(w) / r.mixturePdf : 0.0f;
        out.push_back(r);
    }
    return out;
}

// A record at node 0 of direction w drawn by BSDF sampling (c = 0), bringing `contribution`.
gpu::GuideRecord bsdfRecord(glm::vec3 w, float contribution) {
    const glm::vec3 axis(0.0f, 0.0f, 1.0f), s = gpu::guideExponentCandidates();
    gpu::GuideRecord r = gpu::noGuideRecord();
    r.node = 0;
    r.bsdfPdf = gpu::cosineHemispherePdf(w.z);
    r.mixturePdf = r.bsdfPdf;
    r.lobePdf = {gpu::skeletonLobePdf(axis, s.x, w), gpu::skeletonLobePdf(axis, s.y, w), gpu::skeletonLobePdf(axis, s.z, w)};
    r.contribution = contribution;
    return r;
}

gpu::NodeGuide learn(AdaptiveGuide& g, auto integrand) {
    for (std::uint32_t sample = 1; sample <= 8; ++sample) {
        std::vector<gpu::GuideRecord> r = records(g.nodeGuides()[0], 4000, integrand, sample);
        g.add(r.data(), r.size());
        g.endSample();
    }
    return g.nodeGuides()[0];
}

TEST(AdaptiveGuide, PriorFollowsTheGraphDistanceToTheLight) {
    std::vector<gpu::NodeGuide> prior = priorNodeGuides(chain(6), true);
    EXPECT_EQ(prior[0].probability, 0.0f) << "direct light is NEE's job";
    for (std::size_t i = 1; i < prior.size(); ++i) {
        EXPECT_GT(prior[i].probability, prior[i - 1].probability);
        EXPECT_LE(prior[i].probability, 0.25f);
        EXPECT_EQ(prior[i].exponent, 8.0f);
    }
    for (const gpu::NodeGuide& g : priorNodeGuides(chain(6), false)) {
        EXPECT_EQ(g.probability, 0.5f) << "without NEE the paper's c everywhere";
    }
}

TEST(AdaptiveGuide, LightInANarrowConeLearnsTheNarrowestLobe) {
    SkeletonPrecompute k = chain(2);
    AdaptiveGuide g(k, true);
    gpu::NodeGuide learned = learn(g, [](glm::vec3 w) { return w.z > 0.97f ? 1.0f : 0.0f; });
    EXPECT_EQ(learned.probability, 0.75f);
    EXPECT_EQ(learned.exponent, 32.0f);
}

TEST(AdaptiveGuide, IntegrandShapedLikeTheBsdfLearnsNoLobe) {
    SkeletonPrecompute k = chain(2);
    AdaptiveGuide g(k, true);
    gpu::NodeGuide learned = learn(g, [](glm::vec3 w) { return gpu::cosineHemispherePdf(w.z); });
    EXPECT_EQ(learned.probability, 0.0f);
}

TEST(AdaptiveGuide, LearnsOnlyAfterPowersOfTwoAndEnoughRecords) {
    SkeletonPrecompute k = chain(2);
    AdaptiveGuide g(k, true);
    const gpu::NodeGuide prior = g.nodeGuides()[0];
    auto cone = [](glm::vec3 w) { return w.z > 0.97f ? 1.0f : 0.0f; };
    std::vector<gpu::GuideRecord> few = records(prior, AdaptiveGuide::kMinRecords - 1, cone, 1);
    g.add(few.data(), few.size());
    EXPECT_FALSE(g.endSample()) << "sample 1: too few records";
    EXPECT_FALSE(g.endSample()) << "sample 2: still too few";
    std::vector<gpu::GuideRecord> more = records(prior, 4000, cone, 2);
    g.add(more.data(), more.size());
    EXPECT_FALSE(g.endSample()) << "3 is not a power of two";
    EXPECT_EQ(g.nodeGuides()[0].probability, prior.probability);
    EXPECT_TRUE(g.endSample()) << "sample 4 learns";
    gpu::GuideRecord invalid = gpu::noGuideRecord();
    invalid.node = 7;  // no such node: skipped
    g.add(&invalid, 1);
    EXPECT_EQ(g.records(0), AdaptiveGuide::kMinRecords - 1 + 4000);
}

// A lobe's gain must be clear in the records: one path that found light near the axis, among 4000
// that found none, is no reason to sample toward the axis; one in ten is.
TEST(AdaptiveGuide, OneLuckyRecordIsNoEvidenceManyAre) {
    const glm::vec3 nearAxis = glm::normalize(glm::vec3(0.1f, 0.0f, 1.0f));
    const glm::vec3 aside = glm::normalize(glm::vec3(1.0f, 0.0f, 0.5f));
    for (std::size_t lucky : {std::size_t(1), std::size_t(400)}) {
        SkeletonPrecompute k = chain(1);
        AdaptiveGuide g(k, true);
        std::vector<gpu::GuideRecord> r(4000, bsdfRecord(aside, 0.0f));
        for (std::size_t i = 0; i < lucky; ++i) r[i * 10] = bsdfRecord(nearAxis, 1.0f);
        g.add(r.data(), r.size());
        g.endSample();
        if (lucky == 1) {
            EXPECT_EQ(g.nodeGuides()[0].probability, 0.0f) << "one record";
        } else {
            EXPECT_GT(g.nodeGuides()[0].probability, 0.0f) << lucky << " records";
        }
    }
}

// Records weigh their variance as relative MSE weighs pixels: a bright node's lobe, which would cut the
// film's absolute variance the most, is not worth its rays when its pixels are bright and the dim
// pixels' variance, which no lobe lowers, dominates the relative error.
TEST(AdaptiveGuide, BrightPixelsWeighLessThanDimOnes) {
    auto cone = [](glm::vec3 w) { return w.z > 0.97f ? 1.0f : 0.0f; };
    auto dim = [](glm::vec3 w) { return 0.1f * gpu::cosineHemispherePdf(w.z); };
    for (float brightPixel : {0.01f, 100.0f}) {
        SkeletonPrecompute k = chain(2);
        k.importance.seesLight.assign(2, 0);
        AdaptiveGuide g(k, true);
        std::vector<gpu::GuideRecord> r = records(g.nodeGuides()[0], 4000, cone, 1);
        for (gpu::GuideRecord& x : r) x.pixelMean = brightPixel;
        std::vector<gpu::GuideRecord> d = records(g.nodeGuides()[1], 40000, dim, 2);
        for (std::size_t i = 0; i < d.size(); ++i) {
            d[i].node = 1;
            d[i].pixelMean = 0.01f;
            d[i].contribution *= (i & 1) ? 2.0f : 0.0f;  // deeper bounces' noise, no lobe lowers it
        }
        r.insert(r.end(), d.begin(), d.end());
        // Sample 1 only gives the pixel estimates their image mean; sample 2 weighs and learns. Its
        // records come in two batches, as a GPU sample's passes do: the weights are relative to the
        // whole image's mean, not a batch's (the bright batch alone would weigh its pixels as average).
        std::vector<gpu::GuideRecord> pixels(r.size(), gpu::noGuideRecord());
        for (std::size_t i = 0; i < r.size(); ++i) pixels[i].pixelMean = r[i].pixelMean;
        g.add(pixels.data(), pixels.size());
        g.endSample();
        g.add(r.data(), 4000);
        g.add(r.data() + 4000, r.size() - 4000);
        g.endSample();
        if (brightPixel == 0.01f) {
            EXPECT_GT(g.nodeGuides()[0].probability, 0.0f) << "pixels alike: the cone's lobe pays";
        } else {
            EXPECT_EQ(g.nodeGuides()[0].probability, 0.0f) << "bright pixels: it does not";
        }
    }
}

// Nodes share one time budget: a lobe that cuts a dim node's variance is not worth its occlusion rays
// when a bright node, whose variance no lobe can lower, holds nearly all of the film's variance.
TEST(AdaptiveGuide, DimNodeBesideABrightOneTakesNoLobe) {
    auto cone = [](glm::vec3 w) { return w.z > 0.97f ? 1e-3f : 0.0f; };
    auto bright = [](glm::vec3 w) { return 100.0f * gpu::cosineHemispherePdf(w.z); };
    for (bool alone : {true, false}) {
        SkeletonPrecompute k = chain(2);
        k.importance.seesLight.assign(2, 0);
        AdaptiveGuide g(k, true);
        for (std::uint32_t sample = 1; sample <= 8; ++sample) {
            std::vector<gpu::GuideRecord> r = records(g.nodeGuides()[1], 4000, cone, sample);
            for (gpu::GuideRecord& x : r) x.node = 1;
            if (!alone) {
                std::vector<gpu::GuideRecord> b = records(g.nodeGuides()[0], 4000, bright, 100 + sample);
                // Noise from deeper bounces, the same whatever the first bounce samples: half the paths
                // bring twice the light, half none.
                for (std::size_t i = 0; i < b.size(); ++i) b[i].contribution *= (i & 1) ? 2.0f : 0.0f;
                r.insert(r.end(), b.begin(), b.end());
            }
            g.add(r.data(), r.size());
            g.endSample();
        }
        if (alone) {
            EXPECT_GT(g.nodeGuides()[1].probability, 0.0f) << "alone, the dim node's lobe pays";
        } else {
            EXPECT_EQ(g.nodeGuides()[1].probability, 0.0f) << "beside the bright node it does not";
            EXPECT_EQ(g.nodeGuides()[0].probability, 0.0f);
        }
    }
}

// A skeleton where c = 0 wins everywhere retires guiding at sample 16 (kRetireFrom) and learns nothing after; one
// with a node that keeps c > 0 does not.
TEST(AdaptiveGuide, RetiresWhenEveryNodeTakesNoLobe) {
    auto bsdfShaped = [](glm::vec3 w) { return gpu::cosineHemispherePdf(w.z); };
    auto cone = [](glm::vec3 w) { return w.z > 0.97f ? 1.0f : 0.0f; };
    for (bool lit : {true, false}) {
        SkeletonPrecompute k = chain(1);
        AdaptiveGuide g(k, true);
        for (std::uint32_t sample = 1; sample <= AdaptiveGuide::kRetireFrom; ++sample) {
            EXPECT_FALSE(g.retired()) << "sample " << sample;
            std::vector<gpu::GuideRecord> r = lit ? records(g.nodeGuides()[0], 200, bsdfShaped, sample)
                                                  : records(g.nodeGuides()[0], 200, cone, sample);
            g.add(r.data(), r.size());
            g.endSample();
        }
        EXPECT_EQ(g.retired(), lit);
        EXPECT_EQ(g.learning(), !lit);
        EXPECT_EQ(g.nodeGuides()[0].probability == 0.0f, lit);
    }
}

// Once enough records are in (from sample 16, kRetireFrom), learning stops and the frame asks for no more records;
// guiding itself goes on where a node keeps its lobe.
TEST(AdaptiveGuide, StopsLearningOnceEnoughRecordsAreIn) {
    auto cone = [](glm::vec3 w) { return w.z > 0.97f ? 1.0f : 0.0f; };
    SkeletonPrecompute k = chain(1);
    AdaptiveGuide g(k, true);
    const std::size_t perSample = AdaptiveGuide::kFreezeRecords / AdaptiveGuide::kRetireFrom + 1;
    for (std::uint32_t sample = 1; sample <= AdaptiveGuide::kRetireFrom; ++sample) {
        EXPECT_TRUE(g.learning()) << "sample " << sample;
        std::vector<gpu::GuideRecord> r = records(g.nodeGuides()[0], perSample, cone, sample);
        g.add(r.data(), r.size());
        g.endSample();
    }
    EXPECT_FALSE(g.learning());
    EXPECT_FALSE(g.retired());
    EXPECT_GT(g.nodeGuides()[0].probability, 0.0f);
    const std::uint32_t before = g.records(0);
    std::vector<gpu::GuideRecord> r = records(g.nodeGuides()[0], 100, cone, 99);
    g.add(r.data(), r.size());
    EXPECT_EQ(g.records(0), before) << "nothing is learned after";
    IntegratorSettings settings;
    settings.sampler.adaptive = true;
    settings.guide.skeleton = &k;
    EXPECT_EQ(makeFrameUniforms(settings, finiteLights(1)).flags & HOLLOW_FLAG_GUIDE_LEARNING, HOLLOW_FLAG_GUIDE_LEARNING);
    EXPECT_EQ(g.stage(), GuideStage::Fixed);
    const std::uint32_t guiding = HOLLOW_FLAG_NEE | HOLLOW_FLAG_GUIDE | HOLLOW_FLAG_ADAPTIVE_GUIDE;
    EXPECT_EQ(makeFrameUniforms(settings, finiteLights(1), g.stage()).flags & ~HOLLOW_FLAG_WIDE_NODE_IDS, guiding);
}

}  // namespace
}  // namespace hollow
