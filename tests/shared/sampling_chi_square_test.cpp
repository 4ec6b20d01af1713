// Chi-square goodness-of-fit of the sampling routines against their densities on a binned sphere, after
// pbrt-v4's BSDF chi-square test: expected counts from integrating the pdf over each bin, bins with
// expected counts below 5 pooled, significance 1% with a Sidak correction over all tests.
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "support/bsdf_params.h"
#include "shared/skeleton_sampling.h"
#include "shared/sampling.h"

namespace hollow::gpu {
namespace {

constexpr int kThetaBins = 16;  // over [0, pi]
constexpr int kPhiBins = 32;    // over [0, 2 pi]
constexpr int kSamples = 1000000;
constexpr int kTests = 14;      // TEST cases below compared against significance(), for the correction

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

// p-value that the samples follow the pdf. `sample` returns false when a draw fails (it then counts in
// no bin, matching a pdf that integrates to the success rate).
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
    std::vector<double> expected = expectedCounts(pdf);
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

// 1% overall, Sidak-corrected for the number of tests.
double significance() { return 1.0 - std::pow(1.0 - 0.01, 1.0 / kTests); }

BsdfParams params(float metallic, float roughness, float specularWeight) {
    return testBsdf(vec3(0.7f, 0.5f, 0.3f), metallic, roughness, specularWeight);
}

void expectBsdfFits(BsdfParams p, float cosO, unsigned seed) {
    vec3 wo(std::sqrt(1.0f - cosO * cosO), 0.0f, cosO);
    double pValue = chiSquarePValue([&](vec3 u, vec3& w) {
        float pdf;
        return bsdfSample(p, wo, u, w, pdf);
    }, [&](vec3 w) { return bsdfPdf(p, wo, w); }, seed);
    EXPECT_GT(pValue, significance()) << "metallic " << p.metallic << " alpha " << p.alpha << " cos " << cosO;
}

TEST(ChiSquare, CosineHemisphere) {
    double pValue = chiSquarePValue([](vec3 u, vec3& w) {
        w = sampleCosineHemisphere(vec2(u.x, u.y));
        return true;
    }, [](vec3 w) { return cosineHemispherePdf(w.z); }, 1);
    EXPECT_GT(pValue, significance());
}

TEST(ChiSquare, DetectsAWrongPdf) {
    // Cosine samples tested against a uniform hemisphere pdf must be rejected: the test has power.
    double pValue = chiSquarePValue([](vec3 u, vec3& w) {
        w = sampleCosineHemisphere(vec2(u.x, u.y));
        return true;
    }, [](vec3 w) { return w.z > 0.0f ? 0.5f * HOLLOW_INV_PI : 0.0f; }, 2);
    EXPECT_LT(pValue, 1e-6);
}

TEST(ChiSquare, LambertBsdf) { expectBsdfFits(params(0.0f, 1.0f, 0.0f), 0.6f, 3); }
TEST(ChiSquare, DielectricRough) { expectBsdfFits(params(0.0f, 1.0f, 1.0f), 0.6f, 4); }
TEST(ChiSquare, DielectricMedium) { expectBsdfFits(params(0.0f, 0.5f, 1.0f), 0.3f, 5); }
TEST(ChiSquare, DielectricGlossy) { expectBsdfFits(params(0.0f, 0.3f, 1.0f), 0.8f, 6); }
TEST(ChiSquare, MetalRough) { expectBsdfFits(params(1.0f, 1.0f, 1.0f), 0.6f, 7); }
TEST(ChiSquare, MetalMedium) { expectBsdfFits(params(1.0f, 0.5f, 1.0f), 0.9f, 8); }
TEST(ChiSquare, MetalGlossyGrazing) { expectBsdfFits(params(1.0f, 0.4f, 1.0f), 0.2f, 9); }
TEST(ChiSquare, HalfMetal) { expectBsdfFits(params(0.5f, 0.6f, 1.0f), 0.5f, 10); }
TEST(ChiSquare, NormalIncidence) { expectBsdfFits(params(0.3f, 0.7f, 1.0f), 1.0f, 11); }
class SkeletonLobeChiSquare : public ::testing::TestWithParam<float> {};

TEST_P(SkeletonLobeChiSquare, FitsItsPdf) {
    const float s = GetParam();
    const vec3 axis = normalize(vec3(0.3f, -0.4f, 0.8f));
    double pValue = chiSquarePValue([&](vec3 u, vec3& w) {
        w = sampleSkeletonLobe(axis, s, vec2(u.x, u.y));
        return true;
    }, [&](vec3 w) { return skeletonLobePdf(axis, s, w); }, 20 + unsigned(s));
    EXPECT_GT(pValue, significance()) << "s = " << s;
}

INSTANTIATE_TEST_SUITE_P(Exponents, SkeletonLobeChiSquare, ::testing::Values(2.0f, 8.0f, 32.0f));

TEST(ChiSquare, UniformTriangle) {
    // Triangle sampling mapped onto the sphere's octant through a fixed triangle, to reuse the binning.
    double pValue = chiSquarePValue([](vec3 u, vec3& w) {
        vec2 b = sampleUniformTriangle(vec2(u.x, u.y));
        vec3 p = (1.0f - b.x - b.y) * vec3(1, 0, 0) + b.x * vec3(0, 1, 0) + b.y * vec3(0, 0, 1);
        w = normalize(p);
        return true;
    }, [](vec3 w) {
        // Density of the direction to a uniform point of the triangle x + y + z = 1 (area sqrt(3)/2):
        // pdf_area * r^2 / cos, with r = 1 / (w.x + w.y + w.z) and cos = (w.x + w.y + w.z) / sqrt(3).
        if (w.x <= 0.0f || w.y <= 0.0f || w.z <= 0.0f) {
            return 0.0f;
        }
        float s = w.x + w.y + w.z;
        return (2.0f / std::sqrt(3.0f)) * (1.0f / (s * s)) * (std::sqrt(3.0f) / s);
    }, 12);
    EXPECT_GT(pValue, significance());
}

}  // namespace
}  // namespace hollow::gpu
