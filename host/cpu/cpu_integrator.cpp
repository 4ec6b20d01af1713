#include "cpu/cpu_integrator.h"

#include <atomic>
#include <chrono>

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include "guide/render_field.h"
#include "shared/trial_pixels.h"

namespace hollow {
namespace {

// Pixels are rendered in blocks of this many, each block's records kept apart so that the field
// learns them in pixel order whatever the schedule.
constexpr std::uint32_t kPixelBlock = 256;

}  // namespace

struct CpuIntegrator::PathCounts {
    std::uint64_t traversalNs = 0;  // with timeTraversal
    std::uint64_t rays = 0;
    std::uint64_t shadowRays = 0;
    std::uint64_t nonFinite = 0;
    std::uint64_t splitCopies = 0;
    std::uint64_t rouletteEnded = 0;
    PathRayCounts trialPixels;  // the paths at the field trial's unguided pixels (shared/trial_pixels.h)
};

CpuIntegrator::CpuIntegrator(const SceneTables& tables, const IntegratorSettings& settings)
    : tables_(tables),
      settings_(settings),
      embree_(std::make_unique<EmbreeScene>(tablePositions(tables))),
      adaptive_(adaptiveGuideFor(settings)),
      field_(renderField(settings, tables)),
      trial_(renderTrial(settings, kCpuFieldVertexCost)),
      frame_(frameUniforms(initialGuideStage(settings_))),
      windows_(frameWindows(settings_, tables.lightSummary)) {
    scene_.tables = &tables_;
    scene_.windows = windows_.data();
    scene_.embree = embree_.get();
    scene_.skeleton = settings.guided() ? settings.guide.skeleton : nullptr;
    if (adaptive_) {
        scene_.nodeGuides = &adaptive_->nodeGuides();
        if (adaptive_->learning()) {
            records_.resize(std::size_t(settings.width) * settings.height);
        }
    }
    if (field_) {
        scene_.field = &*field_;
    }
    film_ = emptyFilm(settings.width, settings.height);
}

FilmSums CpuIntegrator::readFilm() const {
    FilmSums film = film_;
    film.learned = field_ ? fieldLearnedState(*field_, fieldTrial()) : adaptive_ ? adaptive_->learnedState() : std::string();
    return film;
}

// The frame at adaptive guiding's stage, as this backend renders the field (render_field.h).
gpu::FrameUniforms CpuIntegrator::frameUniforms(GuideStage stage) const {
    return withField(makeFrameUniforms(settings_, tables_.lightSummary, stage), guideField(), kCpuOffLeavesExplore);
}

void CpuIntegrator::loadFilm(const FilmSums& film) {
    film_ = film;
    film_.learned.clear();
    if (field_) {
        restoreFieldLearned(*field_, trial_ ? &*trial_ : nullptr, film.learned);
    }
    if (adaptive_ && !film.learned.empty()) {
        restoreLearned(*adaptive_, film.learned);
        if (!adaptive_->learning()) records_.clear();
        frame_ = frameUniforms(adaptive_->stage());
    }
}

// The trace_guide_rays kernel on the CPU (the same guideAtVertex), on a path with frame `frame`: c at
// this vertex, zero unless the importance point is visible. `node` (for the AOVs) receives the nearest
// node, even where the guide falls back, and asks for the lobe even at nodes of c = 0.
gpu::GuideWorkItem CpuIntegrator::guideAt(const gpu::FrameUniforms& frame, const gpu::Surface& surf, std::uint32_t depth,
                                          std::uint32_t* node) const {
    if ((frame.flags & HOLLOW_FLAG_GUIDE_FIELD) != 0u) {
        gpu::GuideWorkItem g = gpu::fieldGuideAtVertex(frame, surf);
        if (node) *node = g.node;
        return g;
    }
    if ((frame.flags & HOLLOW_FLAG_GUIDE) == 0u) {
        return gpu::noGuide(frame, glm::vec3(0.0f, 0.0f, 1.0f));
    }
    if (!node) {
        return gpu::guideAtVertex(frame, surf, depth);
    }
    gpu::FrameUniforms inspecting = frame;
    inspecting.flags |= HOLLOW_FLAG_GUIDE_LEARNING;
    gpu::GuideCandidate c = gpu::skeletonGuideCandidate(inspecting, surf, depth);
    *node = c.node;
    return gpu::guideOfCandidate(frame, surf, c);
}

// A path's state before its camera ray is traced.
gpu::PathHit CpuIntegrator::cameraHit(std::uint32_t pixel, std::uint32_t sampleIndex) const {
    gpu::PathHit hit;
    hit.rayDirection = gpu::cameraRayDirection(frame_, pixel, sampleIndex);
    hit.mixturePdf = 0.0f;
    hit.throughput = glm::vec3(1.0f);
    hit.pixel = pixel;
    hit.sampleIndex = sampleIndex;
    hit.depth = 0;
    hit.branch = 0;
    return hit;
}

std::vector<PrimaryGuide> CpuIntegrator::primaryGuides(std::uint32_t sampleIndex) const {
    std::vector<PrimaryGuide> guides(std::size_t(settings_.width) * settings_.height);
    tbb::parallel_for(std::uint32_t(0), std::uint32_t(guides.size()), [&](std::uint32_t p) {
        SceneBinding binding(scene_);
        gpu::PathHit hit = cameraHit(p, sampleIndex);
        std::optional<EmbreeHit> h = embree_->intersect(frame_.cameraPosition, hit.rayDirection, 3.0e38f);
        if (!h) {
            return;
        }
        hit.triangle = h->triangle;
        hit.barycentrics = h->barycentrics;
        hit.t = h->t;
        PrimaryGuide& out = guides[p];
        gpu::Surface surf = gpu::makeSurface(hit.triangle, hit.barycentrics, hit.rayDirection);
        gpu::GuideWorkItem g = guideAt(frame_, surf, 0, &out.node);
        if (out.node != HOLLOW_INVALID_INDEX) {
            out.axis = g.axis;
            out.probability = g.probability;
            out.exponent = g.exponent;
        }
        out.position = surf.position;
        out.normal = surf.geometricNormal;
    });
    return guides;
}

// One camera sample's path, and the copies guided roulette splits it into: depth first, so that what a
// vertex's continuation gathers is everything added to `radiance` while its subtree is traced.
struct CpuIntegrator::PathState {
    const gpu::FrameUniforms& frame;  // the render's, but at the field trial's unguided pixels (pathFrame)
    PathCounts& counts;
    gpu::GuideRecord* record;  // adaptive guiding's record of the path (never split), or null
    std::vector<gpu::GuideFieldRecord>* fieldRecords;  // the guide field's records, or null
    float estimate = 0.0f;     // what the path is expected to bring, from its first vertex: guided roulette's I
    glm::vec3 radiance = glm::vec3(0.0f);
};

// The wavefront stages for one path, in the same order: extend, shade, shadow. record: where adaptive
// guiding learns from the path's first bounce (else null); fieldRecords: where the guide field's
// records of the path go (else null).
glm::vec3 CpuIntegrator::tracePath(std::uint32_t pixel, std::uint32_t sampleIndex, PathCounts& counts,
                                   gpu::GuideRecord* record, std::vector<gpu::GuideFieldRecord>* fieldRecords) const {
    if (record) {
        *record = gpu::noGuideRecord();
    }
    const gpu::FrameUniforms frame = gpu::pathFrame(frame_, pixel);
    const PathRayCounts before{0, counts.rays, counts.shadowRays};
    PathState path{frame, counts, record, fieldRecords};
    traceRay(path, cameraHit(pixel, sampleIndex), frame_.cameraPosition, HOLLOW_MAX_PATH_SPLITS);
    if (gpu::trialPixelUnguided(frame_.trialPixelShare, frame_.seed, pixel)) {
        counts.trialPixels += PathRayCounts{1, counts.rays, counts.shadowRays} - before;
    }
    return path.radiance;
}

// An Embree call, timed into counts where the render measures traversal (`hollow throughput`).
template <typename Call>
auto CpuIntegrator::timed(PathCounts& counts, Call call) const {
    if (!settings_.timeTraversal) {
        return call();
    }
    auto start = std::chrono::steady_clock::now();
    auto result = call();
    counts.traversalNs += std::uint64_t(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count());
    return result;
}

// The ray of `hit` (direction, density, throughput, depth) from origin, and everything after it; spare:
// the copies it may still split into beyond itself (guided_roulette.h's copyShare).
void CpuIntegrator::traceRay(PathState& path, gpu::PathHit hit, glm::vec3 origin, std::uint32_t spare) const {
    path.counts.rays++;
    if (path.record) {
        gpu::recordRayTraced(*path.record, hit.depth);
    }
    std::optional<EmbreeHit> h = timed(path.counts, [&] { return embree_->intersect(origin, hit.rayDirection, 3.0e38f); });
    if (!h) {
        path.radiance += hit.throughput * gpu::escapedAtMiss(path.frame, origin, hit.rayDirection, hit.mixturePdf, hit.depth);
        return;
    }
    hit.triangle = h->triangle;
    hit.barycentrics = h->barycentrics;
    hit.t = h->t;
    gpu::Surface surf = gpu::makeSurface(hit.triangle, hit.barycentrics, hit.rayDirection);
    gpu::GuideWorkItem guide = guideAt(path.frame, surf, hit.depth);
    glm::vec3 emitted = gpu::emissionAtHit(path.frame, hit, surf);
    path.radiance += emitted;
    if (hit.depth == 0) {
        path.estimate = gpu::pathEstimate(emitted, guide);
    }
    if (hit.depth >= settings_.maxDepth) {
        return;  // the vertex only emits: nothing to decide or scatter
    }
    gpu::RouletteDecision d = gpu::vertexRoulette(path.frame, hit, guide, path.estimate, spare + 1u);
    path.counts.splitCopies += d.copies > 1u ? d.copies - 1u : 0u;
    path.counts.rouletteEnded += d.copies == 0u ? 1u : 0u;
    for (std::uint32_t c = 0; c < d.copies; ++c) {
        scatter(path, gpu::copyOfHit(hit, d, c), surf, guide, d.survival, c == 0 ? emitted : glm::vec3(0.0f),
                gpu::copyShare(spare, d.copies, c));
    }
}

// One copy's light sample and continuation at the vertex of hit (emitted: the vertex's emission, for
// adaptive guiding's record; spare: the copy's share of the splitting budget).
void CpuIntegrator::scatter(PathState& path, const gpu::PathHit& hit, const gpu::Surface& surf,
                            const gpu::GuideWorkItem& guide, float survival, glm::vec3 emitted,
                            std::uint32_t spare) const {
    gpu::VertexResult r = gpu::scatterAtVertex(path.frame, hit, surf, guide, survival);
    path.counts.rouletteEnded += r.rouletteEnded ? 1u : 0u;
    r.emitted = emitted;
    if (path.record) {
        gpu::recordVertex(*path.record, hit.depth, guide, r);
    }
    glm::vec3 ownLight(0.0f);
    if (r.shadowRay) {
        path.counts.shadowRays++;
        if (!timed(path.counts, [&] { return embree_->occluded(r.shadowOrigin, r.shadowDirection, r.shadowTMax); })) {
            ownLight = r.shadowRadiance * gpu::shadowWeight(guide, r);
            path.radiance += ownLight;
            if (path.record) {
                gpu::recordDirectLight(*path.record, hit.depth, ownLight);
            }
        }
    }
    if (!r.continues) {
        return;
    }
    const bool recorded = path.fieldRecords && gpu::fieldVertexRecorded(path.frame, hit, guide, r);
    gpu::FieldVertex vertex{};
    if (recorded) {
        vertex = gpu::beginFieldVertex(guide, hit, r, path.radiance, ownLight);
    }
    gpu::PathHit next = hit;
    next.rayDirection = r.nextDirection;
    next.mixturePdf = r.nextMixturePdf;
    next.throughput = r.nextThroughput;
    next.depth = hit.depth + 1u;
    traceRay(path, next, r.nextOrigin, spare);
    if (recorded) {
        path.fieldRecords->push_back(gpu::finishFieldVertex(vertex, path.radiance));
    }
}

void CpuIntegrator::renderPixels(std::uint32_t first, std::uint32_t end, std::uint32_t sampleIndex,
                                 PathCounts& counts, std::vector<gpu::GuideFieldRecord>* fieldRecords) {
    for (std::uint32_t p = first; p != end; ++p) {
        gpu::GuideRecord* record = records_.empty() ? nullptr : &records_[p];
        glm::vec3 radiance = tracePath(p, sampleIndex, counts, record, fieldRecords);
        if (record) {
            gpu::finishGuideRecord(*record, radiance, gpu::pixelMeanLuminance(glm::vec4(film_.sum[p])));
        }
        addSample(film_, p, radiance, counts.nonFinite);
    }
}

// Between samples: adaptive guiding and the guide field learn from the sample's records, in pixel order.
void CpuIntegrator::learnFromSample(std::uint32_t sampleIndex) {
    if (adaptive_) {
        adaptive_->add(records_.data(), records_.size());
        adaptive_->endSample();  // the bound guides are the learner's own: updated in place
        if (!adaptive_->learning() && !records_.empty()) {
            frame_ = frameUniforms(adaptive_->stage());
            records_.clear();
        }
    }
    if (trial_ && trial_->retired()) {
        return;  // nothing more to learn
    }
    if (field_) {
        // One call for the whole sample, in pixel order: each call sorts its records by leaf.
        sampleFieldRecords_.clear();
        for (const std::vector<gpu::GuideFieldRecord>& block : fieldRecords_) {
            sampleFieldRecords_.insert(sampleFieldRecords_.end(), block.begin(), block.end());
        }
        field_->add(sampleFieldRecords_.data(), sampleFieldRecords_.size(), fieldRecordWeight(settings_, fieldTrial(), sampleIndex));
        if (endsFieldPass(sampleIndex)) {
            field_->endPass();
        }
    }
}

void CpuIntegrator::renderSample(std::uint32_t sampleIndex, const std::function<void(double)>& onPass) {
    const RenderStats before = stats_;
    if (trial_) {
        const GuideStage stage = trialStage(
            *trial_, sampleIndex, [&] { return film_; },
            [&](const FilmSums& film) {
                film_.sum = film.sum;
                film_.squares = film.squares;
            });
        if (stage != fieldStage_) {
            fieldStage_ = stage;
            frame_ = frameUniforms(stage);
        }
    }
    tbb::combinable<PathCounts> counts;
    const std::uint32_t pixels = settings_.width * settings_.height;
    const std::uint32_t blocks = (pixels + kPixelBlock - 1) / kPixelBlock;
    if (field_) {
        fieldRecords_.resize(blocks);
        for (auto& block : fieldRecords_) block.clear();
    }
    // Each pixel is written by one task and its random numbers depend only on (pixel, sample): the
    // result does not depend on the thread count or schedule.
    tbb::parallel_for(std::uint32_t(0), blocks, [&](std::uint32_t b) {
        SceneBinding binding(scene_);
        renderPixels(b * kPixelBlock, std::min(pixels, (b + 1) * kPixelBlock), sampleIndex, counts.local(),
                     field_ ? &fieldRecords_[b] : nullptr);
    });
    counts.combine_each([&](const PathCounts& c) {
        stats_.rays += c.rays;
        stats_.shadowRays += c.shadowRays;
        stats_.nonFiniteSamples += c.nonFinite;
        stats_.splitCopies += c.splitCopies;
        stats_.rouletteEnded += c.rouletteEnded;
        stats_.traversalThreadSeconds += double(c.traversalNs) * 1e-9;
        stats_.trialPixels += c.trialPixels;
    });
    stats_.cameraPaths += pixels;
    if (trial_) trial_->afterSample(sampleIndex, before, stats_);
    learnFromSample(sampleIndex);
    if (onPass) onPass(1.0);
}

}  // namespace hollow
