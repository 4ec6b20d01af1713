// The record adaptive guiding learns from (layout.h GuideRecord), one per path, written only here: reset
// with the camera ray, counted per ray after the first bounce, filled at the first bounce (its sampled
// direction with its densities under the vertex's mixture, under the BSDF, and under the skeleton lobe
// for every candidate exponent), charged the first bounce's own light sample, and finished with what
// came back through the direction when the path ends. The kernels and the CPU backend call the same
// functions at the same points of a path.
#ifndef HOLLOW_GUIDE_RECORD_H
#define HOLLOW_GUIDE_RECORD_H
#include "shared/path_vertex.h"

HOLLOW_BEGIN

// The lobe exponents adaptive guiding chooses from, per node.
HOLLOW_FN vec3 guideExponentCandidates() { return vec3(2.0f, 8.0f, 32.0f); }

HOLLOW_FN GuideRecord noGuideRecord() {
    GuideRecord r;
    r.node = HOLLOW_INVALID_INDEX;
    r.mixturePdf = 0.0f;
    r.bsdfPdf = 0.0f;
    r.direct = 0.0f;
    r.lobePdf = vec3(0.0f);
    r.contribution = 0.0f;
    r.pathRays = 0.0f;
    r.pixelMean = 0.0f;
    return r;
}

// At the first bounce, where a guide applies (guide.node valid); noGuideRecord() elsewhere.
HOLLOW_FN GuideRecord firstBounceRecord(GuideWorkItem guide, VertexResult v) {
    GuideRecord r = noGuideRecord();
    if (guide.node == HOLLOW_INVALID_INDEX) {
        return r;
    }
    r.node = guide.node;
    r.mixturePdf = v.sampledPdf;
    r.bsdfPdf = v.sampledBsdfPdf;
    r.direct = luminance(v.emitted);
    if (v.sampledPdf > 0.0f) {
        vec3 s = guideExponentCandidates();
        r.lobePdf = vec3(skeletonLobePdf(guide.axis, s.x, v.sampledDirection),
                         skeletonLobePdf(guide.axis, s.y, v.sampledDirection),
                         skeletonLobePdf(guide.axis, s.z, v.sampledDirection));
    }
    return r;
}

// The vertex `depth` bounces into the path: the first bounce writes the record.
HOLLOW_FN void recordVertex(HOLLOW_INOUT(GuideRecord) r, uint depth, GuideWorkItem guide, VertexResult v) {
    if (depth == 0u) {
        r = firstBounceRecord(guide, v);
    }
}

// Every closest-hit ray the path traces after its first bounce: what the path costs beyond it.
HOLLOW_FN void recordRayTraced(HOLLOW_INOUT(GuideRecord) r, uint depth) {
    if (depth >= 1u) {
        r.pathRays += 1.0f;
    }
}

// An unoccluded light sample. The first bounce's is the vertex's own, not gathered through its sampled
// direction, so it is taken out of the contribution.
HOLLOW_FN void recordDirectLight(HOLLOW_INOUT(GuideRecord) r, uint depth, vec3 radiance) {
    if (depth == 0u) {
        r.direct += luminance(radiance);
    }
}

// The path's end: what the first bounce's sampled direction brought back, and the pixel's estimate
// before this sample (the learner weighs the record by it).
HOLLOW_FN void finishGuideRecord(HOLLOW_INOUT(GuideRecord) r, vec3 radiance, float pixelMean) {
    r.pixelMean = pixelMean;
    if (r.node != HOLLOW_INVALID_INDEX) {
        r.contribution = luminance(radiance) - r.direct;
    }
}

HOLLOW_END
#endif
