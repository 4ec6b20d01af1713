#version 460
// The shade stage: one path vertex (shared/path_vertex.h) per hit; its light sample goes to the shadow
// queue and its continuation to the next ray queue.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/scene_access.glsl"
#include "shared/guide_record.h"
#include "shared/skeleton_guide.h"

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
    if ((frame.flags & HOLLOW_FLAG_GUIDE) != 0u) {
        guide = guides[i];
    }
    VertexResult result = shadePathVertex(frame, hit, makeSurface(hit.triangle, hit.barycentrics, hit.rayDirection), guide);
    pathRadiance[ray.pixel] += result.emitted;
    if (guideLearning()) {
        recordVertex(guideRecords[ray.pixel], push.depth, guide, result);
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
