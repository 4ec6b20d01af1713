// Where in its pixel a camera sample lands: the (0,2)-sequence (van der Corput's radical inverse and
// Sobol's second dimension, Kollig & Keller 2002), scrambled per pixel and seed by random digits (an XOR,
// which keeps the sequence's net property). Every 2^k consecutive samples from 0 cover the pixel's
// 2^k elementary intervals of each shape once, so an edge or a slit narrower than the pixel converges
// faster than with independent positions (error about N^-1.5 instead of N^-1 at such pixels), and the
// render stays a pure function of (pixel, sample, seed): same image on both backends, resumed or sharded.
#ifndef HOLLOW_PIXEL_SAMPLES_H
#define HOLLOW_PIXEL_SAMPLES_H
#include "shared/rng.h"

HOLLOW_BEGIN

// Sobol's second dimension: the generator matrix's columns v_k, each v_{k-1} ^ (v_{k-1} >> 1) from 2^31.
HOLLOW_FN uint sobolSecondDimension(uint index) {
    uint result = 0u;
    uint column = 1u << 31u;
    for (uint i = index; i != 0u; i >>= 1u) {
        if ((i & 1u) != 0u) {
            result ^= column;
        }
        column ^= column >> 1u;
    }
    return result;
}

// Sample sampleIndex's position in pixel `pixel`, in [0, 1)^2.
HOLLOW_FN vec2 pixelSamplePosition(uint pixel, uint sampleIndex, uint seed) {
    uvec4 scramble = pcg4d(uvec4(pixel, seed, 0x9e3779b9u, HOLLOW_RNG_STREAM_CAMERA));
    uint x = bitfieldReverse(sampleIndex) ^ scramble.x;
    uint y = sobolSecondDimension(sampleIndex) ^ scramble.y;
    return vec2(uintToUnitFloat(x), uintToUnitFloat(y));
}

HOLLOW_END
#endif
