// The GPU BVH traversals (watertight triangle test, SAH BVH, two- and four-wide) must find the same hits
// as Embree.
#include <random>

#include "scene/embree_scene.h"
#include "support/gpu_test.h"
#include "support/gpu_ray_tracer.h"
#include "support/random_triangles.h"

namespace hollow::test {
namespace {

struct Comparison {
    std::size_t rays = 0;
    std::size_t hits = 0;  // among the closest-hit rays (three in four)
    std::size_t mismatches = 0;
};

// Rays from random points of the (slightly enlarged) bounds in uniform random directions; every fourth
// ray is an any-hit query with a random tMax.
Comparison compareWithEmbree(vk::Context& ctx, const Scene& scene, std::size_t rayCount, std::uint32_t seed,
                             bool wide, SceneReach reach = SceneReach::Fitting) {
    std::vector<std::string> warnings;
    SceneTables tables = buildSceneTables(scene, warnings);
    EmbreeScene embree(scene);
    Bounds b = sceneBounds(scene);
    glm::vec3 lo = b.min - 0.1f * b.extent(), hi = b.max + 0.1f * b.extent();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    std::vector<gpu::TestRay> rays(rayCount);
    for (std::size_t i = 0; i < rayCount; ++i) {
        rays[i].origin = lo + (hi - lo) * glm::vec3(unit(rng), unit(rng), unit(rng));
        rays[i].direction = glm::normalize(glm::vec3(normal(rng), normal(rng), normal(rng)));
        rays[i].anyHit = i % 4 == 3 ? 1u : 0u;
        rays[i].tMax = rays[i].anyHit ? glm::length(hi - lo) * unit(rng) : 3.0e38f;
    }
    GpuScene gpuScene = uploadScene(ctx, tables, reach);
    std::vector<gpu::TestHit> hits = traceRaysOnGpu(ctx, gpuScene, rays, wide);
    destroyScene(ctx, gpuScene);
    Comparison c;
    c.rays = rayCount;
    for (std::size_t i = 0; i < rayCount; ++i) {
        const gpu::TestRay& r = rays[i];
        bool gpuHit = hits[i].triangle != HOLLOW_INVALID_INDEX;
        if (r.anyHit) {
            c.mismatches += gpuHit != embree.occluded(r.origin, r.direction, r.tMax);
            continue;
        }
        std::optional<EmbreeHit> e = embree.intersect(r.origin, r.direction, r.tMax);
        c.hits += gpuHit;
        if (gpuHit != e.has_value()) {
            ++c.mismatches;
            continue;
        }
        if (!gpuHit) {
            continue;
        }
        // A different triangle is only acceptable as a tie at the same distance (a shared edge).
        bool sameTriangle = tables.triangleOrder[hits[i].triangle] == e->triangle;
        bool sameT = std::abs(hits[i].t - e->t) <= 1e-4f * std::max(1.0f, e->t);
        bool sameUv = !sameTriangle || glm::length(hits[i].barycentrics - e->barycentrics) < 1e-3f;
        c.mismatches += !(sameT && sameUv);
    }
    return c;
}

class BvhVsEmbree : public GpuTest {};

// Rays that graze a silhouette edge can round to hit in one implementation and miss in the other;
// anything beyond one in ten thousand is a traversal bug.
constexpr double kMaxMismatchFraction = 1e-4;

const char* layoutName(bool wide) { return wide ? "four-wide" : "two-wide"; }

const char* reachName(SceneReach reach) {
    return reach == SceneReach::ByAddress ? "by address" : reach == SceneReach::Bound ? "bound" : "fitting";
}

// How a CPU device reads the scene uploaded as renders upload it (gpu_scene.h): {BVH and triangles from
// uniform copies, BVHs through texel buffers}.
std::pair<bool, bool> cpuDeviceReads(vk::Context& ctx, const Scene& scene) {
    std::vector<std::string> warnings;
    GpuScene uploaded = uploadScene(ctx, buildSceneTables(scene, warnings));
    const std::pair<bool, bool> reads{uploaded.inUniforms, uploaded.inTexels};
    destroyScene(ctx, uploaded);
    return reads;
}

// 5000 triangles, past the uniform copies: on a CPU device the BVHs are read through texel buffers where
// the scene fits (gpu_scene.h), which must find what the storage buffers and the device addresses find.
TEST_F(BvhVsEmbree, RandomTriangleSoup) {
    const Scene scene = randomTriangleScene(5000, 11);
    const bool cpuDevice = ctx().properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    EXPECT_EQ(cpuDeviceReads(ctx(), scene), std::make_pair(false, cpuDevice));
    for (bool wide : {false, true}) {
        for (SceneReach reach : {SceneReach::Fitting, SceneReach::Bound, SceneReach::ByAddress}) {
            Comparison c = compareWithEmbree(ctx(), scene, 40000, 12, wide, reach);
            EXPECT_GT(c.hits, c.rays / 10) << "too few hits for the comparison to mean anything";
            EXPECT_LE(double(c.mismatches), kMaxMismatchFraction * double(c.rays))
                << layoutName(wide) << ", " << reachName(reach) << ": " << c.mismatches << " mismatches";
        }
    }
}

// 800 triangles: their BVH and triangles fit the uniform copies a CPU device reads them from, which
// must find what the storage buffers find.
TEST_F(BvhVsEmbree, SmallTriangleSoupFromTheUniformCopiesOrTheStorageBuffers) {
    const Scene scene = randomTriangleScene(800, 17);
    const bool cpuDevice = ctx().properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    EXPECT_EQ(cpuDeviceReads(ctx(), scene).first, cpuDevice);
    EXPECT_FALSE(cpuDeviceReads(ctx(), randomTriangleScene(2000, 19)).first) << "2000 triangles are past 64 KiB";
    for (bool wide : {false, true}) {
        for (SceneReach reach : {SceneReach::Fitting, SceneReach::Bound}) {
            Comparison c = compareWithEmbree(ctx(), scene, 40000, 18, wide, reach);
            EXPECT_GT(c.hits, c.rays / 10) << "too few hits for the comparison to mean anything";
            EXPECT_LE(double(c.mismatches), kMaxMismatchFraction * double(c.rays))
                << layoutName(wide) << ", " << reachName(reach) << ": " << c.mismatches << " mismatches";
        }
    }
}

// Three triangles fit one leaf: the binary root is a leaf and gets an empty sibling; the wide root holds
// that leaf in its first slot.
TEST_F(BvhVsEmbree, SingleLeafScene) {
    for (bool wide : {false, true}) {
        Comparison c = compareWithEmbree(ctx(), randomTriangleScene(3, 15), 4000, 16, wide);
        EXPECT_GT(c.hits, 0u);
        EXPECT_EQ(c.mismatches, 0u) << layoutName(wide);
    }
}

TEST_F(BvhVsEmbree, CornellBox) {
    Scene scene = loadSceneFile(repoScene("cornell-box"));
    for (bool wide : {false, true}) {
        Comparison c = compareWithEmbree(ctx(), scene, 20000, 13, wide);
        EXPECT_GT(c.hits, c.rays * 3 / 8) << "under half of the closest-hit rays hit";
        EXPECT_LE(double(c.mismatches), kMaxMismatchFraction * double(c.rays))
            << layoutName(wide) << ": " << c.mismatches << " mismatches";
    }
}

TEST_F(BvhVsEmbree, Sponza) {
    std::string path = sharedScene("sponza_lod4_decimated/sponza_s_lod4.glb");
    if (path.empty()) {
        GTEST_SKIP() << "../shared/scenes/sponza_lod4_decimated is absent";
    }
    Scene scene = loadSceneFile(path);
    scene.punctualLights.push_back(PunctualLight{});  // the tables need a light; rays ignore it
    for (bool wide : {false, true}) {
        Comparison c = compareWithEmbree(ctx(), scene, 40000, 14, wide);
        EXPECT_GT(c.hits, c.rays * 3 / 8) << "under half of the closest-hit rays hit";
        EXPECT_LE(double(c.mismatches), kMaxMismatchFraction * double(c.rays))
            << layoutName(wide) << ": " << c.mismatches << " mismatches";
    }
}

}  // namespace
}  // namespace hollow::test
