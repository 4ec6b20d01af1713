#include "image_metrics.h"

#include <cmath>
#include <stdexcept>

namespace hollow {
namespace {

constexpr float kRelativeEpsilon = 0.01f;

float luminance(glm::vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

// The 8-bit value before rounding.
double tonemap8(float linear, Tonemap t) { return 255.0 * double(srgbEncode(linear * t.exposure)); }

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
    double logSum = 0.0;
    for (const glm::vec3& p : reference.pixels) {
        logSum += std::log(1e-4 + double(std::max(0.0f, luminance(p))));
    }
    double logAverage = reference.pixels.empty() ? 1.0 : std::exp(logSum / double(reference.pixels.size()));
    Tonemap t;
    t.exposure = float(0.18 / std::max(logAverage, 1e-4));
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

Image varianceOfMean(const FilmSums& film) {
    Image v;
    v.width = film.width;
    v.height = film.height;
    v.pixels.resize(film.sum.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i < film.sum.size(); ++i) {
        double n = film.sum[i].w;
        if (n < 2.0) {
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            double m = film.sum[i][c] / n;
            v.pixels[i][c] = float(std::max(0.0, (film.squares[i][c] - n * m * m) / (n - 1.0)) / n);
        }
    }
    return v;
}

NoiseFloor noiseFloor(const Image& reference, const Image& variance, Tonemap t) {
    NoiseFloor f;
    f.mse8Bit = meanOverChannels(variance, reference, [t](float var, float r) {
        // Slope of the (unrounded) tonemap by a central difference one standard deviation wide.
        double h = std::max(1e-6, std::sqrt(double(var)));
        double lo = std::max(0.0, double(r) - h), hi = double(r) + h;
        double slope = (tonemap8(float(hi), t) - tonemap8(float(lo), t)) / (hi - lo);
        return slope * slope * double(var);
    });
    f.relativeMse = meanOverChannels(variance, reference, [t](float var, float r) {
        double rr = double(r) * t.exposure;
        return double(var) * t.exposure * t.exposure / (rr * rr + kRelativeEpsilon);
    });
    return f;
}

}  // namespace hollow
