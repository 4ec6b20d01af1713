// Curvilinear skeleton of the void by EDT-gated, subfield-parallel thinning with adaptive isthmus
// persistence (design note ../shared/design/skeleton.md section 3.2; the voxel form of Chaussard's
// "keep 1-D elements whose lifetime exceeds their opening value", Biri & Chaussard 2012):
// - only simple voxels are removed, 8 parity subfields at a time, so the void's topology (components,
//   tunnels, cavities) is kept exactly: a tunnel around a pillar stays a cycle;
// - a voxel may go only once the clock passes kappa * R(x) (R = distance to the walls), so the peeling
//   follows the Euclidean distance and the skeleton is centred;
// - a voxel that has been a curve voxel for at least max(n0, beta * R(x)) rounds is locked: branches
//   shorter than their radius (spurs from wall bumps) vanish, real routes stay;
// - a closed shell around a cavity (an object floating in the void) is opened once by one voxel, merging
//   the cavity with the background, and thinning goes on (design note section 3.4).
#pragma once
#include <vector>

#include "skeleton/simple_points.h"
#include "skeleton/voxel_grid.h"

namespace hollow {

struct ThinningOptions {
    float kappa = 2.0f;   // sub-rounds per cell of distance; >= sqrt(3) keeps the front Euclidean
    float beta = 1.0f;    // lifetime / radius ratio of the filter
    int minLifetime = 3;  // n0: minimum lifetime in rounds
};

struct ThinningResult {
    ByteGrid skeleton;    // 1 = skeleton voxel
    std::size_t voxels = 0;
    int rounds = 0;
    std::size_t tests = 0;
    std::size_t punctures = 0;  // voxels removed to open closed shells around cavities
};

// voidCells: 1 = void; distance2: squaredDistanceToSolid(voidCells). The void must not touch the grid's
// border (voxelizeSurfaces keeps a solid border). Anchors (cell indices) are never removed: the skeleton
// of a scene lit from outside keeps a curve from its rooms out to the outside's cell.
ThinningResult thinToCurves(const ByteGrid& voidCells, const std::vector<float>& distance2,
                            const SimplePointTable& table, const ThinningOptions& options,
                            const std::vector<std::size_t>& anchors = {});

// 26-bit neighbourhood mask of cell i in a grid whose value-1 bytes are the object.
std::uint32_t neighbourhoodMask(const ByteGrid& grid, std::size_t i, std::uint8_t objectBit = 1);

}  // namespace hollow
