#version 460
// The rays of this depth that left the scene (lib/miss_queue.glsl) end their paths with what the lights
// at infinity send along them (environment.h); dispatched only where the scene has such lights.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/miss_queue.glsl"
#include "lib/scene_access.glsl"
#include "shared/path_vertex.h"

void main() {
    uint k = gl_GlobalInvocationID.x;
    if (k >= counters.missCount) {
        return;
    }
    RayWorkItem ray = readRay(push.depth & 1u, missedRay(k));
    pathRadiance[ray.pixel] +=
        pathThroughput[ray.pixel] * escapedAtMiss(frame, ray.origin, ray.direction, ray.mixturePdf, push.depth);
}
