// The CPU reference and the GPU wavefront kernels run the same estimator with the same random numbers:
// their images agree per block within noise, and at one sample most pixels agree to float precision.
#include "support/gpu_test.h"

namespace hollow::test {
namespace {

class BackendAgreement : public GpuTest {};

// Different seeds, so the two estimates are independent and the block test is fair.
void expectSameImage(vk::Context& ctx, const std::string& scene, std::uint32_t spp, std::uint32_t maxDepth) {
    RenderResult gpuImage = renderForTest(ctx, scene, 64, 64, spp, maxDepth, true, 21, Backend::Gpu);
    RenderResult cpuImage = renderForTest(ctx, scene, 64, 64, spp, maxDepth, true, 22, Backend::Cpu);
    BlockComparison z = compareBlocks(gpuImage.film, cpuImage.film, 4);
    std::printf("%s: largest block z, GPU vs CPU: %.2f (Sidak threshold %.2f)\n", scene.c_str(), z.largestZ, z.threshold());
    EXPECT_LT(z.largestZ, z.threshold()) << z.comparisons << " comparisons";
}

TEST_F(BackendAgreement, CornellBox) { expectSameImage(ctx(), repoScene("cornell-box"), 128, 8); }

TEST_F(BackendAgreement, CorridorOne) { expectSameImage(ctx(), repoScene("corridor-1"), 64, 12); }

// The share of pixels whose 1-spp values agree to 1e-3 between the backends at the same seed. Paths diverge
// only where Embree's and our intersection rounding differ enough to flip a decision.
double samePixelShare(vk::Context& ctx, const std::string& scene, std::uint32_t maxDepth) {
    RenderResult g = renderForTest(ctx, scene, 64, 64, 1, maxDepth, true, 5, Backend::Gpu);
    RenderResult c = renderForTest(ctx, scene, 64, 64, 1, maxDepth, true, 5, Backend::Cpu);
    std::size_t close = 0;
    for (std::size_t i = 0; i < g.film.sum.size(); ++i) {
        glm::vec3 a(g.film.sum[i]), b(c.film.sum[i]);
        close += glm::length(a - b) <= 1e-3f * (1.0f + glm::length(a));
    }
    double fraction = double(close) / double(g.film.sum.size());
    std::printf("%s: pixels equal to 1e-3 at 1 spp: %.1f%%\n", scene.c_str(), 100.0 * fraction);
    return fraction;
}

TEST_F(BackendAgreement, SameRandomNumbersSamePaths) {
    EXPECT_GT(samePixelShare(ctx(), repoScene("cornell-box"), 8), 0.9);
}

// Hotel-room's floor lies at y = 0 with x and z near 1e4 mm: a light sample spawned from it, moved by
// ulps of each coordinate, sits 1.5e-5 mm above it, within the watertight test's rounding, and until
// intersectTriangle bounded that error the GPU's shadow rays hit the floor again (at t = 3e-5 to 2.5e-4
// mm) in a third of the sunlit floor's samples while Embree's did not: the GPU's sunlit floor was 30 %
// darker, and every lavapipe error on hotel-room carried it (pt+nee 64 spp 0.060 -> 0.045).
TEST_F(BackendAgreement, SameRandomNumbersSameLightOnAFloorFarFromTheOrigin) {
    if (sharedScene("hotel_room/hotel_room.gltf").empty()) GTEST_SKIP() << "../shared/scenes/hotel_room is absent";
    EXPECT_GT(samePixelShare(ctx(), repoScene("hotel-room"), 1), 0.99);
}

}  // namespace
}  // namespace hollow::test
