// Per-pixel running sums both backends produce, and the statistics every renderer reports.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "film/film_io.h"

namespace hollow {

// rgb sums in xyz and the sample count in w; squares (xyz) for the per-pixel variance. Doubles, so that
// sums of float samples do not depend on their grouping in practice: a render resumed from a checkpoint
// or merged from shards equals the uninterrupted one (the GPU accumulates in float and is read back).
struct FilmSums {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<glm::dvec4> sum;
    std::vector<glm::dvec4> squares;
    // What the render learned up to these samples (the guide field, host/guide), so that a resumed render
    // goes on exactly as the uninterrupted one; empty where nothing is learned, or for a merge of shards.
    std::string learned;  // bytes
};

// Camera paths and the rays they traced.
struct PathRayCounts {
    std::uint64_t cameraPaths = 0;
    std::uint64_t rays = 0;  // closest-hit rays, camera rays included
    std::uint64_t shadowRays = 0;

    PathRayCounts& operator+=(const PathRayCounts& c) {
        cameraPaths += c.cameraPaths;
        rays += c.rays;
        shadowRays += c.shadowRays;
        return *this;
    }
    friend PathRayCounts operator-(const PathRayCounts& a, const PathRayCounts& b) {
        return {a.cameraPaths - b.cameraPaths, a.rays - b.rays, a.shadowRays - b.shadowRays};
    }
};

struct RenderStats {
    std::uint64_t cameraPaths = 0;
    std::uint64_t rays = 0;  // closest-hit rays, camera rays included
    std::uint64_t shadowRays = 0;
    std::uint64_t nonFiniteSamples = 0;
    std::uint64_t splitCopies = 0;     // paths guided roulette added by splitting
    std::uint64_t rouletteEnded = 0;   // ... and paths it ended at a vertex
    std::uint64_t wavefrontPasses = 0; // GPU: passes from camera rays to the film (several samples each
                                       // on a small film, a share of a sample's pixels each on a large one)
    std::vector<double> kernelSeconds;  // GPU only, indexed by Kernel
    // CPU with IntegratorSettings::timeTraversal: seconds spent in Embree's closest-hit and occlusion
    // calls, summed over the threads.
    double traversalThreadSeconds = 0.0;
    PathRayCounts trialPixels;  // of the above, those at the guide field trial's unguided pixels (shared/trial_pixels.h)
};

// Continues a learner (the guide field, adaptive guiding) from a film's learned state (empty: it learns
// again). Throws std::runtime_error saying the film cannot be continued where the state is not its own.
template <typename Learner>
void restoreLearned(Learner& learner, const std::string& learned) {
    if (learned.empty()) {
        return;
    }
    try {
        learner.restore(learned);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string("the film's learned state cannot be continued: ") + e.what());
    }
}

// Adds one path's radiance to pixel i, or counts it when it is not finite (it never reaches the film).
inline void addSample(FilmSums& film, std::size_t i, glm::vec3 radiance, std::uint64_t& nonFinite) {
    if (!std::isfinite(radiance.x) || !std::isfinite(radiance.y) || !std::isfinite(radiance.z)) {
        ++nonFinite;
        return;
    }
    film.sum[i] += glm::dvec4(glm::dvec3(radiance), 1.0);
    film.squares[i] += glm::dvec4(glm::dvec3(radiance) * glm::dvec3(radiance), 0.0);
}

// Per-pixel mean radiance (sum / sample count).
Image filmMean(const FilmSums& film);

// A film of width x height with nothing accumulated.
FilmSums emptyFilm(std::uint32_t width, std::uint32_t height);
// a += b, pixel by pixel (same size; throws std::runtime_error otherwise).
void accumulate(FilmSums& a, const FilmSums& b);

}  // namespace hollow
