// The malformed-input corpus: every glTF of Debian's assimp-testmodels (broken ones included), the shared
// scenes when present, and variants generated here from valid files (truncated, bytes flipped, accessor
// counts near 2^31, offsets and indices out of range, NaN attributes, cyclic nodes, missing images,
// unknown required extensions, descriptors with wrong types). Each must either render (one CPU sample;
// a point light is added to scenes that have none) or be refused with an error naming the file. A crash
// or hang fails the run; the file count of each outcome is printed.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/error.h"
#include "app/render_job.h"
#include "scene/scene_descriptor.h"

namespace hollow {
namespace fs = std::filesystem;
namespace {

const fs::path kAssimp = "/usr/share/assimp/models/glTF2";

struct Outcomes {
    int rendered = 0;
    int refused = 0;
    std::vector<std::string> failures;
};

void renderOne(const std::string& path) {
    Scene scene = loadSceneFile(path);
    bool lit = !scene.punctualLights.empty();
    for (const Material& m : scene.materials) lit |= glm::length(m.emission) > 0.0f;
    if (!lit && scene.triangleCount() > 0) {
        Bounds b = sceneBounds(scene);
        PunctualLight light;
        light.position = b.max + b.extent();
        light.intensity = glm::vec3(100.0f);
        scene.punctualLights.push_back(light);
    }
    std::vector<std::string> warnings;
    SceneTables tables = buildSceneTables(scene, warnings);
    RenderJob job;
    job.settings.width = job.settings.height = 8;
    job.settings.maxDepth = 3;
    job.settings.camera = scene.camera.value_or(defaultCamera(scene));
    job.backend = Backend::Cpu;
    job.spp = 1;
    job.quiet = true;
    renderScene(nullptr, tables, job);
}

void tryFile(const std::string& path, Outcomes& out) {
    const std::string name = fs::path(path).filename().string();
    try {
        renderOne(path);
        out.rendered++;
        return;
    } catch (const std::bad_alloc&) {
        out.failures.push_back(path + ": runaway allocation (std::bad_alloc)");
        return;
    } catch (const std::exception& e) {
        // Refused: fine when the message says which file (the element and reason follow it).
        if (std::string(e.what()).find(name) == std::string::npos) {
            out.failures.push_back(path + ": error does not name the file: " + e.what());
        } else {
            out.refused++;
            std::printf("refused: %s\n", e.what());
        }
    }
}

std::string readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeBytes(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// Variants of a binary glTF: truncated at several fractions, and bytes flipped at random.
void glbVariants(const fs::path& source, const fs::path& dir, std::vector<std::string>& files) {
    const std::string bytes = readBytes(source);
    for (double f : {0.02, 0.1, 0.3, 0.5, 0.7, 0.95}) {
        fs::path p = dir / ("truncated_" + std::to_string(int(f * 100)) + ".glb");
        writeBytes(p, bytes.substr(0, std::size_t(double(bytes.size()) * f)));
        files.push_back(p.string());
    }
    std::mt19937 rng(12345);
    for (int k = 0; k < 24; ++k) {
        std::string flipped = bytes;
        for (int i = 0; i < 8; ++i) flipped[rng() % flipped.size()] = char(rng() & 0xff);
        fs::path p = dir / ("flipped_" + std::to_string(k) + ".glb");
        writeBytes(p, flipped);
        files.push_back(p.string());
    }
}

// Variants of a glTF with a separate .bin: one JSON edit each, plus a truncated .bin and NaN positions.
void gltfVariants(const fs::path& source, const fs::path& dir, std::vector<std::string>& files) {
    const nlohmann::json base = nlohmann::json::parse(readBytes(source));
    const std::string bin = readBytes(source.parent_path() / base["buffers"][0]["uri"].get<std::string>());
    auto variant = [&](const std::string& name, auto edit, const std::string& binBytes) {
        nlohmann::json j = base;
        edit(j);
        j["buffers"][0]["uri"] = name + ".bin";
        writeBytes(dir / (name + ".bin"), binBytes);
        writeBytes(dir / (name + ".gltf"), j.dump());
        files.push_back((dir / (name + ".gltf")).string());
    };
    auto none = [](nlohmann::json&) {};
    variant("count_2p31", [](nlohmann::json& j) { j["accessors"][0]["count"] = 2147483647u; }, bin);
    variant("count_2p32m1", [](nlohmann::json& j) { j["accessors"][0]["count"] = 4294967295u; }, bin);
    variant("offset_huge", [](nlohmann::json& j) { j["bufferViews"][0]["byteOffset"] = 2147483648u; }, bin);
    variant("view_out_of_range", [](nlohmann::json& j) { j["accessors"][0]["bufferView"] = 999; }, bin);
    variant("indices_accessor_missing",
            [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["indices"] = 999; }, bin);
    variant("bad_component_type", [](nlohmann::json& j) { j["accessors"][0]["componentType"] = 5000; }, bin);
    variant("node_cycle", [](nlohmann::json& j) { j["nodes"][0]["children"] = {0}; }, bin);
    variant("node_out_of_range", [](nlohmann::json& j) { j["scenes"][0]["nodes"] = {42}; }, bin);
    variant("material_out_of_range", [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["material"] = 77; }, bin);
    variant("unknown_required_extension",
            [](nlohmann::json& j) { j["extensionsRequired"] = {"KHR_does_not_exist"}; j["extensionsUsed"] = {"KHR_does_not_exist"}; },
            bin);
    variant("missing_image", [](nlohmann::json& j) {
        j["images"] = {{{"uri", "no_such_image.png"}}};
        j["textures"] = {{{"source", 0}}};
        j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    }, bin);
    variant("bin_truncated", none, bin.substr(0, bin.size() / 2));
    variant("bin_empty", none, std::string());
    std::string nan = bin;
    const float qnan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i + 4 <= nan.size() && i < 64; i += 4) std::memcpy(&nan[i], &qnan, 4);
    variant("nan_attributes", none, nan);
    std::string json = readBytes(source);
    for (double f : {0.1, 0.5, 0.9}) {
        fs::path p = dir / ("json_truncated_" + std::to_string(int(f * 100)) + ".gltf");
        writeBytes(p, json.substr(0, std::size_t(double(json.size()) * f)));
        files.push_back(p.string());
    }
}

// Descriptors with wrong types, unknown keys and missing files.
void descriptorVariants(const fs::path& gltf, const fs::path& dir, std::vector<std::string>& files) {
    const std::string g = gltf.string();
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"gltf_number", R"({"gltf": 5})"},
        {"gltf_missing", R"({"gltf": "nope.gltf"})"},
        {"spp_string", R"({"gltf": ")" + g + R"(", "render": {"spp": "many"}})"},
        {"spp_negative", R"({"gltf": ")" + g + R"(", "render": {"spp": -1}})"},
        {"unknown_key", R"({"gltf": ")" + g + R"(", "colour": 1})"},
        {"camera_wrong", R"({"gltf": ")" + g + R"(", "camera": {"position": "here"}})"},
        {"light_wrong", R"({"gltf": ")" + g + R"(", "lights": [{"type": "laser"}]})"},
        {"not_json", "{{{"},
        {"array_root", "[1, 2]"},
    };
    for (const auto& [name, text] : cases) {
        writeBytes(dir / (name + ".json"), text);
        files.push_back((dir / (name + ".json")).string());
    }
}

TEST(MalformedInput, EveryFileRendersOrIsRefusedNamingIt) {
    if (!fs::exists(kAssimp)) {
        GTEST_SKIP() << kAssimp << " is absent (Debian package assimp-testmodels)";
    }
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(kAssimp)) {
        if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") files.push_back(e.path().string());
    }
    fs::path shared = fs::path(HOLLOW_SOURCE_DIR) / ".." / "shared" / "scenes";
    if (fs::exists(shared)) {
        for (const auto& e : fs::recursive_directory_iterator(shared)) {
            if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") files.push_back(e.path().string());
        }
    } else {
        std::printf("note: %s absent; its scenes are not in the corpus\n", shared.string().c_str());
    }
    const std::size_t given = files.size();
    fs::path dir = fs::temp_directory_path() / ("hollow_corpus_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    glbVariants(kAssimp / "BoxTextured-glTF-Binary" / "BoxTextured.glb", dir, files);
    gltfVariants(fs::path(HOLLOW_SOURCE_DIR) / "scenes" / "corridor-1" / "corridor-1.gltf", dir, files);
    descriptorVariants(fs::path(HOLLOW_SOURCE_DIR) / "scenes" / "corridor-1" / "corridor-1.gltf", dir, files);
    Outcomes out;
    for (const std::string& f : files) tryFile(f, out);
    std::printf("corpus: %zu files (%zu given, %zu generated): %d render, %d refused naming the file\n",
                files.size(), given, files.size() - given, out.rendered, out.refused);
    for (const std::string& f : out.failures) ADD_FAILURE() << f;
    EXPECT_GT(out.rendered, 10);
    EXPECT_GT(out.refused, 20);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace hollow
