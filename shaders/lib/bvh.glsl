// Stack-based BVH traversal for closest and any hit, nearer child first.
#ifndef HOLLOW_BVH_GLSL
#define HOLLOW_BVH_GLSL
#include "shared/intersect.h"

struct Hit {
    uint triangle;
    float t;
    vec2 barycentrics;
};

vec3 safeInverse(vec3 d) {
    // A zero component would make 0 * inf = NaN in the slab test.
    const float tiny = 1e-30;
    return vec3(1.0) / vec3(abs(d.x) > tiny ? d.x : (d.x >= 0.0 ? tiny : -tiny),
                            abs(d.y) > tiny ? d.y : (d.y >= 0.0 ? tiny : -tiny),
                            abs(d.z) > tiny ? d.z : (d.z >= 0.0 ? tiny : -tiny));
}

// anyHit: stop at the first intersection in (0, tMax).
Hit traceRay(vec3 origin, vec3 direction, float tMax, bool anyHit) {
    Hit hit;
    hit.triangle = HOLLOW_INVALID_INDEX;
    hit.t = tMax;
    hit.barycentrics = vec2(0.0);
    WatertightRay wray = makeWatertightRay(origin, direction);
    vec3 invDir = safeInverse(direction);

    uint stack[HOLLOW_BVH_STACK_SIZE];
    float stackEntry[HOLLOW_BVH_STACK_SIZE];
    uint stackSize = 0u;
    uint node = 0u;
    if (intersectBox(origin, invDir, bvhNodes[0].boundsMin, bvhNodes[0].boundsMax, tMax) < 0.0) {
        return hit;
    }
    while (true) {
        BvhNode n = bvhNodes[node];
        if (n.triangleCount > 0u) {
            for (uint i = 0u; i < n.triangleCount; ++i) {
                uint tri = n.firstChildOrTriangle + i;
                float t;
                vec2 b;
                if (intersectTriangle(wray, triangles[tri].p0, triangles[tri].p1, triangles[tri].p2, 0.0,
                                      hit.t, t, b)) {
                    hit.triangle = tri;
                    hit.t = t;
                    hit.barycentrics = b;
                    if (anyHit) {
                        return hit;
                    }
                }
            }
        } else {
            uint left = n.firstChildOrTriangle;
            uint right = left + 1u;
            float tLeft = intersectBox(origin, invDir, bvhNodes[left].boundsMin, bvhNodes[left].boundsMax, hit.t);
            float tRight =
                intersectBox(origin, invDir, bvhNodes[right].boundsMin, bvhNodes[right].boundsMax, hit.t);
            bool hitLeft = tLeft >= 0.0;
            bool hitRight = tRight >= 0.0;
            if (hitLeft && hitRight) {
                uint nearChild = tLeft <= tRight ? left : right;
                uint farChild = tLeft <= tRight ? right : left;
                stack[stackSize] = farChild;
                stackEntry[stackSize] = max(tLeft, tRight);
                ++stackSize;
                node = nearChild;
                continue;
            }
            if (hitLeft || hitRight) {
                node = hitLeft ? left : right;
                continue;
            }
        }
        // Pop the next far child that can still hold a closer hit.
        bool found = false;
        while (stackSize > 0u && !found) {
            --stackSize;
            found = stackEntry[stackSize] <= hit.t;
            node = stack[stackSize];
        }
        if (!found) {
            break;
        }
    }
    return hit;
}

// shared/scene_access.h's any-hit query.
bool sceneOccluded(vec3 origin, vec3 direction, float tMax) {
    return traceRay(origin, direction, tMax, true).triangle != HOLLOW_INVALID_INDEX;
}

#endif
