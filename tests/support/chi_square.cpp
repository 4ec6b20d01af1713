#include "support/chi_square.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace hollow::gpu {
namespace {

constexpr int kThetaBins = 16;  // over [0, pi]
constexpr int kPhiBins = 32;    // over [0, 2 pi]
constexpr int kSamples = 1000000;

// Regularized upper incomplete gamma Q(a, x) (series for x < a + 1, continued fraction otherwise), as in
// Numerical Recipes section 6.2; the chi-square survival function is Q(dof / 2, chi2 / 2).
double upperGammaQ(double a, double x) {
    if (x <= 0.0) {
        return 1.0;
    }
    double lnPrefix = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1.0) {
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 10000 && std::abs(term) > 1e-15 * std::abs(sum); ++n) {
            term *= x / (a + n);
            sum += term;
        }
        return 1.0 - sum * std::exp(lnPrefix);
    }
    double b = x + 1.0 - a, c = 1e300, d = 1.0 / b, h = d;
    for (int i = 1; i < 10000; ++i) {
        double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        d = std::abs(d) < 1e-300 ? 1e-300 : d;
        c = b + an / c;
        c = std::abs(c) < 1e-300 ? 1e-300 : c;
        d = 1.0 / d;
        double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-15) {
            break;
        }
    }
    return std::exp(lnPrefix) * h;
}

int binOf(vec3 w) {
    float theta = std::acos(std::clamp(w.z, -1.0f, 1.0f));
    float phi = std::atan2(w.y, w.x);
    if (phi < 0.0f) {
        phi += 2.0f * HOLLOW_PI;
    }
    int t = std::min(kThetaBins - 1, int(theta / HOLLOW_PI * kThetaBins));
    int p = std::min(kPhiBins - 1, int(phi / (2.0f * HOLLOW_PI) * kPhiBins));
    return t * kPhiBins + p;
}

// Expected count per bin: the pdf integrated over the bin with a 24 x 24 midpoint rule in (cos theta, phi).
std::vector<double> expectedCounts(const std::function<float(vec3)>& pdf) {
    std::vector<double> expected(kThetaBins * kPhiBins, 0.0);
    const int sub = 24;
    for (int t = 0; t < kThetaBins; ++t) {
        double c0 = std::cos(t * HOLLOW_PI / kThetaBins), c1 = std::cos((t + 1) * HOLLOW_PI / kThetaBins);
        for (int p = 0; p < kPhiBins; ++p) {
            double sum = 0.0;
            for (int i = 0; i < sub; ++i) {
                double cosTheta = c0 + (c1 - c0) * (i + 0.5) / sub;
                double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
                for (int j = 0; j < sub; ++j) {
                    double phi = (p + (j + 0.5) / sub) * 2.0 * HOLLOW_PI / kPhiBins;
                    vec3 w(float(sinTheta * std::cos(phi)), float(sinTheta * std::sin(phi)), float(cosTheta));
                    sum += pdf(w);
                }
            }
            double area = (c0 - c1) * 2.0 * HOLLOW_PI / kPhiBins;
            expected[std::size_t(t * kPhiBins + p)] = sum / (sub * sub) * area * kSamples;
        }
    }
    return expected;
}

}  // namespace

double chiSquarePValue(const std::vector<double>& observed, const std::vector<double>& expected) {
    // Pool bins whose expected count is below 5 into one.
    double chi2 = 0.0, pooledObserved = 0.0, pooledExpected = 0.0;
    int dof = -1;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        if (expected[i] < 5.0) {
            pooledObserved += observed[i];
            pooledExpected += expected[i];
            continue;
        }
        chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
        ++dof;
    }
    if (pooledExpected > 0.0) {
        chi2 += (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) / pooledExpected;
        ++dof;
    } else if (pooledObserved > 0.0) {
        return 0.0;  // samples where the pdf says none can be
    }
    return upperGammaQ(0.5 * dof, 0.5 * chi2);
}

double chiSquarePValue(const std::function<bool(vec3, vec3&)>& sample, const std::function<float(vec3)>& pdf,
                       unsigned seed) {
    std::vector<double> observed(kThetaBins * kPhiBins, 0.0);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < kSamples; ++i) {
        vec3 w;
        if (sample(vec3(unit(rng), unit(rng), unit(rng)), w)) {
            observed[std::size_t(binOf(w))] += 1.0;
        }
    }
    return chiSquarePValue(observed, expectedCounts(pdf));
}

}  // namespace hollow::gpu
