#version 460
// One camera ray per pixel of the pass, jittered over the pixel (box filter); resets the path state.
#extension GL_GOOGLE_include_directive : require
#include "lib/bindings.glsl"
#include "rng.h"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.pixelCount) {
        return;
    }
    uint pixel = push.pixelOffset + i;
    uint x = pixel % frame.width;
    uint y = pixel / frame.width;
    vec4 u = random4(pixel, push.sampleIndex, frame.seed, rngDimension(0u, HOLLOW_RNG_STREAM_CAMERA));
    float sx = (2.0 * (float(x) + u.x) / float(frame.width) - 1.0) * frame.tanHalfFovY * frame.aspect;
    float sy = (1.0 - 2.0 * (float(y) + u.y) / float(frame.height)) * frame.tanHalfFovY;
    RayWorkItem ray;
    ray.origin = frame.cameraPosition;
    ray.direction = normalize(frame.cameraForward + sx * frame.cameraRight + sy * frame.cameraUp);
    ray.pixel = i;
    ray.bsdfPdf = 0.0;
    rayQueue0[i] = ray;
    pathThroughput[i] = vec3(1.0);
    pathRadiance[i] = vec3(0.0);
    if (i == 0u) {
        counters.rayCount[0] = push.pixelCount;
    }
}
