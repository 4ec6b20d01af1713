#include "scene/gltf_prevalidate.h"

#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include "scene/error.h"
#include "scene/file_bytes.h"

namespace hollow {
namespace {

struct GltfText {
    std::string json;
    std::uint64_t binBytes = 0;  // the GLB's BIN chunk; 0 when there is none
    bool binary = false;
};

// The JSON of a .gltf, or the JSON and BIN chunk size of a .glb; nullopt-like empty JSON when the
// container itself is malformed (tinygltf reports that).
GltfText readText(const std::string& path) {
    std::string bytes = readFileBytes(path).value_or(std::string());
    GltfText t;
    if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) {
        t.json = std::move(bytes);
        return t;
    }
    t.binary = true;
    std::uint32_t chunkLength = 0, chunkType = 0;
    if (bytes.size() < 20) return t;
    std::memcpy(&chunkLength, bytes.data() + 12, 4);
    std::memcpy(&chunkType, bytes.data() + 16, 4);
    if (chunkType != 0x4E4F534Au || chunkLength > bytes.size() - 20) return t;  // "JSON"
    t.json = bytes.substr(20, chunkLength);
    std::size_t bin = 20 + std::size_t(chunkLength);
    bin += (4 - bin % 4) % 4;
    if (bin + 8 <= bytes.size()) {
        std::uint32_t binLength = 0;
        std::memcpy(&binLength, bytes.data() + bin, 4);
        t.binBytes = std::min<std::uint64_t>(binLength, bytes.size() - bin - 8);
    }
    return t;
}

std::uint64_t unsignedOr(const nlohmann::json& j, const char* key, std::uint64_t fallback) {
    auto it = j.find(key);
    return it != j.end() && it->is_number_unsigned() ? it->get<std::uint64_t>() : fallback;
}

}  // namespace

void checkBufferViewsBeforeParsing(const std::string& path) {
    GltfText t = readText(path);
    nlohmann::json doc = nlohmann::json::parse(t.json, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return;
    const nlohmann::json& buffers = doc.value("buffers", nlohmann::json::array());
    const nlohmann::json& views = doc.value("bufferViews", nlohmann::json::array());
    if (!buffers.is_array() || !views.is_array()) return;
    for (std::size_t i = 0; i < views.size(); ++i) {
        const nlohmann::json& v = views[i];
        if (!v.is_object()) continue;
        const std::string element = "bufferViews[" + std::to_string(i) + "]";
        std::uint64_t b = unsignedOr(v, "buffer", ~0ull);
        if (b >= buffers.size() || !buffers[b].is_object()) {
            throw InputError(path, element, "buffer index out of range");
        }
        std::uint64_t size = unsignedOr(buffers[b], "byteLength", 0);
        if (t.binary && b == 0 && !buffers[b].contains("uri")) {
            size = std::min(size, t.binBytes);  // the GLB's own chunk may be shorter than declared
        }
        std::uint64_t offset = unsignedOr(v, "byteOffset", 0), length = unsignedOr(v, "byteLength", 0);
        if (offset > size || length > size - offset) {
            throw InputError(path, element, "bytes " + std::to_string(offset) + " + " + std::to_string(length) +
                                                " run past the end of buffer " + std::to_string(b) + " (" +
                                                std::to_string(size) + " bytes)");
        }
    }
    const nlohmann::json& images = doc.value("images", nlohmann::json::array());
    for (std::size_t i = 0; images.is_array() && i < images.size(); ++i) {
        if (images[i].is_object() && images[i].contains("bufferView") &&
            unsignedOr(images[i], "bufferView", ~0ull) >= views.size()) {
            throw InputError(path, "images[" + std::to_string(i) + "]", "bufferView out of range");
        }
    }
}

}  // namespace hollow
