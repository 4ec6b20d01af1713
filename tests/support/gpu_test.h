// Shared fixture for tests that need a Vulkan device: validation always on, and any validation message
// fails the test. Without a device the test is skipped visibly, except under CI=true where that fails.
#pragma once
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "app/render_job.h"
#include "scene/scene_descriptor.h"
#include "vk/context.h"

namespace hollow::test {

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    vk::Context& ctx() { return context_->get(); }

    std::unique_ptr<vk::ScopedContext> context_;
};

// Path of a scene shipped in the repository's scenes/ folder.
std::string repoScene(const std::string& name);
// Path under ../shared/scenes, or "" when that folder is absent.
std::string sharedScene(const std::string& relative);

struct FilmStats {
    double mean = 0.0;          // mean over pixels of the per-pixel mean (luminance-free: channel average)
    double standardError = 0.0; // of that mean, from the per-pixel sample variances
};

// Mean and standard error of the average of channel c (0..2) or all channels (-1) over a pixel block.
FilmStats blockStats(const FilmSums& film, std::uint32_t x0, std::uint32_t y0, std::uint32_t x1, std::uint32_t y1,
                     int channel);

// The |z| that each of `comparisons` independent two-sided z-tests must stay below so that the family
// raises a false alarm with probability `alpha` (Sidak: 1 - (1 - alpha)^(1/m) per test).
double sidakZThreshold(std::size_t comparisons, double alpha = 0.01);

// Two renders compared per block: the largest |difference| / standard error over blocks x blocks blocks
// and the three channels, and the threshold two independent renders of the same image stay below.
struct BlockComparison {
    double largestZ = 0.0;
    std::size_t comparisons = 0;
    double threshold() const { return sidakZThreshold(comparisons); }
};
BlockComparison compareBlocks(const FilmSums& a, const FilmSums& b, std::uint32_t blocks);

// A sampler with the skeleton it reads; by default BSDF sampling.
struct TestSampler {
    SamplerSpec spec{Sampler::Bsdf};
    SkeletonGuide guide;
};

// HOLLOW_TEST_SEED_OFFSET=k (default 0) adds k to the seed of every test render (testJob), keeping
// which renders share a seed: a statistical test that passes at its own seeds alone passes by luck.
std::uint32_t testSeedOffset();

// A quiet BSDF-sampling job for the scene's camera (seed: plus testSeedOffset()); renderForTest's
// starting point.
RenderJob testJob(const Scene& scene, std::uint32_t width, std::uint32_t height, std::uint32_t spp,
                  std::uint32_t maxDepth, bool nee, std::uint32_t seed, Backend backend);

// `nee` overrides the sampler's.
RenderResult renderForTest(vk::Context& ctx, const std::string& scenePath, std::uint32_t width,
                           std::uint32_t height, std::uint32_t spp, std::uint32_t maxDepth, bool nee,
                           std::uint32_t seed, Backend backend = Backend::Gpu, TestSampler sampler = {},
                           std::uint32_t maxPathsPerPass = 0,  // 0: the default
                           const std::function<void(IntegratorSettings&)>& adjust = {});

// The two films' sums (the images) are the same to the bit.
inline bool sameSums(const FilmSums& a, const FilmSums& b) {
    return a.sum.size() == b.sum.size() && std::memcmp(a.sum.data(), b.sum.data(), a.sum.size() * sizeof(glm::dvec4)) == 0;
}

// A scene and its tables, loaded once for several renders.
struct LoadedScene {
    Scene scene;
    SceneTables tables;
};
LoadedScene loadTestScene(const std::string& path);

// Samples first .. first + count - 1 of a 32x32 render of the scene on the GPU, continuing `start` when
// given (resume and shard tests); adjust sets the rest (seed, depth, sampler).
FilmSums renderSampleRange(vk::Context& ctx, const LoadedScene& scene, std::uint32_t first, std::uint32_t count,
                           const FilmSums* start, const std::function<void(IntegratorSettings&)>& adjust,
                           Backend backend = Backend::Gpu);

}  // namespace hollow::test
