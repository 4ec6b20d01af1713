// The environment map's and the sun's sampling (shared/environment.h) against their densities: texel
// cells chosen in proportion to luminance x sin(theta), directions that fit the solid-angle density
// (chi-square on the sphere), a density that integrates to 1, and sample and lookup that agree.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "cpu/scene_binding.h"
#include "scene/scene_descriptor.h"
#include "support/chi_square.h"

namespace hollow {
namespace {

constexpr int kTests = 5;  // p-value comparisons in this file, for the Sidak correction
double significance() { return 1.0 - std::pow(1.0 - 0.01, 1.0 / kTests); }

// A 16 x 8 map whose luminance varies 1 : 4 smoothly with a brighter band, rotated by 40 degrees.
EnvironmentMap testMap() {
    EnvironmentMap map;
    map.width = 16;
    map.height = 8;
    for (std::uint32_t y = 0; y < map.height; ++y) {
        for (std::uint32_t x = 0; x < map.width; ++x) {
            float l = 1.0f + 1.5f * (1.0f + std::sin(0.7f * float(x) + 0.3f)) * (y == 2 ? 1.0f : 0.5f);
            map.radiance.push_back(glm::vec3(l, 0.8f * l, 0.5f * l));
        }
    }
    map.rotation = glm::radians(40.0f);
    map.source = "environment";
    return map;
}

class EnvironmentSampling : public ::testing::Test {
protected:
    void SetUp() override {
        Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/white-sky/white-sky.json");
        scene.environment = testMap();
        scene.sun = SunLight{glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f)), glm::radians(15.0f), glm::vec3(2.0f)};
        std::vector<std::string> warnings;
        tables_ = buildSceneTables(scene, warnings);
        bound_.tables = &tables_;
    }
    const gpu::SceneLights& lights() const { return tables_.lightSummary; }
    gpu::Light sun() const { return tables_.lights[lights().sun]; }

    SceneTables tables_;
    BoundScene bound_;
};

TEST_F(EnvironmentSampling, ChoosesTexelsInProportionToLuminanceTimesSine) {
    SceneBinding binding(bound_);
    EnvironmentMap map = testMap();
    std::vector<double> expected(map.radiance.size());
    double total = 0.0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        double theta = HOLLOW_PI * (double(i / map.width) + 0.5) / map.height;
        expected[i] = gpu::luminance(map.radiance[i]) * std::sin(theta);
        total += expected[i];
    }
    const int samples = 200000;
    for (double& e : expected) e *= samples / total;
    std::vector<double> observed(expected.size(), 0.0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int s = 0; s < samples; ++s) {
        float pdf;
        glm::vec3 radiance;
        glm::vec3 d = gpu::sampleEnvironment(lights(), glm::vec2(unit(rng), unit(rng)), pdf, radiance);
        glm::uvec2 t = gpu::environmentTexel(lights(), gpu::environmentUv(lights(), d));
        observed[t.y * map.width + t.x] += 1.0;
    }
    EXPECT_GT(gpu::chiSquarePValue(observed, expected), significance());
}

TEST_F(EnvironmentSampling, DirectionsFitTheSolidAngleDensity) {
    SceneBinding binding(bound_);
    double p = gpu::chiSquarePValue(
        [&](glm::vec3 u, glm::vec3& w) {
            SceneBinding inner(bound_);  // the chi-square may sample on this thread only; bound either way
            float pdf;
            glm::vec3 radiance;
            w = gpu::sampleEnvironment(lights(), glm::vec2(u.x, u.y), pdf, radiance);
            return pdf > 0.0f;
        },
        [&](glm::vec3 w) {
            SceneBinding inner(bound_);
            return gpu::environmentPdf(lights(), w);
        },
        12);
    EXPECT_GT(p, significance());
}

TEST_F(EnvironmentSampling, DensityIntegratesToOne) {
    SceneBinding binding(bound_);
    // Midpoint rule in (theta, phi) about +y, where pdf x sin(theta) is constant over each texel's cell.
    const int n = 1024;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        double theta = HOLLOW_PI * (i + 0.5) / n;
        for (int j = 0; j < 2 * n; ++j) {
            double phi = 2.0 * HOLLOW_PI * (j + 0.5) / (2 * n);
            glm::vec3 w(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            sum += gpu::environmentPdf(lights(), w) * std::sin(theta);
        }
    }
    EXPECT_NEAR(sum * (HOLLOW_PI / n) * (2.0 * HOLLOW_PI / (2 * n)), 1.0, 1e-3);
}

TEST_F(EnvironmentSampling, SampleAndLookupAgree) {
    SceneBinding binding(bound_);
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int s = 0; s < 1000; ++s) {
        float pdf;
        glm::vec3 radiance;
        glm::vec3 d = gpu::sampleEnvironment(lights(), glm::vec2(unit(rng), unit(rng)), pdf, radiance);
        ASSERT_NEAR(glm::length(d), 1.0f, 1e-5f);
        ASSERT_GT(pdf, 0.0f);
        EXPECT_NEAR(gpu::environmentPdf(lights(), d) / pdf, 1.0f, 1e-3f) << "sample " << s;
        glm::vec3 looked = gpu::environmentRadiance(lights(), d);
        EXPECT_NEAR(looked.x, radiance.x, 1e-5f * radiance.x) << "sample " << s;
        glm::vec2 uv = gpu::environmentUv(lights(), d);
        glm::vec3 back = gpu::environmentDirection(lights(), uv);
        EXPECT_LT(glm::length(back - d), 1e-4f) << "sample " << s;
    }
}

TEST_F(EnvironmentSampling, SunConeFitsItsDensity) {
    // A wide cone about +z whose edge falls on a theta bin's edge (5 of 16), so the binned expectation is
    // exact; the scene's own sun is too small for the 16 x 32 bins.
    gpu::Light s = sun();
    s.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    s.cosOuter = std::cos(5.0f * HOLLOW_PI / 16.0f);
    double p = gpu::chiSquarePValue(
        [&](glm::vec3 u, glm::vec3& w) {
            w = gpu::sampleSun(s, glm::vec2(u.x, u.y));
            return true;
        },
        [&](glm::vec3 w) { return gpu::inSunCone(s, w) ? gpu::uniformConePdf(s.cosOuter) : 0.0f; }, 14);
    EXPECT_GT(p, significance());
}

TEST_F(EnvironmentSampling, SunRadianceGivesItsIrradiance) {
    // Irradiance on a surface facing the sun: L x the cone's projected solid angle, pi sin^2(radius).
    gpu::Light s = sun();
    float sin2 = 1.0f - s.cosOuter * s.cosOuter;
    EXPECT_NEAR(s.intensity.x * HOLLOW_PI * sin2, 2.0f, 1e-4f);
}

TEST_F(EnvironmentSampling, LightListHoldsBothInfiniteLights) {
    ASSERT_NE(lights().environment, HOLLOW_INVALID_INDEX);
    ASSERT_NE(lights().sun, HOLLOW_INVALID_INDEX);
    EXPECT_EQ(tables_.lights[lights().environment].type, HOLLOW_LIGHT_ENVIRONMENT);
    EXPECT_EQ(sun().type, HOLLOW_LIGHT_SUN);
    EXPECT_EQ(lights().count, tables_.lights.size());
    EXPECT_EQ(tables_.environmentCdf.size(), 8u + 1u + 8u * 17u);
}

}  // namespace
}  // namespace hollow
