// The equirectangular map's parameterization: texel (column x, row y) of a width x height image covers
// longitude u = (x + [0, 1)) / width and latitude v = (y + [0, 1)) / height; v = 0 is +y (up), u = 0.5
// looks down -z (glTF's default view) and u grows toward +x; the scene's rotation turns the map about +y.
#ifndef HOLLOW_EQUIRECT_H
#define HOLLOW_EQUIRECT_H
#include "shared/layout.h"
#include "shared/sampling.h"

HOLLOW_BEGIN

// (u, v) of world direction d.
HOLLOW_FN vec2 environmentUv(SceneLights lights, vec3 d) {
    float phi = atan(d.x, -d.z) - lights.environmentRotation;
    float u = phi * (0.5f * HOLLOW_INV_PI) + 0.5f;
    u -= floor(u);
    float v = acos(clamp(d.y, -1.0f, 1.0f)) * HOLLOW_INV_PI;
    return vec2(u, v);
}

HOLLOW_FN vec3 environmentDirection(SceneLights lights, vec2 uv) {
    float phi = (uv.x - 0.5f) * (2.0f * HOLLOW_PI) + lights.environmentRotation;
    float theta = uv.y * HOLLOW_PI;
    float sinTheta = sin(theta);
    return vec3(sinTheta * sin(phi), cos(theta), -sinTheta * cos(phi));
}

HOLLOW_FN uvec2 environmentTexel(SceneLights lights, vec2 uv) {
    uvec2 size = lights.environmentSize;
    return uvec2(min(uint(uv.x * float(size.x)), size.x - 1u), min(uint(uv.y * float(size.y)), size.y - 1u));
}

HOLLOW_END
#endif
