#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "app/commands/commands.h"
#include "scene/camera_check.h"
#include "scene/error.h"
#include "film/film_file.h"
#include "app/interrupt.h"
#include "film/render_key.h"
#include "cpu/guide_aov.h"
#include "app/guide_picture.h"
#include "guide/render_field.h"
#include "shared/trial_pixels.h"
#include "gpu/kernels.h"
#include "app/render_job.h"
#include "scene/scene_descriptor.h"
#include "skeleton/skeleton_cache.h"
#include "app/skeleton_ply.h"
#include "vk/context.h"

namespace hollow {
namespace {

// --sampler's help, from the sampler list.
std::string samplerHelp() {
    std::string help = "Bounce sampling:";
    for (const SamplerInfo& s : samplers()) {
        help += std::string(" ") + s.name + " (" + s.help + "),";
    }
    help.back() = '.';
    return help + " Default " + SamplerArgs{}.sampler;
}

// "skeleton or mis": the samplers that use the skeleton.
std::string skeletonSamplerNames() {
    std::string names;
    for (const SamplerInfo& s : samplers()) {
        if (!s.usesSkeleton) continue;
        names += (names.empty() ? "" : " or ") + std::string(s.name);
    }
    return names;
}

struct RenderArgs {
    std::string scene;
    std::uint32_t spp = 0;
    double seconds = 0.0;
    std::string resolution;
    std::uint32_t seed = 0;
    bool seedGiven = false;
    std::uint32_t maxDepth = 0;
    std::string backend = "gpu";
    std::string bvhWidth = "auto";
    SamplerArgs sampler;
    int skeletonGrid = 250;
    std::vector<std::string> outputs;
    std::vector<std::string> aovs;
    std::string guidePly;
    std::string guideAt;  // X,Y,Z
    std::uint32_t device = 0;
    bool deviceGiven = false;
    bool validate = false;
    bool quiet = false;
    std::uint32_t maxPathsPerPass = kDefaultMaxPathsPerPass;
    std::string samples;  // A:B
    std::string film;
    std::string resume;
    double checkpointSeconds = 30.0;
};

// --samples A:B: the sample indices [A, B).
void parseSampleRange(const std::string& text, std::uint32_t& first, std::uint32_t& end) {
    unsigned a = 0, b = 0;
    char colon = 0;
    if (std::sscanf(text.c_str(), "%u%c%u", &a, &colon, &b) != 3 || colon != ':' || b <= a) {
        throw std::runtime_error("--samples " + text + ": expected A:B with A < B (sample indices A to B - 1)");
    }
    first = a;
    end = b;
}

// --samples and --resume decide which samples this run renders; `resumed` keeps the film it continues.
void planSamples(const RenderArgs& a, std::uint64_t key, RenderJob& job, std::optional<FilmFile>& resumed) {
    std::uint32_t first = 0, end = job.spp;
    if (!a.samples.empty()) {
        parseSampleRange(a.samples, first, end);
    }
    if (!a.resume.empty()) {
        resumed = readFilmFile(a.resume);
        if (resumed->renderKey != key) {
            throw InputError(a.resume, "film", "rendered from another scene or with other settings (size, seed, "
                                               "depth, NEE, sampler, backend-independent); cannot resume");
        }
        if (a.samples.empty()) {
            first = resumed->firstSample;
            end = resumed->firstSample + job.spp;
        } else if (first != resumed->firstSample) {
            throw InputError(a.resume, "film", "holds samples from " + std::to_string(resumed->firstSample) +
                                                   ", not from --samples' " + std::to_string(first));
        }
        if (end <= resumed->endSample && job.seconds <= 0.0) {
            throw InputError(a.resume, "film", "already holds samples up to " + std::to_string(resumed->endSample) +
                                                   "; ask for more with --spp or --samples");
        }
        // A guide field and adaptive guiding go on from the film's learned state.
        const bool learns = job.settings.sampler.adaptive || job.settings.sampler.learnsField();
        if (learns && resumed->film.learned.empty()) {
            std::fprintf(stderr, "warning: --sampler %s learns again from its prior when resumed (the film holds "
                                 "nothing it learned: merged, or older): unbiased, but not the image an "
                                 "uninterrupted render would give\n",
                         job.settings.sampler.adaptive ? "mis --c-skel auto" : job.settings.sampler.name().c_str());
        }
        first = resumed->endSample;
        job.startFilm = &resumed->film;
    }
    job.firstSample = first;
    job.spp = end - first;
}

// The .film of this job after `samples` of its samples (a resumed film's included).
FilmFile filmFileOf(std::uint64_t key, const RenderJob& job, const std::optional<FilmFile>& resumed,
                    std::uint32_t samples, const FilmSums& film) {
    FilmFile f;
    f.renderKey = key;
    f.firstSample = resumed ? resumed->firstSample : job.firstSample;
    f.endSample = job.firstSample + samples;
    f.film = film;
    return f;
}

// --film, and a checkpoint beside the first output when a render is interrupted or fails without --film.
void writeFilm(const RenderArgs& a, const std::string& firstOutput, std::uint64_t key, const RenderJob& job,
               const std::optional<FilmFile>& resumed, const RenderResult& result) {
    std::string path = a.film;
    if (path.empty() && (result.interruptedBy || !result.deviceError.empty())) {
        path = (std::filesystem::path(firstOutput).parent_path() / std::filesystem::path(firstOutput).stem()).string() +
               ".film";
    }
    if (path.empty() || (!resumed && result.samples == 0)) {
        return;
    }
    FilmFile f = filmFileOf(key, job, resumed, result.samples, result.film);
    writeFilmFile(path, f);
    std::fprintf(stderr, "wrote %s (samples %u to %u)\n", path.c_str(), f.firstSample, f.endSample - 1);
}

// --checkpoint-every: a host copy of the film every so often, written to --film when given, so that a
// device error (or a crash, with --film) loses at most that much work.
void planSafetyCopies(const RenderArgs& a, std::uint64_t key, RenderJob& job, const std::optional<FilmFile>& resumed) {
    job.safetyCopySeconds = a.checkpointSeconds;
    if (a.film.empty()) {
        return;
    }
    job.onSafetyCopy = [&a, key, &job, &resumed](std::uint32_t samples, const FilmSums& film) {
        writeFilmFile(a.film, filmFileOf(key, job, resumed, samples, film));
    };
}

// Command line over descriptor over built-in defaults.
RenderJob makeJob(const RenderArgs& a, const Scene& scene) {
    RenderJob job;
    const RenderSettings& s = scene.settings;
    IntegratorSettings& w = job.settings;
    w.width = s.width.value_or(512);
    w.height = s.height.value_or(512);
    if (!a.resolution.empty()) {
        parseResolution(a.resolution, w.width, w.height);
    }
    job.spp = a.spp ? a.spp : s.spp.value_or(64);
    job.seconds = a.seconds;
    w.maxDepth = a.maxDepth ? a.maxDepth : s.maxDepth.value_or(kDefaultMaxDepth);
    w.seed = a.seedGiven ? a.seed : s.seed.value_or(0);
    w.sampler = resolveSamplerSpec(a.sampler, s);
    w.maxPathsPerPass = a.maxPathsPerPass;
    w.camera = scene.camera.value_or(defaultCamera(scene));
    job.quiet = a.quiet;
    job.backend = a.backend == "cpu" ? Backend::Cpu : Backend::Gpu;
    job.settings.bvh = a.bvhWidth == "4" ? BvhWidth::Four : a.bvhWidth == "2" ? BvhWidth::Two : BvhWidth::Auto;
    return job;
}

// What the guide field's trials measured and chose (guide/field_trial.h).
void printFieldTrial(const RenderJob& job, const RenderResult& r) {
    const auto measured = [](const TrialVerdict& v) {
        std::fprintf(stderr, "guided %.3g relative variance x %.2f rays per sample, unguided %.3g x %.2f: ",
                     v.guided.variance, v.guided.cost, v.unguided.variance, v.unguided.cost);
    };
    if (const std::optional<TrialVerdict>& v = r.pixelTrial) {
        std::fprintf(stderr, "guide field pixel trial (samples %u-%u, %.1f %% of the pixels unguided, half their "
                             "samples not in the image, all where the field does not retire): ",
                     FieldTrial::kPixelFirstSample, FieldTrial::kPixelEndSample - 1,
                     100.0 * double(gpu::trialPixelShare(job.settings.width * job.settings.height)));
        measured(*v);
        std::fprintf(stderr, "%s\n", !v->decides     ? "the second trial decides"
                                     : v->keepsField ? "the field stays"
                                                     : "the field retired (BSDF sampling and roulette by throughput since)");
    }
    if (!r.fieldTrial || r.fieldTrial->sample == FieldTrial::kPixelEndSample) return;
    const TrialVerdict& v = *r.fieldTrial;
    const std::uint64_t pixels = std::uint64_t(job.settings.width) * job.settings.height;
    std::fprintf(stderr, "guide field trial (samples %u-%u guided, %u-%u not, %u of those measured per pixel): ",
                 FieldTrial::kFirstSample, FieldTrial::kHalfSample - 1, FieldTrial::kHalfSample,
                 FieldTrial::endSample(pixels) - 1, FieldTrial::measuredPerPixel(pixels));
    measured(v);
    std::fprintf(stderr, "%s\n",
                 v.keepsField ? "the field stays (none of the unguided samples is in the image)"
                              : "the field retired (BSDF sampling and roulette by throughput since; of the unguided "
                                "samples, the half not measured is in the image)");
}

// What --c-skel auto did: how many nodes it guides, and whether it retired or settled.
void printAdaptiveGuide(const RenderJob& job, const RenderResult& r) {
    if (!job.settings.sampler.adaptive || r.nodeGuides.empty() || !job.settings.guide.startNodeGuides.empty()) {
        return;
    }
    if (r.guideRetired) {
        std::fprintf(stderr, "adaptive guiding: retired after sample %u (no lobe paid for its cost); bsdf + NEE from there\n",
                     r.guideSettledAt);
        return;
    }
    std::size_t guided = std::count_if(r.nodeGuides.begin(), r.nodeGuides.end(),
                                       [](const gpu::NodeGuide& g) { return g.probability > 0.0f; });
    std::fprintf(stderr, "adaptive guiding: %zu of %zu skeleton nodes take the lobe (c > 0); ", guided, r.nodeGuides.size());
    if (r.guideSettledAt) {
        std::fprintf(stderr, "learned until sample %u\n", r.guideSettledAt);
    } else {
        std::fprintf(stderr, "still learning at the end\n");
    }
}

void printSummary(const RenderJob& job, const RenderResult& r, const SceneTables& tables,
                  const std::string& device) {
    double paths = double(r.stats.cameraPaths);
    double kernelTotal = 0.0;
    for (double s : r.stats.kernelSeconds) {  // empty on the CPU backend
        kernelTotal += s;
    }
    std::fprintf(stderr,
                 "rendered %ux%u, %u spp in %.2f s on %s: %.2f Mpaths/s, %.2f Mrays/s closest, %.2f Mrays/s "
                 "shadow\n",
                 job.settings.width, job.settings.height, r.samples, r.seconds, device.c_str(),
                 paths / r.seconds * 1e-6, double(r.stats.rays) / r.seconds * 1e-6,
                 double(r.stats.shadowRays) / r.seconds * 1e-6);
    if (r.safetyCopies) {
        std::fprintf(stderr, "film copies (--checkpoint-every): %u in %.3f s, %.2f%% of the rendering time\n",
                     r.safetyCopies, r.safetyCopySeconds, 100.0 * r.safetyCopySeconds / r.seconds);
    }
    printAdaptiveGuide(job, r);
    if (r.guideField) {
        std::fprintf(stderr, "guide field: %zu leaves after %u passes, %.2f MiB\n", r.guideField->leaves,
                     r.guideField->passes, double(r.guideField->bytes) / double(1 << 20));
        if (r.guideField->sunPatchRoots > 0) {
            std::fprintf(stderr, "guide field: %zu of its %u roots draw toward the patch the sun lights through a window\n",
                         r.guideField->sunPatchRoots, r.guideField->roots);
        }
    }
    printFieldTrial(job, r);
    if (job.settings.sampler.guidedRoulette) {
        std::fprintf(stderr, "guided roulette: %.3f copies split off and %.3f paths ended per camera path\n",
                     double(r.stats.splitCopies) / double(r.stats.cameraPaths),
                     double(r.stats.rouletteEnded) / double(r.stats.cameraPaths));
    }
    std::fprintf(stderr, "scene: %zu triangles, %u BVH nodes (built in %.3f s), %zu lights\n",
                 tables.triangles.size(), tables.bvhStats.nodeCount, tables.bvhStats.seconds, tables.lights.size());
    if (r.deviceScene) {
        const RenderResult::DeviceScene& d = *r.deviceScene;
        const char* copies = d.inUniforms && d.tablesInUniforms
                                 ? "; BVH, triangles, materials and lights also as uniform buffers"
                             : d.inUniforms       ? "; BVH and triangles also as uniform buffers"
                             : d.tablesInUniforms ? "; materials and lights also as uniform buffers"
                                                  : "";
        std::fprintf(stderr, "scene on the device: %.1f MiB, %s%s; traversing the %s BVH%s\n",
                     double(d.bytes) / double(1 << 20),
                     d.byAddress ? "large arrays read by address (one is past maxStorageBufferRange)"
                                 : "bound as storage buffers",
                     copies, d.wideBvh ? "four-wide" : "two-wide",
                     d.inTexels && (d.wideBvh || !d.inUniforms) ? " (its nodes through texel buffers)" : "");
    }
    if (kernelTotal > 0.0) {
        std::fprintf(stderr, "kernel time (%llu passes):", static_cast<unsigned long long>(r.stats.wavefrontPasses));
        std::vector<vk::ShaderCode> shaders = wavefrontShaders();
        for (std::size_t k = 0; k < r.stats.kernelSeconds.size(); ++k) {
            double seconds = r.stats.kernelSeconds[k];
            if (seconds <= 0.0) {
                continue;
            }
            std::fprintf(stderr, " %s %.3fs (%.0f%%", shaders[k].name, seconds, 100.0 * seconds / kernelTotal);
            if (k == kIntersectClosest || k == kTraceShadowRays) {
                double rays = double(k == kIntersectClosest ? r.stats.rays : r.stats.shadowRays);
                std::fprintf(stderr, ", %.2f Mrays/s", rays / seconds * 1e-6);
            }
            std::fprintf(stderr, ")");
        }
        std::fprintf(stderr, "\n");
    }
    if (r.stats.nonFiniteSamples) {
        std::fprintf(stderr, "warning: %llu non-finite samples (NaN/Inf) were discarded\n",
                     static_cast<unsigned long long>(r.stats.nonFiniteSamples));
    }
}

// The skeleton for --sampler skeleton|mis (from the cache when valid). A scene the skeleton cannot be built
// for (no positioned light, no void) renders with BSDF sampling, with a warning saying why.
void attachSkeleton(const RenderArgs& a, const Scene& scene, RenderJob& job, std::optional<SkeletonPrecompute>& holder) {
    if (!job.settings.sampler.usesSkeleton()) {
        return;
    }
    SkeletonOptions options;
    options.voxelize.gridMax = a.skeletonGrid;
    try {
        std::string status;
        holder = cachedSkeleton(scene, options, defaultCacheDirectory(), status);
        if (!a.quiet) std::fprintf(stderr, "skeleton: %s\n", status.c_str());
        // As frameWindows decides: the windows serve the environment map's light samples.
        if (!a.quiet && !holder->windows.empty() && job.settings.sampler.windows && scene.environment) {
            const bool sampled = windowsCoverEnough(*holder);
            std::fprintf(stderr, "skeleton: %zu window%s, covering %.0f %% of the sky seen from inside: %s\n",
                         holder->windows.size(), holder->windows.size() == 1 ? "" : "s",
                         100.0 * double(holder->windowCoverage),
                         sampled ? "the sky's light samples go through them (--windows)"
                                 : "too little to sample the sky through them (under half), the map alone does");
        }
        if (!holder->grid.note.empty()) std::fprintf(stderr, "note: skeleton %s\n", holder->grid.note.c_str());
        warnIfCameraCutOff(*holder, "--skeleton-grid");
    } catch (const InputError& e) {
        // The field learns without a skeleton too, from one uniform root (what ppg does).
        const Sampler fallback = job.settings.sampler.learnsField() ? Sampler::Ppg : Sampler::Bsdf;
        job.settings.sampler.sampler = fallback;
        std::fprintf(stderr, "warning: no skeleton (%s); rendering with --sampler %s\n", e.what(),
                     samplerInfo(fallback).name);
        return;
    }
    job.settings.guide = skeletonGuide(*holder);
}

// --guide-ply: the skeleton graph with the c and s every node ended with (learned, or the render's own).
void writeGuidePly(const RenderArgs& args, const RenderJob& job, const RenderResult& result) {
    if (args.guidePly.empty()) {
        return;
    }
    const SkeletonGuide& g = job.settings.guide;
    const SamplerSpec& sampler = job.settings.sampler;
    if (!job.settings.guided()) {
        std::fprintf(stderr, "warning: no skeleton guide in this render; %s not written\n", args.guidePly.c_str());
        return;
    }
    const SkeletonGraph& graph = g.skeleton->graph;
    std::vector<glm::vec3> positions;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    PlyProperty c{"c", {}}, s{"s", {}};
    for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
        positions.push_back(graph.nodes[i].position);
        c.values.push_back(sampler.adaptive ? result.nodeGuides[i].probability : sampler.lobeProbability());
        s.values.push_back(sampler.adaptive ? result.nodeGuides[i].exponent : sampler.exponent);
    }
    for (const SkeletonEdge& e : graph.edges) edges.push_back({e.a, e.b});
    writePly(args.guidePly, positions, edges, {c, s});
    std::fprintf(stderr, "wrote %s\n", args.guidePly.c_str());
}

// --aov images of the first vertex of sample 0, beside each output image.
void writeGuideAovs(const RenderArgs& args, const SceneTables& tables, const RenderJob& job,
                    const RenderResult& result, const std::vector<std::string>& outputs) {
    if (args.aovs.empty()) {
        return;
    }
    if (!job.settings.guided() && !job.settings.sampler.samplesField()) {
        std::fprintf(stderr, "warning: no skeleton guide in this render; --aov images not written\n");
        return;
    }
    IntegratorSettings settings = job.settings;
    settings.guide.startNodeGuides = result.nodeGuides;  // adaptive: what the render ended with
    CpuIntegrator integrator(tables, settings);
    if (settings.sampler.samplesField()) {
        integrator.loadFilm(result.film);  // the guide field as the render left it
    }
    std::vector<PrimaryGuide> guides = integrator.primaryGuides(0);
    for (const std::string& name : args.aovs) {
        GuideAov aov = *parseGuideAov(name);
        Image image = guideAovImage(aov, guides, job.settings.width, job.settings.height);
        for (const std::string& out : outputs) {
            writeImage(guideAovPath(out, aov), image);
            std::fprintf(stderr, "wrote %s\n", guideAovPath(out, aov).c_str());
        }
    }
}

// --guide-at: the field's distribution at the point, learned beside its prior, beside every output.
void writeGuidePicture(const RenderArgs& args, const SceneTables& tables, const RenderJob& job,
                       const RenderResult& result, const std::vector<std::string>& outputs) {
    if (args.guideAt.empty()) {
        return;
    }
    const glm::vec3 p = parsePoint("--guide-at", args.guideAt);
    std::optional<std::uint32_t> entry = fieldEntryAt(job.settings.guided() ? job.settings.guide.skeleton : nullptr, p);
    if (!entry) {
        std::fprintf(stderr, "warning: --guide-at %s lies outside the skeleton's grid; no picture written\n",
                     args.guideAt.c_str());
        return;
    }
    // The picture shows what the film's field learned, from the prior it started from.
    const std::optional<GuideField> prior = renderField(job.settings, tables);
    std::optional<GuideField> learned = prior;
    std::optional<FieldTrial> trial = renderTrial(job.settings, kCpuFieldVertexCost);  // what the film holds beside it
    restoreFieldLearned(*learned, trial ? &*trial : nullptr, result.film.learned);
    GuidePicture g = guidePicture(*prior, *learned, *entry, p, 256);
    std::fprintf(stderr, "guide field at %s: entry %u, leaf %u, c %.2f, L_o %.4g; left the prior, right learned\n",
                 args.guideAt.c_str(), *entry, g.leaf, g.guideProbability, g.outgoingRadiance);
    for (const std::string& out : outputs) {
        writeImage(besideImage(out, "guide"), g.image);
        std::fprintf(stderr, "wrote %s\n", besideImage(out, "guide").c_str());
    }
}

// --aov and --guide-ply show the skeleton guide, --guide-at the field; the field samplers have `--aov c`
// too (each first hit's learned c). Empty when the flags fit the sampler.
std::string guideFlagsMisfit(const RenderArgs& args, const SamplerSpec& sampler) {
    if (!args.guideAt.empty() && !sampler.samplesField()) {
        return "--guide-at shows the learned guide field: it needs --sampler guide or ppg";
    }
    if (args.aovs.empty() && args.guidePly.empty()) {
        return "";
    }
    const bool onlyC = std::all_of(args.aovs.begin(), args.aovs.end(), [](const std::string& a) { return a == "c"; });
    if (sampler.usesSkeleton() || (sampler.samplesField() && onlyC && args.guidePly.empty())) {
        return "";
    }
    return "--aov and --guide-ply show the skeleton guide: they need --sampler " + skeletonSamplerNames() +
           " (guide and ppg have --aov c)";
}

int runRender(const RenderArgs& args) {
    installInterruptHandlers();
    for (const std::string& out : args.outputs) {
        checkImagePath(out);  // fail before any work on an output the render could not write
    }
    Scene scene = loadSceneFile(args.scene);
    for (const std::string& w : scene.warnings) {
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
    RenderJob job = makeJob(args, scene);
    if (std::string misfit = guideFlagsMisfit(args, job.settings.sampler); !misfit.empty()) {
        std::fprintf(stderr, "error: %s\n", misfit.c_str());
        return 2;
    }
    if (!args.guideAt.empty()) {
        parsePoint("--guide-at", args.guideAt);  // fail before the render
    }
    for (auto check : {cameraInsideGeometry, closedToLightsAtInfinity}) {
        if (std::optional<std::string> problem = check(scene, job.settings.camera)) {
            std::fprintf(stderr, "warning: %s\n", problem->c_str());
        }
    }
    std::optional<SkeletonPrecompute> skeleton;
    attachSkeleton(args, scene, job, skeleton);
    std::vector<std::string> tableWarnings;
    SceneTables tables = buildSceneTables(scene, tableWarnings);
    for (const std::string& w : tableWarnings) {
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
    std::unique_ptr<vk::ScopedContext> context;
    std::string device = "CPU (Embree, " + std::to_string(std::thread::hardware_concurrency()) + " threads)";
    if (job.backend == Backend::Gpu) {
        vk::ContextOptions options;
        options.validation = args.validate || std::getenv("HOLLOW_VALIDATE") != nullptr;
        if (args.deviceGiven) {
            options.deviceIndex = args.device;
        }
        context = std::make_unique<vk::ScopedContext>(options);
        device = context->get().info.name;
    }
    const std::uint64_t key = renderKey(tables, job.settings);
    std::optional<FilmFile> resumed;
    planSamples(args, key, job, resumed);
    planSafetyCopies(args, key, job, resumed);
    RenderResult result = renderScene(context ? &context->get() : nullptr, tables, job);
    std::vector<std::string> outputs = args.outputs;
    if (outputs.empty()) {
        outputs = {"render.exr", "render.png"};
    }
    const bool anything = resumed || result.samples > 0;
    for (const std::string& out : outputs) {
        if (!anything) break;  // never an image of no samples
        writeImage(out, filmMean(result.film));
        std::fprintf(stderr, "wrote %s\n", out.c_str());
    }
    writeFilm(args, outputs.front(), key, job, resumed, result);
    if (!result.deviceError.empty()) {
        std::fprintf(stderr, "error: %s\n", result.deviceError.c_str());
        if (anything) {
            std::fprintf(stderr, "the image and film above hold the %u samples read back before it (see "
                                 "--checkpoint-every); continue with --resume\n", result.samples);
        } else {
            std::fprintf(stderr, "no sample had been read back before it (see --checkpoint-every); nothing written\n");
        }
        return 4;
    }
    if (result.interruptedBy) {
        std::fprintf(stderr, "interrupted by signal %d after %u samples; the image and film above hold them; "
                             "continue with --resume\n", result.interruptedBy, result.samples);
        return 128 + result.interruptedBy;
    }
    writeGuideAovs(args, tables, job, result, outputs);
    writeGuidePicture(args, tables, job, result, outputs);
    writeGuidePly(args, job, result);
    printSummary(job, result, tables, device);
    if (std::uint32_t n = context ? context->get().validationMessages.load() : 0u) {
        std::fprintf(stderr, "error: %u Vulkan validation messages\n", n);
        return 3;
    }
    return 0;
}

}  // namespace

void parseResolution(const std::string& text, std::uint32_t& width, std::uint32_t& height) {
    unsigned w = 0, h = 0;
    char x = 0;
    if (std::sscanf(text.c_str(), "%u%c%u", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w == 0 || h == 0 ||
        w > 16384 || h > 16384) {
        throw std::runtime_error("--res " + text + ": expected WIDTHxHEIGHT, each 1..16384");
    }
    width = w;
    height = h;
}

Action addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Path-trace a glTF file or a scene descriptor to EXR/PNG");
    cmd->add_option("scene", args->scene, "Scene: a descriptor (.json) or a glTF (.gltf, .glb)")
        ->required()
        ->check(CLI::ExistingFile);
    auto* spp = cmd->add_option("--spp", args->spp, "Samples per pixel (default: descriptor's, else 64)")
                    ->check(CLI::Range(1u, 1u << 24));
    auto* time = cmd->add_option("--time", args->seconds, "Render whole samples until SECONDS have passed (instead of --spp)")
        ->check(CLI::PositiveNumber)
        ->excludes(spp);
    cmd->add_option("--res", args->resolution, "Film size WIDTHxHEIGHT (default: descriptor's, else 512x512)");
    cmd->add_option("--seed", args->seed, "Seed of the counter-based RNG; same seed, same image (default 0)")
        ->each([args](const std::string&) { args->seedGiven = true; });
    cmd->add_option("--max-depth", args->maxDepth,
                    "Maximum bounces; 1 = direct light only (default: descriptor's, else " + std::to_string(kDefaultMaxDepth) + ")")
        ->check(CLI::Range(1u, 1024u));
    cmd->add_option("--nee", args->sampler.nee,
                    "Next-event estimation with MIS (on) or plain BSDF path tracing (off) (default on)")
        ->check(CLI::IsMember({"on", "off"}));
    cmd->add_option("--roulette", args->sampler.roulette,
                    "Russian roulette: guided (by each path's expected contribution, from the guide field's estimate "
                    "of the light a vertex sends back, with splitting where it is large; --sampler guide and ppg, "
                    "their default) or throughput (survive with max(throughput, 0.8) to bounce 16, then "
                    "throughput; every other sampler's)")
        ->check(CLI::IsMember({"guided", "throughput"}));
    cmd->add_option("--windows", args->sampler.windows,
                    "Where the sky lights the scene and the sampler uses the skeleton (guide, mis, skeleton): "
                    "next-event estimation samples the environment through the windows the skeleton found "
                    "(Bitterli et al. 2015's portals, found instead of placed), three samples in four, the rest "
                    "from the map, and a point picks the sky and the sun by what reaches it through them (the sun "
                    "only where its ray toward the sun leaves through a window, the sky by the windows' solid "
                    "angle) (on); or the map alone, lights picked by power (off); unbiased either way (default on)")
        ->check(CLI::IsMember({"on", "off"}));
    cmd->add_option("--out", args->outputs,
                    "Output image, .exr (linear float) or .png (sRGB, clamped to [0,1]); repeatable "
                    "(default: render.exr and render.png)");
    cmd->add_option("--aov", args->aovs,
                    "Also write a debug image of the skeleton guide at each pixel's first hit, beside every "
                    "--out image as NAME.AOV.EXT: importance (lobe axis toward the importance point, "
                    "0.5*(axis+1) as RGB), node (nearest skeleton node, hashed colour), c (selection "
                    "probability after the visibility test), s (lobe exponent as log2(s) / 5: 2 -> 0.2, 8 -> 0.6, 32 -> 1). "
                    "Black: no hit or no node. With --c-skel auto they show what the render ended with; with "
                    "--sampler guide or ppg, c is the learned field's selection probability at the first hit "
                    "(the only AOV they have). Repeatable")
        ->check(CLI::IsMember({"importance", "node", "c", "s"}));
    cmd->add_option("--guide-ply", args->guidePly,
                    "Also write the skeleton graph as PLY with each node's c and s as vertex properties (with "
                    "--c-skel auto: what each node learned)");
    cmd->add_option("--guide-at", args->guideAt,
                    "With --sampler guide or ppg: also write the learned guide field's distribution of directions "
                    "at world point X,Y,Z beside the prior it started from, beside every --out image as "
                    "NAME.guide.EXT; two panels over the equal-area square (x: (cos theta + 1) / 2, y: phi / 2 pi, "
                    "world axes), each as log(1 + density) scaled to its largest");
    cmd->add_option("--backend", args->backend,
                    "gpu: Vulkan compute wavefront kernels; cpu: the Embree + TBB reference, same estimator and "
                    "random numbers (default gpu)")
        ->check(CLI::IsMember({"gpu", "cpu"}));
    cmd->add_option("--bvh", args->bvhWidth,
                    "GPU backend: traverse the two-wide BVH (2), the four-wide one collapsed from it (4), or auto: "
                    "the four-wide one on a CPU device such as lavapipe, which reads its nodes through texel "
                    "buffers (1.1-1.7x faster there), the two-wide one on GPUs. The same hits and image either "
                    "way; `hollow throughput` compares their speed (default auto)")
        ->check(CLI::IsMember({"auto", "2", "4"}));
    cmd->add_option("--sampler", args->sampler.sampler, samplerHelp())->check(CLI::IsMember(samplerNames()));
    cmd->add_option("--c-skel", args->sampler.cSkel,
                    "Probability c of sampling the skeleton lobe with --sampler mis, in [0, 1], or auto: c and s "
                    "per skeleton node, learned from the render's own paths between samples (unbiased; see "
                    "README) (default: descriptor's render.c_skel, else auto)")
        ->check(CLI::Validator([](std::string& v) { return checkSkeletonProbability(v); }, "C|auto"));
    cmd->add_option("--s", args->sampler.exponent,
                    "Exponent s of the cos^s skeleton lobe (default: descriptor's render.skeleton_exponent, else 8)")
        ->check(CLI::Range(0.0f, 10000.0f));
    cmd->add_option("--skeleton-grid", args->skeletonGrid,
                    "Cells on the longest axis of the skeleton's voxel grid (default 250, the paper's corridor setting; see `hollow precompute`)")
        ->check(CLI::Range(8, 4096));
    cmd->add_option("--device", args->device, "Vulkan device index from `hollow devices` (default: best GPU)")
        ->each([args](const std::string&) { args->deviceGiven = true; });
    cmd->add_option("--max-paths-per-pass", args->maxPathsPerPass,
                    "Paths in flight per pass, copies guided roulette may split off included (17 slots per "
                    "camera path); bounds the queue buffers. A pass takes about a quarter second: part of a "
                    "sample's pixels on a large film, up to 64 samples of every pixel on a small one; the "
                    "image is the same either way (default " + std::to_string(kDefaultMaxPathsPerPass) +
                    ": 65536 camera paths of 17 slots, what a guide field render's pass holds at most)")
        ->check(CLI::Range(1024u, 1u << 24));
    cmd->add_option("--samples", args->samples,
                    "Render only the sample indices A to B - 1 (A:B), e.g. one shard of a render split across "
                    "machines; combine shards' --film files with `hollow merge`")
        ->excludes(spp)
        ->excludes(time);
    cmd->add_option("--film", args->film,
                    "Also write the film's running sums and sample range (a .film file) for --resume and `hollow "
                    "merge`. An interrupted render (SIGINT, SIGTERM) always writes one, beside the first --out "
                    "image when --film is not given");
    cmd->add_option("--checkpoint-every", args->checkpointSeconds,
                    "Every SECONDS of rendering, copy the film to the host and, with --film, write the .film "
                    "file: a Vulkan error (device lost, out of memory) then ends the render with that image "
                    "and film saved (exit 4), and a crash loses at most that much work. 0: never (default 30)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--resume", args->resume,
                    "Continue the film in this .film file (same scene and settings) up to --spp samples in all, "
                    "or to B of --samples A:B")
        ->check(CLI::ExistingFile);
    cmd->add_flag("--validate", args->validate,
                  "Enable the Vulkan validation layer; any message fails the run (exit 3). Also HOLLOW_VALIDATE=1");
    cmd->add_flag("--quiet", args->quiet, "No progress bar");
    return [args]() { return runRender(*args); };
}

}  // namespace hollow
