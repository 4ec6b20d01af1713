// The spatial roots of a guide field: one per skeleton node, over the cells of its region in the
// nearest-node grid (so a cell never straddles a wall), with the skeleton's prior; or one over the
// scene with a uniform prior (the PPG baseline).
#pragma once
#include <vector>

#include "guide/guide_field.h"
#include "scene/scene_tables.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

std::vector<FieldRoot> skeletonFieldRoots(const SkeletonPrecompute& skeleton);
std::vector<FieldRoot> sceneFieldRoot(const SceneTables& tables);

}  // namespace hollow
