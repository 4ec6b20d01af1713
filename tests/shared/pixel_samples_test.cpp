// The camera's positions within a pixel (shared/pixel_samples.h): every aligned block of 2^k samples is a
// (0, k, 2)-net, one point in each of the pixel's 2^k elementary intervals of every shape, in every pixel
// and for every seed; and the scrambles differ between pixels and seeds, so no two pixels share a pattern.
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "shared/pixel_samples.h"

namespace hollow::gpu {
namespace {

// Whether samples [first, first + 2^k) of the pixel put one point in each 2^a x 2^(k-a) cell, every a.
bool isNet(uint pixel, uint seed, uint first, uint k) {
    for (uint a = 0; a <= k; ++a) {
        const uint columns = 1u << a, rows = 1u << (k - a);
        std::vector<int> hits(std::size_t(columns) * rows, 0);
        for (uint i = first; i < first + (1u << k); ++i) {
            const vec2 u = pixelSamplePosition(pixel, i, seed);
            if (u.x < 0.0f || u.x >= 1.0f || u.y < 0.0f || u.y >= 1.0f) return false;
            const uint cx = uint(u.x * float(columns)), cy = uint(u.y * float(rows));
            if (++hits[std::size_t(cy) * columns + cx] > 1) return false;
        }
    }
    return true;
}

TEST(PixelSamples, EveryAlignedBlockIsANet) {
    for (uint pixel : {0u, 1u, 4095u, 123457u}) {
        for (uint seed : {0u, 7u}) {
            for (uint k = 1; k <= 10; ++k) {
                EXPECT_TRUE(isNet(pixel, seed, 0, k)) << "pixel " << pixel << " seed " << seed << " k " << k;
                EXPECT_TRUE(isNet(pixel, seed, 3u << k, k)) << "pixel " << pixel << " seed " << seed << " k " << k;
            }
        }
    }
}

TEST(PixelSamples, ScramblesDifferBetweenPixelsAndSeeds) {
    std::set<std::pair<float, float>> first;
    for (uint pixel = 0; pixel < 256; ++pixel) {
        for (uint seed = 0; seed < 4; ++seed) {
            const vec2 u = pixelSamplePosition(pixel, 0, seed);
            first.insert({u.x, u.y});
        }
    }
    EXPECT_EQ(first.size(), 1024u);
}

// Unscrambled, the second dimension is Sobol's: its first points are 0, 1/2, 3/4, 1/4, 5/8, 1/8
// (direction numbers 1/2, 3/4, 5/8, ...).
TEST(PixelSamples, TheSecondDimensionIsSobols) {
    const float expected[] = {0.0f, 0.5f, 0.75f, 0.25f, 0.625f, 0.125f};
    for (uint i = 0; i < 6; ++i) {
        EXPECT_EQ(uintToUnitFloat(sobolSecondDimension(i)), expected[i]) << i;
    }
}

}  // namespace
}  // namespace hollow::gpu
