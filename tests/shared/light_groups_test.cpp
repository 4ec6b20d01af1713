// Light samples that pick their group by what a point sees of the windows (shared/light_groups.h): the
// groups' probabilities as the header describes them, a pick that follows them (chi-square) and leaves a
// fresh uniform number, and an estimator that stays what picking by power estimates (the light samples'
// mean of radiance times a cosine over their density, with a sun and an environment map, from points
// that see the sun through the window, that see the window but not the sun through it, and that see no
// window from inside).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "cpu/scene_binding.h"
#include "scene/scene_descriptor.h"
#include "shared/light_sampling.h"
#include "shared/window.h"
#include "support/chi_square.h"

namespace hollow {
namespace {

// A 4 m skylight at y = 3, facing up (out of the scene), above the origin.
const gpu::Window kSkylight = gpu::makeWindow(glm::vec3(-2.0f, 3.0f, -2.0f), glm::vec3(0.0f, 0.0f, 4.0f),
                                              glm::vec3(4.0f, 0.0f, 0.0f));
const glm::vec3 kSunTravels = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
const glm::vec3 kSunLit(0.0f);               // its ray toward the sun leaves through the skylight
const glm::vec3 kShaded(3.5f, 0.0f, 0.0f);   // sees the skylight, but the sun only through the roof
const glm::vec3 kAbove(0.0f, 4.0f, 0.0f);    // on the skylight's outer side

class LightGroups : public ::testing::Test {
protected:
    void SetUp() override {
        Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/white-sky/white-sky.json");
        scene.sun = SunLight{kSunTravels, glm::radians(2.0f), glm::vec3(3.0f)};
        std::vector<std::string> warnings;
        tables_ = buildSceneTables(scene, warnings);
        tables_.lightSummary.windowCount = 1;
        bound_.tables = &tables_;
        bound_.windows = &kSkylight;
    }
    const gpu::SceneLights& lights() const { return tables_.lightSummary; }

    SceneTables tables_;
    BoundScene bound_;
};

TEST_F(LightGroups, ProbabilitiesFollowWhatThePointSeesOfTheWindows) {
    SceneBinding binding(bound_);
    ASSERT_TRUE(gpu::lightGroupsReweighed(lights()));
    const glm::vec3 shares = gpu::lightGroupShares(lights());
    ASSERT_EQ(shares.x, 0.0f) << "white-sky has no lights of its own";
    ASSERT_GT(shares.y, 0.0f);
    ASSERT_GT(shares.z, 0.0f);
    auto expected = [&](glm::vec3 x, float sunScale) {
        const float sky = std::clamp(gpu::windowWeight(kSkylight, x) / (2.0f * HOLLOW_PI), 0.25f, 1.0f);
        const glm::vec3 w(0.0f, shares.y * sky, shares.z * sunScale);
        return w / (w.y + w.z);
    };
    for (auto [x, sunScale] : {std::pair{kSunLit, 1.0f}, std::pair{kShaded, 0.25f}}) {
        const glm::vec3 selection = gpu::lightGroupSelection(lights(), shares, x);
        const glm::vec3 e = expected(x, sunScale);
        EXPECT_NEAR(selection.y, e.y, 1e-6f);
        EXPECT_NEAR(selection.z, e.z, 1e-6f);
    }
    const glm::vec3 outside = gpu::lightGroupSelection(lights(), shares, kAbove);
    EXPECT_EQ(outside, shares) << "a point that sees no window from inside picks by power";
}

TEST(LightGroupPick, FollowsTheSelectionAndSkipsGroupsWithoutLights) {
    const glm::vec3 selection(0.2f, 0.5f, 0.3f);
    const glm::vec3 shares(0.0f, 0.4f, 0.6f);  // no lights of the scene's own: 0.2 is never picked
    const int samples = 100000;
    std::vector<double> observed(3, 0.0), vSum(3, 0.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int s = 0; s < samples; ++s) {
        gpu::LightGroupPick pick = gpu::pickLightGroup(selection, shares, unit(rng));
        observed[pick.group] += 1.0;
        vSum[pick.group] += pick.v;
        EXPECT_NEAR(pick.selection, pick.group == 1u ? 0.625f : 0.375f, 1e-6f);
    }
    EXPECT_EQ(observed[0], 0.0);
    std::vector<double> expected = {0.0, 0.625 * samples, 0.375 * samples};
    EXPECT_GT(gpu::chiSquarePValue({observed[1], observed[2]}, {expected[1], expected[2]}), 0.01);
    for (int g = 1; g < 3; ++g) {
        // A fresh uniform number within the group: mean 1/2, standard error 1 / sqrt(12 n).
        EXPECT_NEAR(vSum[g] / observed[g], 0.5, 5.0 / std::sqrt(12.0 * observed[g]));
    }
}

// Mean and standard error of n light samples' luminance times the cosine to +y over their density.
template <typename Sample>
glm::dvec2 lightEstimate(int n, std::uint32_t seed, Sample sample) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    double sum = 0.0, squares = 0.0;
    for (int i = 0; i < n; ++i) {
        gpu::LightSample ls = sample(glm::vec3(unit(rng), unit(rng), unit(rng)));
        const double x = ls.pdf > 0.0f ? gpu::luminance(ls.radiance) * std::max(0.0f, ls.direction.y) / ls.pdf : 0.0;
        sum += x;
        squares += x * x;
    }
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, squares / n - mean * mean) / n)};
}

TEST_F(LightGroups, EstimateWhatPickingByPowerEstimates) {
    SceneBinding binding(bound_);
    for (glm::vec3 x : {kSunLit, kShaded, kAbove}) {
        const int n = 400000;
        auto sample = [&](gpu::LightChoice c, glm::vec3 u) {
            gpu::LightSample ls = gpu::samplePickedLight(lights(), c.index, c.v, x, x, glm::vec2(u.y, u.z));
            ls.pdf *= c.scale;
            return ls;
        };
        glm::dvec2 byGroup = lightEstimate(n, 1, [&](glm::vec3 u) { return sample(gpu::chooseLightByGroup(lights(), x, u.x), u); });
        glm::dvec2 byPower = lightEstimate(n, 2, [&](glm::vec3 u) { return sample(gpu::chooseLightByPower(u.x), u); });
        EXPECT_NEAR(byGroup.x, byPower.x, 5.0 * std::hypot(byGroup.y, byPower.y))
            << "at (" << x.x << ", " << x.y << ", " << x.z << "): by group " << byGroup.x << " +- " << byGroup.y
            << ", by power " << byPower.x << " +- " << byPower.y;
    }
}

}  // namespace
}  // namespace hollow
