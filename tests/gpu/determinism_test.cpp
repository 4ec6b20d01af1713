// Counter-based random numbers make renders reproducible: the same seed gives the same bits, another seed
// another image. Also renders a textured real scene through the whole pipeline.
#include "gpu_test.h"

namespace hollow::test {
namespace {

class Determinism : public GpuTest {};

TEST_F(Determinism, SameSeedSameImage) {
    const std::string scene = repoScene("cornell-box");
    RenderResult a = renderForTest(ctx(), scene, 32, 32, 4, 8, true, 42);
    RenderResult b = renderForTest(ctx(), scene, 32, 32, 4, 8, true, 42);
    RenderResult c = renderForTest(ctx(), scene, 32, 32, 4, 8, true, 43);
    ASSERT_EQ(a.film.sum.size(), b.film.sum.size());
    EXPECT_EQ(0, std::memcmp(a.film.sum.data(), b.film.sum.data(), a.film.sum.size() * sizeof(glm::dvec4)));
    EXPECT_NE(0, std::memcmp(a.film.sum.data(), c.film.sum.data(), a.film.sum.size() * sizeof(glm::dvec4)));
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

}  // namespace
}  // namespace hollow::test
