// Writes Preetham's clear sky (precompute/scene/preetham_sky.h) as the equirectangular EXR that a
// descriptor's "environment" reads, so a baked sky can be edited or reused:
//   bake_sky TURBIDITY DX DY DZ OUT.exr [WIDTH HEIGHT]
// (DX, DY, DZ): the way the sun's light travels, as in a descriptor's "sun"; DY < 0.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "film/film_io.h"
#include "scene/preetham_sky.h"

namespace {

float number(const char* text, const char* what) {
    try {
        std::size_t used = 0;
        float v = std::stof(text, &used);
        if (used == std::string(text).size()) return v;
    } catch (const std::exception&) {
    }
    throw std::runtime_error(std::string(what) + ": expected a number, got '" + text + "'");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 6 && argc != 8) {
        std::fprintf(stderr, "usage: bake_sky TURBIDITY DX DY DZ OUT.exr [WIDTH HEIGHT]\n"
                             "  (DX, DY, DZ): the way the sun's light travels (DY < 0); turbidity 2 to 10\n");
        return 1;
    }
    try {
        hollow::PreethamSky sky;
        sky.turbidity = number(argv[1], "TURBIDITY");
        glm::vec3 travels(number(argv[2], "DX"), number(argv[3], "DY"), number(argv[4], "DZ"));
        if (!(glm::length(travels) > 0.0f) || !(travels.y < 0.0f)) {
            throw std::runtime_error("the sun must be above the horizon: its light travels down (DY < 0)");
        }
        if (sky.turbidity < hollow::kPreethamMinTurbidity || sky.turbidity > hollow::kPreethamMaxTurbidity) {
            throw std::runtime_error("TURBIDITY: expected 2 to 10, the model's fitted range");
        }
        sky.toSun = -glm::normalize(travels);
        if (argc == 8) {
            sky.width = std::uint32_t(number(argv[6], "WIDTH"));
            sky.height = std::uint32_t(number(argv[7], "HEIGHT"));
            if (sky.width < 4 || sky.height < 2) throw std::runtime_error("WIDTH HEIGHT: at least 4 x 2");
        }
        hollow::EnvironmentMap map = hollow::bakePreethamSky(sky);
        hollow::writeImage(argv[5], hollow::Image{map.width, map.height, map.radiance});
        std::printf("wrote %s: %ux%u, turbidity %.1f\n", argv[5], map.width, map.height, double(sky.turbidity));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
