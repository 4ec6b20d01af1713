// Skeleton importance sampling end to end: with the one-sample mixture (any c < 1) the estimator stays
// unbiased (furnace exact, same image as BSDF sampling); with c = 1, the paper's skeleton-only method,
// energy is missing where the lobe never reaches, and the tests show that it is.
#include "gpu_test.h"
#include "skeleton_precompute.h"

namespace hollow::test {
namespace {

SkeletonPrecompute skeletonFor(const std::string& path, int gridMax) {
    SkeletonOptions o;
    o.voxelize.gridMax = gridMax;
    return precomputeSkeleton(loadSceneFile(path), o);
}

SkeletonGuide guideFor(const SkeletonPrecompute& k, float c, float s) {
    SkeletonGuide g;
    g.skeleton = &k;
    g.probability = c;
    g.exponent = s;
    g.lookupOffset = 1.5f * k.grid.cellSize;
    return g;
}

class SkeletonSampling : public GpuTest {};

TEST_F(SkeletonSampling, FurnaceExactWithMisOnBothBackends) {
    const std::string scene = repoScene("furnace");
    SkeletonPrecompute k = skeletonFor(scene, 48);
    for (Backend backend : {Backend::Gpu, Backend::Cpu}) {
        for (bool nee : {true, false}) {
            RenderResult r = renderForTest(ctx(), scene, 32, 32, 64, 64, nee, 9, backend, guideFor(k, 0.5f, 8.0f));
            FilmStats s = blockStats(r.film, 0, 0, 32, 32, -1);
            EXPECT_NEAR(s.mean, 2.0, 3.0 * s.standardError)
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

// Per-block means of BSDF sampling and the mixture agree within noise. The comparison needs light to
// arrive: with NEE off, paths must hit the emitter by chance, which the corridor's hidden light well
// makes too rare at test sample counts, so that case runs on the Cornell box.
void expectMisMatchesBsdf(vk::Context& ctx, const std::string& scene, int gridMax, bool nee, std::uint32_t spp) {
    SkeletonPrecompute k = skeletonFor(scene, gridMax);
    RenderResult bsdf = renderForTest(ctx, scene, 48, 48, spp, 12, nee, 11);
    RenderResult mis = renderForTest(ctx, scene, 48, 48, spp, 12, nee, 12, Backend::Gpu, guideFor(k, 0.5f, 8.0f));
    double z = largestBlockZ(bsdf.film, mis.film, 4);
    std::printf("%s NEE %s: largest block z, bsdf vs mis: %.2f\n", scene.c_str(), nee ? "on" : "off", z);
    EXPECT_GT(blockStats(bsdf.film, 0, 0, 48, 48, -1).mean, 0.0) << "nothing to compare";
    EXPECT_LT(z, 3.0);
}

TEST_F(SkeletonSampling, CorridorMisMatchesBsdfWithNee) { expectMisMatchesBsdf(ctx(), repoScene("corridor-1"), 96, true, 64); }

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

}  // namespace
}  // namespace hollow::test
