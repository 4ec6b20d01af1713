// The lights at infinity on both backends, against answers known exactly: a Lambert plane of albedo a
// under a uniform sky of radiance L has radiance a x L; under a sun of irradiance E at angle theta from
// its normal (the whole cone above the horizon) it has a / pi x E x cos(theta). Camera rays that miss see
// the sky, or nothing where the descriptor hides the background. A non-uniform EXR map, rotated, gives
// the same image with and without light sampling, and on both backends.
#include <cmath>

#include "film/film_io.h"
#include "shared/sampling.h"
#include "support/gltf_fixtures.h"
#include "support/gpu_test.h"

namespace hollow::test {
namespace {

const char* backendName(Backend b) { return b == Backend::Gpu ? "gpu" : "cpu"; }

std::string whiteSkyGltf() { return repoScene("white-sky").substr(0, repoScene("white-sky").size() - 5) + ".gltf"; }

// A descriptor beside the white-sky plane with the given lights at infinity.
std::string planeUnder(const TempDir& dir, const std::string& name, const nlohmann::json& lights) {
    nlohmann::json d = {{"gltf", whiteSkyGltf()}};
    d.update(lights);
    return dir.write(name + ".json", d.dump());
}

// The image's top quarter sees only the sky; its bottom quarter only the plane (white-sky's camera).
FilmStats sky(const FilmSums& f) { return blockStats(f, 0, 0, f.width, f.height / 4, -1); }
FilmStats plane(const FilmSums& f) { return blockStats(f, 0, 3 * f.height / 4, f.width, f.height, -1); }

class EnvironmentLight : public GpuTest {};

TEST_F(EnvironmentLight, PlaneUnderUniformSkyIsAlbedoTimesRadiance) {
    const double threshold = sidakZThreshold(4);
    for (Backend backend : {Backend::Gpu, Backend::Cpu}) {
        for (bool nee : {true, false}) {
            RenderResult r = renderForTest(ctx(), repoScene("white-sky"), 32, 32, 64, 8, nee, 3, backend);
            FilmStats p = plane(r.film);
            EXPECT_NEAR(p.mean, 0.5, threshold * p.standardError)
                << backendName(backend) << " NEE " << nee << ", standard error " << p.standardError;
            EXPECT_LT(p.standardError, 0.01) << "too few samples for the test to mean anything";
            EXPECT_NEAR(sky(r.film).mean, 1.0, 1e-6) << backendName(backend) << ": camera rays that miss see the sky";
        }
    }
}

TEST_F(EnvironmentLight, HiddenBackgroundStillLights) {
    TempDir dir;
    std::string scene = planeUnder(dir, "hidden", {{"environment", {{"radiance", {1, 1, 1}}, {"background", false}}}});
    for (Backend backend : {Backend::Gpu, Backend::Cpu}) {
        RenderResult r = renderForTest(ctx(), scene, 32, 32, 64, 8, true, 4, backend);
        EXPECT_EQ(sky(r.film).mean, 0.0) << backendName(backend);
        FilmStats p = plane(r.film);
        EXPECT_NEAR(p.mean, 0.5, sidakZThreshold(2) * p.standardError) << backendName(backend);
    }
}

TEST_F(EnvironmentLight, PlaneUnderSunIsAlbedoOverPiTimesIrradianceTimesCosine) {
    // A 20-degree sun 50 degrees above the horizon, wide enough for BSDF sampling alone to find it.
    TempDir dir;
    const float elevation = glm::radians(50.0f);
    glm::vec3 travels(0.0f, -std::sin(elevation), -std::cos(elevation));
    std::string scene = planeUnder(dir, "sun", {{"sun", {{"direction", {travels.x, travels.y, travels.z}},
                                                         {"irradiance", {3, 3, 3}},
                                                         {"angular_diameter_degrees", 20}}}});
    const double expected = 0.5 / HOLLOW_PI * 3.0 * std::sin(elevation);
    const double threshold = sidakZThreshold(4);
    for (Backend backend : {Backend::Gpu, Backend::Cpu}) {
        for (bool nee : {true, false}) {
            RenderResult r = renderForTest(ctx(), scene, 32, 32, nee ? 64 : 1024, 8, nee, 5, backend);
            FilmStats p = plane(r.film);
            EXPECT_NEAR(p.mean, expected, threshold * p.standardError)
                << backendName(backend) << " NEE " << nee << ", standard error " << p.standardError;
            EXPECT_LT(p.standardError, 0.02 * expected) << "too few samples for the test to mean anything";
        }
    }
}

// A 32 x 16 map: a dim blue-white gradient and one bright patch, written as EXR.
std::string writeTestMap(const TempDir& dir) {
    Image map;
    map.width = 32;
    map.height = 16;
    for (std::uint32_t y = 0; y < map.height; ++y) {
        for (std::uint32_t x = 0; x < map.width; ++x) {
            float t = float(y) / float(map.height);
            glm::vec3 l(0.3f + 0.5f * t, 0.4f + 0.4f * t, 0.9f);
            if (x >= 20 && x < 23 && y >= 4 && y < 6) l = glm::vec3(30.0f, 25.0f, 20.0f);
            map.pixels.push_back(l);
        }
    }
    std::string path = dir.write("sky.exr", "");
    writeImage(path, map);
    return path;
}

TEST_F(EnvironmentLight, MapGivesTheSameImageWithAndWithoutLightSamplingOnBothBackends) {
    TempDir dir;
    std::string scene = planeUnder(dir, "map", {{"environment", {{"exr", writeTestMap(dir)}, {"strength", 0.5},
                                                                 {"rotation_degrees", 70}}}});
    RenderResult withNee = renderForTest(ctx(), scene, 32, 32, 256, 8, true, 6, Backend::Cpu);
    RenderResult bsdfOnly = renderForTest(ctx(), scene, 32, 32, 1024, 8, false, 7, Backend::Cpu);
    RenderResult gpu = renderForTest(ctx(), scene, 32, 32, 256, 8, true, 8, Backend::Gpu);
    BlockComparison nee = compareBlocks(withNee.film, bsdfOnly.film, 4);
    EXPECT_LT(nee.largestZ, nee.threshold()) << "light sampling against BSDF sampling alone";
    BlockComparison backends = compareBlocks(withNee.film, gpu.film, 4);
    EXPECT_LT(backends.largestZ, backends.threshold()) << "CPU against GPU";
    EXPECT_GT(plane(withNee.film).mean, 0.05) << "the map lights the plane";
}

}  // namespace
}  // namespace hollow::test
