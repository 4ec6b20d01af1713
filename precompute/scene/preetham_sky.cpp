#include "scene/preetham_sky.h"

#include <algorithm>
#include <cmath>

#include "shared/equirect.h"

namespace hollow {
namespace {

// Perez et al.'s luminance distribution, F(theta, gamma), with the model's five coefficients.
struct Perez {
    double a, b, c, d, e;
    double operator()(double cosTheta, double gamma) const {
        double cosGamma = std::cos(gamma);
        return (1.0 + a * std::exp(b / std::max(cosTheta, 1e-4))) *
               (1.0 + c * std::exp(d * gamma) + e * cosGamma * cosGamma);
    }
};

// Table 2 / appendix A.2 of the paper: each coefficient linear in turbidity.
Perez luminanceCoefficients(double t) {
    return {0.1787 * t - 1.4630, -0.3554 * t + 0.4275, -0.0227 * t + 5.3251, 0.1206 * t - 2.5771,
            -0.0670 * t + 0.3703};
}
Perez xCoefficients(double t) {
    return {-0.0193 * t - 0.2592, -0.0665 * t + 0.0008, -0.0004 * t + 0.2125, -0.0641 * t - 0.8989,
            -0.0033 * t + 0.0452};
}
Perez yCoefficients(double t) {
    return {-0.0167 * t - 0.2608, -0.0950 * t + 0.0092, -0.0079 * t + 0.2102, -0.0441 * t - 1.6537,
            -0.0109 * t + 0.0529};
}

// The zenith's chromaticity: a cubic in the sun's zenith angle per power of turbidity.
double zenithChromaticity(const double (&m)[3][4], double t, double thetaSun) {
    double th[4] = {thetaSun * thetaSun * thetaSun, thetaSun * thetaSun, thetaSun, 1.0};
    double tt[3] = {t * t, t, 1.0};
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) sum += tt[i] * m[i][j] * th[j];
    return sum;
}

constexpr double kZenithX[3][4] = {{0.00166, -0.00375, 0.00209, 0.0},
                                   {-0.02903, 0.06377, -0.03202, 0.00394},
                                   {0.11693, -0.21196, 0.06052, 0.25886}};
constexpr double kZenithY[3][4] = {{0.00275, -0.00610, 0.00317, 0.0},
                                   {-0.04214, 0.08970, -0.04153, 0.00516},
                                   {0.15346, -0.26756, 0.06670, 0.26688}};

glm::dvec3 xyYToLinearSrgb(double x, double y, double luminance) {
    double bigX = x / y * luminance, bigZ = (1.0 - x - y) / y * luminance;
    return {3.2406 * bigX - 1.5372 * luminance - 0.4986 * bigZ, -0.9689 * bigX + 1.8758 * luminance + 0.0415 * bigZ,
            0.0557 * bigX - 0.2040 * luminance + 1.0570 * bigZ};
}

}  // namespace

glm::vec3 preethamRadiance(const PreethamSky& sky, glm::vec3 direction) {
    if (direction.y <= 0.0f) {
        return glm::vec3(0.0f);
    }
    const double t = sky.turbidity;
    const double thetaSun = std::acos(std::clamp(double(sky.toSun.y), -1.0, 1.0));
    const double gamma = std::acos(std::clamp(double(glm::dot(direction, sky.toSun)), -1.0, 1.0));
    const double chi = (4.0 / 9.0 - t / 120.0) * (HOLLOW_PI - 2.0 * thetaSun);
    const double zenithLuminance = (4.0453 * t - 4.9710) * std::tan(chi) - 0.2155 * t + 2.4192;
    const double cosTheta = direction.y;
    auto relative = [&](const Perez& f) { return f(cosTheta, gamma) / f(1.0, thetaSun); };
    double luminance = zenithLuminance * relative(luminanceCoefficients(t));
    double x = zenithChromaticity(kZenithX, t, thetaSun) * relative(xCoefficients(t));
    double y = zenithChromaticity(kZenithY, t, thetaSun) * relative(yCoefficients(t));
    return glm::vec3(glm::max(xyYToLinearSrgb(x, y, luminance), glm::dvec3(0.0)));
}

EnvironmentMap bakePreethamSky(const PreethamSky& sky) {
    EnvironmentMap map;
    map.width = sky.width;
    map.height = sky.height;
    map.radiance.resize(std::size_t(sky.width) * sky.height);
    gpu::SceneLights unrotated{};
    for (std::uint32_t y = 0; y < sky.height; ++y) {
        for (std::uint32_t x = 0; x < sky.width; ++x) {
            glm::vec2 uv((float(x) + 0.5f) / float(sky.width), (float(y) + 0.5f) / float(sky.height));
            map.radiance[std::size_t(y) * sky.width + x] =
                preethamRadiance(sky, gpu::environmentDirection(unrotated, uv));
        }
    }
    return map;
}

}  // namespace hollow
