#version 460
// The shade stage: one path vertex (shared/path_vertex.h) per hit; its light sample goes to the shadow
// queue and its continuation to the next ray queue.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/scene_access.glsl"
#include "lib/field_vertices.glsl"
#include "shared/guide_record.h"
#include "shared/skeleton_guide.h"

// The vertex's emission, then guided roulette's decision on the arriving path (its throughput scaled by
// the survivor's weight in hit), then, if it goes on, its light sample and continuation. The kernels do
// not split: a path the roulette would split goes on as one copy of weight 1 (unbiased, as any copy
// count is; the CPU backend splits). The first vertex sets the path's estimate I.
VertexResult shadeArrivingPath(inout PathHit hit, Surface surf, GuideWorkItem guide, uint path) {
    vec3 emitted = emissionAtHit(frame, hit, surf);
    if (fieldLearning() && hit.depth == 0u) {
        pathFieldStates[path].estimate = pathEstimate(emitted, guide);
    }
    VertexResult result = emptyVertexResult();
    if (hit.depth < frame.maxDepth) {
        float estimate = fieldLearning() ? pathFieldStates[path].estimate : 0.0;
        RouletteDecision d = vertexRoulette(frame, hit, guide, estimate, 1u);
        if (d.copies > 0u) {
            hit.throughput *= d.weight;
            result = scatterAtVertex(frame, hit, surf, guide);
        } else {
            atomicAdd(counters.rouletteEnded, 1u);
        }
    }
    result.emitted = emitted;
    return result;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= counters.hitCount) {
        return;
    }
    HitWorkItem item = hitQueue[i];
    RayWorkItem ray = readRay(push.depth & 1u, item.ray);
    PathHit hit;
    hit.triangle = item.triangle;
    hit.barycentrics = item.barycentrics;
    hit.t = item.t;
    hit.rayDirection = ray.direction;
    hit.mixturePdf = ray.mixturePdf;
    hit.throughput = pathThroughput[ray.pixel];
    hit.depth = push.depth;
    hit.pixel = push.pixelOffset + ray.pixel;
    hit.sampleIndex = push.sampleIndex;
    hit.branch = 0u;
    GuideWorkItem guide = noGuide(frame, vec3(0.0, 0.0, 1.0));
    if ((frame.flags & (HOLLOW_FLAG_GUIDE | HOLLOW_FLAG_GUIDE_FIELD)) != 0u) {
        guide = guides[i];  // trace_guide_rays' (the skeleton lobe's or the field's)
    }
    Surface surf = makeSurface(hit.triangle, hit.barycentrics, hit.rayDirection);
    VertexResult result = shadeArrivingPath(hit, surf, guide, ray.pixel);
    pathRadiance[ray.pixel] += result.emitted;
    if (guideLearning()) {
        recordVertex(guideRecords[ray.pixel], push.depth, guide, result);
    }
    if (fieldLearning() && fieldVertexRecorded(frame, guide, result)) {
        storeFieldVertex(push.depth, ray.pixel,
                         beginFieldVertex(guide, surf, hit, result, pathRadiance[ray.pixel], vec3(0.0)));
    }
    if (result.shadowRay) {
        ShadowWorkItem shadow;
        shadow.origin = result.shadowOrigin;
        shadow.direction = result.shadowDirection;
        shadow.tMax = result.shadowTMax;
        shadow.pixel = ray.pixel;
        shadow.radiance = result.shadowRadiance * shadowWeight(guide, result);
        uint slot = atomicAdd(counters.shadowCount, 1u);
        shadowQueue[slot] = shadow;
    }
    if (result.continues) {
        pathThroughput[ray.pixel] = result.nextThroughput;
        RayWorkItem next;
        next.origin = result.nextOrigin;
        next.direction = result.nextDirection;
        next.pixel = ray.pixel;
        next.mixturePdf = result.nextMixturePdf;
        pushRay((push.depth + 1u) & 1u, next);
    }
}
