#version 460
// Adds each finished path to its pixel's running sums; non-finite samples are counted, never added.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/field_vertices.glsl"
#include "shared/guide_record.h"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.pixelCount) {
        return;
    }
    vec3 radiance = pathRadiance[i];
    uint pixel = push.pixelOffset + i;
    // Non-finite records are skipped by the learner, as non-finite samples are here.
    if (guideLearning()) {
        finishGuideRecord(guideRecords[i], radiance, pixelMeanLuminance(filmSum[pixel]));
    }
    if (fieldLearning()) {
        finishFieldVertices(i, radiance);
    }
    if (any(isnan(radiance)) || any(isinf(radiance))) {
        atomicAdd(counters.nonFiniteCount, 1u);
        return;
    }
    filmSum[pixel] += vec4(radiance, 1.0);
    filmSquares[pixel] += vec4(radiance * radiance, 0.0);
}
