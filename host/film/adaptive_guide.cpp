#include "film/adaptive_guide.h"

#include "scene/byte_archive.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace hollow {
namespace {

constexpr float kPriorExponent = 8.0f;
constexpr float kMaxProbability = 0.75f;
// The prior stays at or below the c that method.md section 7 measured to break even with NEE alone.
constexpr float kMaxPriorProbability = 0.25f;
// The occlusion ray to the importance point that a vertex with c > 0 traces, in units of the cost of a
// path vertex (its closest-hit ray, its light sample's shadow ray and its shading).
constexpr double kOcclusionRayCost = 0.5;
// A node lookup (nearest node, its c) at a vertex, in the same units: with every node at c = 0 and no
// records, the CPU backend ran corridor-1 8% and the Cornell box 3% slower than without guiding, about
// 0.08 and 0.03 of a vertex per visit.
constexpr double kLookupCost = 0.05;
// Standard errors a lobe's estimated gain over c = 0 is charged: a few lucky records are no evidence.
constexpr double kConfidence = 2.0;
// The floor of the relative weights as a fraction of the image's mean: the bench's relative MSE
// (error^2 / (reference^2 + 0.01) with the mean exposed to 0.18) has 0.1 / 0.18 of it.
constexpr double kRelativeFloor = 0.1 / 0.18;
constexpr float kExponents[3] = {2.0f, 8.0f, 32.0f};  // guideExponentCandidates() in guide_record.h

// Graph hops from every node to the nearest node that sees the light (BFS from all of them).
std::vector<std::uint32_t> hopsToLight(const SkeletonPrecompute& k) {
    const std::size_t n = k.graph.nodes.size();
    const std::vector<std::vector<std::uint32_t>> adjacency = nodeNeighbours(k.graph);
    std::vector<std::uint32_t> hops(n, std::numeric_limits<std::uint32_t>::max());
    std::deque<std::uint32_t> queue;
    for (std::uint32_t v = 0; v < n; ++v) {
        if (k.importance.seesLight[v]) {
            hops[v] = 0;
            queue.push_back(v);
        }
    }
    while (!queue.empty()) {
        std::uint32_t u = queue.front();
        queue.pop_front();
        for (std::uint32_t v : adjacency[u]) {
            if (hops[v] == std::numeric_limits<std::uint32_t>::max()) {
                hops[v] = hops[u] + 1;
                queue.push_back(v);
            }
        }
    }
    return hops;
}

bool isPowerOfTwo(std::uint32_t v) { return v != 0 && (v & (v - 1)) == 0; }

// How much a record's variance counts: 1 / (pixel^2 + floor^2), as relative MSE weighs the pixel's
// error, with both in units of the image's mean so that the weights do not depend on the scene's (a
// pixel at the mean weighs 0.76, a dark one at most 3.2); 1 everywhere before any estimate.
double relativeWeight(float pixelMean, double image) {
    if (!(image > 0.0) || !std::isfinite(pixelMean)) {
        return 1.0;
    }
    double r = double(pixelMean) / image;
    return 1.0 / (r * r + kRelativeFloor * kRelativeFloor);
}

}  // namespace

std::vector<gpu::NodeGuide> priorNodeGuides(const SkeletonPrecompute& skeleton, bool nee) {
    std::vector<std::uint32_t> hops = hopsToLight(skeleton);
    std::vector<gpu::NodeGuide> guides(hops.size());
    for (std::size_t v = 0; v < hops.size(); ++v) {
        float h = hops[v] == std::numeric_limits<std::uint32_t>::max() ? 1e9f : float(hops[v]);
        float c = nee ? kMaxPriorProbability * (1.0f - std::exp(-h / 3.0f)) : 0.5f;
        guides[v] = {c, kPriorExponent};
    }
    return guides;
}

const std::vector<GuideCandidatePair>& AdaptiveGuide::candidates() {
    static const std::vector<GuideCandidatePair> pairs = [] {
        std::vector<GuideCandidatePair> p = {{0.0f, kPriorExponent, 1}};
        for (float c : {0.1f, 0.25f, 0.5f, kMaxProbability}) {
            for (int s = 0; s < 3; ++s) {
                p.push_back({c, kExponents[s], s});
            }
        }
        return p;
    }();
    return pairs;
}

AdaptiveGuide::AdaptiveGuide(const SkeletonPrecompute& skeleton, bool nee, const std::vector<gpu::NodeGuide>& start) {
    if (!start.empty()) {
        guides_ = start;
        return;
    }
    guides_ = priorNodeGuides(skeleton, nee);
    moments_.assign(guides_.size() * candidates().size(), 0.0);
    counts_.assign(guides_.size(), 0);
    sums_.assign(guides_.size(), 0.0);
    weights_.assign(guides_.size(), 0.0);
    pathCosts_.assign(moments_.size(), 0.0);
    gainSquares_.assign(moments_.size(), 0.0);
}

std::optional<AdaptiveGuide> adaptiveGuideFor(const IntegratorSettings& settings) {
    if (!settings.guided() || !settings.sampler.adaptive) {
        return std::nullopt;
    }
    return AdaptiveGuide(*settings.guide.skeleton, settings.sampler.nee, settings.guide.startNodeGuides);
}

void AdaptiveGuide::add(const gpu::GuideRecord* records, std::size_t count) {
    if (!learning()) {
        return;
    }
    const std::vector<GuideCandidatePair>& pairs = candidates();
    for (std::size_t i = 0; i < count; ++i) {
        const gpu::GuideRecord& r = records[i];
        if (std::isfinite(r.pixelMean)) {
            samplePixelMeans_ += double(r.pixelMean);  // every path's record carries its pixel's
            samplePixels_++;
        }
        if (r.node >= guides_.size() || !std::isfinite(r.contribution) || !std::isfinite(r.mixturePdf)) {
            continue;
        }
        const double weight = relativeWeight(r.pixelMean, imageMean_);
        counts_[r.node]++;
        weights_[r.node] += weight;
        sums_[r.node] += weight * double(r.contribution);
        allRecords_++;
        allPathRays_ += std::isfinite(r.pathRays) ? double(r.pathRays) : 0.0;
        double x2 = weight * double(r.contribution) * double(r.contribution);
        if (!(r.mixturePdf > 0.0f) || !std::isfinite(r.pathRays)) {
            continue;  // no direction drawn: nothing to any pair's second moment or path cost
        }
        const std::size_t row = std::size_t(r.node) * pairs.size();
        double noLobe = 0.0;  // this record's term of pair 0's (c = 0) second moment
        for (std::size_t j = 0; j < pairs.size(); ++j) {
            double p = double(pairs[j].probability) * double(r.lobePdf[pairs[j].exponentIndex]) +
                       (1.0 - double(pairs[j].probability)) * double(r.bsdfPdf);
            // Under pair j the path from w on is the same; it is drawn p / mixturePdf as often.
            pathCosts_[row + j] += double(r.pathRays) * p / double(r.mixturePdf);
            if (x2 == 0.0) continue;
            // A pair that could not have drawn w, where the path found light, has unbounded variance.
            double term = p > 0.0 ? x2 * double(r.mixturePdf) / p : std::numeric_limits<double>::infinity();
            moments_[row + j] += term;
            if (j == 0) {
                noLobe = term;
            } else if (std::isfinite(term - noLobe)) {
                gainSquares_[row + j] += (term - noLobe) * (term - noLobe);
            }
        }
    }
}

// Per node and pair, over the node's records: the weighted variance (second moment - the mean's part,
// which every pair shares; clamped, noise can push it below), charged kConfidence standard errors of
// its difference from c = 0's so that a lobe is taken only on clear evidence, and the time (this
// vertex, the rest of the path one vertex per closest-hit ray, for c > 0 the occlusion rays of all the
// node's visits).
void AdaptiveGuide::estimate(std::size_t v, double visitsPerRecord, double* variance, double* time) const {
    const std::vector<GuideCandidatePair>& pairs = candidates();
    const std::size_t k = pairs.size(), row = v * k;
    const double n = double(counts_[v]);
    const double meanPart = weights_[v] > 0.0 ? sums_[v] * sums_[v] / weights_[v] : 0.0;
    for (std::size_t j = 0; j < k; ++j) {
        variance[j] = std::max(moments_[row + j] - meanPart, 0.0);
        double gain = moments_[row + j] - moments_[row];
        double spread = gainSquares_[row + j] - gain * gain / n;
        if (j > 0 && std::isfinite(gain)) {
            variance[j] += kConfidence * std::sqrt(std::max(spread, 0.0));
        }
        double lobe = pairs[j].probability > 0.0f ? kOcclusionRayCost * visitsPerRecord : 0.0;
        time[j] = n * (1.0 + lobe) + pathCosts_[row + j];
    }
}

bool AdaptiveGuide::endSample() {
    // The next sample's records are weighed with this one's image mean: per sample, not per batch, so
    // that how a sample is split into passes changes nothing.
    imageMean_ = samplePixels_ ? samplePixelMeans_ / double(samplePixels_) : 0.0;
    samplePixelMeans_ = 0.0;
    samplePixels_ = 0;
    if (!isPowerOfTwo(++samples_) || !learning()) {
        return false;
    }
    const std::vector<GuideCandidatePair>& pairs = candidates();
    const std::size_t k = pairs.size();
    // A node's c applies at every visit, not only at the first bounces that record: about this many
    // visits (all depths) per first-bounce visit, the mean path length in vertices.
    const double visitsPerRecord = allRecords_ ? 1.0 + allPathRays_ / double(allRecords_) : 1.0;
    std::vector<double> variance(guides_.size() * k, 0.0), time(guides_.size() * k, 0.0);
    std::vector<std::size_t> choice(guides_.size(), k);  // k: too few records, the node keeps its guide
    double totalVariance = 0.0, totalTime = 0.0, learnedRecords = 0.0;
    for (std::size_t v = 0; v < guides_.size(); ++v) {
        if (counts_[v] < kMinRecords) {
            continue;
        }
        estimate(v, visitsPerRecord, &variance[v * k], &time[v * k]);
        choice[v] = 0;  // c = 0 to start
        totalVariance += variance[v * k];
        totalTime += time[v * k];
        learnedRecords += double(counts_[v]);
    }
    // Guiding off altogether: every learned node at c = 0 and no lookups.
    const double offProduct = totalVariance * totalTime;
    // The film's error at equal time goes as (sum of the variances) x (sum of the times) of all first
    // bounces, not as any node's own product: a dark node's lobe saves little of the total variance but
    // adds its rays to the total time. Coordinate descent on that product, exact per node; two rounds.
    for (int round = 0; round < 2; ++round) {
        for (std::size_t v = 0; v < guides_.size(); ++v) {
            if (choice[v] == k) continue;
            double otherVariance = totalVariance - variance[v * k + choice[v]];
            double otherTime = totalTime - time[v * k + choice[v]];
            auto product = [&](std::size_t j) { return (otherVariance + variance[v * k + j]) * (otherTime + time[v * k + j]); };
            std::size_t best = choice[v];
            for (std::size_t j = 0; j < k; ++j) {
                if (product(j) < product(best)) best = j;
            }
            choice[v] = best;
            totalVariance = otherVariance + variance[v * k + best];
            totalTime = otherTime + time[v * k + best];
        }
    }
    // Guiding on costs every visit its node lookup, whatever the nodes' c.
    const double onProduct = totalVariance * (totalTime + kLookupCost * visitsPerRecord * learnedRecords);
    bool changed = false;
    for (std::size_t v = 0; v < guides_.size(); ++v) {
        if (choice[v] == k) continue;
        gpu::NodeGuide g{pairs[choice[v]].probability, pairs[choice[v]].exponent};
        changed |= g.probability != guides_[v].probability || g.exponent != guides_[v].exponent;
        guides_[v] = g;
    }
    // Every learned node at c = 0 is one case of this: the lookups then make onProduct the larger.
    if (samples_ >= kRetireFrom) {
        retired_ = offProduct <= onProduct;
        frozen_ = allRecords_ >= kFreezeRecords;
    }
    if (retired_) {
        for (gpu::NodeGuide& g : guides_) g.probability = 0.0f;  // what the rest of the render does
    }
    if (!learning()) {
        settledAt_ = samples_;
    }
    return changed;
}

// The learned state's format: every member, after the node count (a guide of another skeleton is refused).
template <typename Archive, typename Guide>
void AdaptiveGuide::transfer(Archive& a, Guide& g) {
    std::uint64_t nodes = g.guides_.size();
    a.field(nodes);
    if (nodes != g.guides_.size()) throw std::runtime_error("a guide of another skeleton");
    a.field(g.guides_);
    a.field(g.moments_);
    a.field(g.gainSquares_);
    a.field(g.counts_);
    a.field(g.weights_);
    a.field(g.sums_);
    a.field(g.pathCosts_);
    a.field(g.imageMean_);
    a.field(g.samplePixelMeans_);
    a.field(g.samplePixels_);
    a.field(g.allRecords_);
    a.field(g.allPathRays_);
    a.field(g.samples_);
    a.field(g.retired_);
    a.field(g.frozen_);
    a.field(g.settledAt_);
}

std::string AdaptiveGuide::learnedState() const {
    return archived(*this, [](ArchiveWriter& w, const AdaptiveGuide& g) { transfer(w, g); });
}

void AdaptiveGuide::restore(const std::string& state) {
    AdaptiveGuide restored = unarchived(*this, state, [](ArchiveReader& r, AdaptiveGuide& g) { transfer(r, g); });
    if (restored.guides_.size() != guides_.size() || restored.moments_.size() != moments_.size() ||
        restored.gainSquares_.size() != gainSquares_.size() || restored.counts_.size() != counts_.size() ||
        restored.weights_.size() != weights_.size() || restored.sums_.size() != sums_.size() ||
        restored.pathCosts_.size() != pathCosts_.size()) {
        throw std::runtime_error("a guide of another size");
    }
    *this = std::move(restored);  // the vectors stay where they are: the integrators bind nodeGuides()
}

}  // namespace hollow
