// Ray/box and watertight ray/triangle tests shared by the GPU traversal and the CPU checks.
#ifndef HOLLOW_INTERSECT_H
#define HOLLOW_INTERSECT_H
#include "shared/glsl_cpp.h"

HOLLOW_BEGIN

// Per-ray constants of the watertight test: Woop, Benthin & Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2(1), 2013. The ray is sheared so it runs along +z of a permuted frame.
struct WatertightRay {
    vec3 origin;
    vec3 shear; // (Sx, Sy, Sz)
    int kx;
    int ky;
    int kz;
};

HOLLOW_FN WatertightRay makeWatertightRay(vec3 origin, vec3 dir) {
    WatertightRay r;
    r.origin = origin;
    vec3 a = abs(dir);
    r.kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    if (dir[r.kz] < 0.0f) {
        int swapTmp = r.kx;
        r.kx = r.ky;
        r.ky = swapTmp;
    }
    r.shear = vec3(dir[r.kx] / dir[r.kz], dir[r.ky] / dir[r.kz], 1.0f / dir[r.kz]);
    return r;
}

// gamma(n) of floating-point error analysis: n roundings of unit roundoff 2^-24 bound a relative error.
HOLLOW_FN float roundingGamma(float n) {
    const float unitRoundoff = 5.96046448e-08f;
    return (n * unitRoundoff) / (1.0f - n * unitRoundoff);
}

// A bound on the rounding error of the watertight test's t (Pharr, Jakob & Humphreys, Physically Based
// Rendering 4th ed., 6.8.7), from the sheared vertices' largest coordinates and edge functions. A hit
// closer than it may be the ray's own surface: offsetRayOrigin moves a spawned ray by ulps of each
// coordinate, which does not cover the error where the surface lies near a coordinate plane of a scene far
// from the origin (hotel-room's floor at y = 0, x and z near 1e4 mm: shadow rays hit it again at t = 3e-5
// to 2.5e-4 mm, a third of the sunlit floor's light samples on the GPU, while Embree saw none).
HOLLOW_FN float triangleHitErrorBound(vec3 xs, vec3 ys, vec3 zs, vec3 edges, float invDet) {
    float maxX = max(max(abs(xs.x), abs(xs.y)), abs(xs.z));
    float maxY = max(max(abs(ys.x), abs(ys.y)), abs(ys.z));
    float maxZ = max(max(abs(zs.x), abs(zs.y)), abs(zs.z));
    float maxE = max(max(abs(edges.x), abs(edges.y)), abs(edges.z));
    float deltaX = roundingGamma(5.0f) * (maxX + maxZ);
    float deltaY = roundingGamma(5.0f) * (maxY + maxZ);
    float deltaZ = roundingGamma(3.0f) * maxZ;
    float deltaE = 2.0f * (roundingGamma(2.0f) * maxX * maxY + deltaY * maxX + deltaX * maxY);
    return 3.0f * (roundingGamma(3.0f) * maxE * maxZ + deltaE * maxZ + deltaZ * maxE) * abs(invDet);
}

// Hit in (tMin, tMax), and past the test's own rounding error: writes t and barycentrics (b1, b2) of p1
// and p2.
HOLLOW_FN bool intersectTriangle(WatertightRay r, vec3 p0, vec3 p1, vec3 p2, float tMin, float tMax,
                                 HOLLOW_OUT(float) t, HOLLOW_OUT(vec2) barycentrics) {
    vec3 a = p0 - r.origin;
    vec3 b = p1 - r.origin;
    vec3 c = p2 - r.origin;
    float ax = a[r.kx] - r.shear.x * a[r.kz];
    float ay = a[r.ky] - r.shear.y * a[r.kz];
    float bx = b[r.kx] - r.shear.x * b[r.kz];
    float by = b[r.ky] - r.shear.y * b[r.kz];
    float cx = c[r.kx] - r.shear.x * c[r.kz];
    float cy = c[r.ky] - r.shear.y * c[r.kz];
    float u = cx * by - cy * bx;
    float v = ax * cy - ay * cx;
    float w = bx * ay - by * ax;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) {
        return false;
    }
    float det = u + v + w;
    if (det == 0.0f) {
        return false;
    }
    float az = r.shear.z * a[r.kz];
    float bz = r.shear.z * b[r.kz];
    float cz = r.shear.z * c[r.kz];
    float scaledT = u * az + v * bz + w * cz;
    float invDet = 1.0f / det;
    t = scaledT * invDet;
    if (!(t > tMin && t < tMax)) {
        return false;
    }
    if (t <= triangleHitErrorBound(vec3(ax, bx, cx), vec3(ay, by, cy), vec3(az, bz, cz), vec3(u, v, w), invDet)) {
        return false;
    }
    barycentrics = vec2(v * invDet, w * invDet);
    return true;
}

// Slab test; returns the entry distance or a negative value on a miss. tMax is widened by 2*gamma(3) so
// the box test never rejects what the watertight triangle test accepts (Ize, "Robust BVH Ray
// Traversal", JCGT 2(2), 2013).
HOLLOW_FN float intersectBox(vec3 origin, vec3 invDir, vec3 boxMin, vec3 boxMax, float tMax) {
    vec3 t0 = (boxMin - origin) * invDir;
    vec3 t1 = (boxMax - origin) * invDir;
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    float enter = max(max(tNear.x, tNear.y), max(tNear.z, 0.0f));
    float leave = min(min(tFar.x, tFar.y), min(tFar.z, tMax)) * 1.00000024f;
    return enter <= leave ? enter : -1.0f;
}

// Spawn point off a surface without self-intersection: Wächter & Binder, "A Fast and Robust Method for
// Avoiding Self-Intersection", Ray Tracing Gems, 2019. n must point to the side the ray leaves toward.
HOLLOW_FN vec3 offsetRayOrigin(vec3 p, vec3 n) {
    ivec3 offsetInt = ivec3(256.0f * n);
    vec3 pInt = vec3(intBitsToFloat(floatBitsToInt(p.x) + (p.x < 0.0f ? -offsetInt.x : offsetInt.x)),
                     intBitsToFloat(floatBitsToInt(p.y) + (p.y < 0.0f ? -offsetInt.y : offsetInt.y)),
                     intBitsToFloat(floatBitsToInt(p.z) + (p.z < 0.0f ? -offsetInt.z : offsetInt.z)));
    const float nearOrigin = 1.0f / 32.0f;
    const float floatScale = 1.0f / 65536.0f;
    return vec3(abs(p.x) < nearOrigin ? p.x + floatScale * n.x : pInt.x,
                abs(p.y) < nearOrigin ? p.y + floatScale * n.y : pInt.y,
                abs(p.z) < nearOrigin ? p.z + floatScale * n.z : pInt.z);
}

HOLLOW_END
#endif
