// Preetham, Shirley & Smits, "A Practical Analytic Model for Daylight" (SIGGRAPH 1999): the clear sky's
// radiance from the sun's position and the atmosphere's turbidity, baked into an environment map.
#pragma once
#include <cstdint>

#include "scene/scene.h"

namespace hollow {

struct PreethamSky {
    glm::vec3 toSun{0.0f, 1.0f, 0.0f};  // unit, above the horizon (y > 0)
    float turbidity = 3.0f;             // 2 (very clear) .. 10 (hazy), the model's fitted range
    std::uint32_t width = 512;
    std::uint32_t height = 256;
};

// The model's valid turbidities.
inline constexpr float kPreethamMinTurbidity = 2.0f;
inline constexpr float kPreethamMaxTurbidity = 10.0f;

// Linear sRGB radiance in kcd/m^2 (the model's zenith luminance unit) for directions above the horizon,
// black below it (the ground is the scene's). Colours outside the sRGB gamut lose their negative
// components, a few per cent of luminance near the horizon at high turbidity.
glm::vec3 preethamRadiance(const PreethamSky& sky, glm::vec3 direction);

// The sky as an equirectangular map (the layout of shaders/shared/environment.h, no rotation).
EnvironmentMap bakePreethamSky(const PreethamSky& sky);

}  // namespace hollow
