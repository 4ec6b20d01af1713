// Where the skeleton points at a surface point: the nearest node's importance point, looked up in the
// nearest-node grid just off the surface on the side the ray came from (method.md section 3), through
// the skeleton accessors of scene_access.h. guideAtVertex is the whole decision, shared by the
// trace_guide_rays kernel and the CPU backend: the candidate, its visibility test, the vertex's guide.
#ifndef HOLLOW_SKELETON_GUIDE_H
#define HOLLOW_SKELETON_GUIDE_H
#include "shared/intersect.h"
#include "shared/layout.h"
#include "shared/nearest_node_lookup.h"
#include "shared/scene_access.h"
#include "shared/surface.h"

HOLLOW_BEGIN

struct GuideCandidate {
    vec3 axis;
    float distance;     // to the importance point; 0 when there is no usable candidate
    float probability;  // c before the visibility test
    uint node;          // nearest skeleton node; HOLLOW_INVALID_INDEX when there is none
};

// Whether a vertex `depth` bounces in needs its node's lobe: not where adaptive guiding gave the node
// c = 0 (the BSDF alone samples there), except at the first bounce while learning, which records what
// the lobe would have done.
HOLLOW_FN bool guideLobeNeeded(FrameUniforms frame, uint node, uint depth) {
    if ((frame.flags & HOLLOW_FLAG_ADAPTIVE_GUIDE) == 0u || skeletonNodeGuide(node).probability > 0.0f) {
        return true;
    }
    return depth == 0u && (frame.flags & HOLLOW_FLAG_GUIDE_LEARNING) != 0u;
}

// The skeleton grid's cell of the void a surface point faces, read just off the surface on the ray's
// side; false outside the grid or without a skeleton.
HOLLOW_FN bool skeletonCellOf(FrameUniforms frame, Surface surf, HOLLOW_OUT(uvec3) cell) {
    if (frame.skeletonNodeCount == 0u) {
        return false;
    }
    vec3 p = surf.position + surf.geometricNormal * frame.guideLookupOffset;
    vec3 c = (p - frame.skeletonOrigin) / frame.skeletonCellSize;
    // Inside the grid (NaN fails too); then truncation is floor, which costs more on CPUs without SSE4.1.
    if (!(c.x >= 0.0f && c.y >= 0.0f && c.z >= 0.0f && c.x < float(frame.skeletonSize.x) &&
          c.y < float(frame.skeletonSize.y) && c.z < float(frame.skeletonSize.z))) {
        return false;
    }
    cell = uvec3(c);
    return true;
}

// The skeleton node of the void a surface point faces; HOLLOW_INVALID_INDEX outside the grid or without
// a skeleton.
HOLLOW_FN uint nearestSkeletonNode(FrameUniforms frame, Surface surf) {
    uvec3 cell;
    if (!skeletonCellOf(frame, surf, cell)) {
        return HOLLOW_INVALID_INDEX;
    }
    uint node = nearestNodeOfCell(frame, cell);
    return node < frame.skeletonNodeCount ? node : HOLLOW_INVALID_INDEX;
}

HOLLOW_FN GuideCandidate skeletonGuideCandidate(FrameUniforms frame, Surface surf, uint depth) {
    GuideCandidate g;
    g.axis = surf.geometricNormal;
    g.distance = 0.0f;
    g.probability = 0.0f;
    g.node = HOLLOW_INVALID_INDEX;
    if ((frame.flags & HOLLOW_FLAG_GUIDE) == 0u) {
        return g;
    }
    uint node = nearestSkeletonNode(frame, surf);
    if (node == HOLLOW_INVALID_INDEX) {
        return g;
    }
    g.node = node;
    if (!guideLobeNeeded(frame, node, depth)) {
        return g;
    }
    vec3 toTarget = skeletonImportancePoint(node) - surf.position;
    float len = length(toTarget);
    // Fallback to the BSDF where the importance point is behind the surface.
    if (!(len > 0.0f) || dot(toTarget, surf.geometricNormal) <= 0.0f) {
        return g;
    }
    g.axis = toTarget / len;
    g.distance = len;
    g.probability = frame.guideProbability;
    return g;
}

// Whether the vertex needs the occlusion ray to its importance point. Not where adaptive guiding gives
// the node c = 0: that vertex samples the BSDF alone whatever the ray says, so the ray is saved and the
// vertex still records what it learns (as if the lobe were usable there).
HOLLOW_FN bool guideNeedsVisibility(FrameUniforms frame, GuideCandidate candidate) {
    if (!(candidate.distance > 0.0f)) {
        return false;
    }
    return (frame.flags & HOLLOW_FLAG_ADAPTIVE_GUIDE) == 0u || skeletonNodeGuide(candidate.node).probability > 0.0f;
}

// The BSDF alone (c = 0), as at a vertex without a usable skeleton guide.
HOLLOW_FN GuideWorkItem noGuide(FrameUniforms frame, vec3 axis) {
    GuideWorkItem guide;
    guide.axis = axis;
    guide.probability = 0.0f;
    guide.exponent = frame.guideExponent;
    guide.node = HOLLOW_INVALID_INDEX;
    guide.fieldLeaf = HOLLOW_INVALID_INDEX;
    guide.outgoingRadiance = 0.0f;
    guide.directRadiance = 0.0f;
    return guide;
}

// The guide of a vertex: the candidate's lobe when its importance point is visible (or need not be
// tested), with c and s from its node (adaptive) or the render's; c = 0 (the BSDF alone) otherwise.
// c depends on the vertex only.
HOLLOW_FN GuideWorkItem resolveGuide(FrameUniforms frame, GuideCandidate candidate, bool visible) {
    GuideWorkItem guide = noGuide(frame, candidate.axis);
    if (!(candidate.distance > 0.0f) || (guideNeedsVisibility(frame, candidate) && !visible)) {
        return guide;
    }
    guide.node = candidate.node;
    guide.probability = candidate.probability;
    if ((frame.flags & HOLLOW_FLAG_ADAPTIVE_GUIDE) != 0u) {
        NodeGuide n = skeletonNodeGuide(candidate.node);
        guide.probability = n.probability;
        guide.exponent = n.exponent;
    }
    return guide;
}

// The candidate's guide after its visibility test: one any-hit ray to the importance point where needed.
HOLLOW_FN GuideWorkItem guideOfCandidate(FrameUniforms frame, Surface surf, GuideCandidate candidate) {
    bool visible = false;
    if (guideNeedsVisibility(frame, candidate)) {
        vec3 origin = offsetRayOrigin(surf.position, surf.geometricNormal);
        visible = !sceneOccluded(origin, candidate.axis, candidate.distance * (1.0f - 1e-4f));
    }
    return resolveGuide(frame, candidate, visible);
}

// The guide of the vertex at surf, `depth` bounces into its path.
HOLLOW_FN GuideWorkItem guideAtVertex(FrameUniforms frame, Surface surf, uint depth) {
    return guideOfCandidate(frame, surf, skeletonGuideCandidate(frame, surf, depth));
}

HOLLOW_END
#endif
