#include "guide/field_trial.h"

#include <algorithm>
#include <stdexcept>

#include "scene/byte_archive.h"
#include "shared/sampling.h"

namespace hollow {
namespace {

// The bench's relative MSE: error^2 / (reference^2 + 0.01) on values exposed so that the image's mean
// luminance is 0.18 (app/bench/image_metrics.h).
constexpr double kRelativeOffset = 0.01;
constexpr double kMeanExposed = 0.18;
// The field retires only where guiding cut the measured variance per sample by less than 30 %. Where
// the light comes by rare paths, the unguided half's sample variance falls far short of its variance
// (corridor-1, 128x128: 14 against pt+nee's 126 per sample at equal time, the guided half's 3.8 against
// 7), so a large cut there says more than its size (corridor-1, corridor-2 and door-ajar: the guided
// half's variance at most 0.63 of the unguided one's, in 60 renders from 32x32 to 128x128); where guiding
// cuts the variance less, the costs decide: sky-room 1.1-1.3, Sponza about 1, the Cornell box 0.76-0.83
// at 128x128 on lavapipe (until stop 42 the share was 0.8, and the Cornell box kept its field in 4 of 8
// renders there: 0.73x of pt+nee in the bench's 30 s, against 0.96x retired).
constexpr double kRetireVarianceShare = 0.7;

double exposureOf(const FilmSums& film) {
    double sum = 0.0;
    for (const glm::dvec4& s : film.sum) {
        if (s.w > 0.0) sum += std::max(0.0, double(gpu::luminance(glm::vec3(glm::dvec3(s) / s.w))));
    }
    const double mean = film.sum.empty() ? 0.0 : sum / double(film.sum.size());
    return mean > 0.0 ? kMeanExposed / mean : 1.0;
}

}  // namespace

std::uint32_t FieldTrial::measuredPerPixel(std::uint64_t pixels) {
    const std::uint64_t perPixel = pixels ? (kMeasuredSamples + pixels - 1) / pixels : kMeasuredSamples;
    return std::uint32_t(std::clamp<std::uint64_t>(perPixel, 2, 16));
}

bool FieldTrial::guided(std::uint32_t sampleIndex) const {
    if (sampleIndex >= endSample()) return !verdict_ || verdict_->keepsField;
    // The second half renders unguided only where the trial is under way (not in a shard begun within it).
    return sampleIndex < kHalfSample || !start_;
}

void FieldTrial::halfSamplesAt(const FilmSums& film, std::size_t p, bool measured, glm::dvec4& sum,
                               glm::dvec4& squares) const {
    const std::vector<glm::dvec4>* fromSum = &start_->at.sum;
    const std::vector<glm::dvec4>* fromSquares = &start_->at.squares;
    const std::vector<glm::dvec4>* toSum = &film.sum;
    const std::vector<glm::dvec4>* toSquares = &film.squares;
    if (start_->middle) {
        const bool evenPixel = ((p % film.width) + (p / film.width)) % 2 == 0;
        const bool endsAtMiddle = evenPixel == measured;
        (endsAtMiddle ? toSum : fromSum) = &start_->middle->sum;
        (endsAtMiddle ? toSquares : fromSquares) = &start_->middle->squares;
    }
    sum = (*toSum)[p] - (*fromSum)[p];
    squares = (*toSquares)[p] - (*fromSquares)[p];
}

TrialHalf FieldTrial::measure(const FilmSums& film, bool guidedHalf) const {
    const double exposure = exposureOf(film);
    double total = 0.0;
    std::size_t terms = 0;
    for (std::size_t p = 0; p < film.sum.size(); ++p) {
        glm::dvec4 sum, squares;
        halfSamplesAt(film, p, true, sum, squares);
        const double n = sum.w;
        if (n < 2.0) continue;  // a pixel whose samples were not finite tells nothing
        const glm::dvec3 s = glm::dvec3(sum);
        const glm::dvec3 q = glm::dvec3(squares);
        const glm::dvec3 mean = glm::dvec3(film.sum[p]) / film.sum[p].w;
        for (int c = 0; c < 3; ++c) {
            const double variance = std::max(0.0, (q[c] - s[c] * s[c] / n) / (n - 1.0));
            const double exposed = exposure * mean[c];
            total += exposure * exposure * variance / (exposed * exposed + kRelativeOffset);
            ++terms;
        }
    }
    TrialHalf half;
    half.variance = terms ? total / double(terms) : 0.0;
    const double paths = double(start_->counts.cameraPaths);
    const double rays = double(start_->counts.rays);
    const double shadowRays = double(start_->counts.shadowRays);
    half.cost = paths > 0.0 ? (rays * (1.0 + (guidedHalf ? fieldVertexCost_ : 0.0)) + 0.5 * shadowRays) / paths : 0.0;
    return half;
}

void FieldTrial::afterSample(std::uint32_t sampleIndex, const RenderStats& before, const RenderStats& after) {
    if (!start_ || sampleIndex < kFirstSample || sampleIndex >= endSample()) return;
    start_->counts.cameraPaths += after.cameraPaths - before.cameraPaths;
    start_->counts.rays += after.rays - before.rays;
    start_->counts.shadowRays += after.shadowRays - before.shadowRays;
}

std::optional<FilmSums> FieldTrial::beforeSample(std::uint32_t sampleIndex, const FilmSums& film) {
    if (!readsFilm(sampleIndex) || verdict_) return std::nullopt;
    if (sampleIndex == kFirstSample) {
        start_ = Start{{film.sum, film.squares}, std::nullopt, {}};
        return std::nullopt;
    }
    if (!start_) return std::nullopt;  // the render began within the trial (a shard, or a film resumed without it)
    if (start_->at.sum.size() != film.sum.size()) throw std::runtime_error("the field trial's film changed size");
    if (sampleIndex == kHalfSample) {
        guidedHalf_ = measure(film, true);
        start_ = Start{{film.sum, film.squares}, std::nullopt, {}};
        return std::nullopt;
    }
    if (!guidedHalf_) return std::nullopt;
    if (sampleIndex == unguidedMiddle()) {
        start_->middle = Snapshot{film.sum, film.squares};
        return std::nullopt;
    }
    if (!start_->middle) return std::nullopt;
    TrialVerdict v;
    v.guided = *guidedHalf_;
    v.unguided = measure(film, false);
    v.keepsField = v.guided.variance < kRetireVarianceShare * v.unguided.variance ||
                   v.guided.variance * v.guided.cost <= v.unguided.variance * v.unguided.cost;
    verdict_ = v;
    FilmSums goOnFrom = emptyFilm(film.width, film.height);
    goOnFrom.sum = start_->at.sum;
    goOnFrom.squares = start_->at.squares;
    if (!v.keepsField) {
        for (std::size_t p = 0; p < film.sum.size(); ++p) {
            glm::dvec4 sum, squares;
            halfSamplesAt(film, p, false, sum, squares);
            goOnFrom.sum[p] += sum;
            goOnFrom.squares[p] += squares;
        }
    }
    start_.reset();
    return goOnFrom;
}

template <typename Archive, typename Half>
static void transferHalf(Archive& a, Half& h) {
    a.field(h.variance);
    a.field(h.cost);
}

// Which parts follow (bits: the half's start, the guided half, the verdict, the unguided half's middle),
// then the parts.
template <typename Archive, typename Trial>
void FieldTrial::transfer(Archive& a, Trial& t) {
    const bool middle = t.start_ && t.start_->middle;
    std::uint8_t parts = (t.start_ ? 1u : 0u) | (t.guidedHalf_ ? 2u : 0u) | (t.verdict_ ? 4u : 0u) | (middle ? 8u : 0u);
    a.field(parts);
    if constexpr (Archive::reading) {
        if (parts > 15u || ((parts & 8u) && !(parts & 1u))) throw std::runtime_error("a field trial state with unknown parts");
        if (parts & 1u) t.start_.emplace();
        if (parts & 2u) t.guidedHalf_.emplace();
        if (parts & 4u) t.verdict_.emplace();
        if (parts & 8u) t.start_->middle.emplace();
    }
    if (t.start_) {
        a.field(t.start_->at.sum);
        a.field(t.start_->at.squares);
        a.field(t.start_->counts);
        if (t.start_->middle) {
            a.field(t.start_->middle->sum);
            a.field(t.start_->middle->squares);
        }
    }
    if (t.guidedHalf_) transferHalf(a, *t.guidedHalf_);
    if (t.verdict_) {
        transferHalf(a, t.verdict_->guided);
        transferHalf(a, t.verdict_->unguided);
        a.field(t.verdict_->keepsField);
    }
}

std::string FieldTrial::state() const {
    ArchiveWriter w;
    transfer(w, *this);
    return w.data();
}

void FieldTrial::restore(const std::string& state) {
    FieldTrial restored(fieldVertexCost_, 0);  // nothing measured yet, and this trial's schedule:
    restored.measured_ = measured_;
    ArchiveReader r(state);
    transfer(r, restored);
    if (!r.atEnd()) throw std::runtime_error("a field trial state with bytes after its end");
    const auto consistent = [](const Start& start) {
        const std::size_t pixels = start.at.sum.size();
        return start.at.squares.size() == pixels &&
               (!start.middle || (start.middle->sum.size() == pixels && start.middle->squares.size() == pixels));
    };
    if (restored.start_ && !consistent(*restored.start_)) {
        throw std::runtime_error("a field trial's film is inconsistent");
    }
    *this = std::move(restored);
}

}  // namespace hollow
