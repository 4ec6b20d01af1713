// Russian roulette and splitting, shared by the kernels and the CPU backend.
//
// By throughput (every sampler): a path survives a bounce with probability min(1, max(beta, floor)).
// Guided (HOLLOW_FLAG_GUIDED_ROULETTE, samplers that learn a field): Vorba & Krivanek 2016's adjoint-
// driven roulette and splitting. At each vertex, before its light sample and continuation, the path's
// expected contribution relative to its pixel is r = beta * L_o / I, with L_o the field leaf's estimate of
// what a vertex there sends back and I what the whole path is expected to bring: the emission at its
// first vertex plus that vertex's L_o. (The pixel's running mean as I, as Vorba & Krivanek have it,
// measured 3.2-3.8x worse in relative MSE on corridor-1: its noise in dim pixels makes fireflies. The
// first vertex's estimate depends on the field alone, so resumed and sharded renders decide alike.) Inside the weight window around 1 the
// path goes on as it is; below it, it survives with probability max(r, HOLLOW_MIN_SURVIVAL) (weight 1 /
// that); above it, it splits
// into about r copies of weight 1 / copies, each drawing its own light sample and continuation. Where
// the leaf's light samples bring at least half of its L_o, a path that may not survive still takes the
// vertex's light sample, one shadow ray and the least noisy part of what the vertex brings, and roulette
// cuts only its continuation (ending every such path at arrival, light sample and all, cost 12 % more
// variance per sample on the Cornell box and 6 % on Sponza for no time saved). Elsewhere the whole path
// survives or ends at arrival (keeping every light sample cost the sky room a fifth of its samples, for
// sun and sky samples that bring little at its dim vertices). Any
// survival probability and any copy count chosen from what is known before the vertex keep the
// estimator unbiased, whatever the estimates; they only decide where the paths go.
#ifndef HOLLOW_GUIDED_ROULETTE_H
#define HOLLOW_GUIDED_ROULETTE_H
#include "shared/layout.h"
#include "shared/rng.h"
#include "shared/sampling.h"

HOLLOW_BEGIN

// The weight window's width s (Vorba & Krivanek use 5): r in [2 / (1 + s), 2 s / (1 + s)] goes on as it is.
#define HOLLOW_ROULETTE_WINDOW 5.0f
// Copies one vertex may split into, and the least survival probability, so that a poor estimate
// cannot blow a path up into a tree or give it a large weight. Since a cut path keeps its light sample,
// 0.35 and 0.5 measured alike and better than 0.2 (guide+nee, CPU, equal time against pt+nee: Cornell
// box 0.73 -> 0.81, door-ajar 0.94 -> 0.90-1.02, Sponza and the corridors within the noise). Above the
// window's lower edge 1 / 3, the floor makes survival below the window one constant probability.
#define HOLLOW_MAX_SPLIT 4u
#define HOLLOW_MIN_SURVIVAL 0.35f
// Copies beyond the first that one camera path may make in all.
#define HOLLOW_MAX_PATH_SPLITS 16u

// The probability that a path with throughput beta survives to bounce `bounce` (rouletteDepth on): at
// least rouletteFloor before rouletteFloorDepth, as MIS weights can push throughput above 1.
HOLLOW_FN float throughputSurvival(FrameUniforms frame, uint bounce, vec3 beta) {
    float floorProbability = bounce <= frame.rouletteFloorDepth ? frame.rouletteFloor : 0.0f;
    return min(1.0f, max(maxComponent(beta), floorProbability));
}

HOLLOW_FN bool guidedRoulette(FrameUniforms frame) { return (frame.flags & HOLLOW_FLAG_GUIDED_ROULETTE) != 0u; }

// What becomes of a path arriving at a vertex: `copies` paths each of throughput * weight, each of
// which takes its light sample and then continues with probability `survival` (weight 1 / survival).
struct RouletteDecision {
    uint copies;
    float weight;
    float survival;
};

// The path goes on as it is: one copy of weight 1.
HOLLOW_FN RouletteDecision oneCopy() {
    RouletteDecision d;
    d.copies = 1u;
    d.weight = 1.0f;
    d.survival = 1.0f;
    return d;
}

// The guided decision at a vertex `depth` bounces in. outgoing: the field's L_o there (0: unknown, then
// roulette by throughput); direct: the part of it the vertex's light sample brings; pathEstimate: I (0:
// unknown); maxCopies: what the path may still spend; u uniform in [0, 1).
HOLLOW_FN RouletteDecision arrivalRoulette(FrameUniforms frame, uint depth, vec3 throughput, float outgoing,
                                           float direct, float pathEstimate, uint maxCopies, float u) {
    RouletteDecision d = oneCopy();
    if (depth < frame.rouletteDepth) {
        return d;
    }
    float survive;
    bool keepsLightSample = true;  // where the field does not know, as roulette by throughput does
    if (outgoing > 0.0f && pathEstimate > 0.0f) {
        float ratio = luminance(throughput) * outgoing / pathEstimate;
        if (ratio > 2.0f * HOLLOW_ROULETTE_WINDOW / (1.0f + HOLLOW_ROULETTE_WINDOW)) {
            // Rounded at random, so that the copies' count averages r where the caps allow.
            uint copies = min(min(HOLLOW_MAX_SPLIT, maxCopies), uint(min(ratio + u, 64.0f)));
            d.copies = max(1u, copies);
            d.weight = 1.0f / float(d.copies);
            return d;
        }
        if (ratio >= 2.0f / (1.0f + HOLLOW_ROULETTE_WINDOW)) {
            return d;
        }
        survive = max(ratio, HOLLOW_MIN_SURVIVAL);
        // A light sample that brings less than half of what the vertex sends back is not worth its
        // shadow ray on a path that may end: then the whole path survives or ends here.
        keepsLightSample = 2.0f * direct >= outgoing;
    } else {
        survive = throughputSurvival(frame, depth, throughput);
    }
    if (keepsLightSample) {
        d.survival = survive;
    } else if (u >= survive) {
        d.copies = 0u;
    } else {
        d.weight = 1.0f / survive;
    }
    return d;
}

// A camera path's copies share its HOLLOW_MAX_PATH_SPLITS by ranges: a copy owns its own slot and
// `spare` slots after it. Splitting into n copies (n <= spare + 1), the copies take consecutive blocks of
// the range, copy c a block of 1 + copyShare slots, the first block the splitting copy's own: the new
// copies use up n - 1 spare slots and the rest is shared out in order. Decided from the copy alone, so
// the kernels give every copy its own path state slot, the same whatever the schedule, and the CPU
// backend, tracing depth first, spends the budget in the same way.
HOLLOW_FN uint copyShare(uint spare, uint copies, uint c) {
    uint rest = spare + 1u - copies;
    return rest / copies + (c < rest % copies ? 1u : 0u);
}

// The first slot of copy c's block, counted from the splitting copy's own.
HOLLOW_FN uint copyOffset(uint spare, uint copies, uint c) {
    uint offset = 0u;
    for (uint k = 0u; k < c; ++k) {
        offset += 1u + copyShare(spare, copies, k);
    }
    return offset;
}

// The random-number branch of copy `copy` of a path on branch `parent` split at `depth`: copy 0 keeps its
// parent's, so a path that never splits draws what it would without splitting.
HOLLOW_FN uint splitBranch(uint parent, uint depth, uint copy) {
    if (copy == 0u) {
        return parent;
    }
    return pcg4d(uvec4(parent, depth, copy, 0x9e3779b9u)).x | 1u;
}

HOLLOW_END
#endif
