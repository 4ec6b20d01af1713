// One window of the frame's (layout.h Window): the rectangle an environment light sample may go
// through (window_sampling.h), what it needs of it computed once, and the tests of it that need nothing
// of the scene, so the host builds windows with the same code.
#ifndef HOLLOW_WINDOW_H
#define HOLLOW_WINDOW_H
#include "shared/guide_portal.h"
#include "shared/layout.h"
#include "shared/sampling.h"

HOLLOW_BEGIN

// The window corner + u edgeU + v edgeV (edgeU x edgeV pointing out of the scene).
HOLLOW_FN Window makeWindow(vec3 corner, vec3 edgeU, vec3 edgeV) {
    Window w;
    w.corner = corner;
    w.edgeU = edgeU;
    w.edgeV = edgeV;
    w.inverseLengthU2 = 1.0f / dot(edgeU, edgeU);
    w.inverseLengthV2 = 1.0f / dot(edgeV, edgeV);
    w.areaNormal = cross(edgeU, edgeV);
    w.centre = corner + 0.5f * (edgeU + edgeV);
    return w;
}

// The density of direction d from x under a point uniform on window w: 0 where the ray misses it.
HOLLOW_FN float windowRayPdf(Window w, vec3 x, vec3 d) {
    return rectangleRayPdf(w.corner, w.edgeU, w.edgeV, w.areaNormal, w.inverseLengthU2, w.inverseLengthV2, x, d);
}

// How likely the point x is to pick window w: its solid angle, approximated from the rectangle's centre
// as A cos / d^2 (at most 2 pi); 0 where x is on the window's outer side, or in its plane.
HOLLOW_FN float windowWeight(Window w, vec3 x) {
    vec3 toCentre = w.centre - x;
    float along = dot(w.areaNormal, toCentre);  // the area times |toCentre| cos
    if (!(along > 0.0f)) {
        return 0.0f;
    }
    float d2 = dot(toCentre, toCentre);
    return min(along / (d2 * sqrt(d2)), 2.0f * HOLLOW_PI);
}

HOLLOW_END
#endif
