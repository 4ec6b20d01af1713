// Whether the guide field pays for itself in this render (--sampler guide). A leaf turns guiding off
// where its records say it does not pay, but the field still costs every vertex its lookup and guided
// roulette its decisions: on the Cornell box a guide+nee sample was 1.15x better than a pt+nee one and
// cost 1.4x its time. So the render measures both ways on its own samples, where a sample's way is the
// field's (guided) or BSDF sampling with roulette by throughput (unguided: the same light sampling,
// windows included; no lookups, no records), and keeps the one of smaller relative variance per sample
// times cost per sample, unless guiding cut the variance by 30 % or more (field_trial.cpp says why).
// Variance: per-pixel sample variance, from the film's sums and squares before and after, weighed as the
// bench's relative MSE weighs a pixel's error (1 / (exposed mean^2 + 0.01), mean luminance exposed to
// 0.18). Cost: counted, not timed, so that the same seed gives the same image on any machine: closest-hit
// rays plus half a shadow ray, and for a guided sample its field vertices (one per closest-hit ray) at
// the backend's field vertex cost more.
//
// It measures twice, the second time only where the first did not decide:
// - The pixel trial, in the field's pass 3 (samples 7-14): a share of the pixels (shared/trial_pixels.h,
//   about 32768 samples in all, at most half the pixels) render unguided, the others guided, the field
//   learning from those. At sample 15 guiding stays where it cut the variance by 30 % or more, and
//   retires where it did not pay and a guided sample cost less than 1.5 times an unguided one
//   (field_trial.cpp says why); else the second trial decides. The unguided pixels are measured on half
//   their samples, as in the second trial (of pixels whose x + y is even 7-10, of the others 11-14):
//   those leave the image, and the others enter it only where the field retires at sample 15. (Until
//   stop 51 all of them left it, and at 16 spp the Cornell box's guide+nee was 0.58x of pt+nee; all of
//   them in gave 0.95x there, but corridor-1 7.2x of pt+nee at equal time, against 9.5x: where the field
//   stays, an unguided sample may be a firefly among guided ones.) (In pass 4, samples 15-30, Sponza's
//   field retired 16 samples later and its unguided pixels lost twice the samples: 0.93x of pt+nee in
//   the lavapipe bench, against 0.96x.)
// - The second trial, in pass 6 (samples 63-126): samples 63-78 render guided, the next 2 m unguided,
//   and from sample 79 + 2 m on the render goes the way the rule says. The unguided half is measured on
//   half its samples, fixed in advance: of pixels whose x + y is even its first m, of the others its last
//   m. Those leave the image whatever the verdict; the other half of each pixel's unguided samples
//   enters it where the field retires (they then are samples of the way the render goes on) and leaves
//   it where the field stays: the verdict does not depend on their values, so whether they enter says
//   nothing of them.
//
// Unbiased: which way a sample renders depends only on its index, its pixel and the samples before it,
// so each sample is an unbiased estimate, and which samples enter the image does not depend on their
// values. The film is the plain average of what entered.
//
// m depends on the film's size alone (so shards and resumed renders share it): every measured sample is
// lost, and what the verdict needs is about 32768 of them in all, 2 to 16 per pixel. Where light comes by
// rare paths the unguided half's tail is seen only in enough samples: 32x32 films, 8 seeds each of
// corridor-1, corridor-2 and door-ajar, retired the field in 3 of 24 renders with 8 per pixel (8192 in
// all), in none with 16; 64x64 films with 8 (32768) in none of 24, the guided half's variance at most
// 0.45 of the unguided one's there (the rule retires above 0.8).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "film/film.h"
#include "film/integrator_settings.h"
#include "shared/layout.h"

namespace hollow {

// What a field vertex adds to a closest-hit ray's cost (a ray plus half a shadow ray), per backend: from
// 64-spp renders at 128x128 of the guided and the unguided way alone, their times and ray counts, on the
// Cornell box, sky-room, hotel-room and corridor-1: CPU 0.26-0.76 (mean 0.47), lavapipe 0.18-0.55 (0.41).
// Hotel-room's is the least: its textures and windows cost both ways alike, and rays do not see them.
// Since lavapipe's passes hold several samples of a small film its measured cost is about 1 (63 samples
// of guide against bsdf: 64x64 Cornell box 1.02-1.19, corridor-1 0.99-1.05, door-ajar 1.06-1.09). It
// stays 0.4: the trial sees the field at samples 63-78 while it goes on learning, and at 1 sky-room's
// field retires at 64x64 (guide+nee 1.15x of pt+nee in the bench's 8 s against 1.33x kept; hotel-room
// 1.01x against 0.97x, the rest within the rounds' spread).
inline constexpr double kCpuFieldVertexCost = 0.5;
inline constexpr double kGpuFieldVertexCost = 0.4;

// One way (guided, unguided) as a trial measured it.
struct TrialHalf {
    double variance = 0.0;  // relative variance of one sample, the mean over pixels and channels
    double cost = 0.0;      // per camera path, in closest-hit rays
};

// Both ways as a trial measured them and what it chose.
struct TrialVerdict {
    TrialHalf guided, unguided;
    bool keepsField = true;
    bool decides = true;     // false: the pixel trial left it to the second trial
    std::uint32_t sample = 0;  // the first sample that renders the way it chose
};

class FieldTrial {
public:
    static constexpr std::uint32_t kPixelFirstSample = HOLLOW_TRIAL_PIXEL_FIRST_SAMPLE;  // the pixel trial: pass 3,
    static constexpr std::uint32_t kPixelEndSample = HOLLOW_TRIAL_PIXEL_END_SAMPLE;      // samples 7 .. 14
    static constexpr std::uint32_t kPixelMiddleSample = (kPixelFirstSample + kPixelEndSample) / 2;  // 11
    static constexpr std::uint32_t kFirstSample = 63;  // the second trial: in pass 6, samples 63 .. 126
    // 16 guided samples, the field as learned from samples 0-62: a guided sample costs lavapipe about
    // 1.6x an unguided one, and where the field retires these are most of what guiding cost the render
    // (32 of them until stop 42: Cornell box 0.91x of pt+nee in the lavapipe bench, 16: see the README).
    // An earlier trial (samples 31-46, the field from 0-30) retired corridor-2's field in 3 of 8 renders
    // at 64x64 and 3 of 4 at 128x128: two bends take longer to learn.
    static constexpr std::uint32_t kHalfSample = 79;
    static constexpr std::uint64_t kMeasuredSamples = 32768;  // unguided samples measured, over the film

    // The unguided samples measured per pixel of a film of `pixels` pixels (m above), and the sample at
    // which the second trial ends there.
    static std::uint32_t measuredPerPixel(std::uint64_t pixels);
    static std::uint32_t endSample(std::uint64_t pixels) { return kHalfSample + 2u * measuredPerPixel(pixels); }

    // seed: the render's, which draws the pixel trial's pixels.
    FieldTrial(double fieldVertexCost, std::uint64_t filmPixels, std::uint32_t seed);

    // Where the unguided half's halves meet, and where the second trial ends.
    std::uint32_t unguidedMiddle() const { return kHalfSample + measured_; }
    std::uint32_t endSample() const { return kHalfSample + 2u * measured_; }
    // How sample sampleIndex renders (beforeSample has seen it): with the field (Fixed), without it
    // (Unguided), or without it at the pixel trial's pixels and with it elsewhere (PixelTrial).
    GuideStage stage(std::uint32_t sampleIndex) const;
    // Whether pixel p is one of those the pixel trial renders unguided.
    bool unguidedPixel(std::size_t p) const;
    // What each field record of sample sampleIndex counts as, times the share of its pass that gives
    // them (render_field.h's fieldRecordWeight): 1, but in the pixel trial, whose unguided pixels give none.
    double recordWeight(std::uint32_t sampleIndex) const;
    // Whether before sample sampleIndex the trial reads the film (beforeSample's film must be current).
    bool readsFilm(std::uint32_t sampleIndex) const {
        return sampleIndex == kPixelFirstSample || sampleIndex == kPixelMiddleSample || sampleIndex == kPixelEndSample ||
               sampleIndex == kFirstSample || sampleIndex == kHalfSample || sampleIndex == unguidedMiddle() ||
               sampleIndex == endSample();
    }
    // Before sample sampleIndex: the film of the samples before it. Where a trial ends (samples 15 and
    // endSample()), the film the render goes on from: at 15 the film without the unguided pixels'
    // samples 7-14, but for those not measured where the field retires; at endSample() the one before the
    // unguided half, plus, where the field retires, each pixel's unguided samples that were not measured. (All unguided samples in where the field stays
    // gave a corridor's image 3x the error at 20 s, their variance among a few hundred guided samples';
    // the measured ones in only where it retires would enter depending on their values.)
    std::optional<FilmSums> beforeSample(std::uint32_t sampleIndex, const FilmSums& film);
    // After sample sampleIndex: the render's stats before and after it.
    void afterSample(std::uint32_t sampleIndex, const RenderStats& before, const RenderStats& after);

    // The render's verdict, from either trial, once there is one; and what the pixel trial measured.
    const std::optional<TrialVerdict>& verdict() const { return verdict_; }
    const std::optional<TrialVerdict>& pixelVerdict() const { return pixelVerdict_; }
    // Whether a trial retired the field: the render learns no more.
    bool retired() const { return verdict_ && !verdict_->keepsField; }

    // What the trial holds, as bytes (its half measured so far, the film where a half began), for a
    // resumed render to go on exactly; restore throws std::runtime_error on bytes that are not a state.
    std::string state() const;
    void restore(const std::string& state);

private:
    struct Snapshot {
        std::vector<glm::dvec4> sum, squares;
    };
    // The film where the half under way began (and, in the unguided half, where its halves meet), and
    // what its samples counted so far, in all and at the pixel trial's unguided pixels.
    struct Start {
        Snapshot at;
        std::optional<Snapshot> middle;
        PathRayCounts counts;
        PathRayCounts trialPixels;
    };
    // Pixel p's samples since start_ that are measured (measured true) or not, as their sums and squares:
    // all of them where start_ has no middle (the second trial's guided half), and as the class comment
    // says where it has (the pixel trial's unguided pixels, the second trial's unguided half).
    void halfSamplesAt(const FilmSums& film, std::size_t p, bool measured, glm::dvec4& sum, glm::dvec4& squares) const;
    // Adds pixel p's samples that were not measured to `to`.
    void addUnmeasuredSamples(const FilmSums& film, std::size_t p, FilmSums& to) const;
    // The relative variance of one sample, over the pixels where samplesAt(p, sum, squares) gives the
    // samples measured; none where no pixel has two.
    template <typename SamplesAt>
    static std::optional<double> relativeVariance(const FilmSums& film, SamplesAt samplesAt);
    double costOf(const PathRayCounts& counts, bool guided) const;
    TrialHalf measure(const FilmSums& film, bool guidedHalf) const;
    FilmSums endPixelTrial(const FilmSums& film);
    template <typename Archive, typename Trial>
    static void transfer(Archive& a, Trial& trial);

    double fieldVertexCost_;
    std::uint32_t measured_;  // unguided samples measured per pixel in the second trial
    float pixelShare_;        // the share of pixels the pixel trial renders unguided
    std::uint32_t seed_;
    std::optional<Start> start_;
    std::optional<TrialHalf> guidedHalf_;  // the second trial's first half, once measured
    std::optional<TrialVerdict> pixelVerdict_;
    std::optional<TrialVerdict> verdict_;
};

}  // namespace hollow
