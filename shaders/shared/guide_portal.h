// A guide field leaf's portal (layout.h GuidePortal), shared by the kernels and the CPU backend: the
// opening the skeleton found on the leaf's way to the light (precompute/skeleton/portals.h), sampled
// from the vertex itself, so its directions follow the vertex across the leaf (a leaf's quadtree holds
// one distribution for all of its points, and a 10 cm slit seen from a room is a different direction
// from every point). A point uniform on the rectangle: in solid angle the density toward a point at
// distance t is t^2 / (A |cos theta|) = t^2 / |(edgeU x edgeV) . w|. Its edges are at right angles
// (rectangleRayPdf finds a point's place by projecting onto each; the field refuses other portals).
#ifndef HOLLOW_GUIDE_PORTAL_H
#define HOLLOW_GUIDE_PORTAL_H
#include "shared/layout.h"

HOLLOW_BEGIN

// Whether a leaf's root has a portal (a leaf without one carries a zero rectangle). Its density is
// evaluated wherever there is one, whatever the leaf's share q, so that records carry it and a leaf
// that learned q = 0 can learn a larger q later.
HOLLOW_FN bool hasPortal(GuidePortal q) {
    return dot(q.edgeU, q.edgeU) > 0.0f && dot(q.edgeV, q.edgeV) > 0.0f;
}

// A direction w from p toward a point uniform on the rectangle corner + u edgeU + v edgeV (areaNormal:
// edgeU x edgeV), with its density; false where p lies in the rectangle's plane. Windows
// (window_sampling.h) share it, with their normal computed once.
HOLLOW_FN bool sampleRectangle(vec3 corner, vec3 edgeU, vec3 edgeV, vec3 areaNormal, vec3 p, vec2 u,
                               HOLLOW_OUT(vec3) w, HOLLOW_OUT(float) pdf) {
    vec3 d = corner + u.x * edgeU + u.y * edgeV - p;
    float t2 = dot(d, d);
    if (!(t2 > 0.0f)) {
        return false;
    }
    w = d / sqrt(t2);
    float projected = abs(dot(areaNormal, w));
    if (!(projected > 0.0f)) {
        return false;
    }
    pdf = t2 / projected;
    return true;
}

// The density of direction w from p under sampleRectangle (inverseLengthU2: 1 / |edgeU|^2, and so for
// v): 0 where the ray misses the rectangle.
HOLLOW_FN float rectangleRayPdf(vec3 corner, vec3 edgeU, vec3 edgeV, vec3 areaNormal, float inverseLengthU2,
                                float inverseLengthV2, vec3 p, vec3 w) {
    float along = dot(areaNormal, w);
    if (along == 0.0f) {
        return 0.0f;
    }
    float t = dot(areaNormal, corner - p) / along;
    if (!(t > 0.0f)) {
        return 0.0f;
    }
    vec3 x = p + t * w - corner;
    float a = dot(x, edgeU) * inverseLengthU2;
    float b = dot(x, edgeV) * inverseLengthV2;
    if (a < 0.0f || a > 1.0f || b < 0.0f || b > 1.0f) {
        return 0.0f;
    }
    return t * t / abs(along);
}

// A direction from p toward the portal, from two uniform numbers, with its density; false where p lies
// in the portal's plane.
HOLLOW_FN bool samplePortal(GuidePortal q, vec3 p, vec2 u, HOLLOW_OUT(vec3) w, HOLLOW_OUT(float) pdf) {
    return sampleRectangle(q.corner, q.edgeU, q.edgeV, cross(q.edgeU, q.edgeV), p, u, w, pdf);
}

// The density of direction w from p under samplePortal: 0 where the ray misses the rectangle.
HOLLOW_FN float portalPdf(GuidePortal q, vec3 p, vec3 w) {
    return rectangleRayPdf(q.corner, q.edgeU, q.edgeV, cross(q.edgeU, q.edgeV), 1.0f / dot(q.edgeU, q.edgeU),
                           1.0f / dot(q.edgeV, q.edgeV), p, w);
}

HOLLOW_END
#endif
