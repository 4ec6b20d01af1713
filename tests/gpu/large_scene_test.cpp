// A scene whose arrays are larger than lavapipe's maxStorageBufferRange (128 MiB) renders on the GPU, its
// large arrays read through device addresses, and gives the CPU backend's image within noise.
#include <chrono>
#include <cmath>

#include "gpu/gpu_scene.h"
#include "support/gpu_test.h"

namespace hollow::test {
namespace {

constexpr float kPi = 3.14159265f;

// A UV sphere of rings x segments quads (fans at the poles, so no triangle is degenerate), smooth normals.
void addSphere(Scene& scene, glm::vec3 centre, float radius, std::uint32_t rings, std::uint32_t segments,
               std::uint32_t material) {
    auto point = [&](std::uint32_t ring, std::uint32_t segment) {
        float theta = kPi * float(ring) / float(rings), phi = 2.0f * kPi * float(segment % segments) / float(segments);
        return glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    };
    auto triangle = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        for (glm::vec3 n : {a, b, c}) {
            scene.positions.push_back(centre + radius * n);
            scene.normals.push_back(n);
            scene.uvs.push_back(glm::vec2(0.0f));
        }
        scene.triangleMaterials.push_back(material);
    };
    for (std::uint32_t r = 0; r < rings; ++r) {
        for (std::uint32_t s = 0; s < segments; ++s) {
            glm::vec3 a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1), d = point(r, s + 1);
            if (r + 1 < rings) {
                triangle(a, b, c);
            }
            if (r > 0) {
                triangle(a, c, d);
            }
        }
    }
}

class LargeScene : public GpuTest {};

TEST_F(LargeScene, PastTheStorageBufferRangeRendersAsOnTheCpu) {
    Scene scene = loadSceneFile(repoScene("cornell-box"));
    // 1060 x 1040 quads: 2.2M triangles, whose shading alone is 150 MB.
    addSphere(scene, glm::vec3(0.278f, 0.16f, 0.28f), 0.14f, 1060, 1040, scene.triangleMaterials.front());
    std::vector<std::string> warnings;
    auto start = std::chrono::steady_clock::now();
    SceneTables tables = buildSceneTables(scene, warnings);
    std::printf("%zu triangles, tables built in %.1f s\n", scene.triangleCount(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const VkDeviceSize shadingBytes = tables.shading.size() * sizeof(gpu::TriangleShading);
    ASSERT_GT(shadingBytes, VkDeviceSize(128) << 20) << "the scene must be past lavapipe's range";
    const bool pastRange = shadingBytes > ctx().properties.limits.maxStorageBufferRange;
    {
        GpuScene uploaded = uploadScene(ctx(), tables);
        EXPECT_EQ(uploaded.byAddress, pastRange) << "only an array past the range needs addresses";
        std::printf("GPU scene data: %.0f MiB, %s\n", double(uploaded.bytes) / double(1 << 20),
                    uploaded.byAddress ? "read by address" : "bound");
        destroyScene(ctx(), uploaded);
    }
    auto render = [&](Backend backend, std::uint32_t seed) {
        RenderJob job = testJob(scene, 32, 32, 128, 8, true, seed, backend);
        job.settings.sceneByAddress = !pastRange;  // a device with a larger range still takes that path
        return renderScene(&ctx(), tables, job);
    };
    RenderResult gpuImage = render(Backend::Gpu, 21), cpuImage = render(Backend::Cpu, 22);
    EXPECT_EQ(gpuImage.stats.nonFiniteSamples, 0u);
    BlockComparison z = compareBlocks(gpuImage.film, cpuImage.film, 4);
    std::printf("largest block z, GPU vs CPU: %.2f (Sidak threshold %.2f)\n", z.largestZ, z.threshold());
    EXPECT_LT(z.largestZ, z.threshold()) << z.comparisons << " comparisons";
    FilmStats centre = blockStats(gpuImage.film, 12, 12, 20, 20, -1);
    EXPECT_GT(centre.mean, 0.0) << "the sphere, in the middle of the frame, is lit";
}

}  // namespace
}  // namespace hollow::test
