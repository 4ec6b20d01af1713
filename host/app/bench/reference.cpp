#include "app/bench/reference.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "scene/content_hash.h"
#include "film/render_key.h"

namespace hollow {
namespace {

// Far from the seeds of the runs it is compared with (0, 1, ...), so their noise is independent; the
// second half uses the next seed.
constexpr std::uint32_t kReferenceSeed = 0x9e3779b9u;

std::string referenceKey(const SceneTables& t, const IntegratorSettings& settings, const ReferenceRequest& r) {
    Hash h;
    h.value(renderKey(t, settings));
    h.value(r.spp);
    h.value(r.backend);
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h.result()));
    return text;
}

struct ReferencePaths {
    std::filesystem::path image, halves[2], info;
};

ReferencePaths pathsFor(const ReferenceRequest& r) {
    std::filesystem::path d(r.directory);
    return {d / (r.name + ".exr"), {d / (r.name + ".half-a.exr"), d / (r.name + ".half-b.exr")}, d / (r.name + ".json")};
}

// The reference, its tonemap and its noise floor from its two halves (equal sample counts).
Reference fromHalves(const Image& a, const Image& b) {
    Reference r;
    r.image = a;
    for (std::size_t i = 0; i < r.image.pixels.size(); ++i) {
        r.image.pixels[i] = 0.5f * (a.pixels[i] + b.pixels[i]);
    }
    r.tonemap = tonemapFor(r.image);
    r.floor = noiseFloorFromHalves(a, b, r.tonemap);
    return r;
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
        Reference r = fromHalves(readExr(p.halves[0].string()), readExr(p.halves[1].string()));
        r.spp = info.at("spp").get<std::uint32_t>();
        r.seeds[0] = info.at("seeds").at(0).get<std::uint32_t>();
        r.seeds[1] = info.at("seeds").at(1).get<std::uint32_t>();
        r.seconds = info.at("seconds").get<double>();
        r.fromCache = true;
        return r;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "warning: cached reference %s unreadable (%s); rendering it again\n",
                     p.info.string().c_str(), e.what());
        return std::nullopt;
    }
}

void store(const ReferencePaths& p, const std::string& key, const Reference& r, const Image halves[2],
           const ReferenceRequest& request) {
    writeImage(p.image.string(), r.image);
    writeImage(p.halves[0].string(), halves[0]);
    writeImage(p.halves[1].string(), halves[1]);
    nlohmann::json info = {{"key", key},
                           {"spp", r.spp},
                           {"seeds", {r.seeds[0], r.seeds[1]}},
                           {"seconds", r.seconds},
                           {"sampler", "bsdf"},
                           {"nee", true},
                           {"backend", request.backend == Backend::Cpu ? "cpu" : "gpu"},
                           {"width", request.settings.width},
                           {"height", request.settings.height},
                           {"max_depth", request.settings.maxDepth},
                           {"exposure", r.tonemap.exposure},
                           {"noise_floor_mse_8bit", r.floor.mse8Bit},
                           {"noise_floor_relative_mse", r.floor.relativeMse}};
    // The JSON names a complete set of images, so it is written last, under a temporary name.
    std::filesystem::path partial = p.info;
    partial += ".partial";
    std::ofstream(partial) << info.dump(2) << "\n";
    std::filesystem::rename(partial, p.info);
}

}  // namespace

Reference loadOrRenderReference(vk::Context* ctx, const SceneTables& tables, const ReferenceRequest& request) {
    RenderJob job;
    job.settings = request.settings;
    job.settings.sampler = SamplerSpec{Sampler::Bsdf, true};
    job.settings.guide = SkeletonGuide{};
    job.settings.seed = kReferenceSeed;
    job.backend = request.backend;
    job.spp = (request.spp + 1) / 2;
    const std::string key = referenceKey(tables, job.settings, request);
    const ReferencePaths paths = pathsFor(request);
    if (std::optional<Reference> cached = loadCached(paths, key)) {
        return *cached;
    }
    std::fprintf(stderr, "reference %s: 2 x %u spp, bsdf + NEE on the %s backend\n", request.name.c_str(), job.spp,
                 request.backend == Backend::Cpu ? "cpu" : "gpu");
    Image halves[2];
    double seconds = 0.0;
    std::uint32_t seeds[2] = {kReferenceSeed, kReferenceSeed + 1};
    for (int h = 0; h < 2; ++h) {
        job.settings.seed = seeds[h];
        RenderResult result = renderScene(ctx, tables, job);
        halves[h] = filmMean(result.film);
        seconds += result.seconds;
    }
    Reference r = fromHalves(halves[0], halves[1]);
    r.spp = 2 * job.spp;
    r.seeds[0] = seeds[0];
    r.seeds[1] = seeds[1];
    r.seconds = seconds;
    std::filesystem::create_directories(request.directory);
    store(paths, key, r, halves, request);
    return r;
}

}  // namespace hollow
