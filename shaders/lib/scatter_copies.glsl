// What the shade stage does with a path copy at its vertex, shared by evaluate_materials (each vertex's
// first copy) and scatter_split_copies (the copies guided roulette split off): the copy's light sample
// goes to the shadow queue and its continuation to the next ray queue.
#ifndef HOLLOW_SCATTER_COPIES_GLSL
#define HOLLOW_SCATTER_COPIES_GLSL
#include "lib/bindings.glsl"
#include "lib/scene_access.glsl"
#include "lib/copy_slots.glsl"
#include "lib/field_vertices.glsl"
#include "lib/pass_paths.glsl"
#include "shared/guide_record.h"
#include "shared/trial_pixels.h"
#include "shared/vertex_guide.h"

// The vertex of hit queue entry `item` (its ray `ray`), reached by a copy with `throughput` and state
// `copy` as it arrived.
PathHit pathHitOf(HitWorkItem item, RayWorkItem ray, vec3 throughput, PathCopy copy) {
    const uint path = cameraPathOf(ray.pixel);
    PathHit hit;
    hit.triangle = item.triangle;
    hit.barycentrics = item.barycentrics;
    hit.t = item.t;
    hit.rayDirection = ray.direction;
    hit.mixturePdf = ray.mixturePdf;
    hit.throughput = throughput;
    hit.depth = push.depth;
    hit.pixel = pixelOfPath(path);
    hit.sampleIndex = sampleOfPath(path);
    hit.branch = copy.branch;
    return hit;
}

// The guide at hit queue entry `hitIndex` of a path with frame f: the field's leaf there (no ray to
// trace: looked up here, not in its own stage), the skeleton lobe trace_guide_rays found, or none.
GuideWorkItem guideOfHit(FrameUniforms f, uint hitIndex, Surface surf) {
    if (fieldLearningIn(f)) {
        return fieldGuideAtVertex(f, surf);
    }
    if (skeletonGuide()) {
        return guides[hitIndex];
    }
    return noGuide(frame, vec3(0.0, 0.0, 1.0));
}

// What the vertex's light sample brings where its shadow ray is not occluded.
vec3 shadowLight(VertexResult result, GuideWorkItem guide) {
    return result.shadowRay ? result.shadowRadiance * shadowWeight(guide, result) : vec3(0.0);
}

// light: shadowLight's, what the ray carries.
void pushShadow(VertexResult result, vec3 light, uint slot) {
    ShadowWorkItem shadow;
    shadow.origin = result.shadowOrigin;
    shadow.direction = result.shadowDirection;
    shadow.tMax = result.shadowTMax;
    shadow.pixel = slot;
    shadow.radiance = light;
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

// The rays a path at the field trial's unguided pixels traces, counted for the trial (host/guide/field_trial.h).
void countTrialPixelRays(uint pixel, VertexResult result) {
    if (!trialPixelUnguided(frame.trialPixelShare, frame.seed, pixel)) {
        return;
    }
    if (result.shadowRay) {
        atomicAdd(counters.trialPixelShadowRays, 1u);
    }
    if (result.continues) {
        atomicAdd(counters.trialPixelRays, 1u);
    }
}

// One copy's light sample and continuation at the vertex, on a path with frame f. The field learns from
// each camera path's first copy (copy slot 0, never split off); what its continuation gathers lies in its
// slot and its spare ones.
void scatterCopy(FrameUniforms f, PathHit hit, Surface surf, GuideWorkItem guide, float survival, uint slot, uint spare,
                 vec3 emitted) {
    VertexResult result = scatterAtVertex(f, hit, surf, guide, survival);
    countTrialPixelRays(hit.pixel, result);
    if (result.rouletteEnded) {
        atomicAdd(counters.rouletteEnded, 1u);
    }
    result.emitted = emitted;
    const vec3 light = shadowLight(result, guide);
    if (guideLearning()) {
        recordVertex(guideRecords[slot], push.depth, guide, result);
    }
    if (fieldLearningIn(f) && copyIndexOf(slot) == 0u && fieldVertexRecorded(f, hit, guide, result)) {
        // Its light sample as it will arrive if unoccluded; the shadow stage marks whether it did.
        FieldVertex v = beginFieldVertex(guide, hit, result, pathRadiance[slot], light);
        v.spare = spare;
        storeFieldVertex(push.depth, cameraPathOf(slot), v);
    }
    if (result.shadowRay) {
        pushShadow(result, light, slot);
    }
    if (result.continues) {
        pushContinuation(result, slot, hit.branch, spare);
    }
}

// Copy c of those roulette decision d made of the copy in `slot` with spare slots `spare` that arrived
// at hit: it takes its block of the spare slots (copy 0 the arriving copy's own slot).
void scatterCopyOfDecision(FrameUniforms f, PathHit hit, Surface surf, GuideWorkItem guide, RouletteDecision d,
                           uint slot, uint spare, uint c, vec3 emitted) {
    const uint path = cameraPathOf(slot);
    uint index = copyIndexOf(slot) + copyOffset(spare, d.copies, c);
    uint at = copySlot(path, index);
    if (c > 0u) {  // a new copy: its slot starts from nothing, and the film update is to read it
        pathRadiance[at] = vec3(0.0);
        atomicOr(pathFieldStates[path].usedSlots, 1u << index);
    }
    scatterCopy(f, copyOfHit(hit, d, c), surf, guide, d.survival, at, copyShare(spare, d.copies, c), emitted);
}

#endif
