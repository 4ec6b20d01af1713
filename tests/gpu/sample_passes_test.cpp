// Where the film is small a GPU pass holds several samples of every pixel (WavefrontIntegrator::
// renderSamples): the image is the same to the bit as with fewer samples per pass, and a render job's
// checkpoints still see the film after exactly the sample counts they are due at.
#include <vector>

#include "support/gpu_test.h"

namespace hollow::test {
namespace {

class SamplePasses : public GpuTest {};

struct Checkpointed {
    RenderResult result;
    std::vector<std::uint32_t> at;       // the sample counts the checkpoints were called with
    std::vector<double> pixelSamples;    // ... and the samples pixel 0 held then
};

Checkpointed renderCheckpointed(vk::Context& ctx, std::uint32_t maxPathsPerPass) {
    Scene scene = loadSceneFile(repoScene("cornell-box"));
    std::vector<std::string> warnings;
    SceneTables tables = buildSceneTables(scene, warnings);
    RenderJob job = testJob(scene, 16, 16, 40, 16, true, 5, Backend::Gpu);
    job.settings.maxPathsPerPass = maxPathsPerPass;
    Checkpointed c;
    job.checkpoint = [&](std::uint32_t samples, double, const FilmSums& film) {
        c.at.push_back(samples);
        c.pixelSamples.push_back(film.sum[0].w);
    };
    c.result = renderScene(&ctx, tables, job);
    return c;
}

TEST_F(SamplePasses, SeveralSamplesPerPassGiveTheSameImageAndCheckpoints) {
    Checkpointed many = renderCheckpointed(ctx(), 1u << 20);  // 256 pixels: up to 64 samples per pass
    Checkpointed few = renderCheckpointed(ctx(), 1024);       // 4 samples per pass at most
    EXPECT_TRUE(sameSums(many.result.film, few.result.film));
    EXPECT_EQ(many.result.samples, 40u);
    // Checkpoints every 1.25x and at powers of two, so passes end there: 1 2 3 4 5 7 8 10 13 16 20 25 32 40.
    const std::vector<std::uint32_t> due{1, 2, 3, 4, 5, 7, 8, 10, 13, 16, 20, 25, 32, 40};
    EXPECT_EQ(many.at, due);
    EXPECT_EQ(few.at, due);
    for (std::size_t i = 0; i < many.at.size(); ++i) {
        EXPECT_EQ(many.pixelSamples[i], double(many.at[i])) << "checkpoint " << i;
    }
    EXPECT_EQ(many.result.stats.wavefrontPasses, due.size()) << "a pass from one checkpoint to the next";
    EXPECT_GT(few.result.stats.wavefrontPasses, many.result.stats.wavefrontPasses);
}

}  // namespace
}  // namespace hollow::test
