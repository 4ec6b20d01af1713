// libFuzzer target: the scene loader (binary glTF, glTF JSON, scene descriptor) and the scene tables
// built from what it accepts. Any input must load or throw an exception; crashes, sanitizer reports,
// hangs and out-of-memory are what the fuzzer looks for. The first byte picks the format.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "scene_descriptor.h"
#include "scene_tables.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    static const char* extensions[3] = {".glb", ".gltf", ".json"};
    const std::string path = "/tmp/hollow_fuzz_" + std::to_string(::getpid()) + extensions[data[0] % 3];
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
    try {
        hollow::Scene scene = hollow::loadSceneFile(path);
        std::vector<std::string> warnings;
        hollow::buildSceneTables(scene, warnings);
    } catch (const std::exception&) {
        // Refusing the input is a correct outcome.
    }
    std::remove(path.c_str());
    return 0;
}
