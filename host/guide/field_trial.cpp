#include "guide/field_trial.h"

#include <algorithm>
#include <stdexcept>

#include "scene/byte_archive.h"
#include "shared/sampling.h"
#include "shared/trial_pixels.h"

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
// The pixel trial retires the field only where a guided sample cost less than this many unguided ones.
// Where guided paths cost far more, guided roulette is splitting them into light that unguided paths
// seldom reach, and the field is still learning there: at samples 7-14 corridor-2's field had 3.5 times
// the unguided variance per sample (at 15-22 1.05-1.13), its guided samples 2.4 times the cost
// (corridor-1 2.4, door-ajar 1.8), and by samples 63-78 0.5 times the variance; the Cornell box's 1.18,
// Sponza's 1.19, sky-room's 1.06 (64x64, lavapipe).
constexpr double kPixelRetireCostShare = 1.5;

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

FieldTrial::FieldTrial(double fieldVertexCost, std::uint64_t filmPixels, std::uint32_t seed)
    : fieldVertexCost_(fieldVertexCost),
      measured_(measuredPerPixel(filmPixels)),
      pixelShare_(gpu::trialPixelShare(std::uint32_t(std::min<std::uint64_t>(filmPixels, HOLLOW_INVALID_INDEX)))),
      seed_(seed) {}

GuideStage FieldTrial::stage(std::uint32_t sampleIndex) const {
    if (verdict_ && sampleIndex >= verdict_->sample) return verdict_->keepsField ? GuideStage::Fixed : GuideStage::Unguided;
    // A trial's unguided samples render only where it is under way (not in a shard begun within it).
    if (!start_) return GuideStage::Fixed;
    if (sampleIndex >= kPixelFirstSample && sampleIndex < kPixelEndSample) return GuideStage::PixelTrial;
    return sampleIndex >= kHalfSample && sampleIndex < endSample() ? GuideStage::Unguided : GuideStage::Fixed;
}

bool FieldTrial::unguidedPixel(std::size_t p) const { return gpu::trialPixelUnguided(pixelShare_, seed_, std::uint32_t(p)); }

double FieldTrial::recordWeight(std::uint32_t sampleIndex) const {
    return stage(sampleIndex) == GuideStage::PixelTrial ? 1.0 / (1.0 - double(pixelShare_)) : 1.0;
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

void FieldTrial::addUnmeasuredSamples(const FilmSums& film, std::size_t p, FilmSums& to) const {
    glm::dvec4 sum, squares;
    halfSamplesAt(film, p, false, sum, squares);
    to.sum[p] += sum;
    to.squares[p] += squares;
}

template <typename SamplesAt>
std::optional<double> FieldTrial::relativeVariance(const FilmSums& film, SamplesAt samplesAt) {
    const double exposure = exposureOf(film);
    double total = 0.0;
    std::size_t terms = 0;
    for (std::size_t p = 0; p < film.sum.size(); ++p) {
        glm::dvec4 sum, squares;
        if (!samplesAt(p, sum, squares)) continue;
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
    if (!terms) return std::nullopt;
    return total / double(terms);
}

double FieldTrial::costOf(const PathRayCounts& counts, bool guided) const {
    const double paths = double(counts.cameraPaths);
    const double rays = double(counts.rays) * (1.0 + (guided ? fieldVertexCost_ : 0.0));
    return paths > 0.0 ? (rays + 0.5 * double(counts.shadowRays)) / paths : 0.0;
}

TrialHalf FieldTrial::measure(const FilmSums& film, bool guidedHalf) const {
    TrialHalf half;
    half.variance = relativeVariance(film, [&](std::size_t p, glm::dvec4& sum, glm::dvec4& squares) {
                        halfSamplesAt(film, p, true, sum, squares);
                        return true;
                    }).value_or(0.0);
    half.cost = costOf(start_->counts, guidedHalf);
    return half;
}

// Each way's pixels since the pixel trial began (the guided ones on all their samples, the unguided ones
// on those measured), and the verdict; the film goes on without the unguided pixels' samples, but for
// those not measured where the field retires.
FilmSums FieldTrial::endPixelTrial(const FilmSums& film) {
    const auto samplesOf = [&](bool unguided) {
        return [&, unguided](std::size_t p, glm::dvec4& sum, glm::dvec4& squares) {
            const bool unguidedAt = unguidedPixel(p);
            if (unguidedAt) {
                halfSamplesAt(film, p, true, sum, squares);
            } else {
                sum = film.sum[p] - start_->at.sum[p];
                squares = film.squares[p] - start_->at.squares[p];
            }
            return unguidedAt == unguided;
        };
    };
    const std::optional<double> guided = relativeVariance(film, samplesOf(false));
    const std::optional<double> unguided = relativeVariance(film, samplesOf(true));
    TrialVerdict v;
    v.guided = {guided.value_or(0.0), costOf(start_->counts - start_->trialPixels, true)};
    v.unguided = {unguided.value_or(0.0), costOf(start_->trialPixels, false)};
    v.sample = kPixelEndSample;
    const bool clearWin = v.guided.variance < kRetireVarianceShare * v.unguided.variance;
    const bool pays = v.guided.variance * v.guided.cost <= v.unguided.variance * v.unguided.cost;
    v.keepsField = clearWin || pays;  // where it does not decide, what it would have chosen
    v.decides = guided && unguided && (clearWin || (!pays && v.guided.cost < kPixelRetireCostShare * v.unguided.cost));
    pixelVerdict_ = v;
    if (v.decides) verdict_ = v;
    FilmSums goOnFrom = emptyFilm(film.width, film.height);
    goOnFrom.sum = film.sum;
    goOnFrom.squares = film.squares;
    for (std::size_t p = 0; p < film.sum.size(); ++p) {
        if (!unguidedPixel(p)) continue;
        goOnFrom.sum[p] = start_->at.sum[p];
        goOnFrom.squares[p] = start_->at.squares[p];
        if (retired() && start_->middle) addUnmeasuredSamples(film, p, goOnFrom);
    }
    start_.reset();
    return goOnFrom;
}

void FieldTrial::afterSample(std::uint32_t sampleIndex, const RenderStats& before, const RenderStats& after) {
    const bool pixelTrial = sampleIndex >= kPixelFirstSample && sampleIndex < kPixelEndSample;
    if (!start_ || (!pixelTrial && (sampleIndex < kFirstSample || sampleIndex >= endSample()))) return;
    start_->counts += PathRayCounts{after.cameraPaths, after.rays, after.shadowRays} -
                      PathRayCounts{before.cameraPaths, before.rays, before.shadowRays};
    start_->trialPixels += after.trialPixels - before.trialPixels;
}

std::optional<FilmSums> FieldTrial::beforeSample(std::uint32_t sampleIndex, const FilmSums& film) {
    if (!readsFilm(sampleIndex) || verdict_) return std::nullopt;
    if (sampleIndex == kPixelFirstSample || sampleIndex == kFirstSample) {
        start_ = Start{{film.sum, film.squares}, std::nullopt, {}, {}};
        return std::nullopt;
    }
    if (!start_) return std::nullopt;  // the render began within the trial (a shard, or a film resumed without it)
    if (start_->at.sum.size() != film.sum.size()) throw std::runtime_error("the field trial's film changed size");
    if (sampleIndex == kPixelMiddleSample) {
        start_->middle = Snapshot{film.sum, film.squares};
        return std::nullopt;
    }
    if (sampleIndex == kPixelEndSample) return endPixelTrial(film);
    if (sampleIndex == kHalfSample) {
        guidedHalf_ = measure(film, true);
        start_ = Start{{film.sum, film.squares}, std::nullopt, {}, {}};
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
    v.sample = endSample();
    v.keepsField = v.guided.variance < kRetireVarianceShare * v.unguided.variance ||
                   v.guided.variance * v.guided.cost <= v.unguided.variance * v.unguided.cost;
    verdict_ = v;
    FilmSums goOnFrom = emptyFilm(film.width, film.height);
    goOnFrom.sum = start_->at.sum;
    goOnFrom.squares = start_->at.squares;
    if (!v.keepsField) {
        for (std::size_t p = 0; p < film.sum.size(); ++p) addUnmeasuredSamples(film, p, goOnFrom);
    }
    start_.reset();
    return goOnFrom;
}

template <typename Archive, typename Verdict>
static void transferVerdict(Archive& a, Verdict& v) {
    a.field(v.guided.variance);
    a.field(v.guided.cost);
    a.field(v.unguided.variance);
    a.field(v.unguided.cost);
    a.field(v.keepsField);
}

// Which parts follow (bits: the half's start, the second trial's guided half, the verdict, the unguided
// half's middle, the pixel trial's verdict, the start's counts at the trial's pixels; films written
// before the pixel trial have none of the last two), then the parts.
template <typename Archive, typename Trial>
void FieldTrial::transfer(Archive& a, Trial& t) {
    const bool middle = t.start_ && t.start_->middle;
    std::uint8_t parts = (t.start_ ? 33u : 0u) | (t.guidedHalf_ ? 2u : 0u) | (t.verdict_ ? 4u : 0u) | (middle ? 8u : 0u) |
                         (t.pixelVerdict_ ? 16u : 0u);
    a.field(parts);
    if constexpr (Archive::reading) {
        if (parts > 63u || ((parts & 40u) && !(parts & 1u))) throw std::runtime_error("a field trial state with unknown parts");
        if (parts & 1u) t.start_.emplace();
        if (parts & 2u) t.guidedHalf_.emplace();
        if (parts & 4u) t.verdict_.emplace();
        if (parts & 8u) t.start_->middle.emplace();
        if (parts & 16u) t.pixelVerdict_.emplace();
    }
    if (t.start_) {
        a.field(t.start_->at.sum);
        a.field(t.start_->at.squares);
        a.field(t.start_->counts);
        if (parts & 32u) a.field(t.start_->trialPixels);
        if (t.start_->middle) {
            a.field(t.start_->middle->sum);
            a.field(t.start_->middle->squares);
        }
    }
    if (t.guidedHalf_) {
        a.field(t.guidedHalf_->variance);
        a.field(t.guidedHalf_->cost);
    }
    if (t.pixelVerdict_) {
        transferVerdict(a, *t.pixelVerdict_);
        a.field(t.pixelVerdict_->decides);
    }
    if (t.verdict_) transferVerdict(a, *t.verdict_);
    if constexpr (Archive::reading) {
        if (t.pixelVerdict_) t.pixelVerdict_->sample = kPixelEndSample;
        if (t.verdict_) t.verdict_->sample = t.pixelVerdict_ && t.pixelVerdict_->decides ? kPixelEndSample : t.endSample();
    }
}

std::string FieldTrial::state() const {
    ArchiveWriter w;
    transfer(w, *this);
    return w.data();
}

void FieldTrial::restore(const std::string& state) {
    FieldTrial restored = *this;  // this trial's schedule, nothing measured yet
    restored.start_.reset();
    restored.guidedHalf_.reset();
    restored.pixelVerdict_.reset();
    restored.verdict_.reset();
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
