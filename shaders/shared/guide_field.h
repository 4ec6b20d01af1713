// The learned guide field, shared by the kernels and the CPU backend: find a vertex's spatial leaf, then
// sample or evaluate its directional quadtree times a bound of the cosine (design/guiding.md section 3).
// Directions live on the equal-area square (equal_area.h), so a leaf is sampled uniformly.
// The product: at every level a quadrant's flux is weighted by the largest cosine any of its directions
// makes with the surface normal. Quadrants wholly below the surface get nothing, and the density stays
// exact because evaluation walks the same weights.
#ifndef HOLLOW_GUIDE_FIELD_H
#define HOLLOW_GUIDE_FIELD_H
#include "shared/equal_area.h"
#include "shared/layout.h"
#include "shared/scene_access.h"

HOLLOW_BEGIN

// The surface normal as the cosine bound needs it: with its length in xy.
struct GuideNormal {
    vec3 n;
    float rho;
};

HOLLOW_FN GuideNormal guideNormal(vec3 n) {
    GuideNormal g;
    g.n = n;
    g.rho = length(vec2(n.x, n.y));
    return g;
}

HOLLOW_FN float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

// The largest n.xy . (cos phi, sin phi) over the arc of phi from csA to csB (their cosines and sines; the
// arc at most pi wide), given its value at either end: rho where the normal's own phi lies on the arc
// (tested by cross products, with no angle computed), else the larger end.
HOLLOW_FN float phiRangeBound(GuideNormal g, vec2 csA, vec2 csB, float atA, float atB) {
    vec2 nxy = vec2(g.n.x, g.n.y);
    return cross2(csA, nxy) >= 0.0f && cross2(nxy, csB) >= 0.0f ? g.rho : max(atA, atB);
}

// The largest n.z z + a sqrt(1 - z^2) over z in [z0, z1] (s = sqrt(1 - z^2) at either end), given
// r = |(n.z, a)|: a sinusoid in theta, largest at its peak z = n.z / r when a > 0 and the peak is in
// range (tested as n.z against z r, with no division), else at an end.
HOLLOW_FN float zRangeBound(float nz, float a, float r, float z0, float s0, float z1, float s1) {
    float atEnds = max(nz * z0 + a * s0, nz * z1 + a * s1);
    return a > 0.0f && nz >= z0 * r && nz <= z1 * r ? r : atEnds;
}

// Where a walk down a quadtree is: the node's rectangle [lo, lo + size] of the square; the cosine and
// sine of its phi range's ends and of half its width (pi size); and sqrt(1 - z^2) at its z range's ends
// (z = 2 x - 1): carried down instead of recomputed.
struct QuadCursor {
    vec2 lo;
    float size;
    vec2 csLo;
    vec2 csHi;
    vec2 csHalf;
    vec2 sinZ;
};

HOLLOW_FN QuadCursor rootCursor() {
    QuadCursor c;
    c.lo = vec2(0.0f);
    c.size = 1.0f;
    c.csLo = vec2(1.0f, 0.0f);
    c.csHi = vec2(1.0f, 0.0f);
    c.csHalf = vec2(-1.0f, 0.0f);
    c.sinZ = vec2(0.0f);
    return c;
}

// (cos, sin) of phi at the middle of the cursor's phi range.
HOLLOW_FN vec2 cursorMiddle(QuadCursor c) {
    return vec2(c.csLo.x * c.csHalf.x - c.csLo.y * c.csHalf.y, c.csLo.y * c.csHalf.x + c.csLo.x * c.csHalf.y);
}

// z at the middle of the cursor's x range, and sqrt(1 - z^2) there.
HOLLOW_FN vec2 cursorMiddleZ(QuadCursor c) {
    float z = 2.0f * (c.lo.x + 0.5f * c.size) - 1.0f;
    return vec2(z, sqrt(max(0.0f, 1.0f - z * z)));
}

// The four quadrants' sampling weights at the cursor's node `depth` levels down: flux times the largest
// n . w of the quadrant's directions (the phi range first, then the z range), flux alone past the
// cosine levels.
HOLLOW_FN vec4 quadrantWeights(GuideQuadNode q, GuideNormal g, QuadCursor c, uint depth) {
    if (depth >= HOLLOW_GUIDE_COSINE_LEVELS) {
        return q.flux;
    }
    vec2 mid = cursorMiddle(c);
    vec2 nxy = vec2(g.n.x, g.n.y);
    vec3 along = vec3(dot(nxy, c.csLo), dot(nxy, mid), dot(nxy, c.csHi));
    float aLow = phiRangeBound(g, c.csLo, mid, along.x, along.y);
    float aHigh = phiRangeBound(g, mid, c.csHi, along.y, along.z);
    float rLow = sqrt(g.n.z * g.n.z + aLow * aLow);
    float rHigh = sqrt(g.n.z * g.n.z + aHigh * aHigh);
    float z0 = 2.0f * c.lo.x - 1.0f;
    float z1 = 2.0f * (c.lo.x + c.size) - 1.0f;
    vec2 m = cursorMiddleZ(c);
    vec4 bound = vec4(zRangeBound(g.n.z, aLow, rLow, z0, c.sinZ.x, m.x, m.y),
                      zRangeBound(g.n.z, aLow, rLow, m.x, m.y, z1, c.sinZ.y),
                      zRangeBound(g.n.z, aHigh, rHigh, z0, c.sinZ.x, m.x, m.y),
                      zRangeBound(g.n.z, aHigh, rHigh, m.x, m.y, z1, c.sinZ.y));
    return q.flux * max(vec4(0.0f), bound);
}

// The cursor moved into quadrant i (x half i & 1, y half i >> 1).
HOLLOW_FN QuadCursor descend(QuadCursor c, uint i) {
    vec2 mid = cursorMiddle(c);
    float sinMidZ = cursorMiddleZ(c).y;
    float h = 0.5f * c.size;
    c.lo += vec2(float(i & 1u), float(i >> 1u)) * h;
    c.size = h;
    if ((i & 1u) == 0u) {
        c.sinZ.y = sinMidZ;
    } else {
        c.sinZ.x = sinMidZ;
    }
    if ((i >> 1u) == 0u) {
        c.csHi = mid;
    } else {
        c.csLo = mid;
    }
    // Half angle; the sine from sin / 2 cos where that is precise (small angles), else from the cosine.
    float cosHalf = sqrt(max(0.0f, 0.5f * (1.0f + c.csHalf.x)));
    float sinHalf = cosHalf > 0.5f ? c.csHalf.y / (2.0f * cosHalf) : sqrt(max(0.0f, 0.5f * (1.0f - c.csHalf.x)));
    c.csHalf = vec2(cosHalf, sinHalf);
    return c;
}

// Whether the quadtree at root has any weight above the surface of normal n (else it cannot sample).
// Where all four quadrants have flux it has: they tile the sphere, so one holds the normal's own
// direction, whose bound is 1, and the bounds need not be taken.
HOLLOW_FN bool guideQuadtreeUsable(uint root, vec3 n) {
    GuideQuadNode q = guideQuadNode(root);
    if (all(greaterThan(q.flux, vec4(0.0f)))) {
        return true;
    }
    vec4 w = quadrantWeights(q, guideNormal(n), rootCursor(), 0u);
    return w.x + w.y + w.z + w.w > 0.0f;
}

// One walk down the quadtree at root times the cosine bound of normal n that either draws a direction
// (draw: u.x picks the quadrants and is rescaled at each level, u.yz the point within the leaf) or finds
// the density of direction w, with the same loop: a vertex that samples the BSDF still needs the guide's
// density of its direction, and SIMD lanes that draw and lanes that evaluate then walk together instead
// of one after the other (lavapipe runs a row of eight vertices, GPUs 32 or 64).
struct QuadtreeWalk {
    vec3 direction;  // the drawn direction; w where not drawing
    float pdf;       // its density (solid angle); 0 where nothing is above the surface or w has none
};

HOLLOW_FN QuadtreeWalk walkGuideQuadtree(uint root, vec3 n, bool draw, vec3 u, vec3 w) {
    GuideNormal g = guideNormal(n);
    vec2 s = draw ? vec2(0.0f) : directionToSquare(w);
    QuadtreeWalk walk;
    walk.direction = w;
    walk.pdf = 0.0f;
    QuadCursor c = rootCursor();
    float density = 1.0f;  // on the unit square
    float r = u.x;
    uint node = root;
    for (uint depth = 0u; depth < HOLLOW_GUIDE_MAX_QUAD_DEPTH; ++depth) {
        GuideQuadNode q = guideQuadNode(node);
        vec4 weights = quadrantWeights(q, g, c, depth);
        float total = weights.x + weights.y + weights.z + weights.w;
        if (!(total > 0.0f)) {
            return walk;
        }
        uint i = 0u;
        if (draw) {
            // The first quadrant whose running sum passes the target, with no loop (SIMD lanes would run
            // it as often as the row's largest count): the sums only grow, so that is the number of sums
            // at or below it; a quadrant of no weight adds nothing to the sum before it, so it is skipped.
            float target = r * total;
            vec3 sums = vec3(weights.x, weights.x + weights.y, weights.x + weights.y + weights.z);
            i = (target >= sums.x ? 1u : 0u) + (target >= sums.y ? 1u : 0u) + (target >= sums.z ? 1u : 0u);
            float below = i == 0u ? 0.0f : sums[i - 1u];
            r = clamp((target - below) / weights[i], 0.0f, 0.99999994f);
        } else {
            float h = 0.5f * c.size;
            i = (s.x >= c.lo.x + h ? 1u : 0u) + (s.y >= c.lo.y + h ? 2u : 0u);
        }
        if (!(weights[i] > 0.0f)) {
            return walk;  // drawing: rounding put u.x past the last quadrant with weight
        }
        density *= 4.0f * weights[i] / total;
        c = descend(c, i);
        node = q.child[i];
        if (node == 0u) {
            break;
        }
    }
    if (draw) {
        walk.direction = squareToDirection(c.lo + vec2(u.y, u.z) * c.size);
    }
    walk.pdf = density * (0.25f * HOLLOW_INV_PI);
    return walk;
}

// Density (solid angle) of direction w under the quadtree at root times the cosine bound of normal n.
HOLLOW_FN float guideQuadtreePdf(uint root, vec3 n, vec3 w) { return walkGuideQuadtree(root, n, false, vec3(0.0f), w).pdf; }

// A direction from the quadtree at root times the cosine bound of normal n, with its density (what
// guideQuadtreePdf gives); false where nothing is above the surface.
HOLLOW_FN bool sampleGuideQuadtree(uint root, vec3 n, vec3 u, HOLLOW_OUT(vec3) w, HOLLOW_OUT(float) pdf) {
    QuadtreeWalk walk = walkGuideQuadtree(root, n, true, u, n);
    w = walk.direction;
    pdf = walk.pdf;
    return walk.pdf > 0.0f;
}

// The spatial leaf holding position p, from the entry of the vertex's cell (its root, or a redirect to it).
HOLLOW_FN uint guideFieldLeaf(uint root, vec3 p) {
    uint i = root;
    for (uint level = 0u; level < 64u; ++level) {
        GuideSpatialNode s = guideSpatialNode(i);
        if (s.axis == HOLLOW_GUIDE_SPATIAL_LEAF) {
            return i;
        }
        i = s.axis == HOLLOW_GUIDE_SPATIAL_REDIRECT ? s.child : s.child + (p[s.axis] >= s.split ? 1u : 0u);
    }
    return HOLLOW_INVALID_INDEX;
}

HOLLOW_END
#endif
