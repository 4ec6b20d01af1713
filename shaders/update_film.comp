#version 460
// Adds each finished camera path (its copies' slots, summed in slot order) to its pixel's running sums;
// non-finite samples are counted, never added. One invocation per pixel of the pass adds the pass's
// samples of it in sample order: the same bits as one pass per sample, whatever the schedule.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/copy_slots.glsl"
#include "shared/guide_record.h"
#include "shared/guided_roulette.h"

void addPath(uint path, uint pixel) {
    // Most paths never split: one slot to read. (The host finishes the field's vertices from the same
    // slots: guide/pass_records.h.)
    uint used = (fieldLearning() ? pathFieldStates[path].usedSlots : 0u) | 1u;
    uint lastUsed = uint(findMSB(used));
    vec3 radiance = vec3(0.0);
    for (uint c = 0u; c <= lastUsed; ++c) {
        if (((used >> c) & 1u) != 0u) {
            radiance += pathRadiance[copySlot(path, c)];
        }
    }
    // Non-finite records are skipped by the learner, as non-finite samples are here.
    if (guideLearning()) {
        finishGuideRecord(guideRecords[path], radiance, pixelMeanLuminance(filmSum[pixel]));
    }
    if (any(isnan(radiance)) || any(isinf(radiance))) {
        atomicAdd(counters.nonFiniteCount, 1u);
        return;
    }
    filmSum[pixel] += vec4(radiance, 1.0);
    filmSquares[pixel] += vec4(radiance * radiance, 0.0);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.pixelCount) {
        return;
    }
    for (uint path = i; path < push.pathCount; path += push.pixelCount) {
        addPath(path, push.pixelOffset + i);
    }
}
