// What both integrators need to know about a render, and its translation into the shared FrameUniforms.
#pragma once
#include <cstdint>

#include "layout.h"
#include "scene.h"

namespace hollow {

struct IntegratorSettings {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    std::uint32_t maxDepth = 8;
    std::uint32_t seed = 0;
    bool nee = true;
    std::uint32_t rouletteDepth = 3;           // Russian roulette from this bounce on
    std::uint32_t maxPathsPerPass = 1u << 20;  // GPU: bounds the queue buffers
    Camera camera;
};

gpu::FrameUniforms makeFrameUniforms(const IntegratorSettings& settings, std::uint32_t lightCount);

}  // namespace hollow
