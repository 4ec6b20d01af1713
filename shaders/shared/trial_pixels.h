// The guide field trial's pixels (host/guide/field_trial.h): in the field's pass 3 (samples 7-14) the
// camera paths of a share of the film's pixels render unguided while the others render with the field,
// so that the trial measures both ways within one pass, the field learning from the guided ones. Which
// pixels: a hash of the pixel and the seed, the same on both backends and the host.
#ifndef HOLLOW_TRIAL_PIXELS_H
#define HOLLOW_TRIAL_PIXELS_H
#include "shared/layout.h"
#include "shared/rng.h"

HOLLOW_BEGIN

// The share of a film of `pixels` pixels that renders unguided in the trial's pass: HOLLOW_TRIAL_PIXEL_SAMPLES
// of its samples in expectation, but at most half the pixels, so that the guided ones are measured as well.
HOLLOW_FN float trialPixelShare(uint pixels) {
    float passSamples = float(HOLLOW_TRIAL_PIXEL_END_SAMPLE - HOLLOW_TRIAL_PIXEL_FIRST_SAMPLE);
    return min(HOLLOW_TRIAL_PIXEL_MOST_SHARE, HOLLOW_TRIAL_PIXEL_SAMPLES / (passSamples * float(max(pixels, 1u))));
}

// Whether pixel `pixel` is among the share `share` of the film's pixels that render unguided.
HOLLOW_FN bool trialPixelUnguided(float share, uint seed, uint pixel) {
    return share > 0.0f && uintToUnitFloat(pcg4d(uvec4(pixel, seed, 0x74726961u, 0xfffffffeu)).x) < share;
}

// The frame a camera path at `pixel` renders with: where the trial renders the pixel unguided, with the
// unguided flags it holds (FrameUniforms.trialPixelFlags).
HOLLOW_FN FrameUniforms pathFrame(FrameUniforms frame, uint pixel) {
    if (trialPixelUnguided(frame.trialPixelShare, frame.seed, pixel)) {
        frame.flags = frame.trialPixelFlags;
    }
    return frame;
}

HOLLOW_END
#endif
