// Light-sampling densities and emission profiles shared by the kernels and the CPU code.
#ifndef HOLLOW_LIGHTS_H
#define HOLLOW_LIGHTS_H
#include "shared/glsl_cpp.h"
#include "shared/layout.h"

HOLLOW_BEGIN

// Solid-angle density of picking a point uniformly on an emitting triangle of the given area, seen at
// distance^2 dist2 under cosLight between the light's normal and the direction to the shading point.
HOLLOW_FN float triangleLightPdf(float pmf, float area, float cosLight, float dist2) {
    return cosLight > 0.0f && area > 0.0f ? pmf * dist2 / (area * cosLight) : 0.0f;
}

// KHR_lights_punctual's recommended smooth cone falloff.
HOLLOW_FN float spotFalloff(float cosAngle, float cosOuter, float cosInner) {
    float scale = 1.0f / max(1e-3f, cosInner - cosOuter);
    float t = clamp((cosAngle - cosOuter) * scale, 0.0f, 1.0f);
    return t * t;
}

HOLLOW_FN float triangleArea(vec3 p0, vec3 p1, vec3 p2) { return 0.5f * length(cross(p1 - p0, p2 - p0)); }

HOLLOW_END
#endif
