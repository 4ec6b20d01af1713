#include "support/gltf_fixtures.h"

#include <cstring>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "scene/error.h"
#include "scene/scene_descriptor.h"
#include "scene/scene_tables.h"

namespace hollow::test {
namespace {

namespace fs = std::filesystem;
int tempDirCounter = 0;

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= std::uint32_t(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= bytes[i + 2];
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[v & 63] : '=';
    }
    return out;
}

}  // namespace

using nlohmann::json;

TempDir::TempDir()
    : path_(fs::temp_directory_path() /
            ("hollow_test_" + std::to_string(::getpid()) + "_" + std::to_string(tempDirCounter++))) {
    fs::create_directories(path_);
}

TempDir::~TempDir() { fs::remove_all(path_); }

std::string TempDir::write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
    return (path_ / name).string();
}

json triangleGltf(const std::vector<float>& positions, const std::vector<std::uint16_t>& indices, int mode) {
    std::vector<unsigned char> bytes(positions.size() * 4 + indices.size() * 2);
    std::memcpy(bytes.data(), positions.data(), positions.size() * 4);
    std::memcpy(bytes.data() + positions.size() * 4, indices.data(), indices.size() * 2);
    json prim = {{"attributes", {{"POSITION", 0}}}, {"material", 0}, {"mode", mode}};
    json accessors = {{{"bufferView", 0}, {"componentType", 5126}, {"count", positions.size() / 3}, {"type", "VEC3"}}};
    json views = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positions.size() * 4}}};
    if (!indices.empty()) {
        prim["indices"] = 1;
        accessors.push_back({{"bufferView", 1}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}});
        views.push_back({{"buffer", 0}, {"byteOffset", positions.size() * 4}, {"byteLength", indices.size() * 2}});
    }
    return {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", {prim}}}}},
            {"materials", {{{"emissiveFactor", {1.0, 1.0, 1.0}}}}},
            {"accessors", accessors},
            {"bufferViews", views},
            {"buffers", {{{"byteLength", bytes.size()},
                          {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}}};
}

// Runs the loader and the table builder; returns the error message, or "" when both succeed.
std::string loadError(const std::string& path) {
    try {
        Scene s = loadSceneFile(path);
        std::vector<std::string> warnings;
        buildSceneTables(s, warnings);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void expectError(const std::string& path, const std::string& element, const std::string& reason) {
    std::string message = loadError(path);
    EXPECT_NE(message.find(path), std::string::npos) << "message does not name the file: " << message;
    EXPECT_NE(message.find(element), std::string::npos) << "message does not name " << element << ": " << message;
    EXPECT_NE(message.find(reason), std::string::npos) << "message does not say '" << reason << "': " << message;
}

std::string sharedScenes() { return std::string(HOLLOW_SOURCE_DIR) + "/../shared/scenes"; }

}  // namespace hollow::test
