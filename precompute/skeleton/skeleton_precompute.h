// The paper's CPU stage end to end: voxelize, keep the void the light reaches, distance transform, curve
// skeleton, graph, nearest-node grid, importance points, the portals on the way to the light; with the time and memory of every stage.
#pragma once
#include <string>
#include <vector>

#include "skeleton/importance_points.h"
#include "skeleton/nearest_node_bricks.h"
#include "skeleton/nearest_node_grid.h"
#include "skeleton/portals.h"
#include "scene/scene.h"
#include "skeleton/skeleton_graph.h"
#include "skeleton/thinning.h"
#include "skeleton/voxelize.h"

namespace hollow {

struct SkeletonOptions {
    VoxelizeOptions voxelize;
    ThinningOptions thinning;
    float nodeSpacing = 4.0f;  // skeleton cells of arc length between graph nodes
    // The skeleton is computed on a grid this many times coarser (0: 2 when the grid's longest side
    // exceeds 300 cells, else 1); the void and the nearest-node grid keep the full resolution.
    int skeletonScale = 0;
};

struct StageReport {
    std::string name;
    double seconds = 0.0;
    std::size_t bytes = 0;  // the stage's main arrays
};

// The light the skeleton is built for: the most powerful one (emissive surfaces of one material count
// as one light).
struct PrimaryLight {
    glm::vec3 position{0.0f};  // just off the emitting surface, on its emitting side
    std::string description;
    std::size_t lightCount = 0;
    bool outside = false;  // the lights at infinity outshine the others: the light is the outside
};

struct SkeletonPrecompute {
    GridShape grid;
    PrimaryLight light;
    // The surface dilation the void was found with: VoxelizeOptions::dilation, or less where that cut the
    // camera off the light's void and less did not (precomputeSkeleton).
    int dilation = 1;
    bool cameraCutOff = false;  // the camera is in the grid but not in the light's void, at any dilation
    std::size_t voidCells = 0;
    std::size_t droppedComponents = 0;
    std::size_t skeletonVoxels = 0;
    int thinningRounds = 0;
    std::size_t punctures = 0;
    int skeletonScale = 1;
    std::size_t coarseDroppedComponents = 0;  // void pieces cut off by coarsening (scale > 1)
    SkeletonGraph graph;
    NearestNodeGrid nearestNode;
    NearestNodeBricks nearestNodeBricks;  // the grid as the renderers read it (not cached: rebuilt on load)
    ImportancePoints importance;
    SkeletonPortals portals;
    // Where the light is the outside: the portals the sky shows through, oriented out (windows.h), at
    // most HOLLOW_MAX_WINDOWS.
    std::vector<SkeletonPortal> windows;
    float windowCoverage = 1.0f;  // of the sky seen from the nodes inside the scene, the share through them
    std::vector<StageReport> stages;
};

// Throws InputError for a scene without void at the light, a light outside the grid, a grid too large.
PrimaryLight primaryLight(const Scene& scene, float offset);
SkeletonPrecompute precomputeSkeleton(const Scene& scene, const SkeletonOptions& options);

}  // namespace hollow
