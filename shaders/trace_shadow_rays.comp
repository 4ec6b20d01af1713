#version 460
// Any-hit test of every shadow ray; an unoccluded ray adds the light it carries to its copy's slot.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "lib/copy_slots.glsl"
#include "lib/bvh.glsl"
#include "lib/field_vertices.glsl"
#include "shared/guide_record.h"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= counters.shadowCount) {
        return;
    }
    ShadowWorkItem item = shadowQueue[i];
    Hit hit = traceRay(item.origin, item.direction, item.tMax, true);
    if (hit.triangle == HOLLOW_INVALID_INDEX) {
        pathRadiance[item.pixel] += item.radiance;
        if (guideLearning()) {
            recordDirectLight(guideRecords[item.pixel], push.depth, item.radiance);
        }
        if (fieldLearning() && copyIndexOf(item.pixel) == 0u) {  // the camera path's first copy
            markOwnLightArrived(push.depth, cameraPathOf(item.pixel));
        }
    }
}
