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

layout(constant_id = HOLLOW_SPEC_FIELD_IN_TEXELS) const bool kFieldInTexels = false;
layout(binding = BINDING_TEXEL_GUIDE_SPATIAL_NODES) uniform usamplerBuffer texelGuideSpatialNodes;
layout(binding = BINDING_TEXEL_GUIDE_QUAD_NODES) uniform usamplerBuffer texelGuideQuadNodes;

// Words 0-5 the node's own, 6-15 its portal's.
GuideSpatialNode texelGuideSpatialNode(uint i) {
    int base = int(4u * i);
    uvec4 t0 = texelFetch(texelGuideSpatialNodes, base);
    uvec4 t1 = texelFetch(texelGuideSpatialNodes, base + 1);
    uvec4 t2 = texelFetch(texelGuideSpatialNodes, base + 2);
    uvec4 t3 = texelFetch(texelGuideSpatialNodes, base + 3);
    GuideSpatialNode n;
    n.axis = t0.x;
    n.split = uintBitsToFloat(t0.y);
    n.child = t0.z;
    n.guideProbability = uintBitsToFloat(t0.w);
    n.outgoingRadiance = uintBitsToFloat(t1.x);
    n.directRadiance = uintBitsToFloat(t1.y);
    n.portal.corner = uintBitsToFloat(uvec3(t1.zw, t2.x));
    n.portal.share = uintBitsToFloat(t2.y);
    n.portal.edgeU = uintBitsToFloat(uvec3(t2.zw, t3.x));
    n.portal.edgeV = uintBitsToFloat(t3.yzw);
    return n;
}

GuideSpatialNode guideSpatialNode(uint i) {
    if (kFieldInTexels) {
        return texelGuideSpatialNode(i);
    }
    return guideSpatialNodes[i];
}

GuideQuadNode guideQuadNode(uint i) {
    if (kFieldInTexels) {
        GuideQuadNode n;
        n.flux = uintBitsToFloat(texelFetch(texelGuideQuadNodes, int(2u * i)));
        n.child = texelFetch(texelGuideQuadNodes, int(2u * i + 1u));
        return n;
    }
    return guideQuadNodes[i];
}

#endif
