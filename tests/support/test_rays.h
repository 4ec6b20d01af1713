// Ray in, hit out: the layout of the test-only traversal kernel (trace_test_rays.comp), shared by it and
// the C++ test that checks the GPU BVH against Embree.
#ifndef HOLLOW_TEST_RAYS_H
#define HOLLOW_TEST_RAYS_H
#include "shared/layout.h"

// The kernel's own bindings: the scene's arrays at the renderer's numbers (BINDING_SCENE_ARRAYS to
// BINDING_TRIANGLES, 0-3), then rays and hits.
#define TEST_BINDING_RAYS 4
#define TEST_BINDING_HITS 5
#define TEST_BINDING_COUNT 6

HOLLOW_BEGIN

struct TestRay {
    vec3 origin;
    float tMax;
    vec3 direction;
    uint anyHit;
};
HOLLOW_STATIC_ASSERT_SIZE(TestRay, 32);

struct TestHit {
    uint triangle;  // HOLLOW_INVALID_INDEX on a miss
    float t;
    vec2 barycentrics;
};
HOLLOW_STATIC_ASSERT_SIZE(TestHit, 16);

HOLLOW_END
#endif
