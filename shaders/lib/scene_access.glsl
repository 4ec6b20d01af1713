// The scene accessors of shared/scene_access.h, reading the storage buffers (sceneOccluded: lib/bvh.glsl).
#ifndef HOLLOW_SCENE_ACCESS_GLSL
#define HOLLOW_SCENE_ACCESS_GLSL
#include "shared/scene_access.h"

Triangle sceneTriangle(uint i) { return triangles[i]; }
TriangleShading sceneShading(uint i) { return shading[i]; }
Material sceneMaterial(uint i) { return materials[i]; }
Light sceneLight(uint i) { return lights[i]; }
uint sceneLightCount() { return frame.lights.count; }
TextureInfo sceneTexture(uint i) { return textures[i]; }
uint sceneTexel(uint i) { return texels[i]; }
vec3 sceneEnvironmentRadiance(uint i) { return environmentTexels[i]; }
float sceneEnvironmentCdf(uint i) { return environmentCdfTables[i]; }

vec3 skeletonImportancePoint(uint node) { return importancePoints[node]; }
NodeGuide skeletonNodeGuide(uint node) { return nodeGuides[node]; }

uint skeletonGridWord(uint i) { return nearestNodeWords[i]; }

GuideSpatialNode guideSpatialNode(uint i) { return guideSpatialNodes[i]; }
GuideQuadNode guideQuadNode(uint i) { return guideQuadNodes[i]; }

#endif
