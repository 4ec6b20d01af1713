// `hollow precompute` (the skeleton stage's statistics, time and memory) and `hollow skeleton` (the graph
// and importance points as PLY).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/commands/commands.h"
#include "app/render_job.h"
#include "app/skeleton_overlay.h"
#include "app/skeleton_ply.h"
#include "scene/scene_descriptor.h"
#include "skeleton/skeleton_cache.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {
namespace {

struct SkeletonArgs {
    std::string scene;
    int gridMax = 500;
    float voxelSize = 0.0f;
    int dilation = 1;
    int skeletonScale = 0;
    bool noCache = false;
    std::string cacheDir = defaultCacheDirectory();
    bool json = false;
    std::string plyOut;
    std::string importanceOut;
    std::string pngOut;
    std::uint32_t pngSpp = 16;
};

void addGridOptions(CLI::App* cmd, SkeletonArgs& a) {
    cmd->add_option("scene", a.scene, "Scene descriptor (.json) or glTF")->required()->check(CLI::ExistingFile);
    auto* grid = cmd->add_option("--grid-max", a.gridMax, "Cells on the longest axis (default 500, the paper's Sponza)")
                     ->check(CLI::Range(8, 4096));
    cmd->add_option("--voxel-size", a.voxelSize, "Cell size in scene units, instead of --grid-max")
        ->check(CLI::PositiveNumber)
        ->excludes(grid);
    cmd->add_option("--dilation", a.dilation, "Thicken surfaces by this many cells to close cracks in non-watertight meshes (default 1); fewer where that many would cut the camera off the light's void (a doorway narrower than about two cells) and fewer would not")
        ->check(CLI::Range(0, 4));
    cmd->add_option("--skeleton-scale", a.skeletonScale,
                    "Thin on a grid this many times coarser (default: 2 above 300 cells on the longest side, else 1)")
        ->check(CLI::Range(1, 4));
    cmd->add_flag("--no-cache", a.noCache, "Recompute even when a valid cached result exists (and do not store it)");
    cmd->add_option("--cache-dir", a.cacheDir,
                    "Cache folder (default $HOLLOW_CACHE_DIR, else $XDG_CACHE_HOME/hollow, else ~/.cache/hollow)");
}

SkeletonPrecompute run(const SkeletonArgs& a, const Scene& scene) {
    SkeletonOptions options;
    options.voxelize.gridMax = a.gridMax;
    options.voxelize.voxelSize = a.voxelSize;
    options.voxelize.dilation = a.dilation;
    options.skeletonScale = a.skeletonScale;
    std::string status;
    SkeletonPrecompute r = a.noCache ? precomputeSkeleton(scene, options)
                                     : cachedSkeleton(scene, options, a.cacheDir, status);
    if (!a.noCache) std::fprintf(stderr, "skeleton: %s\n", status.c_str());
    warnIfCameraCutOff(r, "--grid-max");
    return r;
}

// windows: those of the portals the sky shows through (the same rectangles, perhaps turned over).
nlohmann::json portalReport(const SkeletonPortals& p, const std::vector<SkeletonPortal>& windows) {
    nlohmann::json portals = nlohmann::json::array();
    for (std::size_t i = 0; i < p.portals.size(); ++i) {
        const SkeletonPortal& q = p.portals[i];
        const glm::vec3 centre = q.corner + 0.5f * (q.edgeU + q.edgeV);
        const bool window = std::any_of(windows.begin(), windows.end(), [&](const SkeletonPortal& w) {
            return w.openingNode == q.openingNode && w.corner == q.corner;
        });
        portals.push_back({{"centre", {centre.x, centre.y, centre.z}},
                           {"size", {glm::length(q.edgeU), glm::length(q.edgeV)}},
                           {"opening_node", q.openingNode},
                           {"window", window},
                           {"nodes", std::count(p.portalOfNode.begin(), p.portalOfNode.end(), std::uint32_t(i))}});
    }
    return portals;
}

nlohmann::json report(const SkeletonPrecompute& r) {
    nlohmann::json stages = nlohmann::json::array();
    double total = 0.0;
    for (const StageReport& s : r.stages) {
        stages.push_back({{"stage", s.name}, {"seconds", s.seconds}, {"bytes", s.bytes}});
        total += s.seconds;
    }
    return {{"grid", {r.grid.size.x, r.grid.size.y, r.grid.size.z}},
            {"cell_size", r.grid.cellSize},
            {"grid_note", r.grid.note},
            {"light", r.light.description},
            {"lights_in_scene", r.light.lightCount},
            {"dilation", r.dilation},
            {"camera_cut_off", r.cameraCutOff},
            {"void_cells", r.voidCells},
            {"dropped_void_components", r.droppedComponents},
            {"skeleton_voxels", r.skeletonVoxels},
            {"thinning_rounds", r.thinningRounds},
            {"cavity_punctures", r.punctures},
            {"skeleton_scale", r.skeletonScale},
            {"coarse_dropped_components", r.coarseDroppedComponents},
            {"nodes", r.graph.nodes.size()},
            {"edges", r.graph.edges.size()},
            {"components", r.graph.components},
            {"independent_cycles", r.graph.cycles()},
            {"nearest_node_grid_bytes", r.nearestNodeBricks.bytes()},
            {"nearest_node_uniform_blocks", r.nearestNodeBricks.uniformBlocks},
            {"nearest_node_uniform_bricks", r.nearestNodeBricks.uniformBricks},
            {"nearest_node_mixed_bricks", r.nearestNodeBricks.mixedBricks},
            {"visibility_tests", r.importance.visibilityTests},
            {"portals", portalReport(r.portals, r.windows)},
            {"window_coverage", r.windowCoverage},
            {"stages", stages},
            {"total_seconds", total}};
}

void printReport(const nlohmann::json& j) {
    std::printf("grid %dx%dx%d (cell %.4g), light: %s (%zu lights in the scene; the most powerful is used)\n",
                j["grid"][0].get<int>(), j["grid"][1].get<int>(), j["grid"][2].get<int>(),
                j["cell_size"].get<double>(), j["light"].get<std::string>().c_str(),
                j["lights_in_scene"].get<std::size_t>());
    if (!j["grid_note"].get<std::string>().empty()) {
        std::printf("note: %s\n", j["grid_note"].get<std::string>().c_str());
    }
    std::printf("void cells %zu (%zu unreachable void components dropped), skeleton voxels %zu, %d rounds, "
                "%zu cavity punctures\n",
                j["void_cells"].get<std::size_t>(), j["dropped_void_components"].get<std::size_t>(),
                j["skeleton_voxels"].get<std::size_t>(), j["thinning_rounds"].get<int>(),
                j["cavity_punctures"].get<std::size_t>());
    std::printf("surfaces dilated by %d cells%s\n", j["dilation"].get<int>(),
                j["camera_cut_off"].get<bool>() ? "; the camera is not in the light's void (see the render's warning)" : "");
    std::printf("skeleton computed at 1/%d resolution (%zu void pieces cut off by coarsening)\n",
                j["skeleton_scale"].get<int>(), j["coarse_dropped_components"].get<std::size_t>());
    std::printf("graph: %zu nodes, %zu edges, %u components, %lld independent cycles\n",
                j["nodes"].get<std::size_t>(), j["edges"].get<std::size_t>(), j["components"].get<unsigned>(),
                static_cast<long long>(j["independent_cycles"].get<std::int64_t>()));
    std::printf("nearest-node grid as uploaded: %.2f MB (%zu one-node 16^3 blocks; in the others %zu one-node 4^3 "
                "bricks, %zu mixed)\n",
                double(j["nearest_node_grid_bytes"].get<std::size_t>()) / 1e6, j["nearest_node_uniform_blocks"].get<std::size_t>(),
                j["nearest_node_uniform_bricks"].get<std::size_t>(), j["nearest_node_mixed_bricks"].get<std::size_t>());
    for (const auto& p : j["portals"]) {
        std::printf("portal at (%.3g, %.3g, %.3g), %.3g x %.3g, the opening of %zu nodes%s\n", p["centre"][0].get<double>(),
                    p["centre"][1].get<double>(), p["centre"][2].get<double>(), p["size"][0].get<double>(),
                    p["size"][1].get<double>(), p["nodes"].get<std::size_t>(),
                    p["window"].get<bool>() ? "; a window: the sky's light samples go through it" : "");
    }
    if (!j["portals"].empty() && j.contains("window_coverage")) {
        std::printf("of the rays from the nodes inside that reach the sky, %.0f %% leave through a window\n",
                    100.0 * j["window_coverage"].get<double>());
    }
    for (const auto& s : j["stages"]) {
        std::printf("  %-20s %8.3f s %10.1f MB\n", s["stage"].get<std::string>().c_str(), s["seconds"].get<double>(),
                    double(s["bytes"].get<std::size_t>()) / 1e6);
    }
    std::printf("  %-20s %8.3f s\n", "total", j["total_seconds"].get<double>());
}

void writeOverlay(const SkeletonArgs& a, const Scene& scene, const SkeletonPrecompute& r) {
    std::vector<std::string> warnings;
    SceneTables tables = buildSceneTables(scene, warnings);
    RenderJob job;
    job.backend = Backend::Cpu;
    job.spp = a.pngSpp;
    job.quiet = true;
    job.settings.width = scene.settings.width.value_or(512);
    job.settings.height = scene.settings.height.value_or(512);
    job.settings.maxDepth = scene.settings.maxDepth.value_or(kDefaultMaxDepth);
    job.settings.camera = scene.camera.value_or(defaultCamera(scene));
    Image image = filmMean(renderScene(nullptr, tables, job).film);
    drawSkeletonOverlay(image, job.settings, r.graph, a.importanceOut.empty() ? nullptr : &r.importance.points);
    writeImage(a.pngOut, image);
    std::printf("wrote %s\n", a.pngOut.c_str());
}

}  // namespace

void warnIfCameraCutOff(const SkeletonPrecompute& skeleton, const char* gridFlag) {
    if (!skeleton.cameraCutOff) return;
    std::fprintf(stderr,
                 "warning: the camera is not in the void the light reaches on the skeleton's grid (a passage on the "
                 "way is narrower than about a cell, or there is none): the skeleton leads nowhere near what the "
                 "camera sees; a finer %s may open it\n",
                 gridFlag);
}

Action addPrecomputeCommand(CLI::App& app) {
    auto args = std::make_shared<SkeletonArgs>();
    CLI::App* cmd = app.add_subcommand("precompute", "Build the void's skeleton, nearest-node grid and importance "
                                                     "points; print sizes, time and memory per stage");
    addGridOptions(cmd, *args);
    cmd->add_flag("--json", args->json, "Print the report as JSON");
    return [args]() {
        nlohmann::json j = report(run(*args, loadSceneFile(args->scene)));
        if (args->json) {
            std::printf("%s\n", j.dump(2).c_str());
        } else {
            printReport(j);
        }
        return 0;
    };
}

Action addSkeletonCommand(CLI::App& app) {
    auto args = std::make_shared<SkeletonArgs>();
    CLI::App* cmd = app.add_subcommand("skeleton", "Write the skeleton graph (and node -> importance point segments) as PLY");
    addGridOptions(cmd, *args);
    cmd->add_option("--out", args->plyOut, "Graph as PLY: vertices x y z, edges vertex1 vertex2")->required();
    cmd->add_option("--importance", args->importanceOut, "Segments node -> importance point as PLY");
    cmd->add_option("--png", args->pngOut,
                    "Draw the graph (yellow), and with --importance the node -> importance point segments "
                    "(cyan), over a CPU render of the scene through its camera");
    cmd->add_option("--png-spp", args->pngSpp, "Samples per pixel of that render (default 16)")
        ->check(CLI::Range(1u, 4096u));
    return [args]() {
        Scene scene = loadSceneFile(args->scene);
        SkeletonPrecompute r = run(*args, scene);
        std::vector<glm::vec3> positions;
        for (const SkeletonNode& n : r.graph.nodes) positions.push_back(n.position);
        std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
        for (const SkeletonEdge& e : r.graph.edges) edges.push_back({e.a, e.b});
        writePly(args->plyOut, positions, edges);
        std::printf("wrote %s: %zu nodes, %zu edges\n", args->plyOut.c_str(), positions.size(), edges.size());
        if (!args->importanceOut.empty()) {
            std::vector<glm::vec3> v;
            std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
            for (std::size_t i = 0; i < positions.size(); ++i) {
                segments.push_back({std::uint32_t(v.size()), std::uint32_t(v.size() + 1)});
                v.push_back(positions[i]);
                v.push_back(r.importance.points[i]);
            }
            writePly(args->importanceOut, v, segments);
            std::printf("wrote %s\n", args->importanceOut.c_str());
        }
        if (!args->pngOut.empty()) {
            writeOverlay(*args, scene, r);
        }
        return 0;
    };
}

}  // namespace hollow
