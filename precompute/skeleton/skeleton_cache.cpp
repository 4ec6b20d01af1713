#include "skeleton/skeleton_cache.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "scene/byte_archive.h"
#include "scene/content_hash.h"
#include "scene/file_bytes.h"
#include "shared/layout.h"

namespace hollow {
namespace {

constexpr char kMagic[8] = {'H', 'O', 'L', 'L', 'O', 'W', 'S', 'K'};

// Counts (std::size_t) are stored as their 8 bytes.
static_assert(sizeof(std::size_t) == sizeof(std::uint64_t), "the cache format stores std::size_t as 64 bits");

// The stage reports, one by one (a name string each).
template <typename Archive, typename Stages>
void transferStages(Archive& a, Stages& stages) {
    const std::size_t n = a.count(stages.size(), 64);
    if constexpr (Archive::reading) stages.resize(n);
    for (auto& st : stages) {
        a.field(st.name);
        a.field(st.seconds);
        a.field(st.bytes);
    }
}

// The cache format: every stored field, in order.
template <typename Archive, typename Result>
void transfer(Archive& a, Result& r) {
    a.field(r.grid.size);
    a.field(r.grid.origin);
    a.field(r.grid.cellSize);
    a.field(r.grid.note);
    a.field(r.light.position);
    a.field(r.light.description);
    a.field(r.light.lightCount);
    a.field(r.light.outside);
    a.field(r.dilation);
    a.field(r.cameraCutOff);
    a.field(r.voidCells);
    a.field(r.droppedComponents);
    a.field(r.skeletonVoxels);
    a.field(r.punctures);
    a.field(r.coarseDroppedComponents);
    a.field(r.thinningRounds);
    a.field(r.skeletonScale);
    a.field(r.graph.nodes);
    a.field(r.graph.edges);
    a.field(r.graph.components);
    a.field(r.nearestNode.node);
    a.field(r.nearestNode.nodeCount);
    a.field(r.importance.points);
    a.field(r.importance.lightNode);
    a.field(r.importance.pathCost);
    a.field(r.importance.seesLight);
    a.field(r.importance.visibilityTests);
    a.field(r.portals.portals);
    a.field(r.portals.openingOfNode);
    a.field(r.portals.portalOfNode);
    a.field(r.windows);
    a.field(r.windowCoverage);
    transferStages(a, r.stages);
}

std::string serialize(const SkeletonPrecompute& r) {
    return archived(r, [](ArchiveWriter& w, const SkeletonPrecompute& v) { transfer(w, v); });
}

SkeletonPrecompute deserialize(std::string_view data) {
    ArchiveReader rd(data);
    SkeletonPrecompute r;
    transfer(rd, r);
    r.nearestNode.shape = r.grid;
    if (r.nearestNode.node.size() != r.grid.cellCount() || r.importance.points.size() != r.graph.nodes.size() ||
        r.importance.seesLight.size() != r.graph.nodes.size() || r.portals.portalOfNode.size() != r.graph.nodes.size() ||
        r.portals.openingOfNode.size() != r.graph.nodes.size() || r.windows.size() > HOLLOW_MAX_WINDOWS) {
        throw std::runtime_error("inconsistent sizes");
    }
    for (const SkeletonEdge& e : r.graph.edges) {
        if (e.a >= r.graph.nodes.size() || e.b >= r.graph.nodes.size()) throw std::runtime_error("edge out of range");
    }
    for (std::uint32_t n : r.nearestNode.node) {
        if (n >= r.graph.nodes.size()) throw std::runtime_error("node id out of range");
    }
    for (std::uint32_t p : r.portals.portalOfNode) {
        if (p != kNoPortal && p >= r.portals.portals.size()) throw std::runtime_error("portal id out of range");
    }
    for (std::uint32_t o : r.portals.openingOfNode) {
        if (o >= r.graph.nodes.size()) throw std::runtime_error("opening node out of range");
    }
    r.nearestNodeBricks = packNearestNodeGrid(r.nearestNode);
    return r;
}

}  // namespace

std::uint64_t skeletonCacheKey(const Scene& scene, const SkeletonOptions& o) {
    Hash h;
    h.value(kSkeletonCacheVersion);
    h.bytes(scene.positions.data(), scene.positions.size() * sizeof(glm::vec3));
    for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
        h.value(scene.materials[scene.triangleMaterials[t]].emission);
    }
    for (const PunctualLight& l : scene.punctualLights) {
        h.value(l.type);
        h.value(l.position);
        h.value(l.intensity);
    }
    // The lights at infinity decide whether the light is the outside, and where.
    if (scene.environment) {
        h.bytes(scene.environment->radiance.data(), scene.environment->radiance.size() * sizeof(glm::vec3));
        h.value(scene.environment->width);
        h.value(scene.environment->rotation);
    }
    if (scene.sun) {
        h.value(scene.sun->direction);
        h.value(scene.sun->irradiance);
    }
    // Where the asked dilation cuts the camera off the light's void, a smaller one is taken.
    if (scene.camera) h.value(scene.camera->position);
    h.value(o.voxelize.gridMax);
    h.value(o.voxelize.voxelSize);
    h.value(o.voxelize.dilation);
    h.value(o.voxelize.cellBudget);
    h.value(o.voxelize.padding);
    h.value(o.thinning);
    h.value(o.nodeSpacing);
    h.value(o.skeletonScale);
    return h.result();
}

std::string defaultCacheDirectory() {
    if (const char* d = std::getenv("HOLLOW_CACHE_DIR")) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME")) return std::string(x) + "/hollow";
    if (const char* home = std::getenv("HOME")) return std::string(home) + "/.cache/hollow";
    return std::filesystem::temp_directory_path().string() + "/hollow-cache";
}

void writeSkeletonCache(const std::string& path, std::uint64_t key, const SkeletonPrecompute& result) {
    std::string payload = serialize(result);
    Hash checksum;
    checksum.bytes(payload.data(), payload.size());
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    // A per-process temporary name: two processes writing the same entry each rename a complete file.
    std::string temp = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary);
        out.write(kMagic, sizeof(kMagic));
        std::uint64_t header[4] = {kSkeletonCacheVersion, key, payload.size(), checksum.result()};
        out.write(reinterpret_cast<const char*>(header), sizeof(header));
        out.write(payload.data(), std::streamsize(payload.size()));
        if (!out) {
            std::filesystem::remove(temp);
            throw std::runtime_error(path + ": cannot write the skeleton cache");
        }
    }
    std::filesystem::rename(temp, path);
}

std::optional<SkeletonPrecompute> readSkeletonCache(const std::string& path, std::uint64_t key, std::string& why) {
    std::optional<std::string> file = readFileBytes(path);
    if (!file) {
        why = "no cache file";
        return std::nullopt;
    }
    const std::string_view data = *file;
    const std::size_t headerBytes = sizeof(kMagic) + 4 * sizeof(std::uint64_t);
    if (data.size() < headerBytes || std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0) {
        why = "not a skeleton cache file (or truncated)";
        return std::nullopt;
    }
    std::uint64_t header[4];
    std::memcpy(header, data.data() + sizeof(kMagic), sizeof(header));
    if (header[0] != kSkeletonCacheVersion) {
        why = "format version " + std::to_string(header[0]) + ", expected " + std::to_string(kSkeletonCacheVersion);
        return std::nullopt;
    }
    if (header[1] != key) {
        why = "stale: made for other geometry, lights or parameters";
        return std::nullopt;
    }
    const std::string_view payload = data.substr(headerBytes);
    Hash checksum;
    checksum.bytes(payload.data(), payload.size());
    if (payload.size() != header[2] || checksum.result() != header[3]) {
        why = "corrupt: checksum or size mismatch";
        return std::nullopt;
    }
    try {
        return deserialize(payload);
    } catch (const std::exception& e) {
        why = std::string("corrupt: ") + e.what();
        return std::nullopt;
    }
}

SkeletonPrecompute cachedSkeleton(const Scene& scene, const SkeletonOptions& options, const std::string& directory,
                                  std::string& status) {
    std::uint64_t key = skeletonCacheKey(scene, options);
    char name[32];
    std::snprintf(name, sizeof(name), "%016llx.skel", static_cast<unsigned long long>(key));
    std::string path = directory + "/" + name;
    std::string why;
    if (std::optional<SkeletonPrecompute> cached = readSkeletonCache(path, key, why)) {
        status = "loaded from cache " + path;
        return std::move(*cached);
    }
    SkeletonPrecompute r = precomputeSkeleton(scene, options);
    writeSkeletonCache(path, key, r);
    status = "computed (" + why + "); cached as " + path;
    return r;
}

}  // namespace hollow
