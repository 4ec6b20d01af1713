#version 460
// The shade stage: one path vertex (shared/path_vertex.h) per hit. Guided roulette decides first what
// becomes of the arriving copy (ended, on as it is, or split into copies, each taking its own slot of the
// camera path's: guided_roulette.h); each copy's light sample goes to the shadow queue and its
// continuation to the next ray queue.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/scene_access.glsl"
#include "lib/copy_slots.glsl"
#include "lib/field_vertices.glsl"
#include "lib/pass_paths.glsl"
#include "shared/guide_record.h"
#include "shared/vertex_guide.h"

void pushShadow(VertexResult result, GuideWorkItem guide, uint slot) {
    ShadowWorkItem shadow;
    shadow.origin = result.shadowOrigin;
    shadow.direction = result.shadowDirection;
    shadow.tMax = result.shadowTMax;
    shadow.pixel = slot;
    shadow.radiance = result.shadowRadiance * shadowWeight(guide, result);
    uint at = atomicAdd(counters.shadowCount, 1u);
    shadowQueue[at] = shadow;
}

void pushContinuation(VertexResult result, uint slot, uint branch, uint spare) {
    pathThroughput[slot] = result.nextThroughput;
    pathCopies[slot].branch = branch;
    pathCopies[slot].spare = spare;
    RayWorkItem next;
    next.origin = result.nextOrigin;
    next.direction = result.nextDirection;
    next.pixel = slot;
    next.mixturePdf = result.nextMixturePdf;
    pushRay((push.depth + 1u) & 1u, next);
}

// One copy's light sample and continuation at the vertex. The field learns from each camera path's first
// copy (copy slot 0, never split off); what its continuation gathers lies in its slot and its spare ones.
void scatterCopy(PathHit hit, Surface surf, GuideWorkItem guide, float survival, uint slot, uint spare, vec3 emitted) {
    VertexResult result = scatterAtVertex(frame, hit, surf, guide, survival);
    if (result.rouletteEnded) {
        atomicAdd(counters.rouletteEnded, 1u);
    }
    result.emitted = emitted;
    if (guideLearning()) {
        recordVertex(guideRecords[slot], push.depth, guide, result);
    }
    if (fieldLearning() && copyIndexOf(slot) == 0u && fieldVertexRecorded(frame, guide, result)) {
        FieldVertex v = beginFieldVertex(guide, hit, result, pathRadiance[slot], vec3(0.0));
        v.spare = spare;
        storeFieldVertex(push.depth, cameraPathOf(slot), v);
    }
    if (result.shadowRay) {
        pushShadow(result, guide, slot);
    }
    if (result.continues) {
        pushContinuation(result, slot, hit.branch, spare);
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
    PathHit hit;
    hit.triangle = item.triangle;
    hit.barycentrics = item.barycentrics;
    hit.t = item.t;
    hit.rayDirection = ray.direction;
    hit.mixturePdf = ray.mixturePdf;
    hit.throughput = pathThroughput[slot];
    hit.depth = push.depth;
    hit.pixel = pixelOfPath(path);
    hit.sampleIndex = sampleOfPath(path);
    hit.branch = copy.branch;
    Surface surf = makeSurface(hit.triangle, hit.barycentrics, hit.rayDirection);
    GuideWorkItem guide = noGuide(frame, vec3(0.0, 0.0, 1.0));
    if (fieldLearning()) {
        guide = fieldGuideAtVertex(frame, surf);  // no ray to trace: looked up here, not in its own stage
    } else if (skeletonGuide()) {
        guide = guides[i];  // trace_guide_rays' skeleton lobe
    }
    vec3 emitted = emissionAtHit(frame, hit, surf);
    pathRadiance[slot] += emitted;
    if (fieldLearning() && hit.depth == 0u) {
        pathFieldStates[path].estimate = pathEstimate(emitted, guide);
    }
    if (hit.depth >= frame.maxDepth) {
        return;  // the vertex only emits: nothing to decide or scatter
    }
    RouletteDecision d = oneCopy();  // unless guided roulette, which only field renders use
    if (fieldLearning()) {
        d = vertexRoulette(frame, hit, guide, pathFieldStates[path].estimate, copy.spare + 1u);
    }
    if (d.copies == 0u) {
        atomicAdd(counters.rouletteEnded, 1u);
    }
    if (d.copies > 1u) {
        atomicAdd(counters.splitCopies, d.copies - 1u);
    }
    for (uint c = 0u; c < d.copies; ++c) {
        uint index = copyIndexOf(slot) + copyOffset(copy.spare, d.copies, c);
        uint at = copySlot(path, index);
        if (c > 0u) {  // a new copy: its slot starts from nothing, and the film update is to read it
            pathRadiance[at] = vec3(0.0);
            atomicOr(pathFieldStates[path].usedSlots, 1u << index);
        }
        scatterCopy(copyOfHit(hit, d, c), surf, guide, d.survival, at, copyShare(copy.spare, d.copies, c),
                    c == 0u ? emitted : vec3(0.0));
    }
}
