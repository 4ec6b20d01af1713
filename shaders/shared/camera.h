// Pinhole camera rays spread over the pixel (box filter) by its scrambled (0,2)-sequence (pixel_samples.h).
#ifndef HOLLOW_CAMERA_H
#define HOLLOW_CAMERA_H
#include "shared/layout.h"
#include "shared/pixel_samples.h"

HOLLOW_BEGIN

HOLLOW_FN vec3 cameraRayDirection(FrameUniforms frame, uint pixel, uint sampleIndex) {
    uint x = pixel % frame.width;
    uint y = pixel / frame.width;
    vec2 u = pixelSamplePosition(pixel, sampleIndex, frame.seed);
    float sx = (2.0f * (float(x) + u.x) / float(frame.width) - 1.0f) * frame.tanHalfFovY * frame.aspect;
    float sy = (1.0f - 2.0f * (float(y) + u.y) / float(frame.height)) * frame.tanHalfFovY;
    return normalize(frame.cameraForward + sx * frame.cameraRight + sy * frame.cameraUp);
}

HOLLOW_END
#endif
