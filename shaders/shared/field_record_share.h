// Which camera paths give the guide field records (field_record.h): where a field pass holds many, a
// share of them, the same on both backends and the host, which weighs their records by it.
#ifndef HOLLOW_FIELD_RECORD_SHARE_H
#define HOLLOW_FIELD_RECORD_SHARE_H
#include "shared/layout.h"
#include "shared/rng.h"

HOLLOW_BEGIN

// The guide field pass sample sampleIndex belongs to: pass k holds samples 2^k - 1 .. 2^(k+1) - 2 (the
// field is fixed within a pass and rebuilt on the host at its end).
HOLLOW_FN uint fieldPassOf(uint sampleIndex) { return uint(findMSB(sampleIndex + 1u)); }

// The share of the camera paths of sample sampleIndex's field pass, over a film of `pixels` pixels, that
// give records: all of them before pass HOLLOW_FIELD_THINNED_PASS (sample 31), and all of them up to
// HOLLOW_FIELD_RECORDED_PATHS paths in a later pass, else that many in expectation. But a pass keeps no
// fewer paths than the last unthinned one (pass HOLLOW_FIELD_THINNED_PASS - 1: half the share in each
// pass after it), nor fewer than HOLLOW_FIELD_LEAST_RECORDED_SHARE of its own. Past that the field has
// records enough, and writing them costs more than learning from them gains: on lavapipe a record costs
// a guided sample through the memory it is written to, not its words (the 79-MB vertex buffer misses
// the cache), and records were about a third of what a guided sample cost (the Cornell box at 64x64,
// 63 spp: 0.82 s against 0.53 s without them; README, "Where lavapipe's time goes"). The host weighs
// each record by 1 / share (GuideField::add), so what a leaf learns is the same in expectation; its
// noise is not: thinned from the first pass on to 65536 paths a pass, 256x256 renders of corridor-1
// and door-ajar had 1.3-1.4x the relative variance per sample (15 s, lavapipe). Halving from pass 5
// keeps a pass's records at least pass 4's.
HOLLOW_FN float fieldRecordShare(uint pixels, uint sampleIndex) {
    uint pass = fieldPassOf(sampleIndex);
    if (pass < HOLLOW_FIELD_THINNED_PASS) {
        return 1.0f;
    }
    float passPaths = float(pixels) * float(1u << pass);
    float halved = 1.0f / float(1u << min(pass - HOLLOW_FIELD_THINNED_PASS + 1u, 31u));
    float least = max(HOLLOW_FIELD_LEAST_RECORDED_SHARE, halved);
    return clamp(HOLLOW_FIELD_RECORDED_PATHS / passPaths, least, 1.0f);
}

// Whether the camera path of sample sampleIndex at pixel gives records: drawn from its own hash (not a
// stream of the path's random numbers, which it leaves as they were), so the same paths on every backend
// and whatever the pass split.
HOLLOW_FN bool fieldPathRecorded(FrameUniforms frame, uint pixel, uint sampleIndex) {
    float share = fieldRecordShare(frame.width * frame.height, sampleIndex);
    return share >= 1.0f || uintToUnitFloat(pcg4d(uvec4(pixel, sampleIndex, frame.seed, 0xffffffffu)).x) < share;
}

HOLLOW_END
#endif
