// Counter-based random numbers: every draw is a pure function of (pixel, sample, seed, dimension), so a
// render is deterministic and the CPU and GPU backends draw identical numbers for the same path vertex.
#ifndef HOLLOW_RNG_H
#define HOLLOW_RNG_H
#include "shared/glsl_cpp.h"

HOLLOW_BEGIN

// Dimensions consumed per path vertex; each stream draws four numbers at once.
#define HOLLOW_RNG_STREAM_CAMERA 0u
#define HOLLOW_RNG_STREAM_LIGHT 1u
#define HOLLOW_RNG_STREAM_BSDF 2u
#define HOLLOW_RNG_STREAM_GUIDE 3u
#define HOLLOW_RNG_STREAMS_PER_VERTEX 4u

// pcg4d: Jarzynski & Olano, "Hash Functions for GPU Rendering", JCGT 9(3), 2020.
HOLLOW_FN uvec4 pcg4d(uvec4 v) {
    v = v * 1664525u + 1013904223u;
    v.x += v.y * v.w;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v.w += v.y * v.z;
    v ^= v >> 16u;
    v.x += v.y * v.w;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v.w += v.y * v.z;
    return v;
}

// 24 high bits to a float in [0, 1): exactly representable, never 1.
HOLLOW_FN float uintToUnitFloat(uint x) { return float(x >> 8u) * (1.0f / 16777216.0f); }

HOLLOW_FN vec4 random4(uint pixel, uint sampleIndex, uint seed, uint dimension) {
    uvec4 h = pcg4d(uvec4(pixel, sampleIndex, seed, dimension));
    return vec4(uintToUnitFloat(h.x), uintToUnitFloat(h.y), uintToUnitFloat(h.z),
                uintToUnitFloat(h.w));
}

HOLLOW_FN uint rngDimension(uint depth, uint stream) {
    return depth * HOLLOW_RNG_STREAMS_PER_VERTEX + stream;
}

HOLLOW_END
#endif
