// Next-event estimation through the skeleton's windows (shared/window_sampling.h), as both backends run
// it: the directions follow the density (chi-square on the sphere) with windows one behind the other,
// the environment's light-sample density (windows mixed with the map) integrates to 1, and a window is
// ignored from its outer side, where the map alone is sampled.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shared/sampling.h"
#include "shared/window_sampling.h"
#include "support/chi_square.h"

namespace hollow::gpu {
namespace {

// Seen from the origin, large and facing the bins' pole (the chi-square's bins integrate the density by
// a midpoint rule, which edges across them defeat: a window facing +x fails it with portal sampling
// alone): a window ahead (+z), a larger one behind it that it partly covers, and one at -z whose outer
// side (edgeU x edgeV, +z) faces the origin.
const Window kWindows[] = {makeWindow(vec3(-1.0f, -1.0f, 0.3f), vec3(2.0f, 0.0f, 0.0f), vec3(0.0f, 2.0f, 0.0f)),
                           makeWindow(vec3(-0.5f, -1.5f, 0.6f), vec3(2.5f, 0.0f, 0.0f), vec3(0.0f, 3.0f, 0.0f)),
                           makeWindow(vec3(-1.0f, -1.0f, -3.0f), vec3(2.0f, 0.0f, 0.0f), vec3(0.0f, 2.0f, 0.0f))};

SceneLights windowedLights() {
    SceneLights l{};
    l.windowCount = 3;
    return l;
}

}  // namespace

// The frame's windows as window_sampling.h reads them (scene_access.h): the test's.
Window sceneWindow(uint i) { return kWindows[i]; }

namespace {

TEST(WindowSampling, ChiSquare) {
    const SceneLights lights = windowedLights();
    const float sum = windowWeightSum(lights, vec3(0.0f));
    ASSERT_GT(sum, 0.0f);
    EXPECT_EQ(windowWeight(kWindows[2], vec3(0.0f)), 0.0f) << "seen from its outer side";
    double pValue = chiSquarePValue([&](vec3 u, vec3& w) { return sampleWindows(lights, vec3(0.0f), u.x, vec2(u.y, u.z), w); },
                                    [&](vec3 w) { return windowDensity(lights, vec3(0.0f), w).pdf; }, 41);
    EXPECT_GT(pValue, 0.01);
}

// Mean and standard error of n draws of f.
template <typename F>
glm::dvec2 meanAndError(int n, F f) {
    double sum = 0.0, squares = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = f();
        sum += x;
        squares += x * x;
    }
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, squares / n - mean * mean) / n)};
}

// What the chi-square's bins cannot resolve at the windows' edges: the integral of a few functions over
// the directions through a window, estimated from the windows' own samples (f / pdf) and from uniform
// directions, must agree; a density that missed the window behind the first would not.
TEST(WindowSampling, SamplesAndDensityAgreeOnIntegrals) {
    const SceneLights lights = windowedLights();
    std::mt19937 rng(43);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int n = 1000000;
    auto functions = {+[](vec3) { return 1.0; }, +[](vec3 w) { return double(w.x * w.x); },
                      +[](vec3 w) { return double(std::max(0.0f, w.y)); }};
    for (auto f : functions) {
        glm::dvec2 sampled = meanAndError(n, [&] {
            vec3 w;
            if (!sampleWindows(lights, vec3(0.0f), unit(rng), vec2(unit(rng), unit(rng)), w)) return 0.0;
            return f(w) / double(windowDensity(lights, vec3(0.0f), w).pdf);
        });
        glm::dvec2 uniform = meanAndError(n, [&] {
            vec3 w = sampleUniformCone(vec2(unit(rng), unit(rng)), -1.0f);
            return windowDensity(lights, vec3(0.0f), w).pdf > 0.0f ? 4.0 * HOLLOW_PI * f(w) : 0.0;
        });
        EXPECT_NEAR(sampled.x, uniform.x, 5.0 * std::sqrt(sampled.y * sampled.y + uniform.y * uniform.y))
            << sampled.x << " from the windows' samples, " << uniform.x << " from uniform directions";
    }
}

// Uniform directions over the sphere: the mean of 4 pi pdf is the integral, 1, within 5 standard errors,
// for windows that cover all of the sky seen from inside (taking three light samples in four) and for
// windows that cover 60 % of it (taking that share).
TEST(WindowSampling, EnvironmentDensityIntegratesToOne) {
    for (float skyBeside : {0.0f, 0.4f}) {
        SceneLights lights = windowedLights();
        lights.skyBesideWindows = skyBeside;
        EXPECT_FLOAT_EQ(windowSampleShare(lights), skyBeside > 0.0f ? 0.6f : HOLLOW_WINDOW_SAMPLE_SHARE);
        std::mt19937 rng(42);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        const float mapPdf = 0.25f * HOLLOW_INV_PI;  // a uniform map
        glm::dvec2 integral = meanAndError(2000000, [&] {
            vec3 w = sampleUniformCone(vec2(unit(rng), unit(rng)), -1.0f);
            return 4.0 * HOLLOW_PI * double(environmentLightPdf(lights, vec3(0.0f), w, mapPdf));
        });
        EXPECT_NEAR(integral.x, 1.0, 5.0 * integral.y) << "standard error " << integral.y << ", sky beside " << skyBeside;
        // Straight ahead, through the first window: the windows' density at their share, the map's at the rest.
        const vec3 ahead(0.0f, 0.0f, 1.0f);
        const float share = windowSampleShare(lights);
        EXPECT_FLOAT_EQ(environmentLightPdf(lights, vec3(0.0f), ahead, mapPdf),
                        share * windowDensity(lights, vec3(0.0f), ahead).pdf + (1.0f - share) * mapPdf);
    }
}

TEST(WindowSampling, FromOutsideEveryWindowTheMapAlone) {
    const SceneLights lights = windowedLights();
    const vec3 outside(0.0f, 0.0f, 5.0f);  // beyond the first two, and on the third's outer side
    EXPECT_EQ(windowWeightSum(lights, outside), 0.0f);
    vec3 w;
    EXPECT_FALSE(sampleWindows(lights, outside, 0.5f, vec2(0.5f), w));
    EXPECT_EQ(environmentLightPdf(lights, outside, vec3(0.0f, 0.0f, -1.0f), 0.3f), 0.3f);
    EXPECT_EQ(environmentLightPdf(SceneLights{}, vec3(0.0f), vec3(0.0f, 0.0f, 1.0f), 0.3f), 0.3f) << "no windows";
}

}  // namespace
}  // namespace hollow::gpu
