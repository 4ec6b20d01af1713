// Skeleton importance sampling end to end: with the one-sample mixture (any c < 1) the estimator stays
// unbiased (furnace exact, same image as BSDF sampling); with c = 1, the paper's skeleton-only method,
// energy is missing where the lobe never reaches, and the tests show that it is.
#include <cstring>

#include "film/adaptive_guide.h"
#include "cpu/cpu_integrator.h"
#include "scene/embree_scene.h"
#include "support/gpu_test.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow::test {
namespace {

SkeletonPrecompute skeletonFor(const std::string& path, int gridMax) {
    SkeletonOptions o;
    o.voxelize.gridMax = gridMax;
    return precomputeSkeleton(loadSceneFile(path), o);
}

// --sampler mis with c and s, or skeleton for c = 1.
TestSampler guideFor(const SkeletonPrecompute& k, float c, float s) {
    Sampler sampler = c >= 1.0f ? Sampler::Skeleton : Sampler::Mis;
    return {{sampler, true, c, s}, skeletonGuide(k)};
}

// --c-skel auto: c and s per node, learned between samples.
TestSampler autoGuide(const SkeletonPrecompute& k) {
    TestSampler t = guideFor(k, 0.0f, 8.0f);
    t.spec.adaptive = true;
    return t;
}

class SkeletonSampling : public GpuTest {};

TEST_F(SkeletonSampling, FurnaceExactWithMisOnBothBackends) {
    const std::string scene = repoScene("furnace");
    SkeletonPrecompute k = skeletonFor(scene, 48);
    for (Backend backend : {Backend::Gpu, Backend::Cpu}) {
        for (bool nee : {true, false}) {
            RenderResult r = renderForTest(ctx(), scene, 32, 32, 64, 64, nee, 9, backend, guideFor(k, 0.5f, 8.0f));
            FilmStats s = blockStats(r.film, 0, 0, 32, 32, -1);
            EXPECT_NEAR(s.mean, 2.0, sidakZThreshold(4) * s.standardError)  // 2 backends x NEE on, off
                << (backend == Backend::Gpu ? "gpu" : "cpu") << " NEE " << nee << " se " << s.standardError;
        }
    }
}

// c = 1 never samples directions outside the lobe's hemisphere, so light arriving from there is lost.
TEST_F(SkeletonSampling, SkeletonOnlyLosesEnergyInTheFurnace) {
    const std::string scene = repoScene("furnace");
    SkeletonPrecompute k = skeletonFor(scene, 48);
    RenderResult r = renderForTest(ctx(), scene, 32, 32, 64, 64, false, 10, Backend::Gpu, guideFor(k, 1.0f, 8.0f));
    FilmStats s = blockStats(r.film, 0, 0, 32, 32, -1);
    EXPECT_LT(s.mean, 2.0 - 5.0 * s.standardError) << "the biased method must show its bias";
}

// Per-block means of BSDF sampling and the mixture agree within noise, with NEE on and off.
void expectMisMatchesBsdf(vk::Context& ctx, const std::string& scene, int gridMax, bool nee, std::uint32_t spp,
                          bool adaptive = false) {
    SkeletonPrecompute k = skeletonFor(scene, gridMax);
    RenderResult bsdf = renderForTest(ctx, scene, 48, 48, spp, 12, nee, 11);
    RenderResult mis = renderForTest(ctx, scene, 48, 48, spp, 12, nee, 12, Backend::Gpu,
                                     adaptive ? autoGuide(k) : guideFor(k, 0.5f, 8.0f));
    BlockComparison z = compareBlocks(bsdf.film, mis.film, 4);
    std::printf("%s NEE %s: largest block z, bsdf vs %s: %.2f\n", scene.c_str(), nee ? "on" : "off",
                adaptive ? "auto" : "mis", z.largestZ);
    EXPECT_GT(blockStats(bsdf.film, 0, 0, 48, 48, -1).mean, 0.0) << "nothing to compare";
    EXPECT_LT(z.largestZ, z.threshold()) << z.comparisons << " comparisons";
}

TEST_F(SkeletonSampling, CorridorMisMatchesBsdfWithNee) { expectMisMatchesBsdf(ctx(), repoScene("corridor-1"), 96, true, 64); }

// Without NEE the corridor's light is found only by paths that hit it around the bends: at 256 spp some
// of bsdf's blocks held no such path, or one (a mean of 0 with a standard error of 0: z 4.3 and 6.6 at
// HOLLOW_TEST_SEED_OFFSET 2 and 5, the threshold 3.71), so both sides take 1024.
TEST_F(SkeletonSampling, CorridorMisMatchesBsdfWithoutNee) {
    expectMisMatchesBsdf(ctx(), repoScene("corridor-1"), 96, false, 1024);
}

TEST_F(SkeletonSampling, CornellMisMatchesBsdfWithoutNee) {
    expectMisMatchesBsdf(ctx(), repoScene("cornell-box"), 64, false, 256);
}

TEST_F(SkeletonSampling, GpuAndCpuAgreeWithMis) {
    const std::string scene = repoScene("corridor-1");
    SkeletonPrecompute k = skeletonFor(scene, 96);
    RenderResult g = renderForTest(ctx(), scene, 48, 48, 1, 12, true, 13, Backend::Gpu, guideFor(k, 0.5f, 8.0f));
    RenderResult c = renderForTest(ctx(), scene, 48, 48, 1, 12, true, 13, Backend::Cpu, guideFor(k, 0.5f, 8.0f));
    std::size_t close = 0;
    for (std::size_t i = 0; i < g.film.sum.size(); ++i) {
        glm::vec3 a(g.film.sum[i]), b(c.film.sum[i]);
        close += glm::length(a - b) <= 1e-3f * (1.0f + glm::length(a));
    }
    EXPECT_GT(double(close) / double(g.film.sum.size()), 0.9) << "same random numbers, same guided paths";
}

// Adaptive guiding stays unbiased: the furnace is exact and corridor-1 converges to BSDF sampling's image.
TEST_F(SkeletonSampling, FurnaceExactWithAutoOnBothBackends) {
    const std::string scene = repoScene("furnace");
    SkeletonPrecompute k = skeletonFor(scene, 48);
    for (Backend backend : {Backend::Gpu, Backend::Cpu}) {
        for (bool nee : {true, false}) {
            RenderResult r = renderForTest(ctx(), scene, 32, 32, 64, 64, nee, 19, backend, autoGuide(k));
            FilmStats s = blockStats(r.film, 0, 0, 32, 32, -1);
            EXPECT_NEAR(s.mean, 2.0, sidakZThreshold(4) * s.standardError)  // 2 backends x NEE on, off
                << (backend == Backend::Gpu ? "gpu" : "cpu") << " NEE " << nee << " se " << s.standardError;
        }
    }
}

TEST_F(SkeletonSampling, CorridorAutoMatchesBsdfWithNee) {
    expectMisMatchesBsdf(ctx(), repoScene("corridor-1"), 96, true, 64, true);
}

// Same seed, same learned values and the same image; the values stay among the candidates, and the
// render does learn (some node leaves its prior). 24 samples: past sample 16, where guiding may retire
// or stop learning and the frame is uploaded again. The second render splits every sample into three
// passes: the image must not depend on the split.
TEST_F(SkeletonSampling, AutoIsDeterministicAndLearnsValidValues) {
    const std::string scene = repoScene("corridor-1");
    SkeletonPrecompute k = skeletonFor(scene, 96);
    RenderResult a = renderForTest(ctx(), scene, 48, 48, 24, 12, true, 21, Backend::Gpu, autoGuide(k));
    RenderResult b = renderForTest(ctx(), scene, 48, 48, 24, 12, true, 21, Backend::Gpu, autoGuide(k), 1024);
    ASSERT_EQ(a.nodeGuides.size(), k.graph.nodes.size());
    EXPECT_TRUE(sameSums(a.film, b.film));
    std::vector<gpu::NodeGuide> prior = priorNodeGuides(k, true);
    std::size_t learned = 0;
    for (std::size_t i = 0; i < a.nodeGuides.size(); ++i) {
        const gpu::NodeGuide& g = a.nodeGuides[i];
        EXPECT_EQ(g.probability, b.nodeGuides[i].probability);
        EXPECT_EQ(g.exponent, b.nodeGuides[i].exponent);
        bool candidate = false;
        for (const GuideCandidatePair& p : AdaptiveGuide::candidates()) {
            candidate |= p.probability == g.probability && (p.probability == 0.0f || p.exponent == g.exponent);
        }
        bool isPrior = g.probability == prior[i].probability && g.exponent == prior[i].exponent;
        EXPECT_TRUE(candidate || isPrior) << "node " << i << ": c " << g.probability << " s " << g.exponent;
        learned += !isPrior;
    }
    std::printf("%zu of %zu nodes left their prior\n", learned, a.nodeGuides.size());
    EXPECT_GT(learned, 0u);
}

// The BSDF fallback (c = 0) where the importance point is below the surface or hidden from it. In
// corridor-1 the far end of the corridor sees its importance point through the bend's wall, so both cases
// occur in one image; c at each first hit is checked against an independent visibility ray, traced from
// the importance point back to the surface.
TEST_F(SkeletonSampling, FallsBackToBsdfWhereTheImportancePointIsHidden) {
    const std::string path = repoScene("corridor-1");
    SkeletonPrecompute k = skeletonFor(path, 96);
    Scene scene = loadSceneFile(path);
    std::vector<std::string> warnings;
    SceneTables tables = buildSceneTables(scene, warnings);
    IntegratorSettings settings;
    settings.width = settings.height = 64;
    settings.camera = scene.camera.value_or(defaultCamera(scene));
    TestSampler mis = guideFor(k, 0.5f, 8.0f);
    settings.sampler = mis.spec;
    settings.guide = mis.guide;
    std::vector<PrimaryGuide> guides = CpuIntegrator(tables, settings).primaryGuides(0);
    EmbreeScene embree(scene);
    std::size_t guided = 0, below = 0, occluded = 0, wrong = 0;
    for (const PrimaryGuide& g : guides) {
        if (g.node == HOLLOW_INVALID_INDEX) {
            continue;
        }
        glm::vec3 toPoint = k.importance.points[g.node] - g.position;
        float distance = glm::length(toPoint);
        bool above = glm::dot(toPoint, g.normal) > 0.0f;
        bool visible = above;
        if (above) {
            std::optional<EmbreeHit> h = embree.intersect(k.importance.points[g.node], -toPoint / distance, distance);
            visible = !h || h->t > distance * (1.0f - 1e-3f);
        }
        (visible ? guided : above ? occluded : below)++;
        wrong += visible != (g.probability > 0.0f);
        if (g.probability > 0.0f) {
            EXPECT_FLOAT_EQ(g.probability, 0.5f);
            EXPECT_NEAR(glm::dot(g.axis, toPoint / distance), 1.0f, 1e-5f);
        }
    }
    std::printf("first hits: %zu guided; BSDF fallback: %zu importance point below the surface, %zu hidden; "
                "%zu disagree with the visibility ray\n", guided, below, occluded, wrong);
    EXPECT_GT(occluded, guides.size() / 100) << "the scene must exercise the fallback";
    EXPECT_GT(guided, guides.size() / 2);
    EXPECT_LE(wrong, guides.size() / 200) << "only grazing rays may disagree";
}

}  // namespace
}  // namespace hollow::test
