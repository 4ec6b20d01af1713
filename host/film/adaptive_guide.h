// Adaptive skeleton guiding (--c-skel auto): every skeleton node gets its own selection probability c
// and lobe exponent s, learned from the render's own paths.
//
// Scheme. For a vertex whose direction w was drawn from the mixture p = c p_skel,s + (1 - c) p_bsdf and
// brought back X (the luminance gathered through w), X^2 p(w) / p'(w) is an unbiased estimate of the
// second moment the estimator would have with any other pair (c', s') at that vertex, since
// E_p[X^2 p / p'] = integral of (f L)^2 / p'. Every first-bounce record adds that estimate to each
// candidate pair of its node; all records ever added stay valid, whatever (c, s) drew them, so nothing is
// forgotten. Records are weighed by 1 / (pixel^2 + floor^2), the pixel being its estimate so far, as
// relative MSE weighs pixels (a bright pixel's noise counts for less than a dark one's of the same
// absolute size; the floor is the bench's relative-MSE floor, in units of the image mean).
// After samples 1, 2, 4, 8, ... the nodes with enough records take the pairs that minimise
// (total variance) x (total time) over all first bounces, by coordinate descent: the film's error at
// equal time, with one time budget shared by all nodes (a lobe that helps a dim node but costs rays
// everywhere is not taken). Per node and pair: variance = weighted second moment - the mean's part
// (which every pair shares), plus, for a lobe, two standard errors of its estimated gain over c = 0 (a
// few lucky paths are no evidence); time = the vertex (1) plus the rays the path traces after it,
// estimated for each pair by the same reweighting (R p' / p has mean E_p'[R]; a lobe can shorten paths),
// plus for c > 0 the occlusion rays (0.5 vertex each) of all the node's visits (a node is visited at
// every depth, about mean-path-length times as often as at first bounces).
// Nodes at c = 0 skip the lobe except at first bounces, which keep recording. From sample 16 on, guiding
// retires for the rest of the render when the best choice, charged the node lookup at every visit, is
// no better than no guiding at all; and learning stops once 4M records are in (no more records, no
// lobes at c = 0 nodes). Parameters change only between samples, so each sample is an unbiased
// estimator, and the film's plain average of all samples is unbiased; the early samples are few and use
// a sensible prior, so they cannot dominate.
//
// Prior (sample 0), with NEE: c = 0 at nodes that see the light (direct light is NEE's job), growing
// with the number of graph hops h to the nearest node that sees it: c = 0.25 (1 - exp(-h / 3)), at most
// the c that method.md section 7 found to break even with NEE. Without NEE, c = 0.5 everywhere (the
// paper's setting). s = 8.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "film/integrator_settings.h"
#include "shared/layout.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

struct GuideCandidatePair {
    float probability;
    float exponent;
    int exponentIndex;  // into guideExponentCandidates(), the record's lobe densities
};

class AdaptiveGuide {
public:
    // Starts from `start` when given (e.g. what a render learned, for its AOVs) and then learns nothing;
    // else from the prior, learning.
    AdaptiveGuide(const SkeletonPrecompute& skeleton, bool nee, const std::vector<gpu::NodeGuide>& start = {});

    // The (c, s) pairs a node can take: c = 0, and c in {0.1, 0.25, 0.5, 0.75} with s in {2, 8, 32}.
    static const std::vector<GuideCandidatePair>& candidates();
    // Nodes learn once they have this many records; until then they keep the prior.
    static constexpr std::uint32_t kMinRecords = 64;

    // From this sample on, an update whose best choice is no better than no guiding (every node at
    // c = 0, or lobes whose gain does not pay for the lookups) retires guiding: the rest of the render
    // is BSDF sampling with NEE, without the lookups or the records (what pt+nee costs).
    static constexpr std::uint32_t kRetireFrom = 16;

    // Learning stops at the first update from kRetireFrom on with this many records in all: the
    // parameters are settled, and the records and the first bounces' lobes at c = 0 nodes cost time.
    static constexpr std::uint64_t kFreezeRecords = std::uint64_t(1) << 22;

    const std::vector<gpu::NodeGuide>& nodeGuides() const { return guides_; }
    bool learning() const { return !moments_.empty() && !retired_ && !frozen_; }
    bool retired() const { return retired_; }
    // What the render's frame says now (makeFrameUniforms): records while learning, no guiding once retired.
    GuideStage stage() const {
        return learning() ? GuideStage::Learning : retired_ ? GuideStage::Retired : GuideStage::Fixed;
    }
    // Adds records in the given order (deterministic); ones without a node or not finite are skipped.
    void add(const gpu::GuideRecord* records, std::size_t count);
    // Call after every sample; after samples 1, 2, 4, 8, ... of this render every node with enough records
    // takes its best pair. True when any node's pair changed.
    bool endSample();
    std::uint32_t records(std::uint32_t node) const { return counts_[node]; }
    // The sample (counted from 1) after which it stopped learning, retired or not; 0 while learning.
    std::uint32_t settledAt() const { return settledAt_; }

    // Everything learned so far as bytes (FilmSums::learned); restore() on a guide of the same skeleton
    // makes it this guide again, bit for bit, so a resumed render goes on exactly as the uninterrupted one.
    std::string learnedState() const;
    // Throws std::runtime_error where the bytes are not a state of such a guide (and stays as it was).
    void restore(const std::string& state);

private:
    template <typename Archive, typename Guide>
    static void transfer(Archive& a, Guide& guide);
    void estimate(std::size_t node, double visitsPerRecord, double* variance, double* time) const;

    std::vector<gpu::NodeGuide> guides_;
    std::vector<double> moments_;  // nodes x candidates: sum of w X^2 p / p' (w: relative weight)
    std::vector<double> gainSquares_;  // nodes x candidates: sum of (that term - c = 0's term)^2
    std::vector<std::uint32_t> counts_;
    std::vector<double> weights_;  // per node: sum of w
    std::vector<double> sums_;  // per node: sum of w X, for the mean every pair shares
    std::vector<double> pathCosts_;  // nodes x candidates: sum of pathRays p' / p
    double imageMean_ = 0.0;  // the last sample's mean pixel estimate, for the weights
    double samplePixelMeans_ = 0.0;
    std::uint64_t samplePixels_ = 0;
    std::uint64_t allRecords_ = 0;   // over all nodes, for the mean path length
    double allPathRays_ = 0.0;
    std::uint32_t samples_ = 0;
    bool retired_ = false;
    bool frozen_ = false;
    std::uint32_t settledAt_ = 0;
};

// The guide of a render with --c-skel auto (settings.sampler.adaptive), else nullopt.
std::optional<AdaptiveGuide> adaptiveGuideFor(const IntegratorSettings& settings);

// The prior alone (what sample 0 uses), for tests and AOVs.
std::vector<gpu::NodeGuide> priorNodeGuides(const SkeletonPrecompute& skeleton, bool nee);

}  // namespace hollow
