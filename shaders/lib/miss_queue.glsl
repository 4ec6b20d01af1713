// The rays that left the scene at this depth, for shade_misses: their ray queue indices, kept at the top
// of the hit queue and growing down while the hits grow up from its bottom (both are at most the depth's
// rays, which the queue holds). Not shaded in intersect_closest: there the lights at infinity's code
// (the map, the windows' densities for MIS) cost lavapipe's traversal a third of its time on sky-room,
// for every row of 8 rays where one of them missed.
#ifndef HOLLOW_MISS_QUEUE_GLSL
#define HOLLOW_MISS_QUEUE_GLSL
#include "lib/bindings.glsl"

uint missQueueEntry(uint k) { return uint(hitQueue.length()) - 1u - k; }

void pushMiss(uint ray) {
    uint k = atomicAdd(counters.missCount, 1u);
    hitQueue[missQueueEntry(k)].ray = ray;
}

uint missedRay(uint k) { return hitQueue[missQueueEntry(k)].ray; }

#endif
