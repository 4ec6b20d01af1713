// The guide field's records in the wavefront (shared/field_record.h), from each camera path's first copy:
// the shade stage begins a field vertex per recorded bounce and the shadow stage adds the vertex's own
// light sample to it; after the pass the host finishes every one with what the copy slots its
// continuation owned (its own and its spare ones: every copy split off below it) gathered
// (guide/pass_records.h).
#ifndef HOLLOW_FIELD_VERTICES_GLSL
#define HOLLOW_FIELD_VERTICES_GLSL
#include "lib/bindings.glsl"
#include "shared/field_record.h"
#include "shared/guided_roulette.h"

uint fieldVertexIndex(uint depth, uint path) { return depth * push.pathCount + path; }

bool holdsFieldVertex(uint depth, uint path) {
    return depth < HOLLOW_FIELD_RECORDED_DEPTHS && ((pathFieldStates[path].recordedDepths >> depth) & 1u) != 0u;
}

void storeFieldVertex(uint depth, uint path, FieldVertex v) {
    if (depth >= HOLLOW_FIELD_RECORDED_DEPTHS) {
        return;
    }
    fieldVertices[fieldVertexIndex(depth, path)] = v;
    pathFieldStates[path].recordedDepths |= 1u << depth;
}

// The vertex's light sample arrived: it is part of what the vertex sent back, not of what its
// continuation gathered.
void addOwnLight(uint depth, uint path, vec3 radiance) {
    if (holdsFieldVertex(depth, path)) {
        uint i = fieldVertexIndex(depth, path);
        fieldVertices[i].radianceBefore += radiance;
        fieldVertices[i].ownLight += radiance;
    }
}

#endif
