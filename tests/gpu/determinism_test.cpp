// Counter-based random numbers make renders reproducible: the same seed gives the same bits, another seed
// another image. Also renders a textured real scene through the whole pipeline.
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "support/gpu_test.h"

namespace hollow::test {
namespace {

class Determinism : public GpuTest {};

TEST_F(Determinism, SameSeedSameImage) {
    const std::string scene = repoScene("cornell-box");
    RenderResult a = renderForTest(ctx(), scene, 32, 32, 4, 8, true, 42);
    RenderResult b = renderForTest(ctx(), scene, 32, 32, 4, 8, true, 42);
    RenderResult c = renderForTest(ctx(), scene, 32, 32, 4, 8, true, 43);
    ASSERT_EQ(a.film.sum.size(), b.film.sum.size());
    EXPECT_TRUE(sameSums(a.film, b.film));
    EXPECT_FALSE(sameSums(a.film, c.film));
}

// On the GPU the film accumulates in float: a resumed render and merged shards agree with the
// uninterrupted one to float rounding (bit-identical on the CPU backend: tests/app/film_resume_test).
TEST_F(Determinism, GpuResumeAndShardsAgreeToFloatRounding) {
    const LoadedScene scene = loadTestScene(repoScene("cornell-box"));
    auto render = [&](std::uint32_t first, std::uint32_t count, const FilmSums* start) {
        return renderSampleRange(ctx(), scene, first, count, start, [](IntegratorSettings& s) {
            s.maxDepth = 5;
            s.seed = 8;
        });
    };
    FilmSums whole = render(0, 8, nullptr);
    FilmSums half = render(0, 3, nullptr);
    FilmSums resumed = render(3, 5, &half);
    FilmSums merged = render(3, 5, nullptr);
    accumulate(merged, half);
    double worst = 0.0;
    for (std::size_t i = 0; i < whole.sum.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            double scale = 1.0 + std::abs(whole.sum[i][c]);
            worst = std::max({worst, std::abs(resumed.sum[i][c] - whole.sum[i][c]) / scale,
                              std::abs(merged.sum[i][c] - whole.sum[i][c]) / scale});
        }
    }
    EXPECT_LT(worst, 1e-5) << "float rounding only";
    EXPECT_GT(std::abs(half.sum[0].w - whole.sum[0].w), 1.0) << "the comparison must be able to fail";
}

TEST_F(Determinism, TexturedHelmetRendersFinite) {
    std::string path = sharedScene("damaged_helmet/DamagedHelmet.gltf");
    if (path.empty()) {
        GTEST_SKIP() << "../shared/scenes/damaged_helmet is absent";
    }
    RenderResult r = renderForTest(ctx(), path, 48, 48, 2, 4, true, 1);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    FilmStats s = blockStats(r.film, 0, 0, 48, 48, -1);
    EXPECT_GT(s.mean, 0.0) << "the emissive texture should light the frame";
}

// The four-wide BVH finds the same closest hits as the two-wide one, so a render through either is the
// same to the bit (corridor-1: 1414 triangles, many leaves, long paths).
TEST_F(Determinism, SameImageThroughEitherBvh) {
    auto render = [&](bool wide) {
        return renderForTest(ctx(), repoScene("corridor-1"), 32, 32, 4, 16, true, 3, Backend::Gpu, {}, 0,
                             [wide](IntegratorSettings& s) { s.bvh = wide ? BvhWidth::Four : BvhWidth::Two; });
    };
    RenderResult binary = render(false), wide = render(true);
    EXPECT_TRUE(sameSums(binary.film, wide.film));
    EXPECT_EQ(binary.stats.rays, wide.stats.rays);
    EXPECT_GT(blockStats(wide.film, 0, 0, 32, 32, -1).mean, 0.0);
}

// A GPU render of `scene` (32x32, 16 spp, through the wide BVH or not) reaching the scene one way or the
// other: `reach(settings, true)` sets the one, `reach(settings, false)` the other.
std::pair<RenderResult, RenderResult> renderBothWays(vk::Context& ctx, const std::string& scene, bool wide,
                                                     const std::function<void(IntegratorSettings&, bool)>& reach) {
    auto render = [&](bool one) {
        return renderForTest(ctx, scene, 32, 32, 4, 16, true, 9, Backend::Gpu, {}, 0, [&](IntegratorSettings& s) {
            s.bvh = wide ? BvhWidth::Four : BvhWidth::Two;
            reach(s, one);
        });
    };
    return {render(true), render(false)};
}

void expectSameImages(const std::pair<RenderResult, RenderResult>& r, const std::string& scene, bool wide) {
    EXPECT_TRUE(sameSums(r.first.film, r.second.film)) << scene << (wide ? ", four-wide BVH" : "");
    EXPECT_GT(blockStats(r.first.film, 0, 0, 32, 32, -1).mean, 0.0) << scene;
}

// Scenes past maxStorageBufferRange read their large arrays through device addresses: the same data, so
// the same image to the bit as through bindings (geometry and both BVHs: Cornell; the environment's
// texels and tables: sky-room; textures: the helmet, when ../shared/scenes is present).
void expectSameImageBoundOrByAddress(vk::Context& ctx, const std::string& scene, bool wide) {
    auto byAddressOrNot = [](IntegratorSettings& s, bool byAddress) { s.sceneByAddress = byAddress; };
    expectSameImages(renderBothWays(ctx, scene, wide, byAddressOrNot), scene, wide);
}

TEST_F(Determinism, SameImageWithTheSceneBoundOrByAddress) {
    expectSameImageBoundOrByAddress(ctx(), repoScene("cornell-box"), false);
    expectSameImageBoundOrByAddress(ctx(), repoScene("cornell-box"), true);
    expectSameImageBoundOrByAddress(ctx(), repoScene("sky-room"), false);
    std::string helmet = sharedScene("damaged_helmet/DamagedHelmet.gltf");
    if (!helmet.empty()) {
        expectSameImageBoundOrByAddress(ctx(), helmet, false);
    }
}

// On a CPU device a small scene's BVH and triangles, and its materials and lights, are read from uniform
// copies, and the BVHs through texel buffers (gpu_scene.h): the same data, so the same image to the bit
// as from the storage buffers, through either BVH (Cornell box, 32 triangles; corridor-1, 1414, near the
// copies' bound; sky-room, whose sun and sky are lights and whose environment map comes through texel
// buffers too; Sponza, whose BVH is past them but whose
// materials and lights are not, and whose two-wide BVH is read through a texel buffer).
// bvhFits: whether the scene's BVH and triangles fit their copies (its materials and lights always do here).
void expectSameImageWithUniformCopiesOrNot(vk::Context& ctx, const std::string& scene, bool wide,
                                           bool bvhFits = true) {
    auto r = renderBothWays(ctx, scene, wide, [](IntegratorSettings& s, bool copies) { s.cpuDeviceReads = copies; });
    const bool cpuDevice = ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    ASSERT_TRUE(r.first.deviceScene && r.second.deviceScene);
    EXPECT_EQ(r.first.deviceScene->inUniforms, bvhFits && cpuDevice) << scene << ": the BVH's and triangles' copies";
    EXPECT_EQ(r.first.deviceScene->tablesInUniforms, cpuDevice) << scene << ": materials and lights too";
    EXPECT_EQ(r.first.deviceScene->inTexels, cpuDevice) << scene << ": the BVHs through texel buffers";
    EXPECT_FALSE(r.second.deviceScene->inUniforms || r.second.deviceScene->tablesInUniforms ||
                 r.second.deviceScene->inTexels)
        << scene;
    expectSameImages(r, scene, wide);
}

TEST_F(Determinism, SameImageFromTheUniformCopiesOrTheStorageBuffers) {
    expectSameImageWithUniformCopiesOrNot(ctx(), repoScene("cornell-box"), false);
    expectSameImageWithUniformCopiesOrNot(ctx(), repoScene("cornell-box"), true);
    expectSameImageWithUniformCopiesOrNot(ctx(), repoScene("corridor-1"), false);
    expectSameImageWithUniformCopiesOrNot(ctx(), repoScene("sky-room"), false);
}

TEST_F(Determinism, SameImageFromTheUniformTablesOrTheStorageBuffers) {
    if (sharedScene("sponza_lod4_decimated/sponza_s_lod4.glb").empty()) GTEST_SKIP() << "../shared/scenes is absent";
    expectSameImageWithUniformCopiesOrNot(ctx(), repoScene("sponza"), false, false);
    expectSameImageWithUniformCopiesOrNot(ctx(), repoScene("sponza"), true, false);
}

}  // namespace
}  // namespace hollow::test
