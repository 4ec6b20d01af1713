// One path vertex of the estimator, shared by the GPU shade kernel and the CPU backend: emission at the
// hit (MIS-weighted against light sampling), one light sample (a shadow ray that adds its radiance if
// unoccluded), and the continuation with Russian roulette, drawn from the one-sample mixture of the
// skeleton lobe (probability c) and the BSDF (1 - c), weighted by the mixture density.
#ifndef HOLLOW_PATH_VERTEX_H
#define HOLLOW_PATH_VERTEX_H
#include "shared/guide_field.h"
#include "shared/guide_portal.h"
#include "shared/guided_roulette.h"
#include "shared/intersect.h"
#include "shared/light_sampling.h"
#include "shared/rng.h"
#include "shared/skeleton_sampling.h"
#include "shared/surface.h"

HOLLOW_BEGIN

struct PathHit {
    uint triangle;
    vec2 barycentrics;
    float t;
    vec3 rayDirection;
    float mixturePdf;  // density of the bounce that made the ray under its mixture; 0 for camera rays
    vec3 throughput;
    uint depth;        // bounces before this hit
    uint pixel;        // film pixel, for the random numbers
    uint sampleIndex;
    uint branch;       // 0, or the copy a split made (guided_roulette.h): its own random numbers
};

// The seed of the path's random numbers: the render's, and the branch where the path split.
HOLLOW_FN uint pathSeed(FrameUniforms frame, PathHit hit) { return frame.seed ^ hit.branch; }

struct VertexResult {
    vec3 emitted;         // added to the path's radiance now
    bool shadowRay;       // a light sample to test
    vec3 shadowOrigin;
    vec3 shadowDirection;
    float shadowTMax;
    vec3 shadowRadiance;  // added if the shadow ray is unoccluded, times shadowWeight (MIS)
    // The light sample's densities, for its MIS weight (shadowWeight), taken once the shadow ray is
    // known to be unoccluded.
    float shadowLightPdf;  // 0: a delta light, weight 1
    float shadowBsdfPdf;
    bool continues;       // a continuation ray
    vec3 nextOrigin;
    vec3 nextDirection;
    float nextMixturePdf;  // what MIS weighs the continuation by (continuationMisPdf), not always its density
    vec3 nextThroughput;
    // The continuation as drawn, kept even when it is then cut (Russian roulette): what adaptive
    // guiding learns from at the first bounce. sampledPdf is 0 when no direction was drawn.
    vec3 sampledDirection;
    float sampledPdf;      // under the vertex's mixture
    float sampledBsdfPdf;  // under BSDF sampling alone
    float sampledGuidePdf; // under the guide alone (0 where the vertex samples the BSDF alone); for a
                           // field leaf, under its quadtree alone
    float sampledPortalPdf; // under a field leaf's portal alone
    float sampledBsdfCosine; // luminance of f * |cos| toward it
    bool fieldRecord;      // whether the vertex gives the guide field a record (field_record.h)
    bool rouletteEnded;    // guided roulette cut the continuation
};

HOLLOW_FN bool neeEnabled(FrameUniforms frame) { return (frame.flags & HOLLOW_FLAG_NEE) != 0u; }

HOLLOW_FN vec3 emissionAtHit(FrameUniforms frame, PathHit hit, Surface surf) {
    vec3 le = emittedRadiance(surf.material, surf.uv, surf.frontFace);
    if (maxComponent(le) <= 0.0f) {
        return vec3(0.0f);
    }
    float weight = 1.0f;
    if (neeEnabled(frame) && hit.mixturePdf > 0.0f) {
        weight = powerHeuristic(hit.mixturePdf, triangleLightPdfAtHit(hit.triangle, hit.rayDirection, hit.t));
    }
    return hit.throughput * le * weight;
}

// What a ray from origin that left the scene brings back: the lights at infinity, weighted against light
// sampling as emitter hits are; camera rays see them only where the scene shows its background.
HOLLOW_FN vec3 escapedAtMiss(FrameUniforms frame, vec3 origin, vec3 direction, float mixturePdf, uint depth) {
    if (depth == 0u && frame.lights.cameraSeesInfinite == 0u) {
        return vec3(0.0f);
    }
    return escapedRadiance(frame.lights, origin, direction, neeEnabled(frame) && mixturePdf > 0.0f, mixturePdf);
}

// A direction's densities under the guide alone (guide), and for a field leaf under its two parts: its
// quadtree and its portal, which the leaf's portal share q mixes, guide = (1 - q) quadtree + q portal.
struct GuideDensity {
    float guide;
    float quadtree;
    float portal;
};

HOLLOW_FN GuideDensity lobeDensity(float pdf) {
    GuideDensity d;
    d.guide = pdf;
    d.quadtree = pdf;
    d.portal = 0.0f;
    return d;
}

HOLLOW_FN GuideDensity fieldDensity(GuidePortal portal, float quadtree, float portalDensity) {
    GuideDensity d;
    d.quadtree = quadtree;
    d.portal = portalDensity;
    d.guide = portal.share > 0.0f ? (1.0f - portal.share) * quadtree + portal.share * portalDensity : quadtree;
    return d;
}

// The guide's part of a continuation from p: where `draw`, a direction wi drawn from the guide alone (pick,
// uniform, chooses a field leaf's portal below its share, else its quadtree; u the rest), else the
// direction wi as given; either way its densities. False where drawing finds nothing. A field leaf walks
// its quadtree once either way (guide_field.h's walkGuideQuadtree), so that vertices that draw from the
// guide and vertices that only need its density share one walk on SIMD hardware.
HOLLOW_FN bool guideStep(GuideWorkItem guide, vec3 p, bool draw, float pick, vec3 u, HOLLOW_INOUT(vec3) wi,
                         HOLLOW_OUT(GuideDensity) d) {
    if (guide.fieldLeaf == HOLLOW_INVALID_INDEX) {
        if (draw) {
            wi = sampleSkeletonLobe(guide.axis, guide.exponent, vec2(u.x, u.y));
        }
        d = lobeDensity(skeletonLobePdf(guide.axis, guide.exponent, wi));
        return true;
    }
    GuideSpatialNode s = guideSpatialNode(guide.fieldLeaf);
    bool viaPortal = draw && pick < s.portal.share;
    float toPortal = 0.0f;
    if (viaPortal && !samplePortal(s.portal, p, vec2(u.x, u.y), wi, toPortal)) {
        return false;
    }
    bool drawsQuadtree = draw && !viaPortal;
    QuadtreeWalk walk = walkGuideQuadtree(s.child, guide.axis, drawsQuadtree, u, wi);
    if (drawsQuadtree) {
        if (!(walk.pdf > 0.0f)) {
            return false;
        }
        wi = walk.direction;
    }
    if (!viaPortal && hasPortal(s.portal)) {
        toPortal = portalPdf(s.portal, p, wi);
    }
    d = fieldDensity(s.portal, walk.pdf, toPortal);
    return true;
}

// Density of direction wi (world) under the vertex's mixture of the skeleton lobe and the BSDF, given its
// BSDF density pBsdf.
HOLLOW_FN float lobeMixturePdf(GuideWorkItem guide, float pBsdf, vec3 wi) {
    if (guide.probability <= 0.0f) {
        return pBsdf;
    }
    return skeletonMixturePdf(guide.probability, skeletonLobePdf(guide.axis, guide.exponent, wi), pBsdf);
}

HOLLOW_FN void sampleDirectLight(FrameUniforms frame, PathHit hit, Surface surf, BsdfParams bsdf, vec3 t, vec3 b,
                                 HOLLOW_INOUT(VertexResult) result) {
    vec3 u = vec3(random4(hit.pixel, hit.sampleIndex, pathSeed(frame, hit),
                          rngDimension(hit.depth, HOLLOW_RNG_STREAM_LIGHT)));
    vec3 origin = offsetRayOrigin(surf.position, surf.geometricNormal);
    LightSample ls = sampleLight(frame.lights, surf.position, origin, u);
    if (ls.pdf <= 0.0f || maxComponent(ls.radiance) <= 0.0f || dot(ls.direction, surf.geometricNormal) <= 0.0f) {
        return;
    }
    vec3 n = surf.shadingNormal;
    vec3 wo = toLocal(-hit.rayDirection, t, b, n);
    vec3 wi = toLocal(ls.direction, t, b, n);
    vec3 f = bsdfEval(bsdf, wo, wi) * abs(wi.z);
    if (maxComponent(f) <= 0.0f) {
        return;
    }
    result.shadowRay = true;
    result.shadowOrigin = origin;
    result.shadowDirection = ls.direction;
    // Stop short of the sampled point so the emitter itself does not occlude it.
    result.shadowTMax = ls.distance >= HOLLOW_INFINITE_DISTANCE ? ls.distance : ls.distance * (1.0f - 1e-4f);
    result.shadowRadiance = hit.throughput * f * ls.radiance / ls.pdf;
    result.shadowLightPdf = ls.isDelta ? 0.0f : ls.misPdf;
    result.shadowBsdfPdf = bsdfPdf(bsdf, wo, wi);
}

// The density MIS weighs the continuation by, toward a direction of BSDF density pBsdf: the mixture's
// where the guide is the skeleton lobe (a closed form), the BSDF's alone where it is the learned field,
// so that a light sample does not walk the quadtree a second time (it cost 8% of a guided render on the
// Cornell box). The light sample (shadowWeight) and the emitter the continuation reaches (emissionAtHit,
// escapedAtMiss) weigh by the same density, so their weights still sum to 1 and the estimator stays
// unbiased: it only changes which strategy is trusted where. Never 0, which marks a camera ray: where
// pBsdf is 0 the continuation's weight is 0 and the light sample's 1.
HOLLOW_FN float continuationMisPdf(GuideWorkItem guide, float pBsdf, vec3 wi) {
    if (guide.fieldLeaf != HOLLOW_INVALID_INDEX) {
        return max(pBsdf, 1e-30f);
    }
    return lobeMixturePdf(guide, pBsdf, wi);
}

// The light sample's MIS weight against the continuation.
HOLLOW_FN float shadowWeight(GuideWorkItem guide, VertexResult v) {
    if (v.shadowLightPdf <= 0.0f) {
        return 1.0f;
    }
    return powerHeuristic(v.shadowLightPdf, continuationMisPdf(guide, v.shadowBsdfPdf, v.shadowDirection));
}

// How a vertex draws its continuation: the probability c of sampling the guide, the uniform number that
// picks the strategy, and whether the vertex gives the guide field a record.
struct VertexStrategy {
    float probability;
    float u;
    bool recorded;
};

// The strategy of a vertex with guide `guide`, from a uniform number u. Under HOLLOW_FLAG_FIELD_EXPLORE
// a field leaf that is off (c = 0) samples the BSDF alone, unrecorded, but a share of its vertices
// explore: they sample the leaf as a leaf that is on would and give it records, so that what it learns
// of guiding's worth comes from directions guiding draws, as an on leaf's does (from BSDF samples alone
// the rare bright directions an off leaf would need to see to turn on are rarely seen). Which vertices
// explore is drawn before the direction, so each one's estimate divides by the density it was drawn
// with and stays unbiased. Without the flag an off leaf's vertices sample the BSDF and all give records.
HOLLOW_FN VertexStrategy vertexStrategy(FrameUniforms frame, GuideWorkItem guide, float u) {
    VertexStrategy s;
    s.probability = guide.probability;
    s.u = u;
    s.recorded = true;
    if (guide.fieldLeaf == HOLLOW_INVALID_INDEX || guide.probability > 0.0f ||
        (frame.flags & HOLLOW_FLAG_FIELD_EXPLORE) == 0u) {
        return s;
    }
    s.recorded = u < HOLLOW_GUIDE_OFF_RECORD_SHARE;
    if (s.recorded && guideQuadtreeUsable(guideSpatialNode(guide.fieldLeaf).child, guide.axis)) {
        s.probability = HOLLOW_GUIDE_EXPLORE_PROBABILITY;
        s.u = u / HOLLOW_GUIDE_OFF_RECORD_SHARE;
    }
    return s;
}

// survival: guided roulette's probability that the continuation survives (1 without it).
HOLLOW_FN void continuePath(FrameUniforms frame, PathHit hit, Surface surf, BsdfParams bsdf, vec3 t, vec3 b,
                            GuideWorkItem guide, float survival, HOLLOW_INOUT(VertexResult) result) {
    vec4 u = random4(hit.pixel, hit.sampleIndex, pathSeed(frame, hit), rngDimension(hit.depth, HOLLOW_RNG_STREAM_BSDF));
    vec3 n = surf.shadingNormal;
    vec3 wo = toLocal(-hit.rayDirection, t, b, n);
    vec3 wiLocal;
    vec3 wi = n;  // drawn from the BSDF or the guide below
    float pdf;
    vec4 g = random4(hit.pixel, hit.sampleIndex, pathSeed(frame, hit), rngDimension(hit.depth, HOLLOW_RNG_STREAM_GUIDE));
    VertexStrategy strategy = vertexStrategy(frame, guide, g.x);
    result.fieldRecord = strategy.recorded;
    bool drawsGuide = strategy.probability > 0.0f && strategy.u < strategy.probability;
    if (!drawsGuide) {
        if (!bsdfSample(bsdf, wo, vec3(u), wiLocal, pdf)) {
            return;
        }
        wi = toWorld(wiLocal, t, b, n);
    }
    // Both strategies' densities for whichever drew the direction (balance heuristic, one sample); the
    // field's also where c = 0 for a vertex that gives a record: what the field learns c from.
    GuideDensity pGuide = lobeDensity(0.0f);
    if (strategy.probability > 0.0f || (guide.fieldLeaf != HOLLOW_INVALID_INDEX && strategy.recorded)) {
        float pick = drawsGuide ? strategy.u / strategy.probability : 0.0f;
        if (!guideStep(guide, surf.position, drawsGuide, pick, vec3(g.y, g.z, g.w), wi, pGuide)) {
            return;
        }
    }
    if (drawsGuide) {
        wiLocal = toLocal(wi, t, b, n);
    }
    float pBsdf = bsdfPdf(bsdf, wo, wiLocal);
    pdf = strategy.probability > 0.0f ? skeletonMixturePdf(strategy.probability, pGuide.guide, pBsdf) : pBsdf;
    result.sampledDirection = wi;
    result.sampledPdf = pdf;
    result.sampledBsdfPdf = pBsdf;
    result.sampledGuidePdf = pGuide.quadtree;
    result.sampledPortalPdf = pGuide.portal;
    if (!(pdf > 0.0f) || wiLocal.z <= 0.0f) {
        return;
    }
    // A direction below the true surface would leak through it.
    if (dot(wi, surf.geometricNormal) <= 0.0f) {
        return;
    }
    vec3 fCos = bsdfEval(bsdf, wo, wiLocal) * abs(wiLocal.z);
    result.sampledBsdfCosine = luminance(fCos);
    vec3 beta = hit.throughput * fCos / pdf;
    // Survive with probability min(1, max(beta, floor)): the floor keeps the long, dim paths that carry
    // indirect light (throughput falls as albedo^k while the light may lie behind a door). Past
    // rouletteFloorDepth, beta alone ends the tail. Guided roulette decided at the vertex's arrival.
    float survive = survival;
    if (hit.depth + 1u >= frame.rouletteDepth && !guidedRoulette(frame)) {
        survive = throughputSurvival(frame, hit.depth + 1u, beta);
    }
    if (survive < 1.0f) {
        if (u.w >= survive) {
            result.rouletteEnded = guidedRoulette(frame);
            return;
        }
        beta /= survive;
    }
    if (maxComponent(beta) <= 0.0f) {
        return;
    }
    result.continues = true;
    result.nextOrigin = offsetRayOrigin(surf.position, surf.geometricNormal);
    result.nextDirection = wi;
    // (Where the guide is the lobe, that is the mixture's density, known here.)
    result.nextMixturePdf = guide.fieldLeaf != HOLLOW_INVALID_INDEX ? continuationMisPdf(guide, pBsdf, wi) : pdf;
    result.nextThroughput = beta;
}

// What becomes of a path arriving at the vertex of hit (guided_roulette.h): one copy of weight 1 unless
// guided roulette is on. Its random number is the light stream's fourth, which light sampling leaves.
HOLLOW_FN RouletteDecision vertexRoulette(FrameUniforms frame, PathHit hit, GuideWorkItem guide, float pathEstimate,
                                          uint maxCopies) {
    if (!guidedRoulette(frame)) {
        return oneCopy();
    }
    float u = random4(hit.pixel, hit.sampleIndex, pathSeed(frame, hit), rngDimension(hit.depth, HOLLOW_RNG_STREAM_LIGHT)).w;
    return arrivalRoulette(frame, hit.depth, hit.throughput, guide.outgoingRadiance, guide.directRadiance,
                           pathEstimate, maxCopies, u);
}

// Guided roulette's I for a path whose first vertex emitted `emitted` and has guide `guide`: what the
// path is expected to bring (0 where the field does not know).
HOLLOW_FN float pathEstimate(vec3 emitted, GuideWorkItem guide) {
    return guide.outgoingRadiance > 0.0f ? luminance(emitted) + guide.outgoingRadiance : 0.0f;
}

HOLLOW_FN VertexResult emptyVertexResult() {
    VertexResult result;
    result.emitted = vec3(0.0f);
    result.shadowRay = false;
    result.continues = false;
    result.sampledPdf = 0.0f;
    result.sampledBsdfPdf = 0.0f;
    result.sampledGuidePdf = 0.0f;
    result.sampledPortalPdf = 0.0f;
    result.sampledBsdfCosine = 0.0f;
    result.fieldRecord = false;
    result.rouletteEnded = false;
    result.sampledDirection = vec3(0.0f);
    result.shadowLightPdf = 0.0f;
    result.shadowBsdfPdf = 0.0f;
    return result;
}

// What the vertex scatters, its emission left out (emitted stays 0): the light sample and the
// continuation. A split path scatters once per copy (guided_roulette.h) but emits once.
HOLLOW_FN VertexResult scatterAtVertex(FrameUniforms frame, PathHit hit, Surface surf, GuideWorkItem guide,
                                       float survival) {
    VertexResult result = emptyVertexResult();
    if (hit.depth >= frame.maxDepth) {
        return result;
    }
    BsdfParams bsdf = materialBsdf(surf.material, surf.uv);
    vec3 t;
    vec3 b;
    orthonormalBasis(surf.shadingNormal, t, b);
    if (neeEnabled(frame) && frame.lights.count > 0u) {
        sampleDirectLight(frame, hit, surf, bsdf, t, b, result);
    }
    continuePath(frame, hit, surf, bsdf, t, b, guide, survival, result);
    return result;
}

// Copy c of the path arriving at hit's vertex, as roulette decision d made it: its share of the weight and
// its own random numbers (copy 0 keeps the path's).
HOLLOW_FN PathHit copyOfHit(PathHit hit, RouletteDecision d, uint c) {
    PathHit copy = hit;
    copy.throughput *= d.weight;
    copy.branch = splitBranch(hit.branch, hit.depth, c);
    return copy;
}

HOLLOW_END
#endif
