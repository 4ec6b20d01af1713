#version 460
// Test only: the renderer's BVH traversal (lib/bvh.glsl) over an array of rays, to check it against Embree.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#include "support/test_rays.h"

layout(scalar, binding = TEST_BINDING_RAYS) readonly buffer TestRays { TestRay testRays[]; };
layout(scalar, binding = TEST_BINDING_HITS) writeonly buffer TestHits { TestHit testHits[]; };
layout(push_constant, scalar) uniform Push { uint rayCount; uint wide; };
#define HOLLOW_WIDE_BVH (wide != 0u)
layout(local_size_x = HOLLOW_WORKGROUP_SIZE) in;

#include "lib/bvh.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= rayCount) {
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
