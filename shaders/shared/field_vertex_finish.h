// A field vertex finished into its record (shared/field_record.h) once everything its continuation
// gathers is in: apart from the rest, so that the host, which finishes the wavefront's vertices
// (guide/pass_records.h), needs no scene access.
#ifndef HOLLOW_FIELD_VERTEX_FINISH_H
#define HOLLOW_FIELD_VERTEX_FINISH_H
#include "shared/layout.h"
#include "shared/sampling.h"

HOLLOW_BEGIN

HOLLOW_FN float perThroughput(float gathered, float throughput) {
    return throughput > 0.0f ? gathered / throughput : 0.0f;
}

HOLLOW_FN float luminancePerThroughput(vec3 gathered, vec3 throughput) {
    return max(0.0f, luminance(vec3(perThroughput(gathered.x, throughput.x), perThroughput(gathered.y, throughput.y),
                                    perThroughput(gathered.z, throughput.z))));
}

// The record once the path has ended with radiance pathRadiance.
HOLLOW_FN GuideFieldRecord finishFieldVertex(FieldVertex f, vec3 pathRadiance) {
    vec3 gathered = pathRadiance - f.radianceBefore;
    GuideFieldRecord r = f.record;
    r.radiance = luminancePerThroughput(gathered, f.throughputAfter);
    r.outgoing = luminancePerThroughput(gathered + f.ownLight, f.throughputIn);
    r.direct = luminancePerThroughput(f.ownLight, f.throughputIn);
    return r;
}

HOLLOW_END
#endif
