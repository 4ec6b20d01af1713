// The spatial roots of a guide field: on the skeleton, the regions of its nodes in the nearest-node grid
// (so a cell never straddles a wall), with the skeleton's prior; or one over the scene with a uniform
// prior (the PPG baseline). A skeleton of many nodes (thinning leaves thousands in Sponza) would spread
// the records too thin to learn from: its nodes are then grouped, along the graph, into at most
// kMaxSkeletonRoots roots of about equal void volume, each with the volume-weighted mixture of its
// nodes' priors. The kernels still look up a node; the field redirects it to its root.
#pragma once
#include <vector>

#include "guide/guide_field.h"
#include "scene/scene_tables.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

inline constexpr std::size_t kMaxSkeletonRoots = 64;

// A portal as a root carries it, its leaves starting from kPriorPortalShare.
gpu::GuidePortal guidePortal(const SkeletonPortal& portal);

// nee: whether the render samples lights, for the priors (skeletonFieldPriors).
FieldRoots skeletonFieldRoots(const SkeletonPrecompute& skeleton, bool nee, std::size_t maxRoots = kMaxSkeletonRoots);
FieldRoots sceneFieldRoot(const SceneTables& tables);

}  // namespace hollow
