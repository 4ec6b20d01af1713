// `hollow throughput`: the same scenes, resolution and spp on both backends in one process, so the
// GPU/CPU ratio is measured under the same conditions.
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/commands/commands.h"
#include "app/render_job.h"
#include "scene/scene_descriptor.h"

namespace hollow {
namespace {

struct ThroughputArgs {
    std::vector<std::string> scenes;
    std::uint32_t width = 512, height = 512, spp = 8, maxDepth = 8;
    bool validate = false;
};

double mpaths(const RenderResult& r) { return double(r.stats.cameraPaths) / r.seconds * 1e-6; }

int runThroughput(const ThroughputArgs& a) {
    vk::ContextOptions options;
    options.validation = a.validate;
    vk::ScopedContext context(options);
    std::printf("%-28s %10s %10s %12s %12s %10s\n", "scene", "triangles", "spp", "gpu Mpath/s", "cpu Mpath/s",
                "gpu/cpu");
    for (const std::string& path : a.scenes) {
        Scene scene = loadSceneFile(path);
        std::vector<std::string> warnings;
        SceneTables tables = buildSceneTables(scene, warnings);
        RenderJob job;
        job.settings.width = a.width;
        job.settings.height = a.height;
        job.settings.maxDepth = a.maxDepth;
        job.settings.camera = scene.camera.value_or(defaultCamera(scene));
        job.spp = a.spp;
        job.quiet = true;
        // One warm-up sample per backend: the first GPU dispatch compiles the pipelines.
        RenderJob warmup = job;
        warmup.spp = 1;
        renderScene(&context.get(), tables, warmup);
        RenderResult gpu = renderScene(&context.get(), tables, job);
        job.backend = Backend::Cpu;
        RenderResult cpu = renderScene(nullptr, tables, job);
        std::printf("%-28s %10zu %10u %12.3f %12.3f %10.2f\n", std::filesystem::path(path).stem().c_str(),
                    tables.triangles.size(), a.spp, mpaths(gpu), mpaths(cpu), mpaths(gpu) / mpaths(cpu));
        std::fflush(stdout);
    }
    std::printf("GPU: %s; CPU: Embree + TBB on %u threads; %ux%u, max depth %u, NEE on\n",
                context.get().info.name.c_str(), std::thread::hardware_concurrency(), a.width, a.height,
                a.maxDepth);
    return context.get().validationMessages.load() ? 3 : 0;
}

}  // namespace

Action addThroughputCommand(CLI::App& app) {
    auto args = std::make_shared<ThroughputArgs>();
    CLI::App* cmd = app.add_subcommand(
        "throughput", "Benchmark: Mpaths/s of the GPU and CPU backends on the same scenes, and their ratio");
    cmd->add_option("scenes", args->scenes, "Scene descriptors or glTF files")->required()->check(CLI::ExistingFile);
    cmd->add_option("--width", args->width, "Film width (default 512)")->check(CLI::Range(1u, 16384u));
    cmd->add_option("--height", args->height, "Film height (default 512)")->check(CLI::Range(1u, 16384u));
    cmd->add_option("--spp", args->spp, "Samples per pixel per backend (default 8)")->check(CLI::Range(1u, 1u << 20));
    cmd->add_option("--max-depth", args->maxDepth, "Maximum bounces (default 8)")->check(CLI::Range(1u, 1024u));
    cmd->add_flag("--validate", args->validate, "Enable the Vulkan validation layer");
    return [args]() { return runThroughput(*args); };
}

}  // namespace hollow
