// The record adaptive guiding learns from (layout.h GuideRecord): the first bounce's sampled direction
// with its densities under the vertex's mixture, under the BSDF, and under the skeleton lobe for every
// candidate exponent. The path's contribution through that direction is filled in when the path ends.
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

HOLLOW_END
#endif
