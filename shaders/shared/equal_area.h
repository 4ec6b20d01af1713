// The equal-area square of directions (Müller et al. 2017): x = (cos theta + 1) / 2, y = phi / 2 pi. A
// region's share of the square is its share of the sphere, which is what the guide field's quadtrees
// rely on: a quadrant of the square is a quarter of its parent's solid angle.
#ifndef HOLLOW_EQUAL_AREA_H
#define HOLLOW_EQUAL_AREA_H
#include "shared/sampling.h"

HOLLOW_BEGIN

HOLLOW_FN vec2 directionToSquare(vec3 w) {
    float phi = atan(w.y, w.x);
    if (phi < 0.0f) {
        phi += 2.0f * HOLLOW_PI;
    }
    return clamp(vec2((w.z + 1.0f) * 0.5f, phi * (0.5f * HOLLOW_INV_PI)), vec2(0.0f), vec2(1.0f));
}

HOLLOW_FN vec3 squareToDirection(vec2 s) {
    float z = 2.0f * s.x - 1.0f;
    float r = sqrt(max(0.0f, 1.0f - z * z));
    float phi = 2.0f * HOLLOW_PI * s.y;
    return vec3(r * cos(phi), r * sin(phi), z);
}

HOLLOW_END
#endif
