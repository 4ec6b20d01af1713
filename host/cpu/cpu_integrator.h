// The reference backend: the same estimator as the wavefront kernels (shared/path_vertex.h), one path at a
// time per pixel on TBB threads, with Embree for closest-hit and occlusion rays.
#pragma once
#include <memory>

#include "embree_scene.h"
#include "film.h"
#include "integrator_settings.h"
#include "scene_tables.h"
#include "scene_access.h"

namespace hollow {

class CpuIntegrator {
public:
    CpuIntegrator(const SceneTables& tables, const IntegratorSettings& settings);
    ~CpuIntegrator();
    CpuIntegrator(const CpuIntegrator&) = delete;
    CpuIntegrator& operator=(const CpuIntegrator&) = delete;

    void renderSample(std::uint32_t sampleIndex);
    FilmSums readFilm() const { return film_; }
    const RenderStats& stats() const { return stats_; }

private:
    struct PathCounts;
    glm::vec3 tracePath(std::uint32_t pixel, std::uint32_t sampleIndex, PathCounts& counts) const;
    gpu::GuideWorkItem guideAt(const gpu::PathHit& hit) const;

    const SceneTables& tables_;
    IntegratorSettings settings_;
    gpu::FrameUniforms frame_;
    std::unique_ptr<EmbreeScene> embree_;
    FilmSums film_;
    RenderStats stats_;
};

}  // namespace hollow
