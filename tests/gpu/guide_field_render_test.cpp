// The guide field end to end (--sampler guide, ppg; CPU backend so far): the furnace stays exact, with
// guided roulette and splitting or roulette by throughput, acting from the first bounce too; corridor-1
// converges to BSDF sampling's image; and the image does not depend on the thread count, though the
// field learns from every thread's paths and paths split.
#include <cstring>

#include <tbb/task_arena.h>

#include "support/gpu_test.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow::test {
namespace {

struct FieldSampler {
    TestSampler sampler;
    SkeletonPrecompute skeleton;  // what sampler.guide points into, for guide
};

// --sampler guide (with the scene's skeleton) or ppg, with guided roulette (their default) or by throughput.
std::unique_ptr<FieldSampler> fieldSampler(Sampler which, const std::string& scene, int gridMax, bool guidedRoulette = true) {
    auto s = std::make_unique<FieldSampler>();
    s->sampler.spec = SamplerSpec{which};
    s->sampler.spec.guidedRoulette = guidedRoulette;
    if (which == Sampler::Guide) {
        SkeletonOptions o;
        o.voxelize.gridMax = gridMax;
        s->skeleton = precomputeSkeleton(loadSceneFile(scene), o);
        s->sampler.guide = skeletonGuide(s->skeleton, o.voxelize.dilation);
    }
    return s;
}

std::string name(Sampler s, bool guidedRoulette) {
    return std::string(samplerInfo(s).name) + (guidedRoulette ? ", guided roulette" : ", roulette by throughput");
}

class GuideFieldRender : public GpuTest {};

// Russian roulette from the first bounce, so that guided roulette and splitting act at every vertex.
void rouletteFromBounceOne(IntegratorSettings& settings) { settings.rouletteDepth = 1; }

// The field's samplers with either roulette, and bsdf with guided roulette.
const std::vector<std::pair<Sampler, bool>> kFieldRenders = {
    {Sampler::Guide, true}, {Sampler::Guide, false}, {Sampler::Ppg, true}, {Sampler::Ppg, false}, {Sampler::Bsdf, true}};

TEST_F(GuideFieldRender, FurnaceExactWithGuideAndPpg) {
    const std::string scene = repoScene("furnace");
    const std::size_t comparisons = kFieldRenders.size() * 2 * 2;  // x NEE x roulette depths
    for (auto [which, guidedRoulette] : kFieldRenders) {
        auto s = fieldSampler(which, scene, 48, guidedRoulette);
        for (bool nee : {true, false}) {
            for (bool earlyRoulette : {false, true}) {
                RenderResult r = renderForTest(ctx(), scene, 32, 32, 64, 64, nee, 31, Backend::Cpu, s->sampler, 0,
                                               [&](IntegratorSettings& settings) {
                                                   if (earlyRoulette) rouletteFromBounceOne(settings);
                                               });
                ASSERT_TRUE(r.guideField.has_value()) << "the render must have learned a field";
                FilmStats f = blockStats(r.film, 0, 0, 32, 32, -1);
                EXPECT_NEAR(f.mean, 2.0, sidakZThreshold(comparisons) * f.standardError)
                    << name(which, guidedRoulette) << " NEE " << nee << " roulette from bounce 1 " << earlyRoulette
                    << " se " << f.standardError;
                EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
            }
        }
    }
}

// Guided roulette and splitting from the first bounce (guide, ppg, and bsdf with a field for L_o alone),
// and roulette by throughput (guide).
TEST_F(GuideFieldRender, CorridorMatchesBsdf) {
    const std::string scene = repoScene("corridor-1");
    RenderResult bsdf = renderForTest(ctx(), scene, 48, 48, 64, 64, true, 32, Backend::Cpu);
    ASSERT_GT(blockStats(bsdf.film, 0, 0, 48, 48, -1).mean, 0.0) << "nothing to compare";
    const std::size_t renders = 4;
    for (auto [which, guidedRoulette] : {std::pair{Sampler::Guide, true}, {Sampler::Ppg, true}, {Sampler::Guide, false},
                                         {Sampler::Bsdf, true}}) {
        auto s = fieldSampler(which, scene, 96, guidedRoulette);
        RenderResult guided = renderForTest(ctx(), scene, 48, 48, 64, 64, true, 33, Backend::Cpu, s->sampler, 0,
                                            guidedRoulette ? rouletteFromBounceOne : [](IntegratorSettings&) {});
        if (guidedRoulette) {
            EXPECT_GT(guided.stats.splitCopies, 0u) << "splitting must have been tested";
            EXPECT_GT(guided.stats.rouletteEnded, 0u) << "and the roulette";
        }
        BlockComparison z = compareBlocks(bsdf.film, guided.film, 4);
        std::printf("corridor-1: largest block z, bsdf vs %s: %.2f\n", name(which, guidedRoulette).c_str(), z.largestZ);
        EXPECT_LT(z.largestZ, sidakZThreshold(renders * z.comparisons))
            << name(which, guidedRoulette) << ", " << z.comparisons << " comparisons";
    }
}

TEST_F(GuideFieldRender, SameImageWhateverTheThreadCount) {
    const std::string scene = repoScene("corridor-1");
    auto s = fieldSampler(Sampler::Guide, scene, 96);
    auto renderWith = [&](int threads) {
        tbb::task_arena arena(threads);
        // 16 samples: four passes end (after samples 0, 2, 6 and 14), so later ones read a learned field.
        return arena.execute([&] { return renderForTest(ctx(), scene, 40, 40, 16, 64, true, 34, Backend::Cpu, s->sampler); });
    };
    RenderResult one = renderWith(1), two = renderWith(2);
    ASSERT_TRUE(one.guideField && two.guideField);
    EXPECT_EQ(one.guideField->passes, 4u);
    EXPECT_EQ(one.guideField->leaves, two.guideField->leaves);
    EXPECT_EQ(0, std::memcmp(one.film.sum.data(), two.film.sum.data(), one.film.sum.size() * sizeof(glm::dvec4)));
}

}  // namespace
}  // namespace hollow::test
