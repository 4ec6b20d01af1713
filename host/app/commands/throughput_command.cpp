// `hollow throughput`: the same scenes, resolution and spp on both backends in one process, so the
// GPU/CPU ratio is measured under the same conditions. Paths/s are whole renders (traversal and
// shading); rays/s are closest-hit and shadow rays per second of traversal alone: the intersect_closest
// and trace_shadow_rays kernels' time on the GPU, the time in Embree's calls on the CPU (summed over its
// threads, divided by their count). Both backends trace the same estimator's rays from the same random
// numbers, so the ray sets are alike (their counts are printed). The GPU renders twice, through the BVH
// `hollow render` traverses by default (four-wide on a CPU device, two-wide on GPUs) and through the
// other one, and the last columns compare their traversal.
// A second table compares the host's BVH build with Embree's rtcBuildBVH on the same triangles: seconds
// and the trees' SAH costs (embree_bvh_build.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/commands/commands.h"
#include "app/render_job.h"
#include "gpu/kernels.h"
#include "scene/embree_bvh_build.h"
#include "scene/scene_descriptor.h"

namespace hollow {
namespace {

struct ThroughputArgs {
    std::vector<std::string> scenes;
    std::uint32_t width = 512, height = 512, spp = 8, maxDepth = 8;
    bool validate = false;
};

double mpaths(const RenderResult& r) { return double(r.stats.cameraPaths) / r.seconds * 1e-6; }

double traceRays(const RenderResult& r) { return double(r.stats.rays + r.stats.shadowRays); }

// Closest-hit and shadow rays per second of traversal (see the file comment).
double gpuTraversalMrays(const RenderResult& r) {
    const std::vector<double>& k = r.stats.kernelSeconds;
    double seconds = k.size() == kKernelCount ? k[kIntersectClosest] + k[kTraceShadowRays] : 0.0;
    return seconds > 0.0 ? traceRays(r) / seconds * 1e-6 : 0.0;
}

double cpuTraversalMrays(const RenderResult& r, unsigned threads) {
    double seconds = r.stats.traversalThreadSeconds / double(threads);
    return seconds > 0.0 ? traceRays(r) / seconds * 1e-6 : 0.0;
}

// Our binned-SAH build against Embree's, on one thread and on all: seconds, and SAH cost (lower: a tree
// rays cross more cheaply).
void printBuildComparison(const std::vector<std::string>& scenes, unsigned threads) {
    std::printf("\n%-20s %9s %10s %9s %14s %12s %13s %12s\n", "scene", "triangles", "ours ms", "ours SAH",
                "embree 1 th ms", "embree SAH", "embree all ms", "ours/embree");
    for (const std::string& path : scenes) {
        Scene scene = loadSceneFile(path);
        const Bvh ours = buildBvh(scene);
        const EmbreeBvh single = buildBvhWithEmbree(scene, 1), all = buildBvhWithEmbree(scene, 0);
        const double embreeSah = bvhSahCost(single.nodes);
        std::printf("%-20s %9zu %10.3f %9.2f %14.3f %12.2f %13.3f %12.2f\n", std::filesystem::path(path).stem().c_str(),
                    scene.triangleCount(), 1e3 * ours.stats.seconds, ours.stats.sahCost, 1e3 * single.seconds, embreeSah,
                    1e3 * all.seconds, single.seconds > 0.0 ? ours.stats.seconds / single.seconds : 0.0);
    }
    std::printf("BVH build on the host: ours (binned SAH, 16 bins, one thread) against Embree's rtcBuildBVH (medium "
                "quality: binned SAH) with the same costs, leaf size (%u) and depth bound, on 1 and on %u threads; "
                "ours/embree: build time on one thread each; SAH: expected cost of a ray in triangle tests\n",
                kMaxLeafTriangles, threads);
}

int runThroughput(const ThroughputArgs& a) {
    vk::ContextOptions options;
    options.validation = a.validate;
    vk::ScopedContext context(options);
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::printf("%-20s %9s %5s %11s %11s %7s %9s %9s %11s %11s %7s %4s %12s %11s\n", "scene", "triangles", "spp",
                "gpu Mpath/s", "cpu Mpath/s", "gpu/cpu", "gpu Mray", "cpu Mray", "gpu Mray/s", "cpu Mray/s", "gpu/cpu",
                "bvh", "other Mray/s", "other/bvh");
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
        const bool wide = gpu.deviceScene && gpu.deviceScene->wideBvh;
        RenderJob other = job;
        other.settings.bvh = warmup.settings.bvh = wide ? BvhWidth::Two : BvhWidth::Four;
        renderScene(&context.get(), tables, warmup);
        const double otherRays = gpuTraversalMrays(renderScene(&context.get(), tables, other));
        job.backend = Backend::Cpu;
        RenderResult cpu = renderScene(nullptr, tables, job);
        job.settings.timeTraversal = true;  // apart: the clock calls would slow the render measured above
        RenderResult cpuTimed = renderScene(nullptr, tables, job);
        const double gpuRays = gpuTraversalMrays(gpu), cpuRays = cpuTraversalMrays(cpuTimed, threads);
        std::printf("%-20s %9zu %5u %11.3f %11.3f %7.2f %9.4f %9.4f %11.2f %11.2f %7.2f %4u %12.2f %11.2f\n",
                    std::filesystem::path(path).stem().c_str(), tables.triangles.size(), a.spp, mpaths(gpu),
                    mpaths(cpu), mpaths(gpu) / mpaths(cpu), traceRays(gpu) * 1e-6, traceRays(cpuTimed) * 1e-6,
                    gpuRays, cpuRays, cpuRays > 0.0 ? gpuRays / cpuRays : 0.0, wide ? 4u : 2u, otherRays,
                    gpuRays > 0.0 ? otherRays / gpuRays : 0.0);
        std::fflush(stdout);
    }
    std::printf("GPU: %s; CPU: Embree + TBB on %u threads; %ux%u, max depth %u, NEE on. Mpath/s: whole renders; "
                "Mray: closest-hit + shadow rays traced; Mray/s: those rays per second of traversal alone "
                "(GPU: intersect_closest + trace_shadow_rays kernel time; CPU: time in Embree calls / threads); "
                "gpu columns: the BVH hollow render traverses by default (bvh: its width), other: the same "
                "render through the other one\n",
                context.get().info.name.c_str(), threads, a.width, a.height, a.maxDepth);
    printBuildComparison(a.scenes, threads);
    return context.get().validationMessages.load() ? 3 : 0;
}

}  // namespace

Action addThroughputCommand(CLI::App& app) {
    auto args = std::make_shared<ThroughputArgs>();
    CLI::App* cmd = app.add_subcommand(
        "throughput", "Benchmark: Mpaths/s of the GPU and CPU backends on the same scenes, and rays/s of their "
                      "traversal alone (kernels vs Embree), with the GPU/CPU ratios");
    cmd->add_option("scenes", args->scenes, "Scene descriptors or glTF files")->required()->check(CLI::ExistingFile);
    cmd->add_option("--width", args->width, "Film width (default 512)")->check(CLI::Range(1u, 16384u));
    cmd->add_option("--height", args->height, "Film height (default 512)")->check(CLI::Range(1u, 16384u));
    cmd->add_option("--spp", args->spp, "Samples per pixel per backend (default 8)")->check(CLI::Range(1u, 1u << 20));
    cmd->add_option("--max-depth", args->maxDepth, "Maximum bounces (default 8)")->check(CLI::Range(1u, 1024u));
    cmd->add_flag("--validate", args->validate, "Enable the Vulkan validation layer");
    return [args]() { return runThroughput(*args); };
}

}  // namespace hollow
