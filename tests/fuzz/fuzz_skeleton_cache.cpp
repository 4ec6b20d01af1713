// libFuzzer target: the skeleton cache reader. The input is a cache payload; the harness wraps it in a
// valid header (magic, version, key, size, checksum) so that mutations reach the field-by-field reader
// instead of stopping at the checksum. Any payload must be refused with a reason or read into a
// consistent result: never a crash, a sanitizer report or a huge allocation.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "content_hash.h"
#include "skeleton_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = "/tmp/hollow_fuzz_cache_" + std::to_string(::getpid()) + ".skel";
    const std::uint64_t key = 42;
    hollow::Hash checksum;
    checksum.bytes(data, size);
    {
        std::ofstream out(path, std::ios::binary);
        out.write("HOLLOWSK", 8);
        std::uint64_t header[4] = {hollow::kSkeletonCacheVersion, key, size, checksum.result()};
        out.write(reinterpret_cast<const char*>(header), sizeof header);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    std::string why;
    std::optional<hollow::SkeletonPrecompute> r = hollow::readSkeletonCache(path, key, why);
    if (r && (r->importance.points.size() != r->graph.nodes.size() ||
              r->nearestNode.node.size() != r->grid.cellCount())) {
        __builtin_trap();  // the reader accepted an inconsistent cache
    }
    std::remove(path.c_str());
    return 0;
}
