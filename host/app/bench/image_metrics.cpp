#include "app/bench/image_metrics.h"

#include <cmath>
#include <stdexcept>

namespace hollow {
namespace {

constexpr float kRelativeEpsilon = 0.01f;

float luminance(glm::vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

void checkSameSize(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) {
        throw std::runtime_error("image " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                 " compared with a reference of " + std::to_string(b.width) + "x" +
                                 std::to_string(b.height));
    }
}

template <typename PerChannel>
double meanOverChannels(const Image& a, const Image& r, PerChannel error) {
    checkSameSize(a, r);
    double sum = 0.0;
    for (std::size_t i = 0; i < r.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            sum += error(a.pixels[i][c], r.pixels[i][c]);
        }
    }
    return r.pixels.empty() ? 0.0 : sum / (3.0 * double(r.pixels.size()));
}

}  // namespace

Tonemap tonemapFor(const Image& reference) {
    double sum = 0.0;
    for (const glm::vec3& p : reference.pixels) {
        sum += double(std::max(0.0f, luminance(p)));
    }
    double mean = reference.pixels.empty() ? 0.0 : sum / double(reference.pixels.size());
    Tonemap t;
    t.exposure = mean > 0.0 ? float(0.18 / mean) : 1.0f;
    return t;
}

double mse8Bit(const Image& image, const Image& reference, Tonemap t) {
    return meanOverChannels(image, reference, [t](float a, float r) {
        double d = double(toSrgb8(a * t.exposure)) - double(toSrgb8(r * t.exposure));
        return d * d;
    });
}

double relativeMse(const Image& image, const Image& reference, Tonemap t) {
    return meanOverChannels(image, reference, [t](float a, float r) {
        double d = double(a - r) * t.exposure;
        double rr = double(r) * t.exposure;
        return d * d / (rr * rr + kRelativeEpsilon);
    });
}

NoiseFloor noiseFloorFromHalves(const Image& a, const Image& b, Tonemap t) {
    checkSameSize(a, b);
    NoiseFloor f;
    f.mse8Bit = mse8Bit(a, b, t) / 4.0;
    // Relative to the whole reference, as runs are measured; a noisy half in the denominator would
    // shrink the error exactly where the noise is.
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            double d = double(a.pixels[i][c] - b.pixels[i][c]) * t.exposure;
            double whole = 0.5 * double(a.pixels[i][c] + b.pixels[i][c]) * t.exposure;
            sum += d * d / (whole * whole + kRelativeEpsilon);
        }
    }
    f.relativeMse = a.pixels.empty() ? 0.0 : sum / (3.0 * double(a.pixels.size())) / 4.0;
    return f;
}

}  // namespace hollow
