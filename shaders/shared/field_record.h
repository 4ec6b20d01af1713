// What the guide field learns from (layout.h GuideFieldRecord): every vertex whose continuation was drawn
// where the field applies. The incident radiance along the continuation is what the path gathers after
// the vertex's own emission and light sample (NEE already covers those, Ruppert et al. 2020), divided by
// the continuation's throughput, which scales everything that comes after it. The record also carries
// what the vertex sent back in all (light sample and continuation) per unit of the throughput that
// reached it: the field's L_o, which guided roulette weighs paths by. Backends keep a FieldVertex per
// recorded vertex and finish it when everything the vertex's continuation gathers is in (the path's
// end, or its copies' ends where it split).
#ifndef HOLLOW_FIELD_RECORD_H
#define HOLLOW_FIELD_RECORD_H
#include "shared/field_record_share.h"
#include "shared/field_vertex_finish.h"
#include "shared/path_vertex.h"

HOLLOW_BEGIN

// Whether the vertex gives the field a record: it found its leaf, its path goes on and is among those
// that give records, and its leaf is on or it is among the share of an off leaf's vertices that give
// records (VertexResult.fieldRecord).
HOLLOW_FN bool fieldVertexRecorded(FrameUniforms frame, PathHit hit, GuideWorkItem guide, VertexResult v) {
    return (frame.flags & HOLLOW_FLAG_GUIDE_FIELD) != 0u && guide.node != HOLLOW_INVALID_INDEX && v.continues &&
           v.fieldRecord && fieldPathRecorded(frame, hit.pixel, hit.sampleIndex);
}

// pathRadiance: the path's radiance so far, the vertex's light sample (ownLight) included.
HOLLOW_FN FieldVertex beginFieldVertex(GuideWorkItem guide, PathHit hit, VertexResult v, vec3 pathRadiance,
                                       vec3 ownLight) {
    FieldVertex f;
    f.record.leaf = guide.node;
    f.record.direction = v.nextDirection;
    f.record.radiance = 0.0f;
    f.record.outgoing = 0.0f;
    f.record.direct = 0.0f;
    f.record.mixturePdf = v.sampledPdf;
    f.record.guidePdf = v.sampledGuidePdf;
    f.record.portalPdf = v.sampledPortalPdf;
    f.record.bsdfPdf = v.sampledBsdfPdf;
    f.record.bsdfCosine = v.sampledBsdfCosine;
    f.radianceBefore = pathRadiance;
    f.throughputAfter = v.nextThroughput;
    f.ownLight = ownLight;
    f.throughputIn = hit.throughput;
    f.spare = 0u;
    return f;
}

HOLLOW_END
#endif
