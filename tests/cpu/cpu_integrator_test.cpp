// Two CPU renders in one process: each task binds its own scene (cpu/scene_binding.h), so renders of
// different scenes running at the same time give the images they give alone, bit for bit.
#include <thread>

#include <gtest/gtest.h>

#include "cpu/cpu_integrator.h"
#include "scene/scene_descriptor.h"

namespace hollow {
namespace {

struct LoadedScene {
    Scene scene;
    SceneTables tables;
    IntegratorSettings settings;
};

LoadedScene load(const std::string& name) {
    LoadedScene s;
    s.scene = loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/" + name + "/" + name + ".json");
    std::vector<std::string> warnings;
    s.tables = buildSceneTables(s.scene, warnings);
    s.settings.width = s.settings.height = 24;
    s.settings.camera = s.scene.camera.value_or(defaultCamera(s.scene));
    return s;
}

FilmSums render(const LoadedScene& s, std::uint32_t samples) {
    CpuIntegrator integrator(s.tables, s.settings);
    for (std::uint32_t i = 0; i < samples; ++i) integrator.renderSample(i);
    return integrator.readFilm();
}

TEST(CpuIntegrator, TwoRendersAtOnceGiveTheirOwnImages) {
    const LoadedScene cornell = load("cornell-box");
    const LoadedScene corridor = load("corridor-1");
    const FilmSums cornellAlone = render(cornell, 4);
    const FilmSums corridorAlone = render(corridor, 4);
    ASSERT_NE(cornellAlone.sum, corridorAlone.sum) << "the two scenes must differ for the test to mean anything";
    // Both alive at once, sampled alternately on this thread, then concurrently on two threads.
    CpuIntegrator a(cornell.tables, cornell.settings), b(corridor.tables, corridor.settings);
    for (std::uint32_t i = 0; i < 4; ++i) {
        a.renderSample(i);
        b.renderSample(i);
    }
    EXPECT_EQ(a.readFilm().sum, cornellAlone.sum);
    EXPECT_EQ(b.readFilm().sum, corridorAlone.sum);
    FilmSums concurrentA, concurrentB;
    std::thread ta([&] { concurrentA = render(cornell, 4); });
    std::thread tb([&] { concurrentB = render(corridor, 4); });
    ta.join();
    tb.join();
    EXPECT_EQ(concurrentA.sum, cornellAlone.sum);
    EXPECT_EQ(concurrentB.sum, corridorAlone.sum);
}

}  // namespace
}  // namespace hollow
