// Linear RGB images and reading them from EXR files: environment maps (scene/) and the benchmark's
// references (host/app/bench) read through the same checks.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace hollow {

struct Image {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<glm::vec3> pixels;  // linear radiance, row-major from the top
};

// The R, G and B channels (half or float) of an EXR file; throws std::runtime_error naming the file and
// what is wrong (no such file, not an EXR, a channel missing or of integer type).
Image readExr(const std::string& path);

}  // namespace hollow
