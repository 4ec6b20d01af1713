#version 460
// The shade stage: one path vertex (shared/path_vertex.h) per hit. Guided roulette decides first what
// becomes of the arriving copy (ended, on as it is, or split into copies, each taking its own slot of the
// camera path's: guided_roulette.h); the first copy scatters here (lib/scatter_copies.glsl), the others
// go to the split queue for scatter_split_copies.
#extension GL_GOOGLE_include_directive : require
#include "lib/scatter_copies.glsl"

// Copies 1 .. d.copies - 1 of the vertex at hit queue entry i, for scatter_split_copies.
void queueSplitCopies(uint i, PathHit hit, PathCopy copy, RouletteDecision d) {
    SplitCopyWorkItem split;
    split.hit = i;
    split.arrived = copy;
    split.throughput = hit.throughput;
    split.copies = d.copies;
    split.weight = d.weight;
    split.survival = d.survival;
    uint first = atomicAdd(counters.splitCount, d.copies - 1u);  // one slot per copy after the first
    for (uint c = 1u; c < d.copies; ++c) {
        split.copy = c;
        splitQueue[first + c - 1u] = split;
    }
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= counters.hitCount) {
        return;
    }
    HitWorkItem item = hitQueue[i];
    RayWorkItem ray = readRay(push.depth & 1u, item.ray);
    const uint slot = ray.pixel;
    const uint path = cameraPathOf(slot);
    PathCopy copy = pathCopies[slot];
    PathHit hit = pathHitOf(item, ray, pathThroughput[slot], copy);
    Surface surf = makeSurface(hit.triangle, hit.barycentrics, hit.rayDirection);
    const FrameUniforms f = pathFrame(frame, hit.pixel);  // the frame, but at the field trial's unguided pixels
    const bool learns = fieldLearningIn(f);
    GuideWorkItem guide = guideOfHit(f, i, surf);
    vec3 emitted = emissionAtHit(f, hit, surf);
    pathRadiance[slot] += emitted;
    if (learns && hit.depth == 0u) {
        pathFieldStates[path].estimate = pathEstimate(emitted, guide);
    }
    if (hit.depth >= frame.maxDepth) {
        return;  // the vertex only emits: nothing to decide or scatter
    }
    RouletteDecision d = oneCopy();  // unless guided roulette, which only field renders use
    if (learns) {
        d = vertexRoulette(f, hit, guide, pathFieldStates[path].estimate, copy.spare + 1u);
    }
    if (d.copies == 0u) {
        atomicAdd(counters.rouletteEnded, 1u);
        return;
    }
    if (d.copies > 1u) {
        atomicAdd(counters.splitCopies, d.copies - 1u);
        queueSplitCopies(i, hit, copy, d);
    }
    scatterCopyOfDecision(f, hit, surf, guide, d, slot, copy.spare, 0u, emitted);
}
