// The benchmark's metrics against hand-computable cases: 8-bit MSE, the exposure, the reference noise
// floor (against the measured error of synthetic noisy images) and the time-to-MSE interpolation.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "convergence.h"
#include "image_metrics.h"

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

TEST(ImageMetrics, ExposureMapsTheLogAverageToMiddleGrey) {
    Tonemap t = tonemapFor(constant(16, 16, 0.02f));
    EXPECT_NEAR(t.exposure * 0.02f, 0.18f, 0.18f * 0.01f);
}

TEST(ImageMetrics, VarianceOfMeanFromRunningSums) {
    FilmSums film;
    film.width = film.height = 1;
    film.sum = {glm::vec4(1.0f + 3.0f, 2.0f + 2.0f, 0.0f, 2.0f)};  // samples 1 and 3; 2 and 2; 0 and 0
    film.squares = {glm::vec4(1.0f + 9.0f, 8.0f, 0.0f, 0.0f)};
    Image v = varianceOfMean(film);
    EXPECT_FLOAT_EQ(v.pixels[0].x, 1.0f);  // sample variance 2, over 2 samples
    EXPECT_FLOAT_EQ(v.pixels[0].y, 0.0f);
    EXPECT_FLOAT_EQ(v.pixels[0].z, 0.0f);
}

// Images drawn around the reference with the variance the floor is computed from have, on average, the
// error the floor predicts: exactly for the linear relative MSE, to the delta method's accuracy for 8-bit.
TEST(ImageMetrics, NoiseFloorPredictsTheErrorOfNoisyImages) {
    const std::uint32_t w = 64, h = 64;
    Image reference = constant(w, h, 0.0f), variance = constant(w, h, 0.0f);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> level(0.05f, 0.5f);
    for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
        reference.pixels[i] = glm::vec3(level(rng), level(rng), level(rng));
        variance.pixels[i] = (0.1f * reference.pixels[i]) * (0.1f * reference.pixels[i]);  // >= 3 8-bit steps
    }
    Tonemap t;
    NoiseFloor floor = noiseFloor(reference, variance, t);
    double mse8 = 0.0, relative = 0.0;
    const int images = 8;
    std::normal_distribution<float> normal;
    for (int k = 0; k < images; ++k) {
        Image noisy = reference;
        for (std::size_t i = 0; i < noisy.pixels.size(); ++i) {
            for (int c = 0; c < 3; ++c) {
                noisy.pixels[i][c] += std::sqrt(variance.pixels[i][c]) * normal(rng);
            }
        }
        mse8 += mse8Bit(noisy, reference, t) / images;
        relative += relativeMse(noisy, reference, t) / images;
    }
    std::printf("measured / predicted: relative MSE %.4f, 8-bit MSE %.4f\n", relative / floor.relativeMse,
                mse8 / floor.mse8Bit);
    // 8 x 12288 squared normals: the relative standard error of each mean is sqrt(2 / 98304) = 0.45%.
    EXPECT_NEAR(relative / floor.relativeMse, 1.0, 0.02);
    EXPECT_NEAR(mse8 / floor.mse8Bit, 1.0, 0.08) << "delta method and 8-bit rounding";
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
