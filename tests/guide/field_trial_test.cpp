// The guide field's trial (guide/field_trial.h) on films made up sample by sample, whose halves' per-pixel
// variances and costs are known: it measures them as the bench weighs pixels, keeps the field exactly when
// its variance times cost is the smaller, follows its schedule, and goes on exactly from its state.
#include <gtest/gtest.h>

#include "guide/field_trial.h"

namespace hollow {
namespace {

constexpr std::uint32_t kPixels = 16;     // a film of one row: 16 unguided samples measured per pixel
constexpr std::uint32_t kWidePixels = 4096;  // 8 per pixel
constexpr double kFieldVertexCost = 0.6;

// One trial driven through samples first .. end - 1: every pixel of a guided sample gets mean +- guidedSpread
// (alternating by sample), of an unguided one mean +- unguidedSpread, plus lateShift from the unguided
// half's middle on; each sample counts its rays.
struct TrialRun {
    explicit TrialRun(std::uint32_t pixels = kPixels) : trial(kFieldVertexCost, pixels), film(emptyFilm(pixels, 1)) {}

    FieldTrial trial;
    FilmSums film;
    RenderStats stats;
    double mean = 0.5, guidedSpread = 0.1, unguidedSpread = 0.2, lateShift = 0.0;
    std::uint64_t guidedRays = 7, unguidedRays = 5, shadowRays = 2;
    double meanAtHalf = 0.0, meanAtEnd = 0.0;  // the film's pixel mean where the halves end

    void run(std::uint32_t first, std::uint32_t end) {
        for (std::uint32_t i = first; i < end; ++i) {
            if (i == FieldTrial::kHalfSample) meanAtHalf = film.sum[0].x / film.sum[0].w;
            if (i == trial.endSample()) meanAtEnd = film.sum[0].x / film.sum[0].w;
            if (trial.readsFilm(i)) {
                if (std::optional<FilmSums> goOnFrom = trial.beforeSample(i, film)) film = *goOnFrom;
            }
            const bool guided = trial.guided(i);
            const double spread = guided ? guidedSpread : unguidedSpread;
            const double x = mean + ((i & 1u) ? spread : -spread) +
                             (!guided && i >= trial.unguidedMiddle() ? lateShift : 0.0);
            const RenderStats before = stats;
            const std::uint64_t pixels = film.sum.size();
            for (std::uint32_t p = 0; p < pixels; ++p) {
                std::uint64_t nonFinite = 0;
                addSample(film, p, glm::vec3(float(x)), nonFinite);
            }
            stats.cameraPaths += pixels;
            stats.rays += pixels * (guided ? guidedRays : unguidedRays);
            stats.shadowRays += pixels * shadowRays;
            trial.afterSample(i, before, stats);
        }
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
    EXPECT_EQ(FieldTrial(kFieldVertexCost, 64 * 64).unguidedMiddle(), FieldTrial::kHalfSample + 8u);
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
        EXPECT_TRUE(run.trial.guided(end));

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
        EXPECT_FALSE(costly.trial.guided(end));
        EXPECT_FALSE(costly.trial.guided(100000));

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

TEST(FieldTrial, RendersItsSecondHalfUnguidedOnlyWhenItSawTheFirst) {
    TrialRun run;
    run.run(0, FieldTrial::kHalfSample + 1);
    for (std::uint32_t i : {0u, 62u, FieldTrial::kFirstSample, FieldTrial::kHalfSample - 1}) {
        EXPECT_TRUE(run.trial.guided(i)) << i;
    }
    EXPECT_FALSE(run.trial.guided(FieldTrial::kHalfSample));
    EXPECT_FALSE(run.trial.guided(run.trial.endSample() - 1));

    TrialRun shard;  // begun within the trial: never sees sample 63, so nothing to compare
    shard.run(70, shard.trial.endSample() + 1);
    EXPECT_TRUE(shard.trial.guided(FieldTrial::kHalfSample));
    EXPECT_FALSE(shard.trial.verdict().has_value());
    EXPECT_TRUE(shard.trial.guided(shard.trial.endSample()));
}

// Stops before, inside and after each half (the film is 16 pixels: 2 x 16 unguided samples).
TEST(FieldTrial, GoesOnExactlyFromItsState) {
    const FieldTrial trial(kFieldVertexCost, kPixels);
    const std::uint32_t middle = trial.unguidedMiddle(), end = trial.endSample();
    ASSERT_EQ(middle, FieldTrial::kHalfSample + 16u);
    for (std::uint32_t stop : {FieldTrial::kFirstSample + 1, FieldTrial::kHalfSample, FieldTrial::kHalfSample + 5,
                               middle, middle + 4, end}) {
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
        EXPECT_EQ(whole.trial.state(), resumed.trial.state()) << stop;
    }
}

TEST(FieldTrial, RefusesBytesThatAreNotItsState) {
    TrialRun run;
    run.run(0, 100);
    const std::string state = run.trial.state();
    FieldTrial trial(kFieldVertexCost, kPixels);
    EXPECT_THROW(trial.restore(state.substr(0, state.size() - 1)), std::runtime_error);
    EXPECT_THROW(trial.restore(state + "x"), std::runtime_error);
    EXPECT_THROW(trial.restore(std::string(1, char(16))), std::runtime_error);
    EXPECT_THROW(trial.restore(std::string(1, char(8))), std::runtime_error);  // a middle without a start
    EXPECT_FALSE(trial.verdict().has_value()) << "a refused state leaves the trial as it was";
    trial.restore(state);
    EXPECT_EQ(trial.state(), state);
}

}  // namespace
}  // namespace hollow
