// The scene's large arrays: bound storage buffers, or, where the pipeline constant kSceneByAddress says
// so (a scene with an array past maxStorageBufferRange), buffer references to the device addresses in
// SceneArrays (shared/layout.h), whose size only device memory limits; the two-wide BVH and the
// triangles of a small scene on a CPU device from uniform buffers, and its BVHs and environment map
// there through uniform texel buffers (layout.h says why). Used by the
// kernels and by the test-only traversal kernel, at the same binding numbers.
#ifndef HOLLOW_SCENE_ARRAYS_GLSL
#define HOLLOW_SCENE_ARRAYS_GLSL
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared/layout.h"

layout(constant_id = HOLLOW_SPEC_SCENE_BY_ADDRESS) const bool kSceneByAddress = false;
layout(constant_id = HOLLOW_SPEC_SCENE_IN_UNIFORMS) const bool kSceneInUniforms = false;
layout(constant_id = HOLLOW_SPEC_SCENE_IN_TEXELS) const bool kSceneInTexels = false;

layout(scalar, binding = BINDING_UNIFORM_BVH_NODES) uniform UniformBvhNodes {
    BvhNode uniformBvhNodes[HOLLOW_UNIFORM_BVH_NODES];
};
layout(scalar, binding = BINDING_UNIFORM_TRIANGLES) uniform UniformTriangles {
    Triangle uniformTriangles[HOLLOW_UNIFORM_TRIANGLES];
};

layout(binding = BINDING_TEXEL_BVH_NODES) uniform usamplerBuffer texelBvhNodes;
layout(binding = BINDING_TEXEL_WIDE_BVH_NODES) uniform usamplerBuffer texelWideBvhNodes;
layout(binding = BINDING_TEXEL_ENVIRONMENT_RADIANCE) uniform samplerBuffer texelEnvironmentRadiance;
layout(binding = BINDING_TEXEL_ENVIRONMENT_CDF) uniform samplerBuffer texelEnvironmentCdf;

layout(scalar, binding = BINDING_SCENE_ARRAYS) readonly buffer SceneArrayAddresses { SceneArrays sceneArrays; };
layout(scalar, binding = BINDING_BVH_NODES) readonly buffer BvhNodes { BvhNode bvhNodes[]; };
layout(scalar, binding = BINDING_WIDE_BVH_NODES) readonly buffer WideBvhNodes { WideBvhNode wideBvhNodes[]; };
layout(scalar, binding = BINDING_TRIANGLES) readonly buffer Triangles { Triangle triangles[]; };
layout(scalar, binding = BINDING_TRIANGLE_SHADING) readonly buffer Shading { TriangleShading shading[]; };
layout(scalar, binding = BINDING_TEXELS) readonly buffer Texels { uint texels[]; };
layout(scalar, binding = BINDING_ENVIRONMENT_RADIANCE) readonly buffer EnvironmentRadiance { vec3 environmentTexels[]; };
layout(scalar, binding = BINDING_ENVIRONMENT_CDF) readonly buffer EnvironmentCdf { float environmentCdfTables[]; };

// Scalar layout: every member is 4-byte aligned, so that is all a reference promises.
layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer BvhNodeArray { BvhNode v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer WideBvhNodeArray { WideBvhNode v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer TriangleArray { Triangle v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer ShadingArray { TriangleShading v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer UintArray { uint v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer Vec3Array { vec3 v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer FloatArray { float v[]; };

// The texel buffers' elements, put together from their texels (layout.h's texel bindings).
BvhNode texelBvhNode(uint i) {
    uvec4 a = texelFetch(texelBvhNodes, int(2u * i));
    uvec4 b = texelFetch(texelBvhNodes, int(2u * i + 1u));
    BvhNode n;
    n.boundsMin = uintBitsToFloat(a.xyz);
    n.firstChildOrTriangle = a.w;
    n.boundsMax = uintBitsToFloat(b.xyz);
    n.triangleCount = b.w;
    return n;
}

// Words 0-11 the four children's minima, 12-23 their maxima, 24-27 children, 28-31 counts.
WideBvhNode texelWideBvhNode(uint i) {
    int base = int(8u * i);
    uvec4 t[8];
    for (int k = 0; k < 8; ++k) {
        t[k] = texelFetch(texelWideBvhNodes, base + k);
    }
    WideBvhNode n;
    n.childMin[0] = uintBitsToFloat(t[0].xyz);
    n.childMin[1] = uintBitsToFloat(uvec3(t[0].w, t[1].xy));
    n.childMin[2] = uintBitsToFloat(uvec3(t[1].zw, t[2].x));
    n.childMin[3] = uintBitsToFloat(t[2].yzw);
    n.childMax[0] = uintBitsToFloat(t[3].xyz);
    n.childMax[1] = uintBitsToFloat(uvec3(t[3].w, t[4].xy));
    n.childMax[2] = uintBitsToFloat(uvec3(t[4].zw, t[5].x));
    n.childMax[3] = uintBitsToFloat(t[5].yzw);
    n.child = uint[4](t[6].x, t[6].y, t[6].z, t[6].w);
    n.count = uint[4](t[7].x, t[7].y, t[7].z, t[7].w);
    return n;
}

// if/else, not ?:, which glslang 12 miscompiles for buffer structs.
#define HOLLOW_SCENE_ARRAY_READ(Type, name, Reference, address, bound) \
    Type name(uint i) {                                               \
        if (kSceneByAddress) {                                        \
            return Reference(sceneArrays.address).v[i];               \
        }                                                             \
        return bound[i];                                              \
    }

// Where the array is in a uniform buffer too, it is read from there.
#define HOLLOW_SMALL_SCENE_ARRAY_READ(Type, name, Reference, address, bound, uniform) \
    Type name(uint i) {                                                          \
        if (kSceneInUniforms) {                                                  \
            return uniform[i];                                                   \
        }                                                                        \
        if (kSceneByAddress) {                                                   \
            return Reference(sceneArrays.address).v[i];                          \
        }                                                                        \
        return bound[i];                                                         \
    }

// A BVH's nodes: from the uniform copy of a small scene's two-wide tree, else from their texel buffer on
// a CPU device, else as the other arrays.
BvhNode sceneBvhNode(uint i) {
    if (kSceneInUniforms) {
        return uniformBvhNodes[i];
    }
    if (kSceneInTexels) {
        return texelBvhNode(i);
    }
    if (kSceneByAddress) {
        return BvhNodeArray(sceneArrays.bvhNodes).v[i];
    }
    return bvhNodes[i];
}

WideBvhNode sceneWideBvhNode(uint i) {
    if (kSceneInTexels) {
        return texelWideBvhNode(i);
    }
    if (kSceneByAddress) {
        return WideBvhNodeArray(sceneArrays.wideBvhNodes).v[i];
    }
    return wideBvhNodes[i];
}

HOLLOW_SMALL_SCENE_ARRAY_READ(Triangle, sceneTriangle, TriangleArray, triangles, triangles, uniformTriangles)
HOLLOW_SCENE_ARRAY_READ(TriangleShading, sceneShading, ShadingArray, shading, shading)
HOLLOW_SCENE_ARRAY_READ(uint, sceneTexel, UintArray, texels, texels)
HOLLOW_SCENE_ARRAY_READ(vec3, storedEnvironmentRadiance, Vec3Array, environmentRadiance, environmentTexels)
HOLLOW_SCENE_ARRAY_READ(float, storedEnvironmentCdf, FloatArray, environmentCdf, environmentCdfTables)

// The environment's radiance and tables: through their texel buffers on a CPU device too, where the
// map's two binary searches per light sample read a table entry per step.
vec3 sceneEnvironmentRadiance(uint i) {
    if (kSceneInTexels) {
        int at = int(3u * i);
        return vec3(texelFetch(texelEnvironmentRadiance, at).x, texelFetch(texelEnvironmentRadiance, at + 1).x,
                    texelFetch(texelEnvironmentRadiance, at + 2).x);
    }
    return storedEnvironmentRadiance(i);
}

float sceneEnvironmentCdf(uint i) {
    if (kSceneInTexels) {
        return texelFetch(texelEnvironmentCdf, int(i)).x;
    }
    return storedEnvironmentCdf(i);
}

#endif
