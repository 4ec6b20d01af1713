// Where a path copy's state lives (shared/layout.h PathCopy): copy slot c of camera path i of the pass at
// c * pathCount + i, so that the first copies, all most paths ever have, lie together.
#ifndef HOLLOW_COPY_SLOTS_GLSL
#define HOLLOW_COPY_SLOTS_GLSL
#include "lib/bindings.glsl"

uint copySlot(uint path, uint copyIndex) { return copyIndex * push.pathCount + path; }
uint cameraPathOf(uint slot) { return slot % push.pathCount; }
uint copyIndexOf(uint slot) { return slot / push.pathCount; }

#endif
