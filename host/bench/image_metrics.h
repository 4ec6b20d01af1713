// Error of a render against a reference, as the paper measures it (MSE of 8-bit tonemapped pixel values,
// 0..255) and as renderers usually do (relative MSE of linear HDR values), plus the reference's own noise.
#pragma once
#include <vector>

#include "film.h"

namespace hollow {

// The tonemap of every metric and figure: 8-bit sRGB of exposure * linear, clamped to [0, 1]. One
// exposure per scene, set from the reference, so dark corridors are measured where they are visible.
struct Tonemap {
    float exposure = 1.0f;
};

// Exposure that maps the reference's log-average luminance to middle grey (0.18), Reinhard's key value.
Tonemap tonemapFor(const Image& reference);

// Mean over pixels and channels of (8-bit a - 8-bit reference)^2.
double mse8Bit(const Image& image, const Image& reference, Tonemap t);
// Mean over pixels and channels of (a - r)^2 / (r^2 + 0.01), on exposed linear values.
double relativeMse(const Image& image, const Image& reference, Tonemap t);

// Variance of every pixel's mean (per channel) from a film's running sums.
Image varianceOfMean(const FilmSums& film);

// The expected MSE of the reference itself against the true image: what every measured MSE includes.
struct NoiseFloor {
    double mse8Bit = 0.0;     // delta method: variance times the squared slope of the 8-bit tonemap
    double relativeMse = 0.0;
};
NoiseFloor noiseFloor(const Image& reference, const Image& variance, Tonemap t);

}  // namespace hollow
