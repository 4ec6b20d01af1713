#version 460
// The shade stage: emission at the hit (MIS-weighted against light sampling), a light sample pushed to the
// shadow queue, a BSDF sample pushed to the next ray queue, and Russian roulette.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/surface.glsl"
#include "lib/light_sampling.glsl"
#include "intersect.h"
#include "rng.h"

bool neeEnabled() { return (frame.flags & HOLLOW_FLAG_NEE) != 0u; }

void addEmission(HitWorkItem hit, RayWorkItem ray, Surface surf, vec3 beta) {
    vec3 le = emittedRadiance(surf.material, surf.uv, surf.frontFace);
    if (maxComponent(le) <= 0.0) {
        return;
    }
    float weight = 1.0;
    if (neeEnabled() && ray.bsdfPdf > 0.0) {
        weight = powerHeuristic(ray.bsdfPdf, triangleLightPdfAtHit(hit.triangle, ray.direction, hit.t));
    }
    pathRadiance[ray.pixel] += beta * le * weight;
}

void sampleDirectLight(RayWorkItem ray, Surface surf, BsdfParams bsdf, vec3 t, vec3 b, vec3 beta,
                       uint globalPixel) {
    vec3 u = random4(globalPixel, push.sampleIndex, frame.seed,
                     rngDimension(push.depth, HOLLOW_RNG_STREAM_LIGHT)).xyz;
    LightSample ls = sampleLight(surf.position, u);
    if (ls.pdf <= 0.0 || maxComponent(ls.radiance) <= 0.0 ||
        dot(ls.direction, surf.geometricNormal) <= 0.0) {
        return;
    }
    vec3 n = surf.shadingNormal;
    vec3 wo = toLocal(-ray.direction, t, b, n);
    vec3 wi = toLocal(ls.direction, t, b, n);
    vec3 f = bsdfEval(bsdf, wo, wi) * abs(wi.z);
    if (maxComponent(f) <= 0.0) {
        return;
    }
    float weight = ls.isDelta ? 1.0 : powerHeuristic(ls.pdf, bsdfPdf(bsdf, wo, wi));
    ShadowWorkItem shadow;
    shadow.origin = offsetRayOrigin(surf.position, surf.geometricNormal);
    shadow.direction = ls.direction;
    // Stop short of the sampled point so the emitter itself does not occlude it.
    shadow.tMax = ls.isDelta && ls.distance > 1e37 ? ls.distance : ls.distance * (1.0 - 1e-4);
    shadow.pixel = ray.pixel;
    shadow.radiance = beta * f * ls.radiance * (weight / ls.pdf);
    uint slot = atomicAdd(counters.shadowCount, 1u);
    shadowQueue[slot] = shadow;
}

void continuePath(RayWorkItem ray, Surface surf, BsdfParams bsdf, vec3 t, vec3 b, vec3 beta,
                  uint globalPixel) {
    vec4 u = random4(globalPixel, push.sampleIndex, frame.seed,
                     rngDimension(push.depth, HOLLOW_RNG_STREAM_BSDF));
    vec3 n = surf.shadingNormal;
    vec3 wo = toLocal(-ray.direction, t, b, n);
    vec3 wiLocal;
    float pdf;
    if (!bsdfSample(bsdf, wo, u.xyz, wiLocal, pdf)) {
        return;
    }
    vec3 wi = toWorld(wiLocal, t, b, n);
    // A direction below the true surface would leak through it.
    if (dot(wi, surf.geometricNormal) <= 0.0) {
        return;
    }
    beta *= bsdfEval(bsdf, wo, wiLocal) * (abs(wiLocal.z) / pdf);
    if (push.depth + 1u >= frame.rouletteDepth) {
        // Survive with probability min(1, q): MIS weights can push throughput above 1.
        float survive = min(1.0, maxComponent(beta));
        if (u.w >= survive) {
            return;
        }
        beta /= survive;
    }
    if (maxComponent(beta) <= 0.0) {
        return;
    }
    pathThroughput[ray.pixel] = beta;
    RayWorkItem next;
    next.origin = offsetRayOrigin(surf.position, surf.geometricNormal);
    next.direction = wi;
    next.pixel = ray.pixel;
    next.bsdfPdf = pdf;
    pushRay((push.depth + 1u) & 1u, next);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= counters.hitCount) {
        return;
    }
    HitWorkItem hit = hitQueue[i];
    RayWorkItem ray = readRay(push.depth & 1u, hit.ray);
    Surface surf = makeSurface(hit.triangle, hit.barycentrics, ray.direction);
    vec3 beta = pathThroughput[ray.pixel];
    addEmission(hit, ray, surf, beta);
    if (push.depth >= frame.maxDepth) {
        return;
    }
    BsdfParams bsdf = materialBsdf(surf.material, surf.uv);
    vec3 t;
    vec3 b;
    orthonormalBasis(surf.shadingNormal, t, b);
    uint globalPixel = push.pixelOffset + ray.pixel;
    if (neeEnabled() && frame.lightCount > 0u) {
        sampleDirectLight(ray, surf, bsdf, t, b, beta, globalPixel);
    }
    continuePath(ray, surf, bsdf, t, b, beta, globalPixel);
}
