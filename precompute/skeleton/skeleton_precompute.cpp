#include "skeleton/skeleton_precompute.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>

#include "scene/environment_distribution.h"
#include "shared/equirect.h"
#include "skeleton/distance_transform.h"
#include "skeleton/windows.h"
#include "scene/embree_scene.h"
#include "scene/error.h"
#include "shared/sampling.h"

namespace hollow {
namespace {

class Stopwatch {
public:
    double lap() {
        auto now = std::chrono::steady_clock::now();
        double s = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return s;
    }

private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// The void at 1/scale resolution: a coarse cell is void only if all its fine cells are, so a coarse void
// path is a fine void path and walls never open.
ByteGrid coarsenVoid(const ByteGrid& fine, int scale) {
    ByteGrid coarse;
    coarse.shape.origin = fine.shape.origin;
    coarse.shape.cellSize = fine.shape.cellSize * float(scale);
    coarse.shape.size = (fine.shape.size + scale - 1) / scale;
    coarse.cells.assign(coarse.shape.cellCount(), 0);
    for (int z = 1; z < coarse.shape.size.z - 1; ++z)
        for (int y = 1; y < coarse.shape.size.y - 1; ++y)
            for (int x = 1; x < coarse.shape.size.x - 1; ++x) {
                bool all = true;
                for (int k = 0; k < scale * scale * scale && all; ++k) {
                    glm::ivec3 f = glm::ivec3(x, y, z) * scale + glm::ivec3(k % scale, (k / scale) % scale, k / (scale * scale));
                    all = fine.shape.contains(f) && fine.at(f.x, f.y, f.z);
                }
                coarse.at(x, y, z) = all ? 1 : 0;
            }
    return coarse;
}

// Coarsening can pinch narrow passages shut; keep the coarse component of the light, as for the fine void.
VoidInfo keepLightComponent(const ByteGrid& coarseVoid, glm::vec3 light, const std::string& file) {
    ByteGrid solid = coarseVoid;
    for (std::uint8_t& c : solid.cells) c = c ? 0 : 1;
    return reachableVoid(solid, light, 4, file);
}

// Whether a void cell lies within `radius` cells of p (the camera may sit within a dilated wall's cells);
// nullopt where p is outside the grid (the Cornell box's camera looks in from outside its bounds).
std::optional<bool> voidNear(const ByteGrid& voidCells, glm::vec3 p, int radius) {
    if (!voidCells.shape.contains(voidCells.shape.cellOf(p))) return std::nullopt;
    return nearestCellHolding(voidCells, p, radius, 1).x >= 0;
}

struct LitVoid {
    VoidInfo info;
    int dilation = 0;
    bool cameraCutOff = false;
    std::size_t solidBytes = 0;
    double voxelizeSeconds = 0.0, floodSeconds = 0.0;  // of every dilation tried
};

// Voxelizes with dilation d and floods the void from the light.
LitVoid voidWithDilation(const Scene& scene, const GridShape& grid, glm::vec3 light, int d) {
    Stopwatch clock;
    LitVoid r;
    r.dilation = d;
    ByteGrid solid = voxelizeSurfaces(scene, grid, d);
    r.solidBytes = solid.cells.size();
    r.voxelizeSeconds = clock.lap();
    r.info = reachableVoid(solid, light, 4 + d, scene.sourceFile);
    r.floodSeconds = clock.lap();
    if (scene.camera) {
        r.cameraCutOff = voidNear(r.info.voidCells, scene.camera->position, d + 1) == false;
    }
    return r;
}

// The void the light reaches, with the asked dilation, or the largest smaller one that leaves the camera in
// it: dilation closes the cracks of leaky meshes, and with them doorways narrower than about two cells
// (door-ajar's 10 cm slit at 250 cells), which cut the camera's room off the light's void and leave a
// skeleton of the lit room alone. Where no dilation joins them, the asked one stands, and cameraCutOff says so.
LitVoid litVoid(const Scene& scene, const GridShape& grid, glm::vec3 light, int dilation) {
    LitVoid asked = voidWithDilation(scene, grid, light, dilation);
    for (int d = dilation - 1; asked.cameraCutOff && d >= 0; --d) {
        LitVoid tried = voidWithDilation(scene, grid, light, d);
        asked.voxelizeSeconds += tried.voxelizeSeconds;
        asked.floodSeconds += tried.floodSeconds;
        if (!tried.cameraCutOff) {
            tried.voxelizeSeconds = asked.voxelizeSeconds;
            tried.floodSeconds = asked.floodSeconds;
            return tried;
        }
    }
    return asked;
}

// Graph nodes found on the coarse grid point at a fine void cell of their block (all of them are void).
void refineNodes(SkeletonGraph& graph, const GridShape& coarse, const GridShape& fine, int scale) {
    for (SkeletonNode& n : graph.nodes) {
        glm::ivec3 f = coarse.coords(n.voxel) * scale;
        n.voxel = std::uint32_t(fine.index(f.x, f.y, f.z));
    }
}

// The nodes' positions within the scene's bounds: the points the windows are seen from.
std::vector<glm::vec3> nodesInside(const SkeletonGraph& graph, const Bounds& inside) {
    std::vector<glm::vec3> points;
    for (const SkeletonNode& n : graph.nodes) {
        if (glm::all(glm::greaterThan(n.position, inside.min)) && glm::all(glm::lessThan(n.position, inside.max))) {
            points.push_back(n.position);
        }
    }
    return points;
}

struct EmitterGroup {
    double power = 0.0;
    glm::dvec3 weightedCentre{0.0};
    glm::dvec3 normal{0.0};
    double area = 0.0;
};

// Where the lights at infinity come from: toward the sun, else the environment's luminance-weighted
// mean direction, else straight up.
glm::vec3 towardInfiniteLights(const Scene& scene) {
    if (scene.sun) {
        return -scene.sun->direction;
    }
    glm::dvec3 mean(0.0);
    const EnvironmentMap& map = *scene.environment;
    gpu::SceneLights placement{};
    placement.environmentRotation = map.rotation;
    for (std::uint32_t y = 0; y < map.height; ++y) {
        for (std::uint32_t x = 0; x < map.width; ++x) {
            glm::vec2 uv((x + 0.5f) / float(map.width), (y + 0.5f) / float(map.height));
            double w = gpu::luminance(map.radiance[std::size_t(y) * map.width + x]) * std::sin(HOLLOW_PI * uv.y);
            mean += w * glm::dvec3(gpu::environmentDirection(placement, uv));
        }
    }
    return glm::length(mean) > 1e-9 * (1.0 + glm::length(mean)) ? glm::vec3(glm::normalize(mean)) : glm::vec3(0, 1, 0);
}

// The outside, as the skeleton's light: a point `offset` beyond the scene's bounds toward the lights at
// infinity. The void is flooded from it, so it holds the space around the scene and, through the
// openings, the rooms the sky lights; importance points and guide priors then lead to the windows.
glm::vec3 outsidePoint(const Scene& scene, float offset) {
    Bounds b = sceneBounds(scene);
    glm::vec3 toward = towardInfiniteLights(scene);
    glm::vec3 half = 0.5f * b.extent() + glm::vec3(offset);
    float t = 3.4e38f;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(toward[i]) > 1e-6f) t = std::min(t, half[i] / std::abs(toward[i]));
    }
    return b.center() + toward * t;
}

// What the lights at infinity send through a disk the size of the scene, in the emitter groups' units
// (area x luminance): the environment's integral and the sun's irradiance times the disk's area / pi.
double infinitePower(const Scene& scene) {
    double radiance = scene.environment ? environmentLuminanceIntegral(*scene.environment) / HOLLOW_PI : 0.0;
    radiance += scene.sun ? gpu::luminance(scene.sun->irradiance) / HOLLOW_PI : 0.0;
    float r = 0.5f * glm::length(sceneBounds(scene).extent());
    return HOLLOW_PI * r * r * radiance;
}

}  // namespace

PrimaryLight primaryLight(const Scene& scene, float offset) {
    std::map<std::uint32_t, EmitterGroup> groups;
    for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
        const Material& m = scene.materials[scene.triangleMaterials[t]];
        float lum = gpu::luminance(m.emission);
        if (!(lum > 0.0f)) continue;
        glm::vec3 a = scene.positions[3 * t], b = scene.positions[3 * t + 1], c = scene.positions[3 * t + 2];
        glm::vec3 n = glm::cross(b - a, c - a);
        double area = 0.5 * glm::length(n);
        EmitterGroup& g = groups[scene.triangleMaterials[t]];
        g.power += area * lum;
        g.area += area;
        g.weightedCentre += glm::dvec3((a + b + c) / 3.0f) * area;
        g.normal += glm::dvec3(n);
    }
    PrimaryLight best;
    double bestPower = -1.0;
    for (const auto& [material, g] : groups) {
        if (g.power > bestPower) {
            bestPower = g.power;
            glm::vec3 n = glm::length(g.normal) > 0.0 ? glm::vec3(glm::normalize(g.normal)) : glm::vec3(0.0f);
            best.position = glm::vec3(g.weightedCentre / g.area) + offset * n;
            best.description = "emissive material '" + scene.materials[material].name + "'";
        }
    }
    for (const PunctualLight& l : scene.punctualLights) {
        if (l.type == PunctualType::Directional) continue;
        double power = 4.0 * HOLLOW_PI * gpu::luminance(l.intensity);
        if (power > bestPower) {
            bestPower = power;
            best.position = l.position;
            best.description = "punctual light '" + l.name + "'";
        }
    }
    best.lightCount = groups.size() + scene.punctualLights.size();
    if ((scene.environment || scene.sun) && infinitePower(scene) > bestPower) {
        best.lightCount += (scene.environment ? 1 : 0) + (scene.sun ? 1 : 0);
        best.position = outsidePoint(scene, offset);
        best.description = "the outside (the sky: environment or sun)";
        best.outside = true;
        return best;
    }
    if (bestPower < 0.0) {
        throw InputError(scene.sourceFile, "lights",
                         "the skeleton needs a light with a position (an emissive surface, a point or a spot light) "
                         "or lights at infinity (an environment or a sun)");
    }
    return best;
}

SkeletonPrecompute precomputeSkeleton(const Scene& scene, const SkeletonOptions& options) {
    SkeletonPrecompute r;
    Stopwatch clock;
    // A scene lit from outside gets room around it for the outside, whose middle is the light.
    VoxelizeOptions voxelize = options.voxelize;
    const bool outside = primaryLight(scene, 0.0f).outside;
    if (outside) voxelize.padding = std::max(voxelize.padding, kOutsidePadding);
    r.grid = makeGridShape(scene, voxelize);
    r.light = primaryLight(scene, (outside ? 0.5f * float(voxelize.padding) : 1.5f) * r.grid.cellSize);
    LitVoid lit = litVoid(scene, r.grid, r.light.position, options.voxelize.dilation);
    clock.lap();  // litVoid timed its own stages, over every dilation it tried
    VoidInfo& v = lit.info;
    r.dilation = lit.dilation;
    r.cameraCutOff = lit.cameraCutOff;
    r.voidCells = v.voidCount;
    r.droppedComponents = v.droppedComponents;
    r.stages.push_back({"voxelize", lit.voxelizeSeconds, lit.solidBytes});
    r.stages.push_back({"void flood fill", lit.floodSeconds, v.voidCells.cells.size()});

    r.skeletonScale = options.skeletonScale > 0 ? options.skeletonScale
                                                : (std::max({r.grid.size.x, r.grid.size.y, r.grid.size.z}) > 300 ? 2 : 1);
    ByteGrid skeletonVoid = v.voidCells;
    glm::ivec3 skeletonSeed = v.seed;
    if (r.skeletonScale > 1) {
        VoidInfo coarse = keepLightComponent(coarsenVoid(v.voidCells, r.skeletonScale), r.light.position, scene.sourceFile);
        r.coarseDroppedComponents = coarse.droppedComponents;
        skeletonVoid = std::move(coarse.voidCells);
        skeletonSeed = coarse.seed;
    }
    // The outside's cell stays, so the skeleton runs from the rooms out through their openings.
    std::vector<std::size_t> anchors;
    if (r.light.outside) {
        anchors.push_back(skeletonVoid.shape.index(skeletonSeed.x, skeletonSeed.y, skeletonSeed.z));
    }
    std::vector<float> d2 = squaredDistanceToSolid(skeletonVoid);
    r.stages.push_back({"distance transform", clock.lap(), d2.size() * sizeof(float)});

    SimplePointTable table;
    ThinningResult k = thinToCurves(skeletonVoid, d2, table, options.thinning, anchors);
    r.skeletonVoxels = k.voxels;
    r.thinningRounds = k.rounds;
    r.punctures = k.punctures;
    // State byte, gate and birth (u16), radius (f32) per cell, plus the lazily touched table pages.
    r.stages.push_back({"curve thinning", clock.lap(), d2.size() * 9});

    r.graph = buildSkeletonGraph(k.skeleton, d2, options.nodeSpacing);
    if (r.skeletonScale > 1) {
        refineNodes(r.graph, skeletonVoid.shape, r.grid, r.skeletonScale);
    }
    r.stages.push_back({"graph", clock.lap(), r.graph.nodes.size() * sizeof(SkeletonNode) +
                                                  r.graph.edges.size() * sizeof(SkeletonEdge)});
    if (r.graph.nodes.empty()) {
        throw InputError(scene.sourceFile, "skeleton", "the void reachable from the light has no skeleton");
    }

    r.nearestNode = buildNearestNodeGrid(v.voidCells, r.graph, r.skeletonScale > 1 ? &skeletonVoid : nullptr,
                                         r.skeletonScale);
    r.nearestNodeBricks = packNearestNodeGrid(r.nearestNode);
    r.stages.push_back({"nearest-node grid", clock.lap(), r.nearestNode.node.size() * sizeof(std::uint32_t)});

    EmbreeScene embree(scene);
    r.importance = computeImportancePoints(r.graph, r.light.position,
                                           [&](glm::vec3 a, glm::vec3 b) { return embree.segmentClear(a, b); });
    r.stages.push_back({"importance points", clock.lap(), r.importance.points.size() * sizeof(glm::vec3)});
    const std::optional<Bounds> inside = r.light.outside ? std::optional<Bounds>(sceneBounds(scene)) : std::nullopt;
    r.portals = findPortals(r.graph, r.importance, v.voidCells, r.dilation, inside ? &*inside : nullptr);
    if (r.light.outside) {
        const EscapeTest escapes = [&](glm::vec3 o, glm::vec3 d) { return embree.escapes(o, d); };
        r.windows = findWindows(r.portals.portals, escapes, HOLLOW_MAX_WINDOWS);
        r.windowCoverage = windowCoverage(r.windows, nodesInside(r.graph, *inside), escapes);
    }
    r.stages.push_back({"portals", clock.lap(), r.portals.portals.size() * sizeof(SkeletonPortal) +
                                                    2 * r.portals.portalOfNode.size() * sizeof(std::uint32_t)});
    return r;
}

}  // namespace hollow
