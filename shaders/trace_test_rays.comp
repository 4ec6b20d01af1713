#version 460
// Standalone traversal of a ray array, used to check the GPU BVH against Embree.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/bvh.glsl"

layout(scalar, binding = BINDING_TEST_RAYS) readonly buffer TestRays { TestRay testRays[]; };
layout(scalar, binding = BINDING_TEST_HITS) writeonly buffer TestHits { TestHit testHits[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.pixelCount) {
        return;
    }
    TestRay ray = testRays[i];
    Hit hit = traceRay(ray.origin, ray.direction, ray.tMax, ray.anyHit != 0u);
    TestHit result;
    result.triangle = hit.triangle;
    result.t = hit.t;
    result.barycentrics = hit.barycentrics;
    testHits[i] = result;
}
