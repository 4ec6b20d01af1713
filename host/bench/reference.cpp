#include "reference.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "content_hash.h"

namespace hollow {
namespace {

// Far from the seeds of the runs it is compared with (0, 1, ...), so their noise is independent.
constexpr std::uint32_t kReferenceSeed = 0x9e3779b9u;

template <typename T>
void hashVector(Hash& h, const std::vector<T>& v) {
    h.value(std::uint64_t(v.size()));
    h.bytes(v.data(), v.size() * sizeof(T));
}

std::string referenceKey(const SceneTables& t, const IntegratorSettings& settings, const ReferenceRequest& r) {
    Hash h;
    hashVector(h, t.triangles);
    hashVector(h, t.shading);
    hashVector(h, t.materials);
    hashVector(h, t.lights);
    hashVector(h, t.textures);
    hashVector(h, t.texels);
    h.value(makeFrameUniforms(settings, std::uint32_t(t.lights.size())));
    h.value(r.spp);
    h.value(r.backend);
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h.result()));
    return text;
}

struct ReferencePaths {
    std::filesystem::path image, variance, info;
};

ReferencePaths pathsFor(const ReferenceRequest& r) {
    std::filesystem::path d(r.directory);
    return {d / (r.name + ".exr"), d / (r.name + ".variance.exr"), d / (r.name + ".json")};
}

std::optional<Reference> loadCached(const ReferencePaths& p, const std::string& key) {
    std::ifstream in(p.info);
    if (!in) {
        return std::nullopt;
    }
    nlohmann::json info = nlohmann::json::parse(in, nullptr, false);
    if (info.is_discarded() || info.value("key", "") != key) {
        return std::nullopt;
    }
    try {
        Reference r;
        r.image = readExr(p.image.string());
        r.variance = readExr(p.variance.string());
        r.spp = info.at("spp").get<std::uint32_t>();
        r.seed = info.at("seed").get<std::uint32_t>();
        r.seconds = info.at("seconds").get<double>();
        r.fromCache = true;
        return r;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "warning: cached reference %s unreadable (%s); rendering it again\n",
                     p.info.string().c_str(), e.what());
        return std::nullopt;
    }
}

void store(const ReferencePaths& p, const std::string& key, const Reference& r, const ReferenceRequest& request) {
    writeImage(p.image.string(), r.image);
    writeImage(p.variance.string(), r.variance);
    nlohmann::json info = {{"key", key},
                           {"spp", r.spp},
                           {"seed", r.seed},
                           {"seconds", r.seconds},
                           {"sampler", "bsdf"},
                           {"nee", true},
                           {"backend", request.backend == Backend::Cpu ? "cpu" : "gpu"},
                           {"width", request.settings.width},
                           {"height", request.settings.height},
                           {"max_depth", request.settings.maxDepth}};
    // The JSON names a complete pair of images, so it is written last, under a temporary name.
    std::filesystem::path partial = p.info;
    partial += ".partial";
    std::ofstream(partial) << info.dump(2) << "\n";
    std::filesystem::rename(partial, p.info);
}

}  // namespace

Reference loadOrRenderReference(vk::Context* ctx, const SceneTables& tables, const ReferenceRequest& request) {
    RenderJob job;
    job.settings = request.settings;
    job.settings.nee = true;
    job.settings.guide = SkeletonGuide{};
    job.settings.seed = kReferenceSeed;
    job.backend = request.backend;
    job.spp = request.spp;
    const std::string key = referenceKey(tables, job.settings, request);
    const ReferencePaths paths = pathsFor(request);
    if (std::optional<Reference> cached = loadCached(paths, key)) {
        return *cached;
    }
    std::fprintf(stderr, "reference %s: %u spp, bsdf + NEE on the %s backend\n", request.name.c_str(), request.spp,
                 request.backend == Backend::Cpu ? "cpu" : "gpu");
    RenderResult result = renderScene(ctx, tables, job);
    Reference r;
    r.image = filmMean(result.film);
    r.variance = varianceOfMean(result.film);
    r.spp = result.samples;
    r.seed = kReferenceSeed;
    r.seconds = result.seconds;
    std::filesystem::create_directories(request.directory);
    store(paths, key, r, request);
    return r;
}

}  // namespace hollow
