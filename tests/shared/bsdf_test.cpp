// The shared BSDF (shaders/shared/bsdf.h) on the CPU: densities integrate to the probability that sampling
// succeeds, Lambert is exact, and no configuration creates energy.
#include <random>

#include <gtest/gtest.h>

#include "support/bsdf_params.h"
#include "shared/skeleton_sampling.h"
#include "shared/sampling.h"

namespace hollow::gpu {
namespace {

BsdfParams params(float metallic, float roughness, float specularWeight) {
    return testBsdf(vec3(0.8f, 0.6f, 0.4f), metallic, roughness, specularWeight);
}

vec3 fromAngles(float cosTheta, float phi) {
    float s = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
    return vec3(s * std::cos(phi), s * std::sin(phi), cosTheta);
}

// Midpoint quadrature over the upper hemisphere in (cos theta, phi): returns (integral of pdf, of f cos).
std::pair<double, double> integrate(const BsdfParams& p, vec3 wo, int n) {
    double pdf = 0.0, reflect = 0.0;
    const double cell = (1.0 / n) * (2.0 * HOLLOW_PI / (2 * n));
    for (int i = 0; i < n; ++i) {
        // Denser near the normal, where narrow lobes peak: cos theta = 1 - x^2.
        double x0 = double(i) / n, x1 = double(i + 1) / n;
        double c0 = 1.0 - x0 * x0, c1 = 1.0 - x1 * x1;
        float cosTheta = float(0.5 * (c0 + c1));
        double width = (c0 - c1) * n;  // relative to a uniform step of 1/n
        for (int j = 0; j < 2 * n; ++j) {
            float phi = float((j + 0.5) * 2.0 * HOLLOW_PI / (2 * n));
            vec3 wi = fromAngles(cosTheta, phi);
            pdf += bsdfPdf(p, wo, wi) * cell * width;
            reflect += luminance(bsdfEval(p, wo, wi)) * cosTheta * cell * width;
        }
    }
    return {pdf, reflect};
}

double successFraction(const BsdfParams& p, vec3 wo, int samples, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int ok = 0;
    for (int i = 0; i < samples; ++i) {
        vec3 wi;
        float pdf;
        ok += bsdfSample(p, wo, vec3(unit(rng), unit(rng), unit(rng)), wi, pdf);
    }
    return double(ok) / samples;
}

TEST(Sampling, CosineHemispherePdfIntegratesToOne) {
    BsdfParams lambert = params(0.0f, 1.0f, 0.0f);
    EXPECT_NEAR(integrate(lambert, vec3(0, 0, 1), 512).first, 1.0, 1e-3);
}

// The skeleton lobe with the corrected (s + 1) normalization integrates to 1 over the sphere; the paper's
// (s + 2) would give (s + 2) / (s + 1).
TEST(Sampling, SkeletonLobePdfIntegratesToOne) {
    for (float s : {0.0f, 2.0f, 8.0f, 32.0f}) {
        double sum = 0.0;
        const int n = 2000;
        for (int i = 0; i < n; ++i) {
            double x = (i + 0.5) / n;  // cos theta = 1 - x^2 for resolution near the axis
            double cosTheta = 1.0 - x * x;
            double weight = 2.0 * x / n;  // d(cos theta)
            sum += skeletonLobePdf(vec3(0, 0, 1), s, fromAngles(float(cosTheta), 0.0f)) * weight * 2.0 * HOLLOW_PI;
        }
        EXPECT_NEAR(sum, 1.0, 1e-3) << "s = " << s;
    }
}

TEST(Bsdf, LambertReflectsItsAlbedo) {
    BsdfParams lambert = params(0.0f, 0.5f, 0.0f);
    for (float cosO : {1.0f, 0.5f, 0.1f}) {
        EXPECT_NEAR(integrate(lambert, fromAngles(cosO, 0.3f), 512).second, luminance(lambert.baseColor), 1e-3);
    }
}

// Sampling fails only when a reflected microfacet direction ends below the surface, so the density's
// integral over the hemisphere must equal the measured success rate.
TEST(Bsdf, PdfIntegratesToSamplingSuccessRate) {
    const int samples = 400000;
    for (float metallic : {0.0f, 1.0f}) {
        for (float roughness : {0.2f, 0.5f, 1.0f}) {
            for (float cosO : {1.0f, 0.7f, 0.3f, 0.1f}) {
                BsdfParams p = params(metallic, roughness, 1.0f);
                vec3 wo = fromAngles(cosO, 1.0f);
                double integral = integrate(p, wo, 768).first;
                double success = successFraction(p, wo, samples, 9);
                double sigma = std::sqrt(success * (1.0 - success) / samples);
                EXPECT_NEAR(integral, success, 4.0 * sigma + 2e-3)
                    << "metallic " << metallic << " roughness " << roughness << " cos " << cosO;
                EXPECT_LE(integral, 1.0 + 2e-3);
            }
        }
    }
}

TEST(Bsdf, SampledPdfEqualsPdfFunction) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (float metallic : {0.0f, 1.0f}) {
        for (float roughness : {0.1f, 0.6f}) {
            BsdfParams p = params(metallic, roughness, 1.0f);
            for (int i = 0; i < 2000; ++i) {
                vec3 wo = fromAngles(0.05f + 0.95f * unit(rng), 6.0f * unit(rng));
                vec3 wi;
                float pdf;
                if (bsdfSample(p, wo, vec3(unit(rng), unit(rng), unit(rng)), wi, pdf)) {
                    ASSERT_NEAR(pdf, bsdfPdf(p, wo, wi), 1e-5f * std::max(1.0f, pdf));
                    ASSERT_GT(wi.z, 0.0f);
                }
            }
        }
    }
}

// Single-scattering GGX loses energy, never gains it: a white metal reflects at most everything.
TEST(Bsdf, MetalNeverCreatesEnergy) {
    for (float roughness : {0.1f, 0.5f, 1.0f}) {
        BsdfParams p = params(1.0f, roughness, 1.0f);
        p.baseColor = vec3(1.0f);
        for (float cosO : {1.0f, 0.5f, 0.1f}) {
            EXPECT_LE(integrate(p, fromAngles(cosO, 0.0f), 768).second, 1.01)
                << "roughness " << roughness << " cos " << cosO;
        }
    }
}

// glTF's dielectric weights the diffuse base by 1 - F(v.h) per direction pair rather than by the
// specular layer's albedo, so a white base gains energy at grazing angles (spec appendix B; the reason
// the paper's scenes use KHR_materials_specular = 0). This pins down that we follow the spec.
TEST(Bsdf, GltfDielectricGainsEnergyAtGrazingAsSpecified) {
    BsdfParams p = params(0.0f, 0.5f, 1.0f);
    p.baseColor = vec3(1.0f);
    EXPECT_LE(integrate(p, vec3(0, 0, 1), 768).second, 1.01);
    EXPECT_GT(integrate(p, fromAngles(0.1f, 0.0f), 768).second, 1.05);
}

}  // namespace
}  // namespace hollow::gpu
