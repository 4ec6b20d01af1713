// Exact squared Euclidean distance (in cells) from every void cell to the nearest non-void cell centre:
// Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled Functions", Theory of Computing 8, 2012.
#pragma once
#include <vector>

#include "skeleton/voxel_grid.h"

namespace hollow {

// voidCells: 1 = void. Non-void cells get 0. Separable passes, parallel over lines.
std::vector<float> squaredDistanceToSolid(const ByteGrid& voidCells);

}  // namespace hollow
