// The wavefront path tracer: camera rays, then per depth extend -> shade -> shadow through queues in
// storage buffers, then the film update (pbrt-v4's wavefront integrator is the model).
#pragma once
#include <cstdint>
#include <vector>

#include "gpu_scene.h"
#include "kernels.h"
#include "scene.h"
#include "vk/pipelines.h"
#include "vk/timestamps.h"

namespace hollow {

struct WavefrontSettings {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    std::uint32_t maxDepth = 8;
    std::uint32_t seed = 0;
    bool nee = true;
    std::uint32_t rouletteDepth = 3;          // Russian roulette from this bounce on
    std::uint32_t maxPathsPerPass = 1u << 20; // bounds the queue buffers
    Camera camera;
};

// Running per-pixel sums: rgb in xyz and the sample count in w; squares for the variance.
struct FilmSums {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<glm::vec4> sum;
    std::vector<glm::vec4> squares;
};

struct WavefrontStats {
    std::uint64_t cameraPaths = 0;
    std::uint64_t rays = 0;        // closest-hit rays, camera rays included
    std::uint64_t shadowRays = 0;
    std::uint64_t nonFiniteSamples = 0;
    std::vector<double> kernelSeconds = std::vector<double>(kKernelCount, 0.0);
};

class WavefrontIntegrator {
public:
    WavefrontIntegrator(vk::Context& ctx, const GpuScene& scene, const WavefrontSettings& settings);
    ~WavefrontIntegrator();
    WavefrontIntegrator(const WavefrontIntegrator&) = delete;
    WavefrontIntegrator& operator=(const WavefrontIntegrator&) = delete;

    // Traces one path through every pixel with sample index `sampleIndex`.
    void renderSample(std::uint32_t sampleIndex);
    FilmSums readFilm();
    // Closest or any hit of each ray through the GPU BVH (the trace_test_rays kernel), for tests.
    std::vector<gpu::TestHit> traceRays(const std::vector<gpu::TestRay>& rays);
    const WavefrontStats& stats() const { return stats_; }

private:
    void release();
    void createBuffers();
    void destroyBuffers();
    void recordPass(VkCommandBuffer cmd, std::uint32_t sampleIndex, std::uint32_t pixelOffset,
                    std::uint32_t pixelCount);
    void recordDepth(VkCommandBuffer cmd, gpu::PushConstants push);
    void dispatch(VkCommandBuffer cmd, Kernel kernel, const gpu::PushConstants& push, std::uint32_t threads);
    void dispatchIndirect(VkCommandBuffer cmd, Kernel kernel, const gpu::PushConstants& push, int stage);
    void submitPass(VkCommandBuffer cmd);
    void bindAll(const vk::Buffer& testRays, const vk::Buffer& testHits);

    vk::Context& ctx_;
    const GpuScene& scene_;
    WavefrontSettings settings_;
    std::uint32_t passCapacity_;
    vk::PipelineSet pipelines_;
    vk::Buffer frame_, counters_, rayQueue_[2], hitQueue_, shadowQueue_, throughput_, radiance_;
    vk::Buffer filmSum_, filmSquares_, testDummy_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    vk::KernelTimer timer_;
    WavefrontStats stats_;
};

gpu::FrameUniforms makeFrameUniforms(const WavefrontSettings& settings, std::uint32_t lightCount);

}  // namespace hollow
