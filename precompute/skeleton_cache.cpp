#include "skeleton_cache.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace hollow {
namespace {

constexpr char kMagic[8] = {'H', 'O', 'L', 'L', 'O', 'W', 'S', 'K'};

// FNV-1a, 64 bit: fast, and enough to tell inputs apart and to catch corruption.
class Hash {
public:
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h_ = (h_ ^ p[i]) * 1099511628211ull;
        }
    }
    template <typename T>
    void value(const T& v) { bytes(&v, sizeof(T)); }
    std::uint64_t result() const { return h_; }

private:
    std::uint64_t h_ = 14695981039346656037ull;
};

class Writer {
public:
    template <typename T>
    void value(const T& v) { raw(&v, sizeof(T)); }
    template <typename T>
    void vector(const std::vector<T>& v) {
        value(std::uint64_t(v.size()));
        raw(v.data(), v.size() * sizeof(T));
    }
    void string(const std::string& s) {
        value(std::uint64_t(s.size()));
        raw(s.data(), s.size());
    }
    const std::string& data() const { return out_; }

private:
    void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
    std::string out_;
};

class Reader {
public:
    explicit Reader(const std::string& data) : data_(data) {}
    template <typename T>
    T value() {
        T v;
        raw(&v, sizeof(T));
        return v;
    }
    template <typename T>
    std::vector<T> vector() {
        std::uint64_t n = value<std::uint64_t>();
        if (n > (data_.size() - pos_) / sizeof(T)) throw std::runtime_error("truncated array");
        std::vector<T> v(n);
        raw(v.data(), n * sizeof(T));
        return v;
    }
    std::string string() {
        std::uint64_t n = value<std::uint64_t>();
        if (n > data_.size() - pos_) throw std::runtime_error("truncated string");
        std::string s(data_, pos_, n);
        pos_ += n;
        return s;
    }

private:
    void raw(void* p, std::size_t n) {
        if (n > data_.size() - pos_) throw std::runtime_error("truncated");
        std::memcpy(p, data_.data() + pos_, n);
        pos_ += n;
    }
    const std::string& data_;
    std::size_t pos_ = 0;
};

std::string serialize(const SkeletonPrecompute& r) {
    Writer w;
    w.value(r.grid.size);
    w.value(r.grid.origin);
    w.value(r.grid.cellSize);
    w.string(r.grid.note);
    w.value(r.light.position);
    w.string(r.light.description);
    w.value(std::uint64_t(r.light.lightCount));
    for (std::size_t v : {r.voidCells, r.droppedComponents, r.skeletonVoxels, r.punctures, r.coarseDroppedComponents}) {
        w.value(std::uint64_t(v));
    }
    w.value(r.thinningRounds);
    w.value(r.skeletonScale);
    w.vector(r.graph.nodes);
    w.vector(r.graph.edges);
    w.value(r.graph.components);
    w.vector(r.nearestNode.node);
    w.value(r.nearestNode.nodeCount);
    w.vector(r.importance.points);
    w.value(r.importance.lightNode);
    w.vector(r.importance.pathCost);
    w.value(std::uint64_t(r.importance.visibilityTests));
    w.value(std::uint64_t(r.stages.size()));
    for (const StageReport& s : r.stages) {
        w.string(s.name);
        w.value(s.seconds);
        w.value(std::uint64_t(s.bytes));
    }
    return w.data();
}

SkeletonPrecompute deserialize(const std::string& data) {
    Reader rd(data);
    SkeletonPrecompute r;
    r.grid.size = rd.value<glm::ivec3>();
    r.grid.origin = rd.value<glm::vec3>();
    r.grid.cellSize = rd.value<float>();
    r.grid.note = rd.string();
    r.light.position = rd.value<glm::vec3>();
    r.light.description = rd.string();
    r.light.lightCount = rd.value<std::uint64_t>();
    for (std::size_t* v : {&r.voidCells, &r.droppedComponents, &r.skeletonVoxels, &r.punctures, &r.coarseDroppedComponents}) {
        *v = rd.value<std::uint64_t>();
    }
    r.thinningRounds = rd.value<int>();
    r.skeletonScale = rd.value<int>();
    r.graph.nodes = rd.vector<SkeletonNode>();
    r.graph.edges = rd.vector<SkeletonEdge>();
    r.graph.components = rd.value<std::uint32_t>();
    r.nearestNode.shape = r.grid;
    r.nearestNode.node = rd.vector<std::uint32_t>();
    r.nearestNode.nodeCount = rd.value<std::uint32_t>();
    r.importance.points = rd.vector<glm::vec3>();
    r.importance.lightNode = rd.value<std::uint32_t>();
    r.importance.pathCost = rd.vector<float>();
    r.importance.visibilityTests = rd.value<std::uint64_t>();
    std::uint64_t stages = rd.value<std::uint64_t>();
    for (std::uint64_t i = 0; i < stages && i < 64; ++i) {
        StageReport s;
        s.name = rd.string();
        s.seconds = rd.value<double>();
        s.bytes = rd.value<std::uint64_t>();
        r.stages.push_back(s);
    }
    if (r.nearestNode.node.size() != r.grid.cellCount() || r.importance.points.size() != r.graph.nodes.size()) {
        throw std::runtime_error("inconsistent sizes");
    }
    for (const SkeletonEdge& e : r.graph.edges) {
        if (e.a >= r.graph.nodes.size() || e.b >= r.graph.nodes.size()) throw std::runtime_error("edge out of range");
    }
    for (std::uint32_t n : r.nearestNode.node) {
        if (n >= r.graph.nodes.size()) throw std::runtime_error("node id out of range");
    }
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
