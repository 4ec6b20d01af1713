#version 460
// Adds each finished path to its pixel's running sums; non-finite samples are counted, never added.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "shared/sampling.h"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.pixelCount) {
        return;
    }
    vec3 radiance = pathRadiance[i];
    uint pixel = push.pixelOffset + i;
    // What the first bounce's sampled direction brought (non-finite ones are skipped by the host too).
    if (guideLearning()) {
        guideRecords[i].pixelMean = pixelMeanLuminance(filmSum[pixel]);
        if (guideRecords[i].node != HOLLOW_INVALID_INDEX) {
            guideRecords[i].contribution = luminance(radiance) - guideRecords[i].direct;
        }
    }
    if (any(isnan(radiance)) || any(isinf(radiance))) {
        atomicAdd(counters.nonFiniteCount, 1u);
        return;
    }
    filmSum[pixel] += vec4(radiance, 1.0);
    filmSquares[pixel] += vec4(radiance * radiance, 0.0);
}
