#include "scene/exr_image.h"

#include <filesystem>
#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

namespace hollow {
namespace {

// Integer channels would be converted silently; a missing one would read as zero.
void checkColourChannels(const Imf::Header& header) {
    for (const char* name : {"R", "G", "B"}) {
        const Imf::Channel* c = header.channels().findChannel(name);
        if (!c) {
            throw std::runtime_error(std::string("expected R, G and B channels; channel ") + name + " is missing");
        }
        if (c->type != Imf::HALF && c->type != Imf::FLOAT) {
            throw std::runtime_error(std::string("channel ") + name + " holds integers; expected half or float");
        }
    }
}

}  // namespace

Image readExr(const std::string& path) {
    if (!std::filesystem::exists(path)) {
        throw std::runtime_error(path + ": does not exist");
    }
    try {
        Imf::InputFile file(path.c_str());
        checkColourChannels(file.header());
        Imath::Box2i dw = file.header().dataWindow();
        Image image;
        image.width = std::uint32_t(dw.max.x - dw.min.x + 1);
        image.height = std::uint32_t(dw.max.y - dw.min.y + 1);
        image.pixels.resize(std::size_t(image.width) * image.height);
        char* base = reinterpret_cast<char*>(image.pixels.data()) -
                     (std::ptrdiff_t(dw.min.x) + std::ptrdiff_t(dw.min.y) * image.width) * sizeof(glm::vec3);
        const std::size_t xStride = sizeof(glm::vec3);
        const std::size_t yStride = xStride * image.width;
        Imf::FrameBuffer fb;
        fb.insert("R", Imf::Slice(Imf::FLOAT, base, xStride, yStride));
        fb.insert("G", Imf::Slice(Imf::FLOAT, base + sizeof(float), xStride, yStride));
        fb.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), xStride, yStride));
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        return image;
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": cannot read EXR: " + e.what());
    }
}

}  // namespace hollow
