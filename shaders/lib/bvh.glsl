// Stack-based BVH traversal for closest and any hit, nearer children first: the four-wide tree where
// HOLLOW_WIDE_BVH holds (by default the pipeline constant kWideBvh, so each pipeline holds one traversal),
// else the two-wide one.
#ifndef HOLLOW_BVH_GLSL
#define HOLLOW_BVH_GLSL
#include "shared/intersect.h"
#include "lib/scene_arrays.glsl"

struct Hit {
    uint triangle;
    float t;
    vec2 barycentrics;
};

Hit noHit(float tMax) {
    Hit hit;
    hit.triangle = HOLLOW_INVALID_INDEX;
    hit.t = tMax;
    hit.barycentrics = vec2(0.0);
    return hit;
}

// Pops the stack (arrays `stack` and `stackEntry`, `stackSize` entries) down to the first entry the ray
// enters before hit.t, into `next`; `found` false when none is left. A macro, as GLSL would copy arrays
// passed to a function.
#define HOLLOW_POP_STACK(next, found)                \
    found = false;                                   \
    while (stackSize > 0u && !found) {               \
        --stackSize;                                 \
        found = stackEntry[stackSize] <= hit.t;      \
        next = stack[stackSize];                     \
    }

vec3 safeInverse(vec3 d) {
    // A zero component would make 0 * inf = NaN in the slab test.
    const float tiny = 1e-30;
    return vec3(1.0) / vec3(abs(d.x) > tiny ? d.x : (d.x >= 0.0 ? tiny : -tiny),
                            abs(d.y) > tiny ? d.y : (d.y >= 0.0 ? tiny : -tiny),
                            abs(d.z) > tiny ? d.z : (d.z >= 0.0 ? tiny : -tiny));
}

#ifndef HOLLOW_WIDE_BVH
#define HOLLOW_WIDE_BVH kWideBvh
#endif

// The leaf's triangles [first, first + count) against the ray, closer than hit.t; true on any hit.
bool intersectLeaf(WatertightRay wray, uint first, uint count, bool anyHit, inout Hit hit) {
    bool any = false;
    for (uint i = 0u; i < count; ++i) {
        uint tri = first + i;
        float t;
        vec2 b;
        Triangle v = sceneTriangle(tri);
        if (intersectTriangle(wray, v.p0, v.p1, v.p2, 0.0, hit.t, t, b)) {
            hit.triangle = tri;
            hit.t = t;
            hit.barycentrics = b;
            any = true;
            if (anyHit) {
                return true;
            }
        }
    }
    return any;
}

// Orders two (entry distance, node) pairs, nearer first.
void orderPair(inout float ta, inout float tb, inout uint na, inout uint nb) {
    if (tb < ta) {
        float t = ta;
        ta = tb;
        tb = t;
        uint n = na;
        na = nb;
        nb = n;
    }
}

const float kNoEntry = 3.0e38;

// A stack entry of the wide traversal: an inner node's index, or a leaf (bit 31) with its triangle
// count - 1 in bits 27-30 and its first triangle below (collapseToWide checks both fit).
uint wideEntry(uint child, uint count) { return count > 0u ? (0x80000000u | ((count - 1u) << 27) | child) : child; }

// The distance at which the ray enters slot s's box; kNoEntry where it misses it or the slot is empty.
float wideSlotEntry(WideBvhNode n, uint s, vec3 origin, vec3 invDir, float tMax) {
    if (n.count[s] == HOLLOW_WIDE_BVH_EMPTY) {
        return kNoEntry;
    }
    float t = intersectBox(origin, invDir, n.childMin[s], n.childMax[s], tMax);
    return t < 0.0 ? kNoEntry : t;
}

// The four-wide tree: a node (one 128-byte read) has its four boxes tested and the children they hold,
// leaves and inner nodes alike, sorted by a fixed network (no dynamically indexed arrays, which
// lavapipe keeps in memory) onto the stack so the nearest is taken next; leaves are intersected when
// taken, at one place of the loop.
Hit traceRayWide(vec3 origin, vec3 direction, float tMax, bool anyHit) {
    Hit hit = noHit(tMax);
    WatertightRay wray = makeWatertightRay(origin, direction);
    vec3 invDir = safeInverse(direction);
    uint stack[HOLLOW_WIDE_BVH_STACK_SIZE];
    float stackEntry[HOLLOW_WIDE_BVH_STACK_SIZE];
    uint stackSize = 0u;
    uint entry = 0u;
    while (true) {
        if ((entry & 0x80000000u) != 0u) {
            if (intersectLeaf(wray, entry & 0x07ffffffu, ((entry >> 27) & 15u) + 1u, anyHit, hit) && anyHit) {
                return hit;
            }
        } else {
            WideBvhNode n = sceneWideBvhNode(entry);
            float t0 = wideSlotEntry(n, 0u, origin, invDir, hit.t);
            float t1 = wideSlotEntry(n, 1u, origin, invDir, hit.t);
            float t2 = wideSlotEntry(n, 2u, origin, invDir, hit.t);
            float t3 = wideSlotEntry(n, 3u, origin, invDir, hit.t);
            uint e0 = wideEntry(n.child[0], n.count[0]);
            uint e1 = wideEntry(n.child[1], n.count[1]);
            uint e2 = wideEntry(n.child[2], n.count[2]);
            uint e3 = wideEntry(n.child[3], n.count[3]);
            orderPair(t0, t1, e0, e1);
            orderPair(t2, t3, e2, e3);
            orderPair(t0, t2, e0, e2);
            orderPair(t1, t3, e1, e3);
            orderPair(t1, t2, e1, e2);
            if (t3 < kNoEntry) {
                stack[stackSize] = e3;
                stackEntry[stackSize] = t3;
                ++stackSize;
            }
            if (t2 < kNoEntry) {
                stack[stackSize] = e2;
                stackEntry[stackSize] = t2;
                ++stackSize;
            }
            if (t1 < kNoEntry) {
                stack[stackSize] = e1;
                stackEntry[stackSize] = t1;
                ++stackSize;
            }
            if (t0 < kNoEntry) {
                entry = e0;
                continue;
            }
        }
        bool found;
        HOLLOW_POP_STACK(entry, found)
        if (!found) {
            break;
        }
    }
    return hit;
}

// anyHit: stop at the first intersection in (0, tMax).
Hit traceRayBinary(vec3 origin, vec3 direction, float tMax, bool anyHit) {
    Hit hit = noHit(tMax);
    WatertightRay wray = makeWatertightRay(origin, direction);
    vec3 invDir = safeInverse(direction);

    uint stack[HOLLOW_BVH_STACK_SIZE];
    float stackEntry[HOLLOW_BVH_STACK_SIZE];
    uint stackSize = 0u;
    uint node = 0u;
    BvhNode root = sceneBvhNode(0u);
    if (intersectBox(origin, invDir, root.boundsMin, root.boundsMax, tMax) < 0.0) {
        return hit;
    }
    while (true) {
        BvhNode n = sceneBvhNode(node);
        if (n.triangleCount > 0u) {
            if (intersectLeaf(wray, n.firstChildOrTriangle, n.triangleCount, anyHit, hit) && anyHit) {
                return hit;
            }
        } else {
            uint left = n.firstChildOrTriangle;
            uint right = left + 1u;
            BvhNode l = sceneBvhNode(left);
            BvhNode r = sceneBvhNode(right);
            float tLeft = intersectBox(origin, invDir, l.boundsMin, l.boundsMax, hit.t);
            float tRight = intersectBox(origin, invDir, r.boundsMin, r.boundsMax, hit.t);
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
        bool found;
        HOLLOW_POP_STACK(node, found)
        if (!found) {
            break;
        }
    }
    return hit;
}

Hit traceRay(vec3 origin, vec3 direction, float tMax, bool anyHit) {
    if (HOLLOW_WIDE_BVH) {
        return traceRayWide(origin, direction, tMax, anyHit);
    }
    return traceRayBinary(origin, direction, tMax, anyHit);
}

// shared/scene_access.h's any-hit query.
bool sceneOccluded(vec3 origin, vec3 direction, float tMax) {
    return traceRay(origin, direction, tMax, true).triangle != HOLLOW_INVALID_INDEX;
}

#endif
