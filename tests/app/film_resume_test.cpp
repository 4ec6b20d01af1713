// Renders split in time (interrupted, then resumed) and across machines (shards of the sample range,
// then merged) equal the uninterrupted render of the same samples and seed: the image bit for bit on the
// CPU backend; and film files that are truncated or corrupt are refused.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scene/error.h"
#include "film/film_file.h"
#include "app/render_job.h"
#include "scene/scene_descriptor.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {
namespace {

class FilmResume : public ::testing::Test {
protected:
    void SetUp() override {
        Scene scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/cornell-box/cornell-box.json");
        std::vector<std::string> warnings;
        tables_ = buildSceneTables(scene, warnings);
        camera_ = scene.camera.value_or(defaultCamera(scene));
    }

    FilmSums render(std::uint32_t first, std::uint32_t count, const FilmSums* start = nullptr,
                    SamplerSpec sampler = SamplerSpec{Sampler::Bsdf}, const SkeletonGuide& guide = {}) {
        RenderJob job;
        job.settings.sampler = sampler;
        job.settings.guide = guide;
        job.settings.width = 24;
        job.settings.height = 24;
        job.settings.maxDepth = 5;
        job.settings.seed = 3;
        job.settings.camera = camera_;
        job.backend = Backend::Cpu;
        job.quiet = true;
        job.firstSample = first;
        job.spp = count;
        job.startFilm = start;
        return renderScene(nullptr, tables_, job).film;
    }

    // The sums (the image) bit for bit. The squares feed only variance estimates; their terms span twice
    // the dynamic range, so grouping can change their last bits: they agree to 1e-12 relative.
    static bool identical(const FilmSums& a, const FilmSums& b) {
        if (a.sum.size() != b.sum.size() ||
            std::memcmp(a.sum.data(), b.sum.data(), a.sum.size() * sizeof(glm::dvec4)) != 0) {
            return false;
        }
        for (std::size_t i = 0; i < a.squares.size(); ++i) {
            for (int c = 0; c < 4; ++c) {
                if (std::abs(a.squares[i][c] - b.squares[i][c]) > 1e-12 * std::abs(a.squares[i][c])) return false;
            }
        }
        return true;
    }

    SceneTables tables_;
    Camera camera_;
};

TEST_F(FilmResume, ResumedRenderEqualsUninterrupted) {
    FilmSums whole = render(0, 12);
    FilmSums firstPart = render(0, 5);
    EXPECT_FALSE(identical(whole, firstPart)) << "the comparison must be able to fail";
    EXPECT_TRUE(identical(whole, render(5, 7, &firstPart)));
}

// The guide field (ppg, with guided roulette) goes on from what the film holds: resumed mid-pass (after
// sample 4 of pass 2, samples 3 to 6), through the file format, the image is the uninterrupted one.
TEST_F(FilmResume, ResumedGuidedRenderEqualsUninterrupted) {
    SamplerSpec ppg{Sampler::Ppg};
    ppg.guidedRoulette = true;
    FilmSums whole = render(0, 12, nullptr, ppg);
    FilmSums firstPart = render(0, 5, nullptr, ppg);
    ASSERT_FALSE(firstPart.learned.empty()) << "the film must hold the field";
    std::string path = (std::filesystem::temp_directory_path() / ("hollow_guided_" + std::to_string(::getpid()) + ".film")).string();
    writeFilmFile(path, FilmFile{0x1234, 0, 5, firstPart});
    FilmFile back = readFilmFile(path);
    std::filesystem::remove(path);
    EXPECT_EQ(back.film.learned, firstPart.learned);
    EXPECT_TRUE(identical(whole, render(5, 7, &back.film, ppg)));
    FilmSums relearned = firstPart;
    relearned.learned.clear();
    EXPECT_FALSE(identical(whole, render(5, 7, &relearned, ppg))) << "the comparison must be able to fail";
}

// Adaptive guiding (--c-skel auto) goes on from what the film holds too: resumed after sample 5 (its
// updates come after samples 1, 2, 4 and 8), the image is the uninterrupted one; relearning differs.
TEST_F(FilmResume, ResumedAdaptiveRenderEqualsUninterrupted) {
    SkeletonOptions options;
    options.voxelize.gridMax = 48;
    const SkeletonPrecompute skeleton =
        precomputeSkeleton(loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/cornell-box/cornell-box.json"), options);
    const SkeletonGuide guide = skeletonGuide(skeleton);
    // Without NEE the prior is c = 0.5 at every node, which the updates change: a guide that learned
    // differs from one starting again.
    SamplerSpec adaptive{Sampler::Mis, false, 0.0f, 8.0f, true};
    FilmSums whole = render(0, 12, nullptr, adaptive, guide);
    FilmSums firstPart = render(0, 5, nullptr, adaptive, guide);
    ASSERT_FALSE(firstPart.learned.empty()) << "the film must hold what adaptive guiding learned";
    EXPECT_TRUE(identical(whole, render(5, 7, &firstPart, adaptive, guide)));
    FilmSums relearned = firstPart;
    relearned.learned.clear();
    EXPECT_FALSE(identical(whole, render(5, 7, &relearned, adaptive, guide))) << "the comparison must be able to fail";
    FilmSums foreign = firstPart;
    foreign.learned = "not a state";
    EXPECT_THROW(render(5, 7, &foreign, adaptive, guide), std::runtime_error);
}

TEST_F(FilmResume, ThreeShardsMergeToTheUninterruptedRender) {
    FilmSums whole = render(0, 12);
    std::string dir = (std::filesystem::temp_directory_path() / ("hollow_film_test_" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(dir);
    FilmSums merged = emptyFilm(24, 24);
    std::uint32_t ranges[3][2] = {{0, 4}, {4, 9}, {9, 12}};
    for (auto [first, end] : ranges) {
        FilmFile f{0x1234, first, end, render(first, end - first)};
        std::string path = dir + "/shard" + std::to_string(first) + ".film";
        writeFilmFile(path, f);
        FilmFile back = readFilmFile(path);  // through the file format
        EXPECT_EQ(back.firstSample, first);
        EXPECT_EQ(back.endSample, end);
        accumulate(merged, back.film);
    }
    EXPECT_TRUE(identical(whole, merged));
    std::filesystem::remove_all(dir);
}

TEST_F(FilmResume, DamagedFilmFilesAreRefused) {
    std::string path = (std::filesystem::temp_directory_path() / ("hollow_bad_" + std::to_string(::getpid()) + ".film")).string();
    writeFilmFile(path, FilmFile{1, 0, 2, render(0, 2)});
    auto expectRefused = [&](const char* why) {
        try {
            readFilmFile(path);
            ADD_FAILURE() << "accepted a film that is " << why;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            std::printf("%s: %s\n", why, e.what());
        }
    };
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(300);
        f.put('\x7f');
    }
    expectRefused("corrupt");
    std::filesystem::resize_file(path, 1000);
    expectRefused("truncated");
    std::ofstream(path) << "not a film";
    expectRefused("not a film");
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace hollow
