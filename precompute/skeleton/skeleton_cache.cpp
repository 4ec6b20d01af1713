#include "skeleton/skeleton_cache.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "scene/content_hash.h"

namespace hollow {
namespace {

constexpr char kMagic[8] = {'H', 'O', 'L', 'L', 'O', 'W', 'S', 'K'};

// Counts (std::size_t) are stored as their 8 bytes.
static_assert(sizeof(std::size_t) == sizeof(std::uint64_t), "the cache format stores std::size_t as 64 bits");

// Writer and Reader expose the same field() calls, so one field list (transfer below) defines the format
// for both directions.
class Writer {
public:
    template <typename T>
    void field(const T& v) { raw(&v, sizeof(T)); }
    template <typename T>
    void field(const std::vector<T>& v) {
        field(std::uint64_t(v.size()));
        raw(v.data(), v.size() * sizeof(T));
    }
    void field(const std::string& s) {
        field(std::uint64_t(s.size()));
        raw(s.data(), s.size());
    }
    void field(const std::vector<StageReport>& stages) {
        field(std::uint64_t(stages.size()));
        for (const StageReport& st : stages) {
            field(st.name);
            field(st.seconds);
            field(st.bytes);
        }
    }
    const std::string& data() const { return out_; }

private:
    void raw(const void* p, std::size_t n) {
        if (n) out_.append(static_cast<const char*>(p), n);
    }
    std::string out_;
};

class Reader {
public:
    explicit Reader(const std::string& data) : data_(data) {}
    template <typename T>
    void field(T& v) { raw(&v, sizeof(T)); }
    template <typename T>
    void field(std::vector<T>& v) {
        v.resize(count(sizeof(T)));
        raw(v.data(), v.size() * sizeof(T));
    }
    void field(std::string& s) {
        s.resize(count(1));
        raw(s.data(), s.size());
    }
    void field(std::vector<StageReport>& stages) {
        std::uint64_t n;
        field(n);
        if (n > 64) throw std::runtime_error("too many stages");
        stages.resize(n);
        for (StageReport& st : stages) {
            field(st.name);
            field(st.seconds);
            field(st.bytes);
        }
    }

private:
    // An element count, refused when the remaining bytes cannot hold that many elements.
    std::size_t count(std::size_t elementBytes) {
        std::uint64_t n;
        field(n);
        if (n > (data_.size() - pos_) / elementBytes) throw std::runtime_error("truncated array");
        return std::size_t(n);
    }
    void raw(void* p, std::size_t n) {
        if (n == 0) return;  // an empty vector's data() may be null
        if (n > data_.size() - pos_) throw std::runtime_error("truncated");
        std::memcpy(p, data_.data() + pos_, n);
        pos_ += n;
    }
    const std::string& data_;
    std::size_t pos_ = 0;
};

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
    a.field(r.stages);
}

std::string serialize(const SkeletonPrecompute& r) {
    Writer w;
    transfer(w, r);
    return w.data();
}

SkeletonPrecompute deserialize(const std::string& data) {
    Reader rd(data);
    SkeletonPrecompute r;
    transfer(rd, r);
    r.nearestNode.shape = r.grid;
    if (r.nearestNode.node.size() != r.grid.cellCount() || r.importance.points.size() != r.graph.nodes.size() ||
        r.importance.seesLight.size() != r.graph.nodes.size()) {
        throw std::runtime_error("inconsistent sizes");
    }
    for (const SkeletonEdge& e : r.graph.edges) {
        if (e.a >= r.graph.nodes.size() || e.b >= r.graph.nodes.size()) throw std::runtime_error("edge out of range");
    }
    for (std::uint32_t n : r.nearestNode.node) {
        if (n >= r.graph.nodes.size()) throw std::runtime_error("node id out of range");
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
    h.value(o.voxelize.gridMax);
    h.value(o.voxelize.voxelSize);
    h.value(o.voxelize.dilation);
    h.value(o.voxelize.cellBudget);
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
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        why = "no cache file";
        return std::nullopt;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::string data = buffer.str();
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
    std::string payload = data.substr(headerBytes);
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
