// The equal-area square of directions (Müller et al. 2017): x = (cos theta + 1) / 2, y = phi / 2 pi. A
// region's share of the square is its share of the sphere, which is what the guide field's quadtrees
// rely on: a quadrant of the square is a quarter of its parent's solid angle.
#ifndef HOLLOW_EQUAL_AREA_H
#define HOLLOW_EQUAL_AREA_H
#include "shared/sampling.h"

HOLLOW_BEGIN

// atan2(y, x) in [0, 2 pi) within 3e-6 radians (a minimax polynomial on [0, 1] and the octant
// symmetries): a fraction of the cost of the library's, and the same bits from C++ and GLSL. The
// quadtrees only need it to tell cells apart, far coarser than its error.
HOLLOW_FN float azimuth(float y, float x) {
    float ax = abs(x);
    float ay = abs(y);
    float t = min(ax, ay) / max(max(ax, ay), 1e-30f);
    float t2 = t * t;
    float a = t * (0.99997726f + t2 * (-0.33262347f + t2 * (0.19354346f + t2 * (-0.11643287f + t2 * (0.05265332f + t2 * -0.01172120f)))));
    a = ay > ax ? 0.5f * HOLLOW_PI - a : a;
    a = x < 0.0f ? HOLLOW_PI - a : a;
    return y < 0.0f ? 2.0f * HOLLOW_PI - a : a;
}

HOLLOW_FN vec2 directionToSquare(vec3 w) {
    float phi = azimuth(w.y, w.x);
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
