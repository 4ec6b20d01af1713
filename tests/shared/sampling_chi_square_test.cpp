// Chi-square goodness-of-fit of the sampling routines against their densities on a binned sphere, after
// pbrt-v4's BSDF chi-square test: expected counts from integrating the pdf over each bin, bins with
// expected counts below 5 pooled, significance 1% with a Sidak correction over all tests.
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "support/bsdf_params.h"
#include "support/chi_square.h"
#include "shared/skeleton_sampling.h"
#include "shared/sampling.h"

namespace hollow::gpu {
namespace {

constexpr int kTests = 14;      // TEST cases below compared against significance(), for the correction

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
