// The guide field's trial (guide/field_trial.h) on films made up sample by sample, whose halves' per-pixel
// variances and costs are known: it measures them as the bench weighs pixels, keeps the field exactly when
// its variance times cost is the smaller, follows its schedule, and goes on exactly from its state.
#include <gtest/gtest.h>

#include "guide/field_trial.h"
#include "shared/trial_pixels.h"

namespace hollow {
namespace {

constexpr std::uint32_t kPixels = 16;     // a film of one row: 16 unguided samples measured per pixel
constexpr std::uint32_t kWidePixels = 4096;  // 8 per pixel
constexpr double kFieldVertexCost = 0.6;
constexpr std::uint32_t kSeed = 3;
constexpr std::uint32_t kPixelTrialSamples = FieldTrial::kPixelEndSample - FieldTrial::kPixelFirstSample;

// One trial driven through samples first .. end - 1: every pixel of a guided sample gets mean +- guidedSpread
// (alternating by sample), of an unguided one mean +- unguidedSpread, plus lateShift from the unguided
// half's middle on, and in the pixel trial a guided pixel mean +- pixelGuidedSpread; each sample counts its
// rays. Samples before the pixel trial are all the mean, so that every pixel's mean is the mean whichever
// samples leave the film. By default the pixel trial leaves the verdict to the second trial: its guided
// pixels are no better per sample, at twice the cost.
struct TrialRun {
    explicit TrialRun(std::uint32_t pixels = kPixels) : trial(kFieldVertexCost, pixels, kSeed), film(emptyFilm(pixels, 1)) {}

    FieldTrial trial;
    FilmSums film;
    RenderStats stats;
    double mean = 0.5, guidedSpread = 0.1, unguidedSpread = 0.2, pixelGuidedSpread = 0.2, lateShift = 0.0;
    std::uint64_t guidedRays = 7, unguidedRays = 5, shadowRays = 2;
    double meanAtPixelEnd = 0.0, meanAtHalf = 0.0, meanAtEnd = 0.0;  // the film's pixel mean where the halves end

    double valueAt(std::uint32_t i, std::uint32_t p, GuideStage stage) const {
        if (i < FieldTrial::kPixelFirstSample) return mean;
        const bool guided = stage == GuideStage::Fixed || (stage == GuideStage::PixelTrial && !trial.unguidedPixel(p));
        const double spread = !guided ? unguidedSpread : stage == GuideStage::PixelTrial ? pixelGuidedSpread : guidedSpread;
        return mean + ((i & 1u) ? spread : -spread) + (!guided && i >= trial.unguidedMiddle() ? lateShift : 0.0);
    }

    void run(std::uint32_t first, std::uint32_t end) {
        for (std::uint32_t i = first; i < end; ++i) {
            if (i == FieldTrial::kPixelEndSample) meanAtPixelEnd = film.sum[0].x / film.sum[0].w;
            if (i == FieldTrial::kHalfSample) meanAtHalf = film.sum[0].x / film.sum[0].w;
            if (i == trial.endSample()) meanAtEnd = film.sum[0].x / film.sum[0].w;
            if (trial.readsFilm(i)) {
                if (std::optional<FilmSums> goOnFrom = trial.beforeSample(i, film)) film = *goOnFrom;
            }
            const GuideStage stage = trial.stage(i);
            const RenderStats before = stats;
            const std::uint32_t pixels = std::uint32_t(film.sum.size());
            for (std::uint32_t p = 0; p < pixels; ++p) {
                std::uint64_t nonFinite = 0;
                addSample(film, p, glm::vec3(float(valueAt(i, p, stage))), nonFinite);
                const bool unguidedPixel = stage == GuideStage::PixelTrial && trial.unguidedPixel(p);
                const bool guided = stage == GuideStage::Fixed || (stage == GuideStage::PixelTrial && !unguidedPixel);
                const std::uint64_t rays = guided ? guidedRays : unguidedRays;
                stats.cameraPaths++;
                stats.rays += rays;
                stats.shadowRays += shadowRays;
                if (unguidedPixel) {
                    stats.trialPixels.cameraPaths++;
                    stats.trialPixels.rays += rays;
                    stats.trialPixels.shadowRays += shadowRays;
                }
            }
            trial.afterSample(i, before, stats);
        }
    }

    std::uint32_t unguidedPixels() const {
        std::uint32_t n = 0;
        for (std::size_t p = 0; p < film.sum.size(); ++p) n += trial.unguidedPixel(p) ? 1u : 0u;
        return n;
    }
};

// The bench's relative weight of a pixel at the image's mean (exposed to 0.18, the film's mean filmMean),
// times the exposure squared, times the sample variance of n samples alternating mean +- spread (in
// floats, as the film adds them).
double expectedVariance(double filmMean, double mean, double spread, double n) {
    const double high = double(float(mean + spread)), low = double(float(mean - spread));
    const double half = n / 2.0;
    const double variance = (half * (high * high + low * low) - (half * (high + low)) * (half * (high + low)) / n) / (n - 1.0);
    const double exposure = 0.18 / filmMean;
    return exposure * exposure * variance / (0.18 * 0.18 + 0.01);
}

// About 32768 unguided samples measured over the film, 2 to 16 per pixel, fixed by its size.
TEST(FieldTrial, MeasuresMoreSamplesPerPixelOnSmallerFilms) {
    EXPECT_EQ(FieldTrial::measuredPerPixel(1), 16u);
    EXPECT_EQ(FieldTrial::measuredPerPixel(2048), 16u);
    EXPECT_EQ(FieldTrial::measuredPerPixel(3000), 11u);  // 10.9, rounded up
    EXPECT_EQ(FieldTrial::measuredPerPixel(64 * 64), 8u);
    EXPECT_EQ(FieldTrial::measuredPerPixel(128 * 128), 2u);
    EXPECT_EQ(FieldTrial::measuredPerPixel(3840 * 2160), 2u);
    EXPECT_EQ(FieldTrial::endSample(64 * 64), FieldTrial::kHalfSample + 16u);
    EXPECT_EQ(FieldTrial(kFieldVertexCost, 64 * 64, kSeed).unguidedMiddle(), FieldTrial::kHalfSample + 8u);
}

// The pixel trial renders about 32768 samples unguided (8 per pixel), at most half the pixels, drawn by a
// hash: the share of pixels drawn is within 4 standard deviations of it.
TEST(FieldTrial, DrawsItsUnguidedPixelsByTheirShare) {
    ASSERT_EQ(kPixelTrialSamples, 8u);
    EXPECT_EQ(gpu::trialPixelShare(1), 0.5f);
    EXPECT_EQ(gpu::trialPixelShare(64 * 64), 0.5f);
    EXPECT_EQ(gpu::trialPixelShare(128 * 128), 0.25f);
    EXPECT_EQ(gpu::trialPixelShare(256 * 256), 0.0625f);
    EXPECT_FLOAT_EQ(gpu::trialPixelShare(1920 * 1080), 32768.0f / (8.0f * 1920.0f * 1080.0f));
    for (std::uint32_t side : {64u, 256u}) {
        const std::uint32_t pixels = side * side;
        const double share = gpu::trialPixelShare(pixels);
        const FieldTrial trial(kFieldVertexCost, pixels, kSeed);
        std::uint32_t drawn = 0;
        for (std::uint32_t p = 0; p < pixels; ++p) drawn += trial.unguidedPixel(p) ? 1u : 0u;
        EXPECT_NEAR(double(drawn), share * pixels, 4.0 * std::sqrt(pixels * share * (1.0 - share))) << side;
        EXPECT_EQ(gpu::trialPixelUnguided(float(share), kSeed, 7u), trial.unguidedPixel(7)) << "the kernels' draw";
    }
    EXPECT_FALSE(gpu::trialPixelUnguided(0.0f, kSeed, 7u)) << "no trial, no unguided pixel";
}

// Each set of the pixel trial's pixels measured, the guided ones on their 8 samples, the unguided ones on 4
// of them: guided at a quarter of the unguided variance, which keeps the field from sample 15 on without a
// second trial.
TEST(FieldTrial, PixelTrialMeasuresBothSetsAndKeepsAClearCut) {
    for (std::uint32_t pixels : {kPixels, kWidePixels}) {
        TrialRun run(pixels);
        ASSERT_GT(run.unguidedPixels(), 0u);
        ASSERT_LT(run.unguidedPixels(), pixels);
        run.pixelGuidedSpread = 0.1;
        run.run(0, FieldTrial::kPixelEndSample + 1);
        ASSERT_TRUE(run.trial.pixelVerdict().has_value());
        const TrialVerdict& v = *run.trial.pixelVerdict();
        EXPECT_NEAR(v.guided.variance / expectedVariance(run.meanAtPixelEnd, 0.5, 0.1, kPixelTrialSamples), 1.0, 1e-6)
            << pixels;
        EXPECT_NEAR(v.unguided.variance / expectedVariance(run.meanAtPixelEnd, 0.5, 0.2, kPixelTrialSamples / 2), 1.0, 1e-6)
            << pixels;
        EXPECT_DOUBLE_EQ(v.guided.cost, 7.0 * (1.0 + kFieldVertexCost) + 0.5 * 2.0);
        EXPECT_DOUBLE_EQ(v.unguided.cost, 5.0 + 0.5 * 2.0);
        EXPECT_TRUE(v.keepsField && v.decides);
        ASSERT_TRUE(run.trial.verdict().has_value());
        EXPECT_EQ(run.trial.verdict()->sample, FieldTrial::kPixelEndSample);
        run.run(FieldTrial::kPixelEndSample + 1, 200);
        EXPECT_EQ(run.trial.verdict()->sample, FieldTrial::kPixelEndSample) << "no second trial";
        for (std::uint32_t i : {FieldTrial::kPixelEndSample, 63u, FieldTrial::kHalfSample, 199u}) {
            EXPECT_EQ(run.trial.stage(i), GuideStage::Fixed) << i;
        }
    }
}

// No better per sample at 1.23x the cost (4 rays a guided sample against 5): the field retires at
// sample 15, and of the unguided pixels' samples 7-14 those not measured stay in the film (of pixels with
// x + y even 11-14, of the others 7-10).
TEST(FieldTrial, PixelTrialRetiresWhereGuidingDoesNotPayAndCostsLittleMore) {
    TrialRun run;
    run.guidedRays = 4;
    run.run(0, FieldTrial::kPixelFirstSample);
    const FilmSums beforeTrial = run.film;
    run.run(FieldTrial::kPixelFirstSample, FieldTrial::kPixelMiddleSample);
    const FilmSums atMiddle = run.film;
    run.run(FieldTrial::kPixelMiddleSample, FieldTrial::kPixelEndSample);
    const FilmSums atEnd = run.film;
    std::optional<FilmSums> goOnFrom = run.trial.beforeSample(FieldTrial::kPixelEndSample, run.film);
    ASSERT_TRUE(goOnFrom.has_value());
    ASSERT_TRUE(run.trial.retired());
    EXPECT_TRUE(run.trial.pixelVerdict()->decides);
    for (std::uint32_t p = 0; p < kPixels; ++p) {
        const FilmSums& keptFrom = p % 2 == 0 ? atMiddle : beforeTrial;  // one row: x + y = p
        const FilmSums& keptTo = p % 2 == 0 ? atEnd : atMiddle;
        glm::dvec4 sum = atEnd.sum[p], squares = atEnd.squares[p];
        if (run.trial.unguidedPixel(p)) {
            sum = beforeTrial.sum[p] + (keptTo.sum[p] - keptFrom.sum[p]);
            squares = beforeTrial.squares[p] + (keptTo.squares[p] - keptFrom.squares[p]);
            EXPECT_EQ(goOnFrom->sum[p].w, FieldTrial::kPixelEndSample - kPixelTrialSamples / 2) << p;
        }
        EXPECT_EQ(goOnFrom->sum[p], sum) << p;
        EXPECT_EQ(goOnFrom->squares[p], squares) << p;
    }
    EXPECT_EQ(run.trial.stage(FieldTrial::kPixelEndSample), GuideStage::Unguided);
    EXPECT_EQ(run.trial.stage(100000), GuideStage::Unguided);
}

// Where guided samples cost far more (twice, with no cut in variance; or 3.4x with a 10 % cut), the pixel
// trial leaves the verdict to the second trial, and still drops its unguided pixels' samples.
TEST(FieldTrial, PixelTrialLeavesDearGuidingToTheSecondTrial) {
    for (std::uint64_t guidedRays : {7u, 12u}) {
        TrialRun run;
        run.guidedRays = guidedRays;
        run.pixelGuidedSpread = guidedRays == 7u ? 0.2 : 0.2 * std::sqrt(0.9);
        run.run(0, FieldTrial::kPixelEndSample + 1);
        ASSERT_TRUE(run.trial.pixelVerdict().has_value());
        EXPECT_FALSE(run.trial.pixelVerdict()->decides) << guidedRays;
        EXPECT_FALSE(run.trial.verdict().has_value()) << guidedRays;
        for (std::uint32_t p = 0; p < kPixels; ++p) {
            const double samples = FieldTrial::kPixelEndSample + 1 - (run.trial.unguidedPixel(p) ? kPixelTrialSamples : 0.0);
            EXPECT_EQ(run.film.sum[p].w, samples) << p;
        }
        run.run(FieldTrial::kPixelEndSample + 1, run.trial.endSample() + 1);
        ASSERT_TRUE(run.trial.verdict().has_value());
        EXPECT_EQ(run.trial.verdict()->sample, run.trial.endSample());
    }
}

// The pixel trial's unguided pixels give no records: the others' count for them too.
TEST(FieldTrial, PixelTrialRecordsCountForItsUnguidedPixels) {
    TrialRun run;
    run.run(0, FieldTrial::kPixelFirstSample + 1);
    EXPECT_EQ(run.trial.recordWeight(FieldTrial::kPixelFirstSample - 1), 1.0);
    const double weight = 1.0 / (1.0 - double(gpu::trialPixelShare(kPixels)));
    EXPECT_EQ(run.trial.recordWeight(FieldTrial::kPixelFirstSample), weight);
    EXPECT_EQ(run.trial.recordWeight(FieldTrial::kPixelEndSample - 1), weight);
    EXPECT_GT(weight, 1.0);
    EXPECT_EQ(run.trial.recordWeight(FieldTrial::kPixelEndSample), 1.0);
}

TEST(FieldTrial, MeasuresBothHalvesAndKeepsTheCheaperError) {
    for (std::uint32_t pixels : {kPixels, kWidePixels}) {
        TrialRun run(pixels);
        const std::uint32_t end = run.trial.endSample();
        run.run(0, end + 1);
        ASSERT_TRUE(run.trial.verdict().has_value());
        const TrialVerdict& v = *run.trial.verdict();
        // Within the float rounding of the luminance the exposure is taken from (shared/sampling.h).
        // The guided half: all its samples; the unguided one: those measured of each pixel.
        const double guided = FieldTrial::kHalfSample - FieldTrial::kFirstSample;
        const double measured = FieldTrial::measuredPerPixel(pixels);
        EXPECT_NEAR(v.guided.variance / expectedVariance(run.meanAtHalf, 0.5, 0.1, guided), 1.0, 1e-6) << pixels;
        EXPECT_NEAR(v.unguided.variance / expectedVariance(run.meanAtEnd, 0.5, 0.2, measured), 1.0, 1e-6) << pixels;
        EXPECT_DOUBLE_EQ(v.guided.cost, 7.0 * (1.0 + kFieldVertexCost) + 0.5 * 2.0);
        EXPECT_DOUBLE_EQ(v.unguided.cost, 5.0 + 0.5 * 2.0);
        // Guided: a quarter of the variance at 12.2 / 6 of the cost.
        EXPECT_TRUE(v.keepsField);
        EXPECT_EQ(v.sample, end);
        EXPECT_EQ(run.trial.stage(end), GuideStage::Fixed);

        // Guided at 3.2x the cost (12 rays a sample against 5) and this share of the unguided variance.
        auto costlyAt = [&](double varianceShare) {
            TrialRun r(pixels);
            r.guidedSpread = 0.2 * std::sqrt(varianceShare);
            r.guidedRays = 12;
            r.run(0, end + 1);
            return r;
        };
        TrialRun costly = costlyAt(0.9);
        ASSERT_TRUE(costly.trial.verdict().has_value());
        EXPECT_FALSE(costly.trial.verdict()->keepsField);
        EXPECT_EQ(costly.trial.stage(end), GuideStage::Unguided);
        EXPECT_EQ(costly.trial.stage(100000), GuideStage::Unguided);

        TrialRun cut = costlyAt(0.65);  // a cut too large to retire on
        ASSERT_TRUE(cut.trial.verdict().has_value());
        EXPECT_TRUE(cut.trial.verdict()->keepsField);

        TrialRun smallCut = costlyAt(0.75);  // the Cornell box's case: retires
        ASSERT_TRUE(smallCut.trial.verdict().has_value());
        EXPECT_FALSE(smallCut.trial.verdict()->keepsField);
    }
}

// Where the trial ends, the render goes on from the film before the unguided half: those samples only measured.
TEST(FieldTrial, GivesBackTheFilmBeforeTheUnguidedHalf) {
    TrialRun run;
    run.run(0, FieldTrial::kHalfSample);
    const FilmSums beforeUnguided = run.film;
    run.run(FieldTrial::kHalfSample, run.trial.endSample());
    std::optional<FilmSums> goOnFrom = run.trial.beforeSample(run.trial.endSample(), run.film);
    ASSERT_TRUE(goOnFrom.has_value());
    EXPECT_EQ(goOnFrom->sum, beforeUnguided.sum);
    EXPECT_EQ(goOnFrom->squares, beforeUnguided.squares);
    EXPECT_FALSE(run.trial.beforeSample(run.trial.endSample(), run.film).has_value()) << "only once";
}

// Where the field retires, each pixel keeps the unguided samples the trial did not measure: of pixels with
// x + y even the later ones (which the late shift marks), of the others the earlier ones.
TEST(FieldTrial, WhereTheFieldRetiresKeepsTheUnguidedSamplesItDidNotMeasure) {
    for (std::uint32_t pixels : {kPixels, kWidePixels}) {
        TrialRun run(pixels);
        run.guidedSpread = 0.2;  // no better per sample, and dearer
        run.guidedRays = 12;
        run.lateShift = 0.25;
        run.run(0, FieldTrial::kHalfSample);
        const FilmSums beforeUnguided = run.film;
        run.run(FieldTrial::kHalfSample, run.trial.endSample());
        std::optional<FilmSums> goOnFrom = run.trial.beforeSample(run.trial.endSample(), run.film);
        ASSERT_TRUE(goOnFrom.has_value());
        ASSERT_TRUE(run.trial.retired());
        const double high = double(float(0.5 + 0.2)), low = double(float(0.5 - 0.2));
        const double lateHigh = double(float(0.75 + 0.2)), lateLow = double(float(0.75 - 0.2));
        const double kept = FieldTrial::measuredPerPixel(pixels);  // as many as were measured
        for (std::uint32_t p = 0; p < pixels; ++p) {
            const bool even = p % 2 == 0;  // one row: x + y = p
            const double keptSum = kept / 2.0 * (even ? lateHigh + lateLow : high + low);
            ASSERT_EQ(goOnFrom->sum[p].w, beforeUnguided.sum[p].w + kept) << pixels << " " << p;
            ASSERT_NEAR(goOnFrom->sum[p].x, beforeUnguided.sum[p].x + keptSum, 1e-9) << pixels << " " << p;
        }
    }
}

TEST(FieldTrial, RendersItsUnguidedSamplesOnlyWhenItSawWhereTheyBegan) {
    TrialRun run;
    run.run(0, FieldTrial::kPixelFirstSample + 1);
    EXPECT_EQ(run.trial.stage(FieldTrial::kPixelFirstSample), GuideStage::PixelTrial);
    run.run(FieldTrial::kPixelFirstSample + 1, FieldTrial::kHalfSample + 1);
    for (std::uint32_t i : {0u, FieldTrial::kPixelFirstSample - 1, FieldTrial::kPixelEndSample, 62u, FieldTrial::kFirstSample,
                            FieldTrial::kHalfSample - 1}) {
        EXPECT_EQ(run.trial.stage(i), GuideStage::Fixed) << i;
    }
    EXPECT_EQ(run.trial.stage(FieldTrial::kHalfSample), GuideStage::Unguided);
    EXPECT_EQ(run.trial.stage(run.trial.endSample() - 1), GuideStage::Unguided);

    TrialRun pixelShard;  // begun within the pixel trial: never sees its first sample
    pixelShard.run(FieldTrial::kPixelFirstSample + 2, 40);
    EXPECT_EQ(pixelShard.trial.stage(FieldTrial::kPixelFirstSample + 2), GuideStage::Fixed);
    EXPECT_FALSE(pixelShard.trial.pixelVerdict().has_value());

    TrialRun shard;  // begun within the second trial: never sees sample 63, so nothing to compare
    shard.run(70, shard.trial.endSample() + 1);
    EXPECT_EQ(shard.trial.stage(FieldTrial::kHalfSample), GuideStage::Fixed);
    EXPECT_FALSE(shard.trial.verdict().has_value());
    EXPECT_EQ(shard.trial.stage(shard.trial.endSample()), GuideStage::Fixed);
}

// Stops before, inside and after each half (the film is 16 pixels: 2 x 16 unguided samples).
TEST(FieldTrial, GoesOnExactlyFromItsState) {
    const FieldTrial trial(kFieldVertexCost, kPixels, kSeed);
    const std::uint32_t middle = trial.unguidedMiddle(), end = trial.endSample();
    ASSERT_EQ(middle, FieldTrial::kHalfSample + 16u);
    for (std::uint32_t stop : {FieldTrial::kPixelFirstSample + 3, FieldTrial::kPixelMiddleSample,
                               FieldTrial::kPixelMiddleSample + 2, FieldTrial::kPixelEndSample, FieldTrial::kFirstSample + 1,
                               FieldTrial::kHalfSample, FieldTrial::kHalfSample + 5, middle, middle + 4, end}) {
        TrialRun whole, first;
        whole.guidedSpread = first.guidedSpread = 0.15;
        whole.run(0, end + 13);
        first.run(0, stop);
        TrialRun resumed;
        resumed.guidedSpread = 0.15;
        resumed.film = first.film;
        resumed.stats = first.stats;
        resumed.trial.restore(first.trial.state());
        resumed.run(stop, end + 13);
        ASSERT_TRUE(whole.trial.verdict() && resumed.trial.verdict()) << stop;
        EXPECT_EQ(whole.trial.verdict()->guided.variance, resumed.trial.verdict()->guided.variance) << stop;
        EXPECT_EQ(whole.trial.verdict()->unguided.variance, resumed.trial.verdict()->unguided.variance) << stop;
        EXPECT_EQ(whole.trial.verdict()->unguided.cost, resumed.trial.verdict()->unguided.cost) << stop;
        ASSERT_TRUE(whole.trial.pixelVerdict() && resumed.trial.pixelVerdict()) << stop;
        EXPECT_EQ(whole.trial.pixelVerdict()->unguided.variance, resumed.trial.pixelVerdict()->unguided.variance) << stop;
        EXPECT_EQ(whole.trial.pixelVerdict()->guided.cost, resumed.trial.pixelVerdict()->guided.cost) << stop;
        EXPECT_EQ(whole.film.sum, resumed.film.sum) << stop;
        EXPECT_EQ(whole.trial.state(), resumed.trial.state()) << stop;
    }
}

TEST(FieldTrial, RefusesBytesThatAreNotItsState) {
    TrialRun run;
    run.run(0, 100);
    const std::string state = run.trial.state();
    FieldTrial trial(kFieldVertexCost, kPixels, kSeed);
    EXPECT_THROW(trial.restore(state.substr(0, state.size() - 1)), std::runtime_error);
    EXPECT_THROW(trial.restore(state + "x"), std::runtime_error);
    EXPECT_THROW(trial.restore(std::string(1, char(64))), std::runtime_error);  // unknown parts
    EXPECT_THROW(trial.restore(std::string(1, char(16))), std::runtime_error);  // a pixel verdict without its bytes
    EXPECT_THROW(trial.restore(std::string(1, char(8))), std::runtime_error);   // a middle without a start
    EXPECT_THROW(trial.restore(std::string(1, char(32))), std::runtime_error);  // trial pixel counts without a start
    EXPECT_FALSE(trial.verdict().has_value()) << "a refused state leaves the trial as it was";
    trial.restore(state);
    EXPECT_EQ(trial.state(), state);
}

}  // namespace
}  // namespace hollow
