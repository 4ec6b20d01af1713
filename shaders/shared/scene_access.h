// The scene accessors the shared headers call and the includer defines: the kernels read the storage
// buffers (shaders/lib/scene_access.glsl, and sceneOccluded in shaders/lib/bvh.glsl), the CPU backend the
// scene bound to its thread (host/cpu/scene_binding.h). Declared once here, in the subset of GLSL and C++
// the shared headers are written in, so both sides implement the same contract.
#ifndef HOLLOW_SCENE_ACCESS_H
#define HOLLOW_SCENE_ACCESS_H
#include "shared/layout.h"

HOLLOW_BEGIN

HOLLOW_FN Triangle sceneTriangle(uint i);
HOLLOW_FN TriangleShading sceneShading(uint i);
HOLLOW_FN Material sceneMaterial(uint i);
HOLLOW_FN Light sceneLight(uint i);
HOLLOW_FN uint sceneLightCount();
HOLLOW_FN TextureInfo sceneTexture(uint i);
HOLLOW_FN uint sceneTexel(uint i);  // packed RGBA8 texel i of all textures (texture.h)
// The environment map (environment.h): texel i's radiance, and entry i of its sampling tables.
HOLLOW_FN vec3 sceneEnvironmentRadiance(uint i);
HOLLOW_FN float sceneEnvironmentCdf(uint i);
// Window i of the frame's (window_sampling.h; FrameBlock).
HOLLOW_FN Window sceneWindow(uint i);
// Whether anything lies on the ray from origin along direction before tMax (an any-hit ray).
HOLLOW_FN bool sceneOccluded(vec3 origin, vec3 direction, float tMax);

// The skeleton guide's data (skeleton_guide.h).
HOLLOW_FN vec3 skeletonImportancePoint(uint node);
HOLLOW_FN NodeGuide skeletonNodeGuide(uint node);  // adaptive c and s
// Word i of packed grid g (HOLLOW_GRID_*): the nearest-node bricks or the field's root grid
// (nearest_node_lookup.h).
HOLLOW_FN uint packedGridWord(uint g, uint i);

// The guide field (guide_field.h).
HOLLOW_FN GuideSpatialNode guideSpatialNode(uint i);
HOLLOW_FN GuideQuadNode guideQuadNode(uint i);

HOLLOW_END
#endif
