// `hollow bench`: the paper's per-scene benchmark. For each scene: a cached high-spp reference, then
// every sampler for the same rendering time in the same process, MSE against the reference along the way;
// a CSV, a convergence plot and the final images per scene, and report.md with Tables 1 and 2.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

#include "app/bench/bench_report.h"
#include "app/commands/commands.h"
#include "scene/error.h"
#include "scene/scene_descriptor.h"

namespace hollow {
namespace {

struct BenchArgs {
    std::vector<std::string> scenes;
    std::string sponza;
    bool quick = false;
    bool sweep = false;
    std::string out = "bench-out";
    std::string resolution;
    double seconds = 0.0;
    std::uint32_t referenceSpp = 0;
    int skeletonGrid = 0;
    std::string backend = "gpu";
    std::string referenceBackend = "cpu";
    std::uint32_t device = 0;
    bool deviceGiven = false;
    bool validate = false;
    std::uint32_t repeat = 1;
    std::vector<std::string> samplers;  // only these rows (and pt+nee); empty: all
};

// Full run and --quick: (resolution, seconds per sampler, reference spp, skeleton grid).
struct BenchSize {
    std::uint32_t width, height;
    double seconds;
    std::uint32_t referenceSpp;
    int skeletonGrid;
};
constexpr BenchSize kFull = {128, 128, 30.0, 4096, 250};
constexpr BenchSize kQuick = {64, 64, 3.0, 256, 96};

std::string repoScene(const std::string& name) {
    return std::string(HOLLOW_SOURCE_DIR) + "/scenes/" + name + "/" + name + ".json";
}

// A bare name is a scene of the repository's scenes/ folder; anything else is a path.
std::string resolveScene(const std::string& s) {
    return std::filesystem::exists(s) || s.find('/') != std::string::npos ? s : repoScene(s);
}

std::vector<std::string> defaultScenes(const BenchArgs& a) {
    std::vector<std::string> scenes = {repoScene("corridor-1"), repoScene("corridor-2"), repoScene("door-ajar"),
                                       repoScene("cornell-box"), repoScene("sky-room")};
    std::string sponza = a.sponza.empty() ? repoScene("sponza") : a.sponza;
    std::filesystem::path shared = std::filesystem::path(HOLLOW_SOURCE_DIR) / ".." / "shared" / "scenes";
    if (!a.sponza.empty() || std::filesystem::exists(shared / "sponza_lod4_decimated")) {
        scenes.push_back(sponza);
    } else {
        std::fprintf(stderr, "note: %s is absent; Sponza skipped (give --sponza DESCRIPTOR)\n", shared.string().c_str());
    }
    // The sky-lit interiors of ../shared/scenes (issue 17), and Sponza under sun and sky.
    const std::pair<const char*, std::string> skyLit[] = {
        {"hotel_room", repoScene("hotel-room")},
        {"dream_apartment", repoScene("dream-apartment")},
        {"sponza_lod4_decimated", (std::filesystem::path(HOLLOW_SOURCE_DIR) / "scenes" / "sponza" / "sponza-sky.json").string()}};
    for (const auto& [folder, descriptor] : skyLit) {
        if (std::filesystem::exists(shared / folder)) {
            scenes.push_back(descriptor);
        } else {
            std::fprintf(stderr, "note: %s is absent; %s skipped\n", (shared / folder).string().c_str(), descriptor.c_str());
        }
    }
    return scenes;
}

// A row of a sampler that learns a guide field, with guided roulette or by throughput.
BenchSampler fieldRow(const std::string& name, Sampler sampler, bool nee, bool guidedRoulette, float s) {
    SamplerSpec spec{sampler, nee, 0.0f, s};
    spec.guidedRoulette = guidedRoulette;
    return {name, spec};
}

// The "/trr" rows take Russian roulette by throughput instead of guided roulette, "/grr" guided roulette
// instead of by throughput: what the roulette is worth.
std::vector<BenchSampler> samplersFor(const Scene& scene, bool sweep) {
    float c = scene.settings.skeletonProbability.value_or(0.5f);
    float s = scene.settings.skeletonExponent.value_or(8.0f);
    const SamplerSpec adaptive{Sampler::Mis, true, 0.0f, s, true};
    if (!sweep) {
        std::vector<BenchSampler> samplers = {
            {"pt", {Sampler::Bsdf, false, 0.0f, s}},          {"pt+nee", {Sampler::Bsdf, true, 0.0f, s}},
            {"skeleton", {Sampler::Skeleton, false, 1.0f, s}}, {"mis", {Sampler::Mis, false, c, s}},
            {"mis+nee", {Sampler::Mis, true, c, s}},           {"auto+nee", adaptive},
            fieldRow("pt+nee/grr", Sampler::Bsdf, true, true, s),   fieldRow("guide", Sampler::Guide, false, true, s),
            fieldRow("guide+nee", Sampler::Guide, true, true, s),   fieldRow("guide+nee/trr", Sampler::Guide, true, false, s),
            fieldRow("ppg", Sampler::Ppg, false, true, s),          fieldRow("ppg+nee", Sampler::Ppg, true, true, s),
            fieldRow("ppg+nee/trr", Sampler::Ppg, true, false, s)};
        return samplers;
    }
    // Fixed (c, s) pairs against adaptive guiding, all with NEE (issue 8's sweep).
    std::vector<BenchSampler> samplers = {{"pt+nee", {Sampler::Bsdf, true, 0.0f, s}}};
    for (float sc : {0.1f, 0.25f, 0.5f, 0.75f}) {
        for (float se : {2.0f, 8.0f, 32.0f}) {
            char name[32];
            std::snprintf(name, sizeof name, "c=%g,s=%g", sc, se);
            samplers.push_back({name, {Sampler::Mis, true, sc, se}});
        }
    }
    samplers.push_back({"auto+nee", adaptive});
    return samplers;
}

// The rows --samplers names, and pt+nee, the baseline every ratio is taken against.
std::vector<BenchSampler> selectedSamplers(std::vector<BenchSampler> all, const BenchArgs& a) {
    for (const std::string& name : a.samplers) {
        if (std::none_of(all.begin(), all.end(), [&](const BenchSampler& r) { return r.name == name; })) {
            throw std::invalid_argument("--samplers " + name + ": no such row in this benchmark");
        }
    }
    if (a.samplers.empty()) return all;
    std::erase_if(all, [&](const BenchSampler& r) {
        return r.name != "pt+nee" && std::find(a.samplers.begin(), a.samplers.end(), r.name) == a.samplers.end();
    });
    return all;
}

struct BenchContext {
    BenchSize size;
    const BenchArgs* args;
    vk::Context* ctx;
};

// Equal-time relative MSE ratios vs pt+nee, against the truth, as report.md has them; and where the
// reference's noise floor is over a quarter of some run's final error, the --reference-spp that would
// bring it under (the ratios lean on the floor's subtraction there).
void printEqualTimeRatios(const SceneBench& s) {
    const SamplerRun* nee = findRun(s, "pt+nee");
    const Reference& ref = s.reference;
    std::uint32_t wanted = ref.spp;
    for (const SamplerRun& r : s.runs) {
        if (!r.curve.empty()) {
            const double floor = ref.floor.relativeMse;
            wanted = std::max(wanted, referenceSppForFloor(ref.spp, floor, errorAgainstTruth(r.curve.back().relativeMse, floor)));
        }
        if (&r == nee) continue;
        std::fprintf(stderr, "  %-10s vs pt+nee at equal time, rel. MSE against the truth: %s\n", r.sampler.name.c_str(),
                     equalTimeRatio(s, nee, r, &ConvergencePoint::relativeMse).c_str());
    }
    if (wanted > ref.spp) {
        std::fprintf(stderr, "  note: the reference's noise floor is over a quarter of a run's error; --reference-spp %u would bring it under\n",
                     wanted);
    }
}

SceneBench benchScene(const BenchContext& b, const std::string& path) {
    SceneBench result;
    result.path = path;
    result.name = std::filesystem::path(path).stem().string();
    Scene scene = loadSceneFile(path);
    std::vector<std::string> warnings;
    SceneTables tables = buildSceneTables(scene, warnings);
    for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s: %s\n", result.name.c_str(), w.c_str());

    SkeletonOptions options;
    options.voxelize.gridMax = b.size.skeletonGrid;
    result.skeleton = precomputeSkeleton(scene, options);
    warnIfCameraCutOff(result.skeleton, "--skeleton-grid");

    ConvergenceSetup setup;
    setup.tables = &tables;
    setup.ctx = b.ctx;
    setup.backend = b.args->backend == "cpu" ? Backend::Cpu : Backend::Gpu;
    setup.settings.width = b.size.width;
    setup.settings.height = b.size.height;
    setup.settings.maxDepth = scene.settings.maxDepth.value_or(kDefaultMaxDepth);
    setup.settings.camera = scene.camera.value_or(defaultCamera(scene));
    setup.skeleton = &result.skeleton;
    setup.seconds = b.size.seconds;

    ReferenceRequest request;
    request.settings = setup.settings;
    request.backend = b.args->referenceBackend == "cpu" ? Backend::Cpu : Backend::Gpu;
    request.spp = b.size.referenceSpp;
    request.directory = (std::filesystem::path(b.args->out) / "reference").string();
    request.name = result.name;
    result.reference = loadOrRenderReference(b.ctx, tables, request);
    setup.reference = &result.reference.image;
    setup.tonemap = result.reference.tonemap;
    std::fprintf(stderr, "%s: reference %u spp (%s), exposure %.3g, noise floor MSE %.3g, rel. MSE %.3g\n",
                 result.name.c_str(), result.reference.spp, result.reference.fromCache ? "cached" : "rendered",
                 result.reference.tonemap.exposure, result.reference.floor.mse8Bit, result.reference.floor.relativeMse);

    // Rounds of every sampler, one seed each: a slow spell of a shared machine hits a round, not a sampler.
    // Compiling a sampler's kernels is not part of its time.
    const std::vector<BenchSampler> samplers = selectedSamplers(samplersFor(scene, b.args->sweep), *b.args);
    for (const BenchSampler& sampler : samplers) warmUpSampler(setup, sampler);
    for (std::uint32_t round = 0; round < b.args->repeat; ++round) {
        setup.settings.seed = round;
        for (std::size_t i = 0; i < samplers.size(); ++i) {
            SamplerRun run = runConvergence(setup, samplers[i]);
            const ConvergencePoint& last = run.curve.back();
            std::string seed = round ? " (seed " + std::to_string(round) + ")" : "";
            std::fprintf(stderr, "  %-10s %6u spp in %6.2f s: MSE %8.2f, rel. MSE %.3g%s\n", samplers[i].name.c_str(),
                         last.samples, last.seconds, last.mse8Bit, last.relativeMse, seed.c_str());
            if (round == 0) {
                result.runs.push_back(std::move(run));
            } else {
                result.runs[i].repeats.push_back(last);
            }
        }
    }
    printEqualTimeRatios(result);
    return result;
}

void writeSceneOutputs(const std::string& out, const SceneBench& s) {
    std::filesystem::path dir = std::filesystem::path(out) / s.name;
    std::filesystem::create_directories(dir);
    writeConvergenceCsv((dir / "convergence.csv").string(), s);
    plotConvergence(dir.string(), s);
    writeFigure((dir / "figure.png").string(), s);
}

int runBench(const BenchArgs& a) {
    BenchSize size = a.quick ? kQuick : kFull;
    if (!a.resolution.empty()) parseResolution(a.resolution, size.width, size.height);
    if (a.seconds > 0.0) size.seconds = a.seconds;
    if (a.referenceSpp) size.referenceSpp = a.referenceSpp;
    if (a.skeletonGrid) size.skeletonGrid = a.skeletonGrid;
    std::vector<std::string> scenes;
    for (const std::string& s : a.scenes) scenes.push_back(resolveScene(s));
    if (scenes.empty()) scenes = defaultScenes(a);

    std::unique_ptr<vk::ScopedContext> context;
    std::string device = "CPU (Embree, " + std::to_string(std::thread::hardware_concurrency()) + " threads)";
    if (a.backend == "gpu" || a.referenceBackend == "gpu") {
        vk::ContextOptions options;
        options.validation = a.validate;
        if (a.deviceGiven) options.deviceIndex = a.device;
        context = std::make_unique<vk::ScopedContext>(options);
        if (a.backend == "gpu") device = context->get().info.name + " (Vulkan)";
    }
    std::filesystem::create_directories(a.out);
    BenchContext b{size, &a, context ? &context->get() : nullptr};
    std::vector<SceneBench> results;
    for (const std::string& path : scenes) {
        results.push_back(benchScene(b, path));
        writeSceneOutputs(a.out, results.back());
    }
    BenchSetup setup{device, size.width, size.height, size.seconds, size.referenceSpp, a.referenceBackend,
                     size.skeletonGrid, a.repeat};
    std::string report = (std::filesystem::path(a.out) / "report.md").string();
    writeReport(report, setup, results);
    std::fprintf(stderr, "wrote %s\n", report.c_str());
    if (std::uint32_t n = context ? context->get().validationMessages.load() : 0u) {
        std::fprintf(stderr, "error: %u Vulkan validation messages\n", n);
        return 3;
    }
    return 0;
}

}  // namespace

Action addBenchCommand(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "The paper's per-scene benchmark: time to reach an MSE for each sampler, Tables 1 and 2, plots");
    cmd->add_option("scenes", args->scenes,
                    "Scene names from scenes/ or descriptor paths (default: corridor-1 corridor-2 door-ajar cornell-box "
                    "sky-room, and sponza, hotel-room, dream-apartment and sponza-sky when ../shared/scenes is present)");
    cmd->add_option("--sponza", args->sponza, "Sponza descriptor to add to the default scenes")->check(CLI::ExistingFile);
    cmd->add_flag("--quick", args->quick,
                  "Small run for checks: 64x64, 3 s per sampler, 256-spp references, skeleton grid 96 (full: 128x128, "
                  "30 s, 4096 spp, 250)");
    cmd->add_flag("--sweep", args->sweep,
                  "Instead of the five samplers: pt+nee, skeleton guiding with NEE at fixed c in {0.1, 0.25, 0.5, "
                  "0.75} x s in {2, 8, 32}, and auto+nee, with a table of equal-time MSE ratios vs pt+nee");
    cmd->add_option("--repeat", args->repeat,
                    "Run every sampler N times, in N rounds with seeds 0 to N-1; equal-time ratios are then the "
                    "geometric mean of the rounds' ratios, with their range (default 1)")
        ->check(CLI::Range(1u, 100u));
    cmd->add_option("--samplers", args->samplers,
                    "Only these rows, by the names the report gives them (pt+nee, the baseline, always runs); "
                    "e.g. --samplers pt,guide+nee")
        ->delimiter(',');
    cmd->add_option("--out", args->out, "Output folder (default bench-out); references are cached in OUT/reference");
    cmd->add_option("--res", args->resolution, "Film size WIDTHxHEIGHT (overrides the run size)");
    cmd->add_option("--time", args->seconds, "Rendering seconds per sampler (overrides the run size)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--reference-spp", args->referenceSpp, "Samples per pixel of the references (overrides the run size)")
        ->check(CLI::Range(2u, 1u << 24));
    cmd->add_option("--skeleton-grid", args->skeletonGrid, "Cells on the skeleton grid's longest axis (overrides)")
        ->check(CLI::Range(8, 4096));
    cmd->add_option("--backend", args->backend, "Backend of the timed runs: gpu (Vulkan) or cpu (default gpu)")
        ->check(CLI::IsMember({"gpu", "cpu"}));
    cmd->add_option("--reference-backend", args->referenceBackend,
                    "Backend of the references: cpu (Embree, an independent implementation; the default) or gpu")
        ->check(CLI::IsMember({"gpu", "cpu"}));
    cmd->add_option("--device", args->device, "Vulkan device index from `hollow devices` (default: best GPU)")
        ->each([args](const std::string&) { args->deviceGiven = true; });
    cmd->add_flag("--validate", args->validate, "Enable the Vulkan validation layer; any message fails the run (exit 3)");
    return [args]() { return runBench(*args); };
}

}  // namespace hollow
