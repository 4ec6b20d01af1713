#include "support/gpu_test.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace hollow::test {

void GpuTest::SetUp() {
    vk::ContextOptions options;
    options.validation = true;
    try {
        context_ = std::make_unique<vk::ScopedContext>(options);
    } catch (const std::exception& e) {
        if (std::getenv("CI")) {
            FAIL() << "no Vulkan device under CI: " << e.what();
        }
        GTEST_SKIP() << "no usable Vulkan device: " << e.what();
    }
}

void GpuTest::TearDown() {
    if (context_) {
        EXPECT_EQ(context_->get().validationMessages.load(), 0u) << "Vulkan validation reported messages";
    }
}

std::string repoScene(const std::string& name) {
    return std::string(HOLLOW_SOURCE_DIR) + "/scenes/" + name + "/" + name + ".json";
}

std::string sharedScene(const std::string& relative) {
    std::filesystem::path p = std::filesystem::path(HOLLOW_SOURCE_DIR) / ".." / "shared" / "scenes" / relative;
    return std::filesystem::exists(p) ? p.string() : std::string();
}

FilmStats blockStats(const FilmSums& film, std::uint32_t x0, std::uint32_t y0, std::uint32_t x1, std::uint32_t y1,
                     int channel) {
    double sum = 0.0;
    double varianceSum = 0.0;
    std::size_t pixels = 0;
    for (std::uint32_t y = y0; y < y1; ++y) {
        for (std::uint32_t x = x0; x < x1; ++x) {
            const glm::dvec4& s = film.sum[std::size_t(y) * film.width + x];
            const glm::dvec4& q = film.squares[std::size_t(y) * film.width + x];
            double n = s.w;
            if (n < 2) {
                continue;
            }
            // Per-pixel mean and sample variance of the chosen channel; for the channel average the
            // covariance between channels is unknown, so use the largest channel variance (conservative).
            double mean = 0.0;
            double variance = 0.0;
            for (int c = 0; c < 3; ++c) {
                if (channel >= 0 && c != channel) {
                    continue;
                }
                double m = s[c] / n;
                double v = std::max(0.0, (q[c] - n * m * m) / (n - 1));
                mean += m;
                variance = channel >= 0 ? v : std::max(variance, v);
            }
            if (channel < 0) {
                mean /= 3.0;
            }
            sum += mean;
            varianceSum += variance / n;
            ++pixels;
        }
    }
    FilmStats stats;
    if (pixels) {
        stats.mean = sum / double(pixels);
        stats.standardError = std::sqrt(varianceSum) / double(pixels);
    }
    return stats;
}

double sidakZThreshold(std::size_t comparisons, double alpha) {
    const double perTest = 1.0 - std::pow(1.0 - alpha, 1.0 / double(comparisons));
    // Two-sided: P(|Z| > z) = erfc(z / sqrt 2), decreasing in z; bisection to far below test precision.
    double lo = 0.0, hi = 40.0;
    for (int i = 0; i < 200; ++i) {
        double mid = 0.5 * (lo + hi);
        (std::erfc(mid / std::sqrt(2.0)) > perTest ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

BlockComparison compareBlocks(const FilmSums& a, const FilmSums& b, std::uint32_t blocks) {
    BlockComparison result;
    double& worst = result.largestZ;
    const std::uint32_t step = a.width / blocks;
    for (std::uint32_t by = 0; by < blocks; ++by) {
        for (std::uint32_t bx = 0; bx < blocks; ++bx) {
            for (int c = 0; c < 3; ++c) {
                FilmStats sa = blockStats(a, bx * step, by * step, (bx + 1) * step, (by + 1) * step, c);
                FilmStats sb = blockStats(b, bx * step, by * step, (bx + 1) * step, (by + 1) * step, c);
                double se = std::hypot(sa.standardError, sb.standardError);
                if (se > 0.0) {
                    worst = std::max(worst, std::abs(sa.mean - sb.mean) / se);
                    result.comparisons++;
                }
            }
        }
    }
    return result;
}

std::uint32_t testSeedOffset() {
    const char* text = std::getenv("HOLLOW_TEST_SEED_OFFSET");
    if (!text || !*text) return 0;
    char* end = nullptr;
    const unsigned long offset = std::strtoul(text, &end, 10);
    if (*end != '\0' || offset > 0xffffu) {
        throw std::invalid_argument(std::string("HOLLOW_TEST_SEED_OFFSET=") + text +
                                    ": expected an integer in [0, 65535]");
    }
    return std::uint32_t(offset);
}

RenderJob testJob(const Scene& scene, std::uint32_t width, std::uint32_t height, std::uint32_t spp,
                  std::uint32_t maxDepth, bool nee, std::uint32_t seed, Backend backend) {
    RenderJob job;
    job.settings.width = width;
    job.settings.height = height;
    job.settings.maxDepth = maxDepth;
    job.settings.sampler.nee = nee;
    job.settings.seed = seed + testSeedOffset();
    job.settings.camera = scene.camera.value_or(defaultCamera(scene));
    job.spp = spp;
    job.backend = backend;
    job.quiet = true;
    return job;
}

RenderResult renderForTest(vk::Context& ctx, const std::string& scenePath, std::uint32_t width,
                           std::uint32_t height, std::uint32_t spp, std::uint32_t maxDepth, bool nee,
                           std::uint32_t seed, Backend backend, TestSampler sampler, std::uint32_t maxPathsPerPass,
                           const std::function<void(IntegratorSettings&)>& adjust) {
    Scene scene = loadSceneFile(scenePath);
    std::vector<std::string> warnings;
    SceneTables tables = buildSceneTables(scene, warnings);
    RenderJob job = testJob(scene, width, height, spp, maxDepth, nee, seed, backend);
    job.settings.sampler = sampler.spec;
    job.settings.sampler.nee = nee;
    job.settings.guide = sampler.guide;
    if (maxPathsPerPass) job.settings.maxPathsPerPass = maxPathsPerPass;
    if (adjust) adjust(job.settings);
    return renderScene(&ctx, tables, job);
}

LoadedScene loadTestScene(const std::string& path) {
    LoadedScene s{loadSceneFile(path), {}};
    std::vector<std::string> warnings;
    s.tables = buildSceneTables(s.scene, warnings);
    return s;
}

FilmSums renderSampleRange(vk::Context& ctx, const LoadedScene& scene, std::uint32_t first, std::uint32_t count,
                           const FilmSums* start, const std::function<void(IntegratorSettings&)>& adjust,
                           Backend backend) {
    RenderJob job;
    job.backend = backend;
    job.settings.width = job.settings.height = 32;
    job.settings.camera = scene.scene.camera.value_or(defaultCamera(scene.scene));
    adjust(job.settings);
    job.quiet = true;
    job.firstSample = first;
    job.spp = count;
    job.startFilm = start;
    return renderScene(&ctx, scene.tables, job).film;
}

}  // namespace hollow::test
