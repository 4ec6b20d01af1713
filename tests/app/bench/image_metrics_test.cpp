// The benchmark's metrics against hand-computable cases: 8-bit MSE, the exposure, the reference noise
// floor (against the actual error of synthetic noisy references) and the time-to-MSE interpolation.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "app/bench/convergence.h"
#include "app/bench/image_metrics.h"

namespace hollow {
namespace {

// The linear value whose sRGB encoding is exactly v / 255.
float linearOf8Bit(int v) {
    float s = float(v) / 255.0f;
    return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

Image constant(std::uint32_t w, std::uint32_t h, float v) {
    Image image;
    image.width = w;
    image.height = h;
    image.pixels.assign(std::size_t(w) * h, glm::vec3(v));
    return image;
}

TEST(ImageMetrics, Mse8BitCountsEightBitSteps) {
    Image reference = constant(8, 8, linearOf8Bit(100));
    Image image = reference;
    for (std::size_t i = 0; i < image.pixels.size(); i += 2) {
        image.pixels[i] = glm::vec3(linearOf8Bit(110));  // half the pixels 10 steps up
    }
    EXPECT_DOUBLE_EQ(mse8Bit(reference, reference, Tonemap{}), 0.0);
    EXPECT_DOUBLE_EQ(mse8Bit(image, reference, Tonemap{}), 50.0);
    EXPECT_THROW(mse8Bit(constant(4, 4, 0.0f), reference, Tonemap{}), std::runtime_error);
}

TEST(ImageMetrics, ExposureMapsTheMeanLuminanceToMiddleGrey) {
    Image image = constant(16, 16, 0.0f);
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        image.pixels[i] = glm::vec3(0.08f);  // a quarter of the pixels lit: mean 0.02
    }
    EXPECT_FLOAT_EQ(tonemapFor(image).exposure, 0.18f / 0.02f);
    EXPECT_FLOAT_EQ(tonemapFor(constant(4, 4, 0.0f)).exposure, 1.0f) << "a black reference";
}

// The floor estimated from two halves of a reference predicts the reference's actual error against the
// truth: exactly in expectation for the linear relative MSE, closely for the clamped 8-bit MSE, with
// noise that has a few outliers.
TEST(ImageMetrics, NoiseFloorFromHalvesPredictsTheReferenceError) {
    const std::uint32_t w = 64, h = 64;
    Image truth = constant(w, h, 0.0f);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> level(0.05f, 0.5f), unit(0.0f, 1.0f);
    for (glm::vec3& p : truth.pixels) {
        p = glm::vec3(level(rng), level(rng), level(rng));
    }
    // One "half": the truth plus zero-mean noise; 1% of the values are outliers four times larger.
    auto half = [&]() {
        Image image = truth;
        std::normal_distribution<float> normal;
        for (glm::vec3& p : image.pixels) {
            for (int c = 0; c < 3; ++c) {
                float sigma = 0.1f * p[c] * (unit(rng) < 0.01f ? 4.0f : 1.0f);
                p[c] += sigma * normal(rng);
            }
        }
        return image;
    };
    Tonemap t;
    double predicted8 = 0.0, predictedRel = 0.0, actual8 = 0.0, actualRel = 0.0;
    const int trials = 8;
    for (int k = 0; k < trials; ++k) {
        Image a = half(), b = half(), whole = a;
        for (std::size_t i = 0; i < whole.pixels.size(); ++i) whole.pixels[i] = 0.5f * (a.pixels[i] + b.pixels[i]);
        NoiseFloor f = noiseFloorFromHalves(a, b, t);
        predicted8 += f.mse8Bit / trials;
        predictedRel += f.relativeMse / trials;
        actual8 += mse8Bit(whole, truth, t) / trials;
        actualRel += relativeMse(whole, truth, t) / trials;
    }
    std::printf("actual / predicted: relative MSE %.4f, 8-bit MSE %.4f\n", actualRel / predictedRel,
                actual8 / predicted8);
    // Outliers make each estimate noisier than Gaussian noise would; 8 x 12288 values keep it within ~3%.
    EXPECT_NEAR(actualRel / predictedRel, 1.0, 0.08);
    // The 8-bit estimate is biased, not just noisy: clamping bounds a half's outliers more than the
    // whole's (halved) ones. It is an approximation, good to ~10% with this much tail.
    EXPECT_NEAR(actual8 / predicted8, 1.0, 0.15) << "8-bit rounding and clamping";
}

// A run measured against a noisy reference, less the reference's floor, is the run's error against the
// truth: the equal-time ratios the bench reports (here the run is four times as noisy as each half).
TEST(ImageMetrics, MeasuredErrorLessTheFloorIsTheErrorAgainstTheTruth) {
    const std::uint32_t w = 64, h = 64;
    Image truth = constant(w, h, 0.0f);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> level(0.05f, 0.5f);
    for (glm::vec3& p : truth.pixels) p = glm::vec3(level(rng), level(rng), level(rng));
    auto noisy = [&](float relativeSigma) {
        Image image = truth;
        std::normal_distribution<float> normal;
        for (glm::vec3& p : image.pixels) {
            for (int c = 0; c < 3; ++c) p[c] += relativeSigma * p[c] * normal(rng);
        }
        return image;
    };
    Tonemap t;
    double estimated = 0.0, actual = 0.0, measured = 0.0;
    const int trials = 8;
    for (int k = 0; k < trials; ++k) {
        Image a = noisy(0.1f), b = noisy(0.1f), whole = a, run = noisy(0.4f);
        for (std::size_t i = 0; i < whole.pixels.size(); ++i) whole.pixels[i] = 0.5f * (a.pixels[i] + b.pixels[i]);
        double m = relativeMse(run, whole, t);
        measured += m / trials;
        estimated += errorAgainstTruth(m, noiseFloorFromHalves(a, b, t).relativeMse) / trials;
        actual += relativeMse(run, truth, t) / trials;
    }
    std::printf("measured / actual %.4f, estimated / actual %.4f\n", measured / actual, estimated / actual);
    EXPECT_GT(measured / actual, 1.02) << "the reference's noise is in what is measured";
    // What is left is the reference in the denominator, (x - r)^2 / r^2: its noise inflates every term by
    // about 1 + 3 x its relative variance (0.005 here), the floor's as well as the run's.
    EXPECT_NEAR(estimated / actual, 1.0, 0.025);
}

// The floor falls as 1 / spp: the suggested reference has it at most a quarter of the error, and is the
// least power of two doubling of the current spp that does. Door-ajar at 128x128 had a 4096-spp floor of
// 0.0199 against guide+nee's 0.0174 (its measured 0.0373 less the floor).
TEST(ImageMetrics, ReferenceSppForFloorPutsTheFloorUnderAQuarter) {
    EXPECT_EQ(referenceSppForFloor(4096, 0.01, 0.02), 8192u);
    const std::uint32_t doorAjar = referenceSppForFloor(4096, 0.0199, 0.0174);
    EXPECT_EQ(doorAjar, 32768u);
    EXPECT_LE(0.0199 * 4096.0 / doorAjar, 0.25 * 0.0174);
    EXPECT_GT(0.0199 * 4096.0 / (doorAjar / 2), 0.25 * 0.0174) << "the least power of two that does";
    EXPECT_EQ(referenceSppForFloor(4096, 0.001, 0.1), 4096u) << "already under a quarter";
    EXPECT_EQ(referenceSppForFloor(4096, 0.01, 0.0), 4096u) << "no error to compare with";
    EXPECT_EQ(referenceSppForFloor(4096, 0.01, -0.001), 4096u);
}

TEST(Convergence, SecondsToReachInterpolatesLogLog) {
    std::vector<ConvergencePoint> curve;
    for (double t : {1.0, 2.0, 4.0, 8.0}) {
        curve.push_back({std::uint32_t(t), t, 1000.0 / t, 0.0});  // MSE ~ 1/t, a line in log-log
    }
    EXPECT_NEAR(secondsToReach(curve, 300.0), 1000.0 / 300.0, 1e-9);
    EXPECT_DOUBLE_EQ(secondsToReach(curve, 2000.0), 1.0);
    EXPECT_LT(secondsToReach(curve, 100.0), 0.0) << "never reached";
}

}  // namespace
}  // namespace hollow
