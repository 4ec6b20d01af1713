// The paper's skeleton lobe and its one-sample mixture with the BSDF (method.md sections 3 and 4):
// p_skel(w) = (s + 1) / (2 pi) * max(0, dot(a, w))^s around the axis a toward the importance point (the
// paper prints s + 2, which normalizes a Phong lobe times the cosine, not cos^s), chosen with probability
// c; every sampled direction is weighted by f / (c p_skel + (1 - c) p_bsdf).
#ifndef HOLLOW_SKELETON_SAMPLING_H
#define HOLLOW_SKELETON_SAMPLING_H
#include "shared/glsl_cpp.h"
#include "shared/sampling.h"

HOLLOW_BEGIN

HOLLOW_FN float skeletonLobePdf(vec3 axis, float s, vec3 w) {
    float c = dot(axis, w);
    return c > 0.0f ? (s + 1.0f) * (0.5f * HOLLOW_INV_PI) * pow(c, s) : 0.0f;
}

// cos(theta) = u.x^(1 / (s + 1)), phi = 2 pi u.y around the axis.
HOLLOW_FN vec3 sampleSkeletonLobe(vec3 axis, float s, vec2 u) {
    float cosTheta = pow(max(u.x, 1e-30f), 1.0f / (s + 1.0f));
    float sinTheta = sqrt(max(0.0f, 1.0f - cosTheta * cosTheta));
    float phi = 2.0f * HOLLOW_PI * u.y;
    vec3 t;
    vec3 b;
    orthonormalBasis(axis, t, b);
    return toWorld(vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta), t, b, axis);
}

// One-sample mixture density (balance heuristic): both densities for every direction.
HOLLOW_FN float skeletonMixturePdf(float c, float skeletonPdf, float bsdfPdfValue) {
    return c * skeletonPdf + (1.0f - c) * bsdfPdfValue;
}

HOLLOW_END
#endif
