#version 460
// Turns the queue sizes into indirect dispatch arguments for the next stages (niagara's clustersubmit).
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"

uint groupsFor(uint count) {
    return (count + HOLLOW_WORKGROUP_SIZE - 1u) / HOLLOW_WORKGROUP_SIZE;
}

void setArgs(int stage, uint count) {
    counters.dispatch[stage].x = groupsFor(count);
    counters.dispatch[stage].y = 1u;
    counters.dispatch[stage].z = 1u;
}

void main() {
    if (gl_GlobalInvocationID.x != 0u) {
        return;
    }
    uint rays = counters.rayCount[push.depth & 1u];
    if (push.stage == HOLLOW_DISPATCH_INTERSECT) {
        counters.totalRays += rays;
    }
    if (push.stage == HOLLOW_DISPATCH_SHADOW) {
        counters.totalShadowRays += counters.shadowCount;
    }
    setArgs(HOLLOW_DISPATCH_INTERSECT, rays);
    setArgs(HOLLOW_DISPATCH_SHADE, counters.hitCount);
    setArgs(HOLLOW_DISPATCH_SHADOW, counters.shadowCount);
    setArgs(HOLLOW_DISPATCH_SPLIT, counters.splitCount);
    setArgs(HOLLOW_DISPATCH_MISS, counters.missCount);
}
