#include "skeleton_precompute.h"

#include <chrono>
#include <map>

#include "distance_transform.h"
#include "embree_scene.h"
#include "error.h"
#include "sampling.h"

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

struct EmitterGroup {
    double power = 0.0;
    glm::dvec3 weightedCentre{0.0};
    glm::dvec3 normal{0.0};
    double area = 0.0;
};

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
    if (bestPower < 0.0) {
        throw InputError(scene.sourceFile, "lights",
                         "the skeleton needs a light with a position (an emissive surface, a point or a spot light)");
    }
    return best;
}

SkeletonPrecompute precomputeSkeleton(const Scene& scene, const SkeletonOptions& options) {
    SkeletonPrecompute r;
    Stopwatch clock;
    r.grid = makeGridShape(scene, options.voxelize);
    r.light = primaryLight(scene, 1.5f * r.grid.cellSize);
    ByteGrid solid = voxelizeSurfaces(scene, r.grid, options.voxelize.dilation);
    r.stages.push_back({"voxelize", clock.lap(), solid.cells.size()});

    VoidInfo v = reachableVoid(solid, r.light.position, 4 + options.voxelize.dilation, scene.sourceFile);
    r.voidCells = v.voidCount;
    r.droppedComponents = v.droppedComponents;
    std::vector<std::uint8_t>().swap(solid.cells);
    r.stages.push_back({"void flood fill", clock.lap(), v.voidCells.cells.size() * 5});

    std::vector<float> d2 = squaredDistanceToSolid(v.voidCells);
    r.stages.push_back({"distance transform", clock.lap(), d2.size() * sizeof(float)});

    SimplePointTable table;
    ThinningResult k = thinToCurves(v.voidCells, d2, table, options.thinning);
    r.skeletonVoxels = k.voxels;
    r.thinningRounds = k.rounds;
    r.punctures = k.punctures;
    // State byte, gate and birth (u16), radius (f32) per cell, plus the lazily touched table pages.
    r.stages.push_back({"curve thinning", clock.lap(), d2.size() * 9});

    r.graph = buildSkeletonGraph(k.skeleton, d2, options.nodeSpacing);
    r.stages.push_back({"graph", clock.lap(), r.graph.nodes.size() * sizeof(SkeletonNode) +
                                                  r.graph.edges.size() * sizeof(SkeletonEdge)});
    if (r.graph.nodes.empty()) {
        throw InputError(scene.sourceFile, "skeleton", "the void reachable from the light has no skeleton");
    }

    r.nearestNode = buildNearestNodeGrid(v.voidCells, r.graph);
    r.stages.push_back({"nearest-node grid", clock.lap(), r.nearestNode.deviceBytes()});

    EmbreeScene embree(scene);
    r.importance = computeImportancePoints(r.graph, r.light.position, [&](glm::vec3 a, glm::vec3 b) {
        glm::vec3 d = b - a;
        float len = glm::length(d);
        return len <= 0.0f || !embree.occluded(a, d / len, len * (1.0f - 1e-4f));
    });
    r.stages.push_back({"importance points", clock.lap(), r.importance.points.size() * sizeof(glm::vec3)});
    return r;
}

}  // namespace hollow
