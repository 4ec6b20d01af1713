// Every buffer of the renderer, declared once; all kernels share one pipeline layout.
#ifndef HOLLOW_BINDINGS_GLSL
#define HOLLOW_BINDINGS_GLSL
#extension GL_EXT_scalar_block_layout : require
#include "shared/layout.h"
#include "lib/scene_arrays.glsl"

layout(scalar, binding = BINDING_MATERIALS) readonly buffer Materials { Material materials[]; };
layout(scalar, binding = BINDING_LIGHTS) readonly buffer Lights { Light lights[]; };
// Their uniform copies (layout.h), where kTablesInUniforms.
layout(constant_id = HOLLOW_SPEC_TABLES_IN_UNIFORMS) const bool kTablesInUniforms = false;
layout(scalar, binding = BINDING_UNIFORM_MATERIALS) uniform UniformMaterials {
    Material uniformMaterials[HOLLOW_UNIFORM_MATERIALS];
};
layout(scalar, binding = BINDING_UNIFORM_LIGHTS) uniform UniformLights {
    Light uniformLights[HOLLOW_UNIFORM_LIGHTS];
};
layout(scalar, binding = BINDING_TEXTURES) readonly buffer Textures { TextureInfo textures[]; };
layout(scalar, binding = BINDING_FRAME) uniform Frame {  // FrameBlock
    FrameUniforms frame;
    Window frameWindows[HOLLOW_MAX_WINDOWS];
};

layout(scalar, binding = BINDING_COUNTERS) coherent buffer Counters { QueueCounters counters; };
layout(scalar, binding = BINDING_RAY_QUEUE_0) buffer RayQueue0 { RayWorkItem rayQueue0[]; };
layout(scalar, binding = BINDING_RAY_QUEUE_1) buffer RayQueue1 { RayWorkItem rayQueue1[]; };
layout(scalar, binding = BINDING_HIT_QUEUE) buffer HitQueue { HitWorkItem hitQueue[]; };
layout(scalar, binding = BINDING_SHADOW_QUEUE) buffer ShadowQueue { ShadowWorkItem shadowQueue[]; };
layout(scalar, binding = BINDING_PATH_THROUGHPUT) buffer PathThroughput { vec3 pathThroughput[]; };
layout(scalar, binding = BINDING_PATH_RADIANCE) buffer PathRadiance { vec3 pathRadiance[]; };

layout(scalar, binding = BINDING_FILM_SUM) buffer FilmSum { vec4 filmSum[]; };
layout(scalar, binding = BINDING_FILM_SQUARES) buffer FilmSquares { vec4 filmSquares[]; };

layout(scalar, binding = BINDING_IMPORTANCE_POINTS) readonly buffer ImportancePoints { vec3 importancePoints[]; };
layout(scalar, binding = BINDING_NEAREST_NODE_GRID) readonly buffer NearestNodeGrid { uint nearestNodeWords[]; };
layout(scalar, binding = BINDING_GUIDE_ROOT_GRID) readonly buffer GuideRootGrid { uint fieldRootWords[]; };
layout(scalar, binding = BINDING_GUIDES) buffer Guides { GuideWorkItem guides[]; };
layout(scalar, binding = BINDING_SPLIT_QUEUE) buffer SplitQueue { SplitCopyWorkItem splitQueue[]; };  // aliases guides
layout(scalar, binding = BINDING_NODE_GUIDES) readonly buffer NodeGuides { NodeGuide nodeGuides[]; };
layout(scalar, binding = BINDING_GUIDE_RECORDS) buffer GuideRecords { GuideRecord guideRecords[]; };
layout(scalar, binding = BINDING_GUIDE_SPATIAL_NODES) readonly buffer GuideSpatialNodes { GuideSpatialNode guideSpatialNodes[]; };
layout(scalar, binding = BINDING_GUIDE_QUAD_NODES) readonly buffer GuideQuadNodes { GuideQuadNode guideQuadNodes[]; };
layout(scalar, binding = BINDING_FIELD_VERTICES) buffer FieldVertices { FieldVertex fieldVertices[]; };
layout(scalar, binding = BINDING_PATH_FIELD_STATES) buffer PathFieldStates { PathFieldState pathFieldStates[]; };
layout(scalar, binding = BINDING_PATH_COPIES) buffer PathCopies { PathCopy pathCopies[]; };

layout(push_constant, scalar) uniform Push { PushConstants push; };

// What the render may use, fixed when its pipelines are made (vk::createPipelineSet's specialization): the
// rest is not compiled into its kernels. The frame's flags then say what is on now (adaptive guiding
// retires mid-render).
layout(constant_id = HOLLOW_SPEC_WIDE_BVH) const bool kWideBvh = false;
layout(constant_id = HOLLOW_SPEC_LIGHTS_AT_INFINITY) const bool kLightsAtInfinity = false;
layout(constant_id = HOLLOW_SPEC_GUIDE_FIELD) const bool kGuideField = false;
layout(constant_id = HOLLOW_SPEC_SKELETON_GUIDE) const bool kSkeletonGuide = false;
layout(constant_id = HOLLOW_SPEC_GUIDE_RECORDS) const bool kGuideRecords = false;
layout(constant_id = HOLLOW_SPEC_WINDOWS) const uint kWindowCount = 0u;  // the frame's windowCount
#define HOLLOW_WINDOWS_COMPILED (kWindowCount > 0u)  // shared/window_sampling.h
#define HOLLOW_WINDOW_LOOP_COUNT(lights) kWindowCount

// Adaptive guiding is still learning: paths write their GuideRecord.
bool guideLearning() { return kGuideRecords && (frame.flags & HOLLOW_FLAG_GUIDE_LEARNING) != 0u; }
// The render learns a guide field: paths keep their field vertices and guided roulette's estimate; a
// path with frame f (shared/trial_pixels.h's pathFrame) does.
bool fieldLearningIn(FrameUniforms f) { return kGuideField && (f.flags & HOLLOW_FLAG_GUIDE_FIELD) != 0u; }
bool fieldLearning() { return fieldLearningIn(frame); }
// The skeleton lobe is sampled now.
bool skeletonGuide() { return kSkeletonGuide && (frame.flags & HOLLOW_FLAG_GUIDE) != 0u; }

layout(local_size_x = HOLLOW_WORKGROUP_SIZE) in;

// Ray queues are double-buffered by depth parity (pbrt-v4 wavefront).
RayWorkItem readRay(uint queue, uint index) {
    // if/else, not ?:, which glslang 12 miscompiles for buffer structs.
    if (queue == 0u) {
        return rayQueue0[index];
    }
    return rayQueue1[index];
}

void pushRay(uint queue, RayWorkItem item) {
    uint slot = atomicAdd(counters.rayCount[queue], 1u);
    if (queue == 0u) {
        rayQueue0[slot] = item;
    } else {
        rayQueue1[slot] = item;
    }
}

#endif
