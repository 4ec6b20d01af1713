#version 460
// Closest hit for every ray of the current queue; hits go to the hit queue, and where the scene has
// lights at infinity, misses to the miss queue (shade_misses adds what those lights send along them).
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/bvh.glsl"
#include "lib/miss_queue.glsl"
#include "lib/scene_access.glsl"
#include "shared/guide_record.h"

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint queue = push.depth & 1u;
    if (i >= counters.rayCount[queue]) {
        return;
    }
    RayWorkItem ray = readRay(queue, i);
    if (guideLearning()) {
        recordRayTraced(guideRecords[ray.pixel], push.depth);
    }
    Hit hit = traceRay(ray.origin, ray.direction, 3.0e38, false);
    if (hit.triangle == HOLLOW_INVALID_INDEX) {
        if (kLightsAtInfinity) {
            pushMiss(i);
        }
        return;
    }
    HitWorkItem item;
    item.ray = i;
    item.triangle = hit.triangle;
    item.barycentrics = hit.barycentrics;
    item.t = hit.t;
    uint slot = atomicAdd(counters.hitCount, 1u);
    hitQueue[slot] = item;
}
