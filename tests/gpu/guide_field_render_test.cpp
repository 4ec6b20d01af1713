// The guide field end to end (--sampler guide, ppg): on both backends the furnace stays exact, with
// guided roulette and splitting or roulette by throughput, acting from the first bounce too;
// corridor-1 converges to BSDF sampling's image on the CPU, and the GPU's to the CPU's; sky-room's light
// samples through its window, and its field's draws toward the sun's patch, keep its image; and the image
// depends neither on the thread count (CPU), though the field learns from every thread's paths and paths
// split, nor on how the pixels are split into passes (GPU).
#include <cstring>

#include <tbb/task_arena.h>

#include "guide/field_roots.h"
#include "guide/sun_patch.h"
#include "shared/guided_roulette.h"
#include "skeleton/skeleton_precompute.h"
#include "support/gpu_test.h"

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
        s->sampler.guide = skeletonGuide(s->skeleton);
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

TEST_F(GuideFieldRender, FurnaceExactWithGuideAndPpgOnBothBackends) {
    const std::string scene = repoScene("furnace");
    const std::size_t comparisons = kFieldRenders.size() * 2 * 2 * 2;  // x NEE x roulette depths x backends
    for (auto [which, guidedRoulette] : kFieldRenders) {
        auto s = fieldSampler(which, scene, 48, guidedRoulette);
        for (Backend backend : {Backend::Cpu, Backend::Gpu}) {
            for (bool nee : {true, false}) {
                for (bool earlyRoulette : {false, true}) {
                    RenderResult r = renderForTest(ctx(), scene, 32, 32, 64, 64, nee, 31, backend, s->sampler, 0,
                                                   [&](IntegratorSettings& settings) {
                                                       if (earlyRoulette) rouletteFromBounceOne(settings);
                                                   });
                    ASSERT_TRUE(r.guideField.has_value()) << "the render must have learned a field";
                    FilmStats f = blockStats(r.film, 0, 0, 32, 32, -1);
                    EXPECT_NEAR(f.mean, 2.0, sidakZThreshold(comparisons) * f.standardError)
                        << name(which, guidedRoulette) << (backend == Backend::Gpu ? " GPU" : " CPU") << " NEE "
                        << nee << " roulette from bounce 1 " << earlyRoulette << " se " << f.standardError;
                    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
                }
            }
        }
    }
}

// Guided roulette and splitting from the first bounce (guide, ppg, and bsdf with a field for L_o alone),
// and roulette by throughput (guide). Around the corridor's bends the light comes by rare paths, so at
// 64 spp a block of an unguided render misses them, low, with a standard error that does not show it:
// the bsdf side has 1024 spp (at 64 its blocks had z of -4.3, -5.7, -5.0, -1.6 and -2.5 against a
// 2048-spp one at seeds 32-36, and guide at seeds 33-44 3.8-5.1 against it, the threshold 4.04: this
// test passed at seed 33 alone, at 3.93), and guide with roulette by throughput, which ends many of
// those paths, 256 (at 64, -2.5 to -4.7 against the 1024-spp bsdf at seeds 33-40, at 256 -1.6 to -2.5;
// at 4096 spp each, guide and bsdf agree within 2.5: no bias, a heavy tail; HOLLOW_TEST_SEED_OFFSET).
TEST_F(GuideFieldRender, CorridorMatchesBsdf) {
    const std::string scene = repoScene("corridor-1");
    RenderResult bsdf = renderForTest(ctx(), scene, 48, 48, 1024, 64, true, 32, Backend::Cpu);
    ASSERT_GT(blockStats(bsdf.film, 0, 0, 48, 48, -1).mean, 0.0) << "nothing to compare";
    const std::size_t renders = 4;
    for (auto [which, guidedRoulette] : {std::pair{Sampler::Guide, true}, {Sampler::Ppg, true}, {Sampler::Guide, false},
                                         {Sampler::Bsdf, true}}) {
        auto s = fieldSampler(which, scene, 96, guidedRoulette);
        RenderResult guided = renderForTest(
            ctx(), scene, 48, 48, guidedRoulette ? 64 : 256, 64, true, 33, Backend::Cpu, s->sampler, 0,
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

// The kernels learn their own field from their own records (each camera path's first copy): with guided
// roulette and splitting from the first bounce, their image must agree with the CPU backend's per block
// (different seeds: independent).
TEST_F(GuideFieldRender, GpuMatchesCpuOnTheCorridor) {
    const std::string scene = repoScene("corridor-1");
    const std::size_t renders = 2;
    for (Sampler which : {Sampler::Guide, Sampler::Ppg}) {
        auto s = fieldSampler(which, scene, 96);
        RenderResult cpu = renderForTest(ctx(), scene, 48, 48, 64, 64, true, 35, Backend::Cpu, s->sampler, 0,
                                         rouletteFromBounceOne);
        RenderResult gpu = renderForTest(ctx(), scene, 48, 48, 64, 64, true, 36, Backend::Gpu, s->sampler, 0,
                                         rouletteFromBounceOne);
        ASSERT_TRUE(gpu.guideField.has_value());
        EXPECT_EQ(gpu.guideField->passes, 6u) << "passes end after samples 0, 2, 6, 14, 30 and 62";
        EXPECT_GT(gpu.guideField->leaves, gpu.guideField->passes) << "the GPU's records must have split leaves";
        EXPECT_GT(gpu.stats.rouletteEnded, 0u) << "guided roulette must have acted on the GPU";
        EXPECT_GT(gpu.stats.splitCopies, 0u) << "and split paths";
        EXPECT_EQ(gpu.stats.nonFiniteSamples, 0u);
        BlockComparison z = compareBlocks(cpu.film, gpu.film, 4);
        std::printf("corridor-1: largest block z, %s CPU vs GPU: %.2f\n", samplerInfo(which).name, z.largestZ);
        EXPECT_LT(z.largestZ, sidakZThreshold(renders * z.comparisons)) << samplerInfo(which).name;
    }
}

// On a CPU device the kernels read the field's nodes through texel buffers (layout.h): the same nodes, so
// the same image to the bit as from the storage buffers (corridor-1, guide, its field learned over six
// passes and sampled by every pass after the first).
TEST_F(GuideFieldRender, SameImageWithTheFieldReadThroughTexelsOrStorage) {
    const std::string scene = repoScene("corridor-1");
    auto s = fieldSampler(Sampler::Guide, scene, 96);
    auto render = [&](bool cpuDeviceReads) {
        return renderForTest(ctx(), scene, 32, 32, 64, 64, true, 37, Backend::Gpu, s->sampler, 0,
                             [&](IntegratorSettings& settings) { settings.cpuDeviceReads = cpuDeviceReads; });
    };
    RenderResult texels = render(true), storage = render(false);
    ASSERT_TRUE(texels.deviceScene && storage.deviceScene);
    EXPECT_EQ(texels.deviceScene->fieldInTexels, ctx().properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU);
    EXPECT_FALSE(storage.deviceScene->fieldInTexels);
    ASSERT_TRUE(texels.guideField.has_value());
    EXPECT_GT(texels.guideField->leaves, texels.guideField->passes) << "the field must have grown";
    EXPECT_TRUE(sameSums(texels.film, storage.film));
}

// Sky-room, lit only from outside through its window by a sun and Preetham's sky: the guide field on the
// outside's skeleton (its uniform-prior cells, environment MIS, the kernels specialized for lights at
// infinity) gives the CPU's image on the GPU, per block. On the render's own grid its nodes are more than
// the field's roots, so the kernels read the field's root grid (bound and read under the validation
// layer; which root a cell finds is tested exactly in FieldRoots, as any root would keep the image unbiased).
TEST_F(GuideFieldRender, GpuMatchesCpuInTheSkyLitRoom) {
    const std::string scene = repoScene("sky-room");
    auto s = fieldSampler(Sampler::Guide, scene, 250);
    ASSERT_TRUE(s->skeleton.light.outside) << s->skeleton.light.description;
    ASSERT_FALSE(skeletonFieldRoots(s->skeleton, true).rootOfEntry.empty()) << "the nodes must be grouped into roots";
    ASSERT_EQ(s->skeleton.windows.size(), 1u) << "the light samples go through the window on both backends";
    RenderResult cpu = renderForTest(ctx(), scene, 32, 32, 64, 64, true, 38, Backend::Cpu, s->sampler);
    RenderResult gpu = renderForTest(ctx(), scene, 32, 32, 64, 64, true, 39, Backend::Gpu, s->sampler);
    ASSERT_TRUE(gpu.guideField.has_value());
    EXPECT_EQ(gpu.guideField->passes, 6u);
    EXPECT_EQ(gpu.stats.nonFiniteSamples, 0u);
    EXPECT_GT(blockStats(gpu.film, 0, 0, 32, 32, -1).mean, 0.01) << "the sky lights the room";
    BlockComparison z = compareBlocks(cpu.film, gpu.film, 4);
    std::printf("sky-room: largest block z, guide CPU vs GPU: %.2f\n", z.largestZ);
    EXPECT_LT(z.largestZ, z.threshold());
}

// The sky's light samples through sky-room's window (shared/window_sampling.h), MIS-weighted against the
// continuations that leave through it, give the image of the map's samples alone, per block.
TEST_F(GuideFieldRender, WindowsKeepTheSkyLitRoomsImage) {
    const std::string scene = repoScene("sky-room");
    auto s = fieldSampler(Sampler::Guide, scene, 250);
    ASSERT_EQ(s->skeleton.windows.size(), 1u);
    RenderResult windows = renderForTest(ctx(), scene, 32, 32, 64, 64, true, 40, Backend::Cpu, s->sampler);
    s->sampler.spec.windows = false;
    RenderResult map = renderForTest(ctx(), scene, 32, 32, 64, 64, true, 41, Backend::Cpu, s->sampler);
    EXPECT_GT(blockStats(map.film, 0, 0, 32, 32, -1).mean, 0.01) << "the sky lights the room";
    BlockComparison z = compareBlocks(windows.film, map.film, 4);
    std::printf("sky-room: largest block z, windows vs the map alone: %.2f\n", z.largestZ);
    EXPECT_LT(z.largestZ, z.threshold());
}

// Where the sun comes in through sky-room's window, the field's roots draw toward the patch it lights
// on the floor (guide/sun_patch.h): with guided roulette from the first bounce, the image is BSDF
// sampling's, per block, on the CPU backend.
TEST_F(GuideFieldRender, TheSunPatchKeepsTheSkyLitRoomsImage) {
    const std::string scene = repoScene("sky-room");
    auto s = fieldSampler(Sampler::Guide, scene, 250);
    std::vector<std::string> warnings;
    const SceneTables tables = buildSceneTables(loadSceneFile(scene), warnings);
    FieldRoots roots = skeletonFieldRoots(s->skeleton, true);
    const std::vector<FieldRoot> before = roots.roots;
    const std::size_t given = giveRootsSceneSunPatches(roots.roots, s->skeleton.windows, tables);
    EXPECT_GT(given, roots.roots.size() / 2);
    EXPECT_LT(given, roots.roots.size()) << "the roots out past the window, which the walls hide the patch from";
    // The room is the scene's bounds: every root inside it takes the patch.
    Bounds room;
    for (const gpu::Triangle& t : tables.triangles) {
        for (glm::vec3 p : {t.p0, t.p1, t.p2}) room.extend(p);
    }
    for (std::size_t r = 0; r < roots.roots.size(); ++r) {
        const glm::vec3 centre = 0.5f * (roots.roots[r].lo + roots.roots[r].hi);
        const bool inside = glm::all(glm::greaterThan(centre, room.min)) && glm::all(glm::lessThan(centre, room.max));
        const bool took = roots.roots[r].portal.corner != before[r].portal.corner;
        EXPECT_TRUE(took || !inside) << "root " << r;
        if (took) {
            EXPECT_NEAR(roots.roots[r].portal.corner.y, 0.0f, 1e-3f) << "the sun lands on the floor";
        }
    }
    RenderResult bsdf = renderForTest(ctx(), scene, 32, 32, 64, 64, true, 42, Backend::Cpu);
    RenderResult guided = renderForTest(ctx(), scene, 32, 32, 64, 64, true, 43, Backend::Cpu, s->sampler, 0,
                                        rouletteFromBounceOne);
    EXPECT_GT(guided.stats.splitCopies, 0u) << "splitting must have been tested";
    EXPECT_GT(blockStats(bsdf.film, 0, 0, 32, 32, -1).mean, 0.01) << "the sun lights the room";
    BlockComparison z = compareBlocks(bsdf.film, guided.film, 4);
    std::printf("sky-room: largest block z, bsdf vs guide with the sun patch: %.2f\n", z.largestZ);
    EXPECT_LT(z.largestZ, z.threshold());
}

// The field learns the pass's records path by path whatever the passes' sizes, and split copies' slots
// are summed in slot order: the same field and the same image, to the bit, from passes of several
// samples (the default on a film this small) and from passes of a share of one sample's pixels.
TEST_F(GuideFieldRender, GpuImageDoesNotDependOnThePassSplit) {
    const std::string scene = repoScene("corridor-1");
    auto s = fieldSampler(Sampler::Guide, scene, 96);
    auto renderWith = [&](std::uint32_t maxPathsPerPass) {
        return renderForTest(ctx(), scene, 40, 40, 16, 64, true, 37, Backend::Gpu, s->sampler, maxPathsPerPass);
    };
    RenderResult whole = renderWith(0), split = renderWith(4096);  // 240 camera paths per pass
    EXPECT_GT(whole.stats.splitCopies, 0u);
    ASSERT_TRUE(whole.guideField && split.guideField);
    EXPECT_EQ(whole.guideField->passes, 4u);
    EXPECT_EQ(whole.guideField->leaves, split.guideField->leaves);
    // Samples 0, 1-2, 3-6, 7-14 (a field pass each: the field changes only between them; the pixel trial
    // reads the film at 11, which splits 7-14) and 15.
    EXPECT_EQ(whole.stats.wavefrontPasses, 6u);
    EXPECT_EQ(split.stats.wavefrontPasses, 16u * 7u);  // 1600 pixels, 240 per pass
    EXPECT_TRUE(sameSums(whole.film, split.film));
}

// Where the trial retires the field (the Cornell box), the samples after it store no field vertex and
// never split, so their passes may hold more camera paths than a field pass (65536 at most: 40 samples
// of a 40x40 film, against the 64 a pass may hold): the image is the same bits as with one sample per
// pass. The trial ends at 111 here; of the 128 samples after it, lavapipe on 2 cores takes about 50 in
// a pass once the pass size has grown to the device's speed (13 passes in all before, 12 now; the
// size follows the device, so the test does not count them).
TEST_F(GuideFieldRender, RetiredFieldPassesGiveTheSameImage) {
    const std::string scene = repoScene("cornell-box");
    auto s = fieldSampler(Sampler::Guide, scene, 48);
    const std::uint32_t spp = FieldTrial::endSample(40 * 40) + 128;
    auto renderWith = [&](std::uint32_t maxPathsPerPass) {
        return renderForTest(ctx(), scene, 40, 40, spp, 64, true, 43, Backend::Gpu, s->sampler, maxPathsPerPass);
    };
    RenderResult large = renderWith(0);
    RenderResult small = renderWith(40 * 40 * (HOLLOW_MAX_PATH_SPLITS + 1));  // one sample per pass
    ASSERT_TRUE(large.fieldTrial.has_value());
    EXPECT_FALSE(large.fieldTrial->keepsField) << "the Cornell box's field must retire for this test";
    EXPECT_GT(small.stats.wavefrontPasses, large.stats.wavefrontPasses);
    EXPECT_TRUE(sameSums(large.film, small.film));
}

// Resumed mid-pass (after sample 4 of pass 2, samples 3 to 6) from the film, the GPU's field goes on as
// it was: the uninterrupted image to the bit (the device's float film survives its round trip through
// double exactly); relearning from nothing gives another.
TEST_F(GuideFieldRender, GpuResumedRenderEqualsUninterrupted) {
    const LoadedScene scene = loadTestScene(repoScene("corridor-1"));
    auto render = [&](std::uint32_t first, std::uint32_t count, const FilmSums* start) {
        return renderSampleRange(ctx(), scene, first, count, start, [](IntegratorSettings& s) {
            s.seed = 9;
            s.sampler = SamplerSpec{Sampler::Ppg};
            s.sampler.guidedRoulette = true;
        });
    };
    FilmSums whole = render(0, 12, nullptr);
    FilmSums firstPart = render(0, 5, nullptr);
    ASSERT_FALSE(firstPart.learned.empty()) << "the film must hold the field";
    FilmSums resumed = render(5, 7, &firstPart);
    EXPECT_TRUE(sameSums(whole, resumed));
    FilmSums relearning = firstPart;
    relearning.learned.clear();
    FilmSums relearned = render(5, 7, &relearning);
    EXPECT_FALSE(sameSums(whole, relearned))
        << "the comparison must be able to fail";
}

// Through the field's trials (guide/field_trial.h) the furnace stays exact on both backends, whatever the
// render keeps after them, the pixel trial's unguided pixels' measured samples of 7-14 and the second
// trial's measured unguided samples left out of the image (and the rest too where the field does not
// retire there): on a film of 8x8 pixels
// (unguided samples 79-110, 16 of them measured) and of 64x64 (79-94, 8 measured). A render resumed inside
// the pixel trial (16x16: 5 samples into it) or the second trial's second half (5 samples into it, and 4
// past the unguided half's middle) or after it (3 past its end: where the field retired, the GPU's kernels
// are compiled without it from the resumed render's first sample, and from the trial's end in the
// uninterrupted one) goes on exactly as the uninterrupted one.
TEST_F(GuideFieldRender, TrialKeepsTheFurnaceExactAndResumesExactly) {
    const std::string furnace = repoScene("furnace");
    auto f = fieldSampler(Sampler::Guide, furnace, 48);
    for (Backend backend : {Backend::Cpu, Backend::Gpu}) {
        for (std::uint32_t side : {8u, 64u}) {
            const std::uint32_t end = FieldTrial::endSample(side * side);
            RenderResult r = renderForTest(ctx(), furnace, side, side, end + 13, 64, true, 41, backend, f->sampler);
            ASSERT_TRUE(r.fieldTrial.has_value()) << "the render must have gone through the trial";
            ASSERT_TRUE(r.pixelTrial.has_value()) << "the render must have gone through the pixel trial";
            const std::uint32_t unguided = end - FieldTrial::kHalfSample;
            const std::uint32_t left = r.pixelTrial->decides ? 0u : r.fieldTrial->keepsField ? unguided : unguided / 2;
            const FieldTrial trial(kGpuFieldVertexCost, side * side, 41 + testSeedOffset());
            const std::uint32_t pixelTrialSamples = FieldTrial::kPixelEndSample - FieldTrial::kPixelFirstSample;
            const bool retiredAt15 = r.pixelTrial->decides && !r.pixelTrial->keepsField;
            for (std::uint32_t p = 0; p < side * side; ++p) {
                const std::uint32_t pixelTrialLeft =
                    trial.unguidedPixel(p) ? (retiredAt15 ? pixelTrialSamples / 2 : pixelTrialSamples) : 0u;
                ASSERT_EQ(r.film.sum[p].w, double(end + 13 - left - pixelTrialLeft))
                    << "the measured unguided samples are not in the image, nor, where the field stays, the others, "
                       "nor the pixel trial's unguided pixels' samples 7-14 it measured (nor the others, where the "
                       "field does not retire at 15): pixel "
                    << p;
            }
            FilmStats stats = blockStats(r.film, 0, 0, side, side, -1);
            EXPECT_NEAR(stats.mean, 2.0, sidakZThreshold(4) * stats.standardError)
                << (backend == Backend::Gpu ? "GPU " : "CPU ") << side;
        }
    }
    const LoadedScene cornell = loadTestScene(repoScene("cornell-box"));
    auto c = fieldSampler(Sampler::Guide, repoScene("cornell-box"), 48);
    for (Backend backend : {Backend::Cpu, Backend::Gpu}) {
        auto render = [&](std::uint32_t first, std::uint32_t count, const FilmSums* start) {
            return renderSampleRange(ctx(), cornell, first, count, start, [&](IntegratorSettings& s) {
                s.width = s.height = 16;
                s.seed = 12;
                s.sampler = c->sampler.spec;
                s.guide = c->sampler.guide;
            }, backend);
        };
        const std::uint32_t trialEnd = FieldTrial::endSample(16 * 16);
        const std::uint32_t middle = FieldTrial(kGpuFieldVertexCost, 16 * 16, 12).unguidedMiddle();
        const std::uint32_t end = trialEnd + 5;
        FilmSums whole = render(0, end, nullptr);
        for (std::uint32_t stop : {FieldTrial::kPixelFirstSample + 5, FieldTrial::kHalfSample + 5, middle + 4, trialEnd + 3}) {
            FilmSums firstPart = render(0, stop, nullptr);
            FilmSums resumed = render(stop, end - stop, &firstPart);
            EXPECT_TRUE(sameSums(whole, resumed)) << (backend == Backend::Gpu ? "GPU " : "CPU ") << stop;
            FilmSums forgetting = firstPart;  // the field's state without the trial's is no state of this render
            forgetting.learned.clear();
            EXPECT_FALSE(sameSums(whole, render(stop, end - stop, &forgetting))) << "the comparison must be able to fail";
        }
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
    EXPECT_TRUE(sameSums(one.film, two.film));
}

}  // namespace
}  // namespace hollow::test
