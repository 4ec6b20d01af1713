// Error of a render against a reference, as the paper measures it (MSE of 8-bit tonemapped pixel values,
// 0..255) and as renderers usually do (relative MSE of linear HDR values), plus the reference's own noise.
#pragma once
#include <cstdint>
#include <vector>

#include "film/film.h"

namespace hollow {

// The tonemap of every metric and figure: 8-bit sRGB of exposure * linear, clamped to [0, 1]. One
// exposure per scene, set from the reference, so dark corridors are measured where they are visible.
struct Tonemap {
    float exposure = 1.0f;
};

// Exposure that maps the reference's mean luminance to middle grey (0.18). The arithmetic mean, not
// Reinhard's log-average: the log-average of a noisy reference is dragged toward zero by pixels no path
// has reached yet, while the mean of an unbiased render is unbiased.
Tonemap tonemapFor(const Image& reference);

// Mean over pixels and channels of (8-bit a - 8-bit reference)^2.
double mse8Bit(const Image& image, const Image& reference, Tonemap t);
// Mean over pixels and channels of (a - r)^2 / (r^2 + 0.01), on exposed linear values.
double relativeMse(const Image& image, const Image& reference, Tonemap t);

// The expected error of the reference itself against the true image: what every measured MSE includes.
// Estimated from two independent halves a and b of the reference's samples: each half's error has twice
// the variance of the whole's, so MSE(a, b) = 4 x the whole's. Empirical, so it holds for the clamped,
// nonlinear 8-bit tonemap and for heavy-tailed noise, where a delta-method estimate from per-pixel
// variances does not.
struct NoiseFloor {
    double mse8Bit = 0.0;
    double relativeMse = 0.0;
};
NoiseFloor noiseFloorFromHalves(const Image& a, const Image& b, Tonemap t);

// A run's error against the truth, from its error against the reference: the run's and the reference's
// noise are independent, so E[(x - r)^2] = E[(x - t)^2] + E[(r - t)^2] and the floor comes off. Zero or
// below where the run is as close to the truth as the reference's noise lets one tell.
inline double errorAgainstTruth(double measured, double floor) { return measured - floor; }

// The reference spp (a power of two, at least `spp`) whose noise floor, which falls as 1 / spp, would be
// at most a quarter of `error` (a run's error against the truth), from the floor `floor` at `spp`; `spp`
// itself where it already is, or where the error is not positive.
inline std::uint32_t referenceSppForFloor(std::uint32_t spp, double floor, double error) {
    if (!(error > 0.0) || !(floor > 0.25 * error)) return spp;
    double wanted = double(spp) * floor / (0.25 * error);
    std::uint64_t s = spp;
    while (double(s) < wanted && s < (std::uint64_t(1) << 24)) s *= 2;
    return std::uint32_t(s);
}

}  // namespace hollow
