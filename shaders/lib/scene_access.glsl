// The scene accessors the shared shading headers expect, reading the storage buffers.
#ifndef HOLLOW_SCENE_ACCESS_GLSL
#define HOLLOW_SCENE_ACCESS_GLSL

Triangle sceneTriangle(uint i) { return triangles[i]; }
TriangleShading sceneShading(uint i) { return shading[i]; }
Material sceneMaterial(uint i) { return materials[i]; }
Light sceneLight(uint i) { return lights[i]; }
uint sceneLightCount() { return frame.lightCount; }
TextureInfo sceneTexture(uint i) { return textures[i]; }
#define HOLLOW_FETCH_TEXEL(i) texels[i]

vec3 skeletonImportancePoint(uint node) { return importancePoints[node]; }
NodeGuide skeletonNodeGuide(uint node) { return nodeGuides[node]; }

uint skeletonGridWord(uint i) { return nearestNodeWords[i]; }

#endif
