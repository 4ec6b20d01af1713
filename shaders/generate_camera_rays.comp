#version 460
// One camera ray per camera path of the pass (a pixel's sample), jittered over the pixel (box filter);
// resets the path state.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/copy_slots.glsl"
#include "lib/pass_paths.glsl"
#include "shared/camera.h"
#include "shared/guide_record.h"
#include "shared/trial_pixels.h"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.pathCount) {
        return;
    }
    RayWorkItem ray;
    ray.origin = frame.cameraPosition;
    ray.direction = cameraRayDirection(frame, pixelOfPath(i), sampleOfPath(i));
    uint slot = copySlot(i, 0u);  // the camera path's first copy
    ray.pixel = slot;
    ray.mixturePdf = 0.0;
    rayQueue0[i] = ray;
    if (trialPixelUnguided(frame.trialPixelShare, frame.seed, pixelOfPath(i))) {  // counted for the field trial
        atomicAdd(counters.trialPixelPaths, 1u);
        atomicAdd(counters.trialPixelRays, 1u);
    }
    pathThroughput[slot] = vec3(1.0);
    pathCopies[slot].branch = 0u;
    pathCopies[slot].spare = frame.copySlots - 1u;
    pathRadiance[slot] = vec3(0.0);
    if (guideLearning()) {
        guideRecords[i] = noGuideRecord();  // until its first bounce writes one
    }
    if (fieldLearning()) {
        pathFieldStates[i].recordedDepths = 0u;
        pathFieldStates[i].litDepths = 0u;
        pathFieldStates[i].estimate = 0.0;  // until the first vertex: what a miss brings
        pathFieldStates[i].usedSlots = 1u;  // the copies splitting adds mark theirs
    }
    if (i == 0u) {
        counters.rayCount[0] = push.pathCount;
    }
}
