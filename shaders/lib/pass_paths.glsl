// Which pixel and sample a camera path of the pass is (shared/layout.h PushConstants): a pass of several
// samples holds them one after the other, each over the same pixels.
#ifndef HOLLOW_PASS_PATHS_GLSL
#define HOLLOW_PASS_PATHS_GLSL
#include "lib/bindings.glsl"

uint pixelOfPath(uint path) { return push.pixelOffset + path % push.pixelCount; }
uint sampleOfPath(uint path) { return push.sampleIndex + path / push.pixelCount; }

#endif
