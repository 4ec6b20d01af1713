// What the guide field learns from (layout.h GuideFieldRecord): every vertex whose continuation was drawn
// where the field applies. The incident radiance along the continuation is what the path gathers after
// the vertex's own emission and light sample (NEE already covers those, Ruppert et al. 2020), divided by
// the continuation's throughput, which scales everything that comes after it. Backends keep a
// FieldVertex per recorded vertex and finish it when the path ends.
#ifndef HOLLOW_FIELD_RECORD_H
#define HOLLOW_FIELD_RECORD_H
#include "shared/path_vertex.h"

HOLLOW_BEGIN

struct FieldVertex {
    GuideFieldRecord record;  // radiance still 0
    vec3 radianceBefore;      // the path's radiance after the vertex's own emission and light sample
    vec3 throughputAfter;     // the continuation's throughput
};

// Whether the vertex gives the field a record: it found its root and its path goes on.
HOLLOW_FN bool fieldVertexRecorded(FrameUniforms frame, GuideWorkItem guide, VertexResult v) {
    return (frame.flags & HOLLOW_FLAG_GUIDE_FIELD) != 0u && guide.node != HOLLOW_INVALID_INDEX && v.continues;
}

// pathRadiance: the path's radiance so far, the vertex's light sample included.
HOLLOW_FN FieldVertex beginFieldVertex(GuideWorkItem guide, Surface surf, VertexResult v, vec3 pathRadiance) {
    FieldVertex f;
    f.record.position = surf.position;
    f.record.root = guide.node;
    f.record.direction = v.nextDirection;
    f.record.radiance = 0.0f;
    f.record.mixturePdf = v.sampledPdf;
    f.record.guidePdf = v.sampledGuidePdf;
    f.record.bsdfPdf = v.sampledBsdfPdf;
    f.record.bsdfCosine = v.sampledBsdfCosine;
    f.radianceBefore = pathRadiance;
    f.throughputAfter = v.nextThroughput;
    return f;
}

HOLLOW_FN float incidentComponent(float gathered, float throughput) {
    return throughput > 0.0f ? gathered / throughput : 0.0f;
}

// The record once the path has ended with radiance pathRadiance.
HOLLOW_FN GuideFieldRecord finishFieldVertex(FieldVertex f, vec3 pathRadiance) {
    vec3 gathered = pathRadiance - f.radianceBefore;
    vec3 incident = vec3(incidentComponent(gathered.x, f.throughputAfter.x),
                         incidentComponent(gathered.y, f.throughputAfter.y),
                         incidentComponent(gathered.z, f.throughputAfter.z));
    GuideFieldRecord r = f.record;
    r.radiance = max(0.0f, luminance(incident));
    return r;
}

HOLLOW_END
#endif
