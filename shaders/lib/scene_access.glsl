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

// Node ids are 16 bits, two per word, unless the grid was uploaded with 32-bit ids.
uint skeletonNodeAt(uint cell) {
    if ((frame.flags & HOLLOW_FLAG_WIDE_NODE_IDS) != 0u) {
        return nearestNodeWords[cell];
    }
    uint id = (nearestNodeWords[cell >> 1u] >> ((cell & 1u) * 16u)) & 0xffffu;
    return id == 0xffffu ? HOLLOW_INVALID_INDEX : id;
}

#endif
