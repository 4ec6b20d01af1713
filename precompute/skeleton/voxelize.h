// Conservative voxelization: every cell whose closed box meets a triangle is solid (26-separating, so no
// 26-path of void cells crosses a surface), then the void that the light can reach is kept.
#pragma once
#include "scene/scene.h"
#include "skeleton/voxel_grid.h"

namespace hollow {

struct VoxelizeOptions {
    int gridMax = 500;          // cells on the longest axis (the paper's Sponza setting)
    float voxelSize = 0.0f;     // > 0: use this cell size instead of gridMax
    int dilation = 1;           // 26-dilate the surface by this many cells (closes cracks in leaky meshes)
    std::size_t maxCells = std::size_t(1) << 31;  // refuse grids beyond this (memory)
    // Coarsen the cells until the grid has at most this many, so the precompute's per-cell arrays stay
    // near 1 GB (thinning keeps 9 bytes a cell; Sponza at 500 cells: 39 M; a cube at 500 would be
    // 128 M). The renderers' nearest-node grid is sparse and far smaller. 0 = no budget.
    std::size_t cellBudget = std::size_t(64) << 20;
    // Cells of padding around the scene's bounds; the outermost is solid. Scenes lit from outside get
    // more (kOutsidePadding), so the void holds the space around them that the sky lights.
    int padding = 2;
};

inline constexpr int kOutsidePadding = 16;

// A grid over the scene bounds padded by options.padding cells (the outermost solid, so by default, with
// two, the bounds act as a closed box around scenes that leak to the outside). Throws InputError when it would exceed maxCells.
GridShape makeGridShape(const Scene& scene, const VoxelizeOptions& options);

// 1 = solid (touched by a triangle), 0 = empty. Parallel over triangles; the result does not depend on
// the thread count.
ByteGrid voxelizeSurfaces(const Scene& scene, const GridShape& shape, int dilation);

// Exact triangle/box overlap by the separating axis theorem (Akenine-Möller, JGT 6(1), 2001).
bool triangleOverlapsBox(glm::vec3 center, glm::vec3 halfSize, glm::vec3 a, glm::vec3 b, glm::vec3 c);

struct VoidInfo {
    ByteGrid voidCells;             // 1 = void reachable from the seed (6-connected), 0 = solid or cut off
    std::size_t voidCount = 0;
    std::size_t droppedComponents = 0;  // empty 6-components the seed cannot reach
    std::size_t droppedCells = 0;
    glm::ivec3 seed{0};
};

// Flood fill from the empty cell nearest `seedPoint` (searched outward up to `searchRadius` cells).
// Throws InputError when the point is outside the grid or no empty cell is near it.
VoidInfo reachableVoid(const ByteGrid& solid, glm::vec3 seedPoint, int searchRadius, const std::string& file);

}  // namespace hollow
