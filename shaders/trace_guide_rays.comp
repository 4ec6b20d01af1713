#version 460
// Per hit, before shading: the skeleton lobe's axis toward the nearest node's importance point, c and s —
// c zero unless that point is above the surface and visible from it (an any-hit ray). c depends on the
// vertex only, never on the direction that will be sampled. Renders with the guide field skip this stage
// (evaluate_materials looks the field up: it needs no ray).
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/bvh.glsl"
#include "lib/scene_access.glsl"
#include "shared/vertex_guide.h"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= counters.hitCount) {
        return;
    }
    HitWorkItem hit = hitQueue[i];
    RayWorkItem ray = readRay(push.depth & 1u, hit.ray);
    Surface surf = makeSurface(hit.triangle, hit.barycentrics, ray.direction);
    guides[i] = vertexGuide(frame, surf, push.depth);
}
