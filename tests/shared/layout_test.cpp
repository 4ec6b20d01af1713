// Field offsets of the structs shared with GLSL: with the scalar block layout every member sits at its
// packed C offset, so these checks fail the build if a member is reordered or resized on one side.
#include <cstddef>

#include <gtest/gtest.h>

#include "shared/layout.h"

namespace hollow::gpu {

static_assert(offsetof(BvhNode, firstChildOrTriangle) == 12);
static_assert(offsetof(BvhNode, boundsMax) == 16);
static_assert(offsetof(BvhNode, triangleCount) == 28);
static_assert(offsetof(TriangleShading, uv0) == 36);
static_assert(offsetof(TriangleShading, material) == 60);
static_assert(offsetof(Material, emission) == 16);
static_assert(offsetof(Material, dielectricF0) == 32);
static_assert(offsetof(Material, doubleSided) == 60);
static_assert(offsetof(Light, position) == 16);
static_assert(offsetof(Light, intensity) == 48);
static_assert(offsetof(FrameUniforms, width) == 44);
static_assert(offsetof(FrameUniforms, lightCount) == 64);
static_assert(offsetof(QueueCounters, dispatch) == 32);
static_assert(offsetof(RayWorkItem, bsdfPdf) == 28);
static_assert(offsetof(ShadowWorkItem, radiance) == 32);
static_assert(offsetof(PushConstants, stage) == 16);

// Indirect dispatch arguments must be 4-byte aligned and laid out as VkDispatchIndirectCommand.
TEST(Layout, DispatchArgsMatchVulkan) {
    EXPECT_EQ(sizeof(DispatchArgs), 12u);
    EXPECT_EQ(offsetof(QueueCounters, dispatch) % 4, 0u);
}

}  // namespace hollow::gpu
