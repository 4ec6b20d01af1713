// The scene accessors of shared/scene_access.h, reading the storage buffers, or the materials' and
// lights' uniform copies where there are (lib/bindings.glsl; the large arrays: lib/scene_arrays.glsl;
// sceneOccluded: lib/bvh.glsl).
#ifndef HOLLOW_SCENE_ACCESS_GLSL
#define HOLLOW_SCENE_ACCESS_GLSL
#include "shared/scene_access.h"

// if/else, not ?:, which glslang 12 miscompiles for buffer structs.
Material sceneMaterial(uint i) {
    if (kTablesInUniforms) {
        return uniformMaterials[i];
    }
    return materials[i];
}

Light sceneLight(uint i) {
    if (kTablesInUniforms) {
        return uniformLights[i];
    }
    return lights[i];
}
Window sceneWindow(uint i) { return frameWindows[i]; }
uint sceneLightCount() { return frame.lights.count; }
TextureInfo sceneTexture(uint i) { return textures[i]; }

vec3 skeletonImportancePoint(uint node) { return importancePoints[node]; }
NodeGuide skeletonNodeGuide(uint node) { return nodeGuides[node]; }

uint packedGridWord(uint g, uint i) { return g == HOLLOW_GRID_FIELD_ROOT ? fieldRootWords[i] : nearestNodeWords[i]; }

GuideSpatialNode guideSpatialNode(uint i) { return guideSpatialNodes[i]; }
GuideQuadNode guideQuadNode(uint i) { return guideQuadNodes[i]; }

#endif
