// The whole guide decision at a path vertex, shared by the trace_guide_rays kernel and the CPU backend:
// the learned field's leaf where the field is on, else the skeleton lobe (skeleton_guide.h).
#ifndef HOLLOW_VERTEX_GUIDE_H
#define HOLLOW_VERTEX_GUIDE_H
#include "shared/guide_field.h"
#include "shared/skeleton_guide.h"

HOLLOW_BEGIN

// The field's spatial root of the vertex: its skeleton node's, or the one root over the scene. Where
// nodes are grouped into roots, the field's own root grid leads there without the node and its redirect
// (on Sponza at grid 250, 3358 nodes in 64 roots: 1.1 MB to the node grid's 2.3 MB, and a tenth faster).
HOLLOW_FN uint guideFieldRoot(FrameUniforms frame, Surface surf) {
    if ((frame.flags & HOLLOW_FLAG_FIELD_ON_SKELETON) == 0u) {
        return 0u;
    }
    if ((frame.flags & HOLLOW_FLAG_FIELD_ROOT_GRID) == 0u) {
        return nearestSkeletonNode(frame, surf);
    }
    uvec3 cell;
    return skeletonCellOf(frame, surf, cell) ? fieldRootOfCell(frame, cell) : HOLLOW_INVALID_INDEX;
}

// The vertex's leaf (node: for its record, even where the field cannot sample), the leaf's L_o and its
// light samples' part of it, and where bounces sample the field, the leaf and its c: where c is 0 (the
// BSDF alone; the field's density is still taken for the vertices that give records), else where the
// leaf's quadtree has weight above the surface. No occlusion ray: the field learned where light comes from.
HOLLOW_FN GuideWorkItem fieldGuideAtVertex(FrameUniforms frame, Surface surf) {
    GuideWorkItem g = noGuide(frame, surf.geometricNormal);
    uint root = guideFieldRoot(frame, surf);
    if (root == HOLLOW_INVALID_INDEX) {
        return g;
    }
    uint leaf = guideFieldLeaf(root, surf.position);
    if (leaf == HOLLOW_INVALID_INDEX) {
        return g;
    }
    g.node = leaf;  // the record names its leaf, so the host need not walk the tree again
    GuideSpatialNode s = guideSpatialNode(leaf);
    g.outgoingRadiance = s.outgoingRadiance;
    g.directRadiance = s.directRadiance;
    if ((frame.flags & HOLLOW_FLAG_FIELD_SAMPLING) == 0u) {
        return g;
    }
    if (!(s.guideProbability > 0.0f)) {
        g.fieldLeaf = leaf;  // its density where there is no weight above the surface is 0
    } else if (guideQuadtreeUsable(s.child, surf.geometricNormal)) {
        g.fieldLeaf = leaf;
        g.probability = s.guideProbability;
    }
    return g;
}

// The guide of the vertex at surf, `depth` bounces into its path.
HOLLOW_FN GuideWorkItem vertexGuide(FrameUniforms frame, Surface surf, uint depth) {
    if ((frame.flags & HOLLOW_FLAG_GUIDE_FIELD) != 0u) {
        return fieldGuideAtVertex(frame, surf);
    }
    return guideAtVertex(frame, surf, depth);
}

HOLLOW_END
#endif
