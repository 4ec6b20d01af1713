// Image output: linear float EXR and 8-bit sRGB PNG, written to a temporary file and renamed so a crash
// never leaves a truncated image.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/exr_image.h"

namespace hollow {

// Throws std::runtime_error naming the file unless it ends in .exr or .png in an existing folder.
void checkImagePath(const std::string& path);

// An image beside `output`, in its format: render.png + "c" -> render.c.png (AOVs, the guide picture).
std::string besideImage(const std::string& output, const std::string& what);

// The format follows the extension (.exr or .png); throws std::runtime_error naming the file.
void writeImage(const std::string& path, const Image& image);

// sRGB-encoded 8-bit value of a linear value (clamped to [0, 1] after exposure; documented in --help).
std::uint8_t toSrgb8(float linear);

}  // namespace hollow
