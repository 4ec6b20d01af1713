#include "film/film_io.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <algorithm>
#include <ImfHeader.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfOutputFile.h>
#include <stb_image_write.h>

namespace hollow {
namespace {

void writeExr(const std::string& path, const Image& image) {
    Imf::Header header(int(image.width), int(image.height));
    header.channels().insert("R", Imf::Channel(Imf::FLOAT));
    header.channels().insert("G", Imf::Channel(Imf::FLOAT));
    header.channels().insert("B", Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(path.c_str(), header);
    Imf::FrameBuffer fb;
    char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels.data()));
    const std::size_t xStride = sizeof(glm::vec3);
    const std::size_t yStride = xStride * image.width;
    fb.insert("R", Imf::Slice(Imf::FLOAT, base, xStride, yStride));
    fb.insert("G", Imf::Slice(Imf::FLOAT, base + sizeof(float), xStride, yStride));
    fb.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), xStride, yStride));
    file.setFrameBuffer(fb);
    file.writePixels(int(image.height));
}

void writePng(const std::string& path, const Image& image) {
    std::vector<std::uint8_t> bytes(image.pixels.size() * 3);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            bytes[3 * i + std::size_t(c)] = toSrgb8(image.pixels[i][c]);
        }
    }
    if (!stbi_write_png(path.c_str(), int(image.width), int(image.height), 3, bytes.data(), int(image.width * 3))) {
        throw std::runtime_error(path + ": cannot write PNG");
    }
}

}  // namespace

std::uint8_t toSrgb8(float linear) {
    float v = std::isfinite(linear) ? std::clamp(linear, 0.0f, 1.0f) : 0.0f;
    float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return std::uint8_t(std::lround(s * 255.0f));
}

std::string besideImage(const std::string& output, const std::string& what) {
    std::filesystem::path p(output);
    return (p.parent_path() / (p.stem().string() + "." + what + p.extension().string())).string();
}

void checkImagePath(const std::string& path) {
    std::filesystem::path target(path);
    if (target.extension() != ".exr" && target.extension() != ".png") {
        throw std::runtime_error(path + ": output must end in .exr or .png");
    }
    if (target.has_parent_path() && !std::filesystem::is_directory(target.parent_path())) {
        throw std::runtime_error(path + ": folder " + target.parent_path().string() + " does not exist");
    }
}

void writeImage(const std::string& path, const Image& image) {
    checkImagePath(path);
    std::filesystem::path target(path);
    std::string ext = target.extension().string();
    // Same folder, so the rename is atomic.
    std::string temp = path + ".partial" + ext;
    try {
        if (ext == ".exr") {
            writeExr(temp, image);
        } else {
            writePng(temp, image);
        }
        std::filesystem::rename(temp, target);
    } catch (const std::exception& e) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        throw std::runtime_error(path + ": cannot write image: " + e.what());
    }
}

}  // namespace hollow
