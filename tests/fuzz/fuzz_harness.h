// What the fuzz targets do with one input, shared with the regression test that replays every input the
// fuzzers ever crashed on (tests/fuzz/regressions/).
#pragma once
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "scene/content_hash.h"
#include "scene/scene_descriptor.h"
#include "scene/scene_tables.h"
#include "skeleton/skeleton_cache.h"

namespace hollow::fuzz {

// The first byte picks binary glTF, glTF JSON or a scene descriptor; the rest is the file. Loading and
// building the scene tables must succeed or throw.
inline void sceneLoaderInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return;
    static const char* extensions[3] = {".glb", ".gltf", ".json"};
    const std::string path = "/tmp/hollow_fuzz_" + std::to_string(::getpid()) + extensions[data[0] % 3];
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
    try {
        Scene scene = loadSceneFile(path);
        std::vector<std::string> warnings;
        buildSceneTables(scene, warnings);
    } catch (const std::exception&) {
        // Refusing the input is a correct outcome.
    }
    std::remove(path.c_str());
}

// The input is a cache payload, wrapped in a valid header and checksum so that mutations reach the field
// reader. It must be refused or read into a consistent result. Returns false on an inconsistent result.
inline bool skeletonCacheInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = "/tmp/hollow_fuzz_cache_" + std::to_string(::getpid()) + ".skel";
    const std::uint64_t key = 42;
    Hash checksum;
    checksum.bytes(data, size);
    {
        std::ofstream out(path, std::ios::binary);
        out.write("HOLLOWSK", 8);
        std::uint64_t header[4] = {kSkeletonCacheVersion, key, size, checksum.result()};
        out.write(reinterpret_cast<const char*>(header), sizeof header);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    std::string why;
    std::optional<SkeletonPrecompute> r = readSkeletonCache(path, key, why);
    std::remove(path.c_str());
    return !r || (r->importance.points.size() == r->graph.nodes.size() &&
                  r->nearestNode.node.size() == r->grid.cellCount());
}

}  // namespace hollow::fuzz
