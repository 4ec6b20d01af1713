// The guide field's records in the wavefront (shared/field_record.h), from each camera path's first copy:
// the shade stage begins a field vertex per recorded bounce, with its light sample as that would arrive,
// and the shadow stage marks whether it did; after the pass the host finishes every one with what the
// copy slots its continuation owned (its own and its spare ones: every copy split off below it) gathered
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

// The vertex's light sample arrived: the host adds it (FieldVertex.ownLight, written when the vertex
// began) to what the vertex sent back, not to what its continuation gathered. A bit in the path's state,
// not a read and write of the vertex, whose layer is megabytes wide and out of the cache by then.
void markOwnLightArrived(uint depth, uint path) {
    if (holdsFieldVertex(depth, path)) {
        pathFieldStates[path].litDepths |= 1u << depth;
    }
}

#endif
