#version 460
// The copies guided roulette split off at this depth's vertices, other than each vertex's first (which
// evaluate_materials scattered): each scatters as it would have in the shade stage, from the vertex as
// its copy arrived (shared/layout.h SplitCopyWorkItem says why they have a stage of their own).
#extension GL_GOOGLE_include_directive : require
#include "lib/scatter_copies.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= counters.splitCount) {
        return;
    }
    SplitCopyWorkItem split = splitQueue[i];
    HitWorkItem item = hitQueue[split.hit];
    RayWorkItem ray = readRay(push.depth & 1u, item.ray);
    PathHit hit = pathHitOf(item, ray, split.throughput, split.arrived);
    Surface surf = makeSurface(hit.triangle, hit.barycentrics, hit.rayDirection);
    RouletteDecision d;
    d.copies = split.copies;
    d.weight = split.weight;
    d.survival = split.survival;
    // Only paths with the field split (never those at the field trial's unguided pixels): the frame is theirs.
    scatterCopyOfDecision(frame, hit, surf, guideOfHit(frame, split.hit, surf), d, ray.pixel, split.arrived.spare,
                          split.copy, vec3(0.0));
}
