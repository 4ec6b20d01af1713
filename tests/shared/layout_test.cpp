// Member offsets of every struct shared with GLSL (shared/layout.h). Under the scalar block layout every
// member of these structs (32-bit scalars and vectors of them) sits right after the previous one, 4-byte
// aligned, so the C++ struct must have no padding anywhere: each member starts where the previous one
// ends, the first at 0, and the struct ends where its last member does. A member reordered, resized or
// padded on the C++ side fails the build here. (Generated from layout.h's member lists; keep it whole.)
#include <cstddef>

#include <gtest/gtest.h>

#include "shared/layout.h"

namespace hollow::gpu {

#define HOLLOW_EXPECT_FIRST(T, m) static_assert(offsetof(T, m) == 0, #T "." #m " must come first")
#define HOLLOW_EXPECT_FOLLOWS(T, a, b) \
    static_assert(offsetof(T, b) == offsetof(T, a) + sizeof(T::a), #T "." #b " must follow " #a " unpadded")
#define HOLLOW_EXPECT_LAST(T, m) \
    static_assert(sizeof(T) == offsetof(T, m) + sizeof(T::m), #T " must end at " #m)

HOLLOW_EXPECT_FIRST(BvhNode, boundsMin);
HOLLOW_EXPECT_FOLLOWS(BvhNode, boundsMin, firstChildOrTriangle);
HOLLOW_EXPECT_FOLLOWS(BvhNode, firstChildOrTriangle, boundsMax);
HOLLOW_EXPECT_FOLLOWS(BvhNode, boundsMax, triangleCount);
HOLLOW_EXPECT_LAST(BvhNode, triangleCount);

HOLLOW_EXPECT_FIRST(Triangle, p0);
HOLLOW_EXPECT_FOLLOWS(Triangle, p0, p1);
HOLLOW_EXPECT_FOLLOWS(Triangle, p1, p2);
HOLLOW_EXPECT_LAST(Triangle, p2);

HOLLOW_EXPECT_FIRST(TriangleShading, n0);
HOLLOW_EXPECT_FOLLOWS(TriangleShading, n0, n1);
HOLLOW_EXPECT_FOLLOWS(TriangleShading, n1, n2);
HOLLOW_EXPECT_FOLLOWS(TriangleShading, n2, uv0);
HOLLOW_EXPECT_FOLLOWS(TriangleShading, uv0, uv1);
HOLLOW_EXPECT_FOLLOWS(TriangleShading, uv1, uv2);
HOLLOW_EXPECT_FOLLOWS(TriangleShading, uv2, material);
HOLLOW_EXPECT_FOLLOWS(TriangleShading, material, light);
HOLLOW_EXPECT_LAST(TriangleShading, light);

HOLLOW_EXPECT_FIRST(Material, baseColor);
HOLLOW_EXPECT_FOLLOWS(Material, baseColor, baseColorTexture);
HOLLOW_EXPECT_FOLLOWS(Material, baseColorTexture, emission);
HOLLOW_EXPECT_FOLLOWS(Material, emission, emissiveTexture);
HOLLOW_EXPECT_FOLLOWS(Material, emissiveTexture, dielectricF0);
HOLLOW_EXPECT_FOLLOWS(Material, dielectricF0, specularWeight);
HOLLOW_EXPECT_FOLLOWS(Material, specularWeight, metallic);
HOLLOW_EXPECT_FOLLOWS(Material, metallic, roughness);
HOLLOW_EXPECT_FOLLOWS(Material, roughness, metallicRoughnessTexture);
HOLLOW_EXPECT_FOLLOWS(Material, metallicRoughnessTexture, doubleSided);
HOLLOW_EXPECT_LAST(Material, doubleSided);

HOLLOW_EXPECT_FIRST(Light, type);
HOLLOW_EXPECT_FOLLOWS(Light, type, triangle);
HOLLOW_EXPECT_FOLLOWS(Light, triangle, cdf);
HOLLOW_EXPECT_FOLLOWS(Light, cdf, pmf);
HOLLOW_EXPECT_FOLLOWS(Light, pmf, position);
HOLLOW_EXPECT_FOLLOWS(Light, position, cosOuter);
HOLLOW_EXPECT_FOLLOWS(Light, cosOuter, direction);
HOLLOW_EXPECT_FOLLOWS(Light, direction, cosInner);
HOLLOW_EXPECT_FOLLOWS(Light, cosInner, intensity);
HOLLOW_EXPECT_FOLLOWS(Light, intensity, pad);
HOLLOW_EXPECT_LAST(Light, pad);

HOLLOW_EXPECT_FIRST(TextureInfo, offset);
HOLLOW_EXPECT_FOLLOWS(TextureInfo, offset, width);
HOLLOW_EXPECT_FOLLOWS(TextureInfo, width, height);
HOLLOW_EXPECT_FOLLOWS(TextureInfo, height, srgb);
HOLLOW_EXPECT_LAST(TextureInfo, srgb);

HOLLOW_EXPECT_FIRST(FrameUniforms, cameraPosition);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, cameraPosition, tanHalfFovY);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, tanHalfFovY, cameraForward);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, cameraForward, aspect);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, aspect, cameraRight);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, cameraRight, width);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, width, cameraUp);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, cameraUp, height);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, height, lightCount);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, lightCount, maxDepth);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, maxDepth, seed);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, seed, flags);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, flags, rouletteDepth);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, rouletteDepth, skeletonNodeCount);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, skeletonNodeCount, guideProbability);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, guideProbability, guideExponent);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, guideExponent, skeletonOrigin);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, skeletonOrigin, skeletonCellSize);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, skeletonCellSize, skeletonSize);
HOLLOW_EXPECT_FOLLOWS(FrameUniforms, skeletonSize, guideLookupOffset);
HOLLOW_EXPECT_LAST(FrameUniforms, guideLookupOffset);

HOLLOW_EXPECT_FIRST(PushConstants, sampleIndex);
HOLLOW_EXPECT_FOLLOWS(PushConstants, sampleIndex, depth);
HOLLOW_EXPECT_FOLLOWS(PushConstants, depth, pixelOffset);
HOLLOW_EXPECT_FOLLOWS(PushConstants, pixelOffset, pixelCount);
HOLLOW_EXPECT_FOLLOWS(PushConstants, pixelCount, stage);
HOLLOW_EXPECT_LAST(PushConstants, stage);

HOLLOW_EXPECT_FIRST(DispatchArgs, x);
HOLLOW_EXPECT_FOLLOWS(DispatchArgs, x, y);
HOLLOW_EXPECT_FOLLOWS(DispatchArgs, y, z);
HOLLOW_EXPECT_LAST(DispatchArgs, z);

HOLLOW_EXPECT_FIRST(QueueCounters, rayCount);
HOLLOW_EXPECT_FOLLOWS(QueueCounters, rayCount, hitCount);
HOLLOW_EXPECT_FOLLOWS(QueueCounters, hitCount, shadowCount);
HOLLOW_EXPECT_FOLLOWS(QueueCounters, shadowCount, nonFiniteCount);
HOLLOW_EXPECT_FOLLOWS(QueueCounters, nonFiniteCount, totalRays);
HOLLOW_EXPECT_FOLLOWS(QueueCounters, totalRays, totalShadowRays);
HOLLOW_EXPECT_FOLLOWS(QueueCounters, totalShadowRays, pad0);
HOLLOW_EXPECT_FOLLOWS(QueueCounters, pad0, dispatch);
HOLLOW_EXPECT_FOLLOWS(QueueCounters, dispatch, pad1);
HOLLOW_EXPECT_LAST(QueueCounters, pad1);

HOLLOW_EXPECT_FIRST(RayWorkItem, origin);
HOLLOW_EXPECT_FOLLOWS(RayWorkItem, origin, pixel);
HOLLOW_EXPECT_FOLLOWS(RayWorkItem, pixel, direction);
HOLLOW_EXPECT_FOLLOWS(RayWorkItem, direction, mixturePdf);
HOLLOW_EXPECT_LAST(RayWorkItem, mixturePdf);

HOLLOW_EXPECT_FIRST(HitWorkItem, ray);
HOLLOW_EXPECT_FOLLOWS(HitWorkItem, ray, triangle);
HOLLOW_EXPECT_FOLLOWS(HitWorkItem, triangle, barycentrics);
HOLLOW_EXPECT_FOLLOWS(HitWorkItem, barycentrics, t);
HOLLOW_EXPECT_LAST(HitWorkItem, t);

HOLLOW_EXPECT_FIRST(ShadowWorkItem, origin);
HOLLOW_EXPECT_FOLLOWS(ShadowWorkItem, origin, pixel);
HOLLOW_EXPECT_FOLLOWS(ShadowWorkItem, pixel, direction);
HOLLOW_EXPECT_FOLLOWS(ShadowWorkItem, direction, tMax);
HOLLOW_EXPECT_FOLLOWS(ShadowWorkItem, tMax, radiance);
HOLLOW_EXPECT_LAST(ShadowWorkItem, radiance);

HOLLOW_EXPECT_FIRST(GuideWorkItem, axis);
HOLLOW_EXPECT_FOLLOWS(GuideWorkItem, axis, probability);
HOLLOW_EXPECT_FOLLOWS(GuideWorkItem, probability, exponent);
HOLLOW_EXPECT_FOLLOWS(GuideWorkItem, exponent, node);
HOLLOW_EXPECT_FOLLOWS(GuideWorkItem, node, pad0);
HOLLOW_EXPECT_FOLLOWS(GuideWorkItem, pad0, pad1);
HOLLOW_EXPECT_LAST(GuideWorkItem, pad1);

HOLLOW_EXPECT_FIRST(NodeGuide, probability);
HOLLOW_EXPECT_FOLLOWS(NodeGuide, probability, exponent);
HOLLOW_EXPECT_LAST(NodeGuide, exponent);

HOLLOW_EXPECT_FIRST(GuideRecord, node);
HOLLOW_EXPECT_FOLLOWS(GuideRecord, node, mixturePdf);
HOLLOW_EXPECT_FOLLOWS(GuideRecord, mixturePdf, bsdfPdf);
HOLLOW_EXPECT_FOLLOWS(GuideRecord, bsdfPdf, direct);
HOLLOW_EXPECT_FOLLOWS(GuideRecord, direct, lobePdf);
HOLLOW_EXPECT_FOLLOWS(GuideRecord, lobePdf, contribution);
HOLLOW_EXPECT_FOLLOWS(GuideRecord, contribution, pathRays);
HOLLOW_EXPECT_FOLLOWS(GuideRecord, pathRays, pixelMean);
HOLLOW_EXPECT_LAST(GuideRecord, pixelMean);

static_assert(alignof(glm::vec3) == 4 && alignof(glm::vec2) == 4, "GLM vectors must align as scalar GLSL ones");

// Indirect dispatch arguments must be 4-byte aligned and laid out as VkDispatchIndirectCommand.
TEST(Layout, DispatchArgsMatchVulkan) {
    EXPECT_EQ(sizeof(DispatchArgs), 12u);
    EXPECT_EQ(offsetof(QueueCounters, dispatch) % 4, 0u);
}

// A few absolute offsets the host code relies on (vkCmdFillBuffer of queue counters, push constants).
TEST(Layout, OffsetsTheHostUses) {
    EXPECT_EQ(offsetof(QueueCounters, hitCount), 8u);
    EXPECT_EQ(offsetof(QueueCounters, dispatch), 32u);
    EXPECT_EQ(offsetof(PushConstants, stage), 16u);
    EXPECT_EQ(offsetof(FrameUniforms, lightCount), 64u);
}

}  // namespace hollow::gpu
