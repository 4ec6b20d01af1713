// Sampling routines and their densities, each sampler paired with its pdf.
#ifndef HOLLOW_SAMPLING_H
#define HOLLOW_SAMPLING_H
#include "shared/glsl_cpp.h"

HOLLOW_BEGIN

#define HOLLOW_PI 3.14159265358979323846f
#define HOLLOW_INV_PI 0.31830988618379067154f

HOLLOW_FN float maxComponent(vec3 v) { return max(v.x, max(v.y, v.z)); }
HOLLOW_FN float luminance(vec3 c) { return dot(c, vec3(0.2126f, 0.7152f, 0.0722f)); }

// The pixel's estimate so far (its film sum: radiance sum, sample count) as luminance; 0 before any sample.
HOLLOW_FN float pixelMeanLuminance(vec4 filmSum) {
    return filmSum.w > 0.0f ? luminance(vec3(filmSum.x, filmSum.y, filmSum.z) / filmSum.w) : 0.0f;
}

// Orthonormal basis around unit n: Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017.
HOLLOW_FN void orthonormalBasis(vec3 n, HOLLOW_OUT(vec3) t, HOLLOW_OUT(vec3) b) {
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float c = n.x * n.y * a;
    t = vec3(1.0f + s * n.x * n.x * a, s * c, -s * n.x);
    b = vec3(c, s + n.y * n.y * a, -n.y);
}

HOLLOW_FN vec3 toLocal(vec3 v, vec3 t, vec3 b, vec3 n) { return vec3(dot(v, t), dot(v, b), dot(v, n)); }
HOLLOW_FN vec3 toWorld(vec3 v, vec3 t, vec3 b, vec3 n) { return v.x * t + v.y * b + v.z * n; }

// Concentric disk mapping: Shirley & Chiu, "A Low Distortion Map Between Disk and Square", 1997.
HOLLOW_FN vec2 sampleConcentricDisk(vec2 u) {
    vec2 o = 2.0f * u - vec2(1.0f);
    if (o.x == 0.0f && o.y == 0.0f) {
        return vec2(0.0f);
    }
    float r;
    float theta;
    if (abs(o.x) > abs(o.y)) {
        r = o.x;
        theta = (HOLLOW_PI / 4.0f) * (o.y / o.x);
    } else {
        r = o.y;
        theta = (HOLLOW_PI / 2.0f) - (HOLLOW_PI / 4.0f) * (o.x / o.y);
    }
    return r * vec2(cos(theta), sin(theta));
}

// Cosine-weighted hemisphere around +z (Malley's method).
HOLLOW_FN vec3 sampleCosineHemisphere(vec2 u) {
    vec2 d = sampleConcentricDisk(u);
    float z = sqrt(max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
    return vec3(d.x, d.y, z);
}

HOLLOW_FN float cosineHemispherePdf(float cosTheta) { return max(cosTheta, 0.0f) * HOLLOW_INV_PI; }

// Uniform direction in the cone of directions within acos(cosMax) of +z.
HOLLOW_FN vec3 sampleUniformCone(vec2 u, float cosMax) {
    float cosTheta = 1.0f - u.x * (1.0f - cosMax);
    float sinTheta = sqrt(max(0.0f, 1.0f - cosTheta * cosTheta));
    float phi = 2.0f * HOLLOW_PI * u.y;
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

HOLLOW_FN float uniformConePdf(float cosMax) { return 1.0f / (2.0f * HOLLOW_PI * (1.0f - cosMax)); }

// Uniform point on a triangle as barycentrics (b1, b2): Heitz, "A Low-Distortion Map Between Triangle and
// Square", 2019.
HOLLOW_FN vec2 sampleUniformTriangle(vec2 u) {
    float b0;
    float b1;
    if (u.x < u.y) {
        b0 = u.x / 2.0f;
        b1 = u.y - b0;
    } else {
        b1 = u.y / 2.0f;
        b0 = u.x - b1;
    }
    return vec2(b1, 1.0f - b0 - b1);
}

// Veach's power heuristic with beta = 2, for two strategies with one sample each.
HOLLOW_FN float powerHeuristic(float pdfA, float pdfB) {
    float a = pdfA * pdfA;
    float b = pdfB * pdfB;
    return a + b > 0.0f ? a / (a + b) : 0.0f;
}

HOLLOW_END
#endif
