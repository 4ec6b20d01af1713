// Preetham's sky as baked: the zenith has the model's zenith luminance (Y of the colour, whose Rec. 709
// weights are the XYZ -> sRGB matrix's inverse row), the sky brightens toward the sun, is black below the
// horizon, and the baked map holds the same values as direct evaluation.
#include <cmath>

#include <gtest/gtest.h>

#include "scene/preetham_sky.h"
#include "shared/equirect.h"

namespace hollow {
namespace {

PreethamSky testSky() {
    PreethamSky sky;
    sky.turbidity = 3.0f;
    sky.toSun = glm::normalize(glm::vec3(0.6f, 0.6f, -0.2f));
    sky.width = 64;
    sky.height = 32;
    return sky;
}

TEST(PreethamSky, ZenithHasTheModelsZenithLuminance) {
    PreethamSky sky = testSky();
    double thetaSun = std::acos(double(sky.toSun.y));
    double t = sky.turbidity;
    double chi = (4.0 / 9.0 - t / 120.0) * (3.14159265358979 - 2.0 * thetaSun);
    double zenith = (4.0453 * t - 4.9710) * std::tan(chi) - 0.2155 * t + 2.4192;
    EXPECT_NEAR(gpu::luminance(preethamRadiance(sky, glm::vec3(0, 1, 0))), zenith, 1e-3 * zenith);
}

TEST(PreethamSky, BrighterTowardTheSunBlackBelowTheHorizon) {
    PreethamSky sky = testSky();
    glm::vec3 nearSun = glm::normalize(sky.toSun + glm::vec3(0.0f, 0.1f, 0.0f));
    glm::vec3 away = glm::normalize(glm::vec3(-sky.toSun.x, sky.toSun.y, -sky.toSun.z));
    EXPECT_GT(gpu::luminance(preethamRadiance(sky, nearSun)), 2.0f * gpu::luminance(preethamRadiance(sky, away)));
    EXPECT_EQ(preethamRadiance(sky, glm::vec3(0.3f, -0.1f, 0.9f)), glm::vec3(0.0f));
    glm::vec3 blue = preethamRadiance(sky, away);
    EXPECT_GT(blue.z, blue.x) << "a clear sky away from the sun is blue";
}

TEST(PreethamSky, BakedMapHoldsTheModelAtTexelCentres) {
    PreethamSky sky = testSky();
    EnvironmentMap map = bakePreethamSky(sky);
    ASSERT_EQ(map.radiance.size(), std::size_t(64 * 32));
    gpu::SceneLights placement{};
    for (std::uint32_t i = 0; i < map.radiance.size(); i += 97) {
        glm::vec2 uv((float(i % 64) + 0.5f) / 64.0f, (float(i / 64) + 0.5f) / 32.0f);
        glm::vec3 expected = preethamRadiance(sky, gpu::environmentDirection(placement, uv));
        EXPECT_NEAR(map.radiance[i].y, expected.y, 1e-6f * (1.0f + expected.y)) << "texel " << i;
    }
}

}  // namespace
}  // namespace hollow
