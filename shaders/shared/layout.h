// Buffer layouts, binding numbers and workgroup sizes shared by the host and every kernel. All buffers use
// the scalar block layout, so a struct has the same bytes in C++ and GLSL; sizes are asserted in C++.
#ifndef HOLLOW_LAYOUT_H
#define HOLLOW_LAYOUT_H
#include "shared/glsl_cpp.h"

HOLLOW_BEGIN

#define HOLLOW_WORKGROUP_SIZE 64
#define HOLLOW_BVH_STACK_SIZE 64
#define HOLLOW_INVALID_INDEX 0xffffffffu

// Scene buffers. The large arrays (BVH to environment sampling tables) are bound where each fits
// maxStorageBufferRange, else read through the device addresses in SceneArrays (HOLLOW_SPEC_SCENE_BY_ADDRESS).
#define BINDING_SCENE_ARRAYS 0
#define BINDING_BVH_NODES 1
#define BINDING_WIDE_BVH_NODES 2
#define BINDING_TRIANGLES 3
#define BINDING_TRIANGLE_SHADING 4
#define BINDING_TEXELS 5
#define BINDING_ENVIRONMENT_RADIANCE 6
#define BINDING_ENVIRONMENT_CDF 7
#define BINDING_MATERIALS 8
#define BINDING_LIGHTS 9
#define BINDING_TEXTURES 10
#define BINDING_GUIDE_ROOT_GRID 11 // cell -> field root (nearest_node_lookup.h)
// Wavefront queues and path state.
#define BINDING_COUNTERS 12
#define BINDING_RAY_QUEUE_0 13
#define BINDING_RAY_QUEUE_1 14
#define BINDING_HIT_QUEUE 15
#define BINDING_SHADOW_QUEUE 16
#define BINDING_PATH_THROUGHPUT 17
#define BINDING_PATH_RADIANCE 18
// Film.
#define BINDING_FILM_SUM 19
#define BINDING_FILM_SQUARES 20
// Skeleton guiding.
#define BINDING_IMPORTANCE_POINTS 21
#define BINDING_NEAREST_NODE_GRID 22
#define BINDING_GUIDES 23
#define BINDING_NODE_GUIDES 24
#define BINDING_GUIDE_RECORDS 25
// The learned guide field (guide_field.h).
#define BINDING_GUIDE_SPATIAL_NODES 26
#define BINDING_GUIDE_QUAD_NODES 27
#define BINDING_FIELD_VERTICES 28
#define BINDING_PATH_FIELD_STATES 29
#define BINDING_PATH_COPIES 30
// The skeleton lobe's guides and guided roulette's split copies never meet in one render (the field
// traces no lobe), and lavapipe binds at most 32 storage buffers per stage: they share a binding.
#define BINDING_SPLIT_QUEUE BINDING_GUIDES
#define HOLLOW_BINDING_COUNT 31 // storage buffers, bindings 0 .. 30

// Uniform buffers, after the storage buffers. First the frame's (FrameBlock: the render's settings and
// the windows), on every device: every kernel reads it at every vertex, at addresses the same in all
// lanes, which llvmpipe reads as one word for the row, where from a storage buffer it loops over the
// lanes (lavapipe, 64x64, guide: sky-room's shade stage, with its window loops in light sampling, 3.50 ->
// 3.08 s; corridor-1's 2.74-2.81 -> 2.57-2.69 s; the Cornell box with bsdf the same). Then, on CPU
// devices (host/gpu/gpu_scene.h), copies of the two-wide BVH and the triangles, for a scene small enough
// for them (lib/scene_arrays.glsl), and of the materials and lights, where they fit
// (lib/scene_access.glsl). Mesa 22.3's llvmpipe reads a storage buffer one SIMD lane at a time, in a loop
// that tests each lane's execution bit and the buffer's bound, but gathers a uniform buffer's words
// without a branch: a Cornell box render's traversal kernels took 17 % less time from them, its shade
// stage 9-14 % less from the materials and lights there.
#define BINDING_FRAME 31
#define BINDING_UNIFORM_BVH_NODES 32
#define BINDING_UNIFORM_TRIANGLES 33
#define BINDING_UNIFORM_MATERIALS 34
#define BINDING_UNIFORM_LIGHTS 35
#define HOLLOW_UNIFORM_BINDING_COUNT 5  // the frame's and the four copies'
#define HOLLOW_UNIFORM_ARRAY_BYTES 65536u  // each at most: the least maxUniformBufferRange of desktop GPUs
// Each copy's element count, fixed (not a pipeline constant, so that every scene shares the compiled
// kernels): its buffer is padded to it. Elements of 32, 36, 64 and 64 bytes (static_asserts in
// host/gpu/gpu_scene.cpp).
#define HOLLOW_UNIFORM_BVH_NODES 2048u
#define HOLLOW_UNIFORM_TRIANGLES 1820u
#define HOLLOW_UNIFORM_MATERIALS 1024u
#define HOLLOW_UNIFORM_LIGHTS 1024u

// Uniform texel buffers, after the uniform ones, on CPU devices: both BVHs (the two-wide one where it is
// not in its uniform copy), through texel views of their storage buffers (lib/scene_arrays.glsl).
// llvmpipe fetches a 16-byte texel per lane with one gather, where it reads a storage buffer word by word
// and lane by lane: on Sponza the four-wide tree's closest-hit kernel took 0.52-0.61 s instead of
// 1.04 s (the two-wide tree's from storage 0.87-0.89 s). Triangles read as texels were slower than as
// storage (9 one-word or 3 three-word texels each), so they stay storage buffers. The environment's
// radiance and sampling tables are read through them too (one-float texels, a format every device
// views), where the map's binary searches read an entry per step: shade stage 2-8 % faster with a map.
#define BINDING_TEXEL_BVH_NODES 36      // two 32-bit uvec4 texels a BvhNode
#define BINDING_TEXEL_WIDE_BVH_NODES 37 // eight a WideBvhNode
#define BINDING_TEXEL_ENVIRONMENT_RADIANCE 38 // three 32-bit float texels a texel's radiance
#define BINDING_TEXEL_ENVIRONMENT_CDF 39      // one a table entry
#define HOLLOW_SCENE_TEXEL_BINDING_COUNT 4
// And the guide field's nodes, on a CPU device (lib/scene_access.glsl).
#define BINDING_TEXEL_GUIDE_SPATIAL_NODES 40 // four texels a GuideSpatialNode
#define BINDING_TEXEL_GUIDE_QUAD_NODES 41    // two a GuideQuadNode
#define HOLLOW_TEXEL_BINDING_COUNT 6

// Device addresses (low word, high word) of the scene's arrays that grow with its input, for scenes where
// one of them is larger than maxStorageBufferRange (128 MiB on lavapipe: about 2M triangles' shading):
// read through buffer references (lib/scene_arrays.glsl), no array is bounded by it. Bound buffers are
// the default because lavapipe traverses a third slower through addresses.
struct SceneArrays {
    uvec2 bvhNodes;            // BvhNode[]
    uvec2 wideBvhNodes;        // WideBvhNode[]
    uvec2 triangles;           // Triangle[]
    uvec2 shading;             // TriangleShading[]
    uvec2 texels;              // uint[]: RGBA8 texels of every texture
    uvec2 environmentRadiance; // vec3[]: the environment map (environment.h)
    uvec2 environmentCdf;      // float[]: its sampling tables
};
HOLLOW_STATIC_ASSERT_SIZE(SceneArrays, 56);

// Two-wide BVH node: an interior node stores its children's indices, a leaf a triangle range.
struct BvhNode {
    vec3 boundsMin;
    uint firstChildOrTriangle; // interior: left child (right = left + 1); leaf: first triangle
    vec3 boundsMax;
    uint triangleCount;        // 0 for interior nodes
};
HOLLOW_STATIC_ASSERT_SIZE(BvhNode, 32);

// Pipeline (specialization) constants: what a render does not use is not compiled into its kernels.
#define HOLLOW_SPEC_WIDE_BVH 0           // rays traverse the four-wide BVH (else the two-wide one)
#define HOLLOW_SPEC_LIGHTS_AT_INFINITY 1 // the scene has an environment or a sun: misses look them up
#define HOLLOW_SPEC_GUIDE_FIELD 2        // the render learns a guide field (HOLLOW_FLAG_GUIDE_FIELD may be set)
#define HOLLOW_SPEC_SKELETON_GUIDE 3     // the render may sample the skeleton lobe (HOLLOW_FLAG_GUIDE may be set)
#define HOLLOW_SPEC_GUIDE_RECORDS 4      // adaptive guiding may record (HOLLOW_FLAG_GUIDE_LEARNING may be set)
#define HOLLOW_SPEC_SCENE_BY_ADDRESS 5   // the scene's large arrays are read through SceneArrays' addresses
#define HOLLOW_SPEC_WINDOWS 6            // how many windows environment light samples may go through (window_sampling.h)
#define HOLLOW_SPEC_SCENE_IN_UNIFORMS 7  // the two-wide BVH and the triangles are read from uniform buffers
#define HOLLOW_SPEC_TABLES_IN_UNIFORMS 8 // the materials and the lights are read from uniform buffers
#define HOLLOW_SPEC_SCENE_IN_TEXELS 9  // both BVHs and the environment are read from uniform texel buffers
#define HOLLOW_SPEC_FIELD_IN_TEXELS 10 // the guide field's nodes are read from uniform texel buffers
#define HOLLOW_SPEC_COUNT 11

// Four-wide BVH node, collapsed from the two-wide tree (wide_bvh.h): each slot holds a child's box and
// either an inner node's index (count 0) or a leaf's triangle range (count > 0); unused slots have
// count HOLLOW_WIDE_BVH_EMPTY. A node's children's boxes are read with it, one load per step.
#define HOLLOW_WIDE_BVH_EMPTY 0xffffffffu
#define HOLLOW_WIDE_BVH_STACK_SIZE 96
struct WideBvhNode {
    vec3 childMin[4];
    vec3 childMax[4];
    uint child[4];
    uint count[4];
};
HOLLOW_STATIC_ASSERT_SIZE(WideBvhNode, 128);

// World-space vertices, in BVH leaf order.
struct Triangle {
    vec3 p0;
    vec3 p1;
    vec3 p2;
};
HOLLOW_STATIC_ASSERT_SIZE(Triangle, 36);

struct TriangleShading {
    vec3 n0;
    vec3 n1;
    vec3 n2;
    vec2 uv0;
    vec2 uv1;
    vec2 uv2;
    uint material;
    uint light; // index into the light list when the triangle emits, else HOLLOW_INVALID_INDEX
};
HOLLOW_STATIC_ASSERT_SIZE(TriangleShading, 68);

#define HOLLOW_NO_TEXTURE 0xffffffffu

struct Material {
    vec3 baseColor;
    uint baseColorTexture;
    vec3 emission; // emissiveFactor * emissiveStrength
    uint emissiveTexture;
    vec3 dielectricF0;
    float specularWeight;
    float metallic;
    float roughness;
    uint metallicRoughnessTexture;
    uint doubleSided;
};
HOLLOW_STATIC_ASSERT_SIZE(Material, 64);

#define HOLLOW_LIGHT_TRIANGLE 0u
#define HOLLOW_LIGHT_POINT 1u
#define HOLLOW_LIGHT_SPOT 2u
#define HOLLOW_LIGHT_DIRECTIONAL 3u
#define HOLLOW_LIGHT_ENVIRONMENT 4u // the equirectangular map of environment.h
#define HOLLOW_LIGHT_SUN 5u         // a disk of uniform radiance at infinity, seen under a cone

// One entry of the light list. cdf is the inclusive cumulative selection probability (by power), so the
// list doubles as the sampling table; pmf = cdf[i] - cdf[i-1] is stored to avoid a second read.
struct Light {
    uint type;
    uint triangle;  // HOLLOW_LIGHT_TRIANGLE: index into the triangle buffers
    float cdf;
    float pmf;
    vec3 position;  // point, spot
    float cosOuter; // spot cone; sun: cosine of its angular radius
    vec3 direction; // spot, directional, sun: direction the light travels
    float cosInner;
    vec3 intensity; // point, spot: W/sr (color * intensity); directional: irradiance; sun: radiance
    float pad;
};
HOLLOW_STATIC_ASSERT_SIZE(Light, 64);

// Textures are RGBA8 texels packed one uint each into one buffer (lavapipe has no descriptor indexing).
struct TextureInfo {
    uint offset;
    uint width;
    uint height;
    uint srgb;
};
HOLLOW_STATIC_ASSERT_SIZE(TextureInfo, 16);

#define HOLLOW_FLAG_NEE 1u
#define HOLLOW_FLAG_GUIDE 2u        // skeleton guiding on (c > 0 where the skeleton allows)
#define HOLLOW_FLAG_WIDE_NODE_IDS 4u // nearest-node bricks hold 32-bit ids (else two 16-bit ids per word)
#define HOLLOW_FLAG_ADAPTIVE_GUIDE 8u // c and s per skeleton node (NodeGuide), learned between samples
#define HOLLOW_FLAG_GUIDE_LEARNING 16u // adaptive guiding records first bounces (not given fixed node guides)
#define HOLLOW_FLAG_GUIDE_FIELD 32u    // vertices look up and learn the guide field (guide_field.h) ...
#define HOLLOW_FLAG_FIELD_SAMPLING 256u // ... and bounces mix it with the BSDF (else it serves guided roulette)
#define HOLLOW_FLAG_FIELD_ON_SKELETON 64u // the field's spatial roots are the skeleton's node regions
#define HOLLOW_FLAG_GUIDED_ROULETTE 128u  // roulette and splitting by expected contribution (guided_roulette.h)
#define HOLLOW_FLAG_FIELD_EXPLORE 512u // field leaves that are off skip the field but for the vertices that
                                       // explore (path_vertex.h's vertexStrategy)
#define HOLLOW_FLAG_FIELD_ROOT_GRID 1024u // on the skeleton, vertices find their field root in the field's own
                                          // grid (its nodes are grouped into fewer roots), else their node is it

// The nearest-node grid's bricks (see nearest_node_lookup.h).
#define HOLLOW_NODE_BRICK_SIZE 4u
#define HOLLOW_UNIFORM_BRICK 0x80000000u
// The grids packed that way (scene_access.h's packedGridWord): cell -> skeleton node, and cell -> the
// guide field root of its node.
#define HOLLOW_GRID_NEAREST_NODE 0u
#define HOLLOW_GRID_FIELD_ROOT 1u

// A rectangle a point samples by area (guide_portal.h): a guide field leaf's portal, where `share` is
// the share of the leaf's guide density it takes (0 where the leaf has none), or a window the sky
// shows through (window_sampling.h), where edgeU x edgeV points outside and `share` is unused (0).
struct GuidePortal {
    vec3 corner;   // the rectangle is corner + u edgeU + v edgeV, u and v in [0, 1]
    float share;
    vec3 edgeU;
    vec3 edgeV;
};
HOLLOW_STATIC_ASSERT_SIZE(GuidePortal, 40);

// Windows next-event estimation samples the environment through (window_sampling.h), at most.
#define HOLLOW_MAX_WINDOWS 8u

// A window as light samples read it, several times per sample: the rectangle corner + u edgeU + v edgeV
// (u, v in [0, 1]) with what every test of it needs, computed once (window.h's makeWindow).
struct Window {
    vec3 corner;
    float inverseLengthU2;  // 1 / |edgeU|^2
    vec3 edgeU;
    float inverseLengthV2;  // 1 / |edgeV|^2
    vec3 edgeV;
    vec3 areaNormal;  // edgeU x edgeV: out of the scene, its length the area
    vec3 centre;
};
HOLLOW_STATIC_ASSERT_SIZE(Window, 68);

// The lights of a scene as the kernels see them: the list's length, which of its entries lie at
// infinity, where rays that leave the scene find them (environment.h), and how many windows the
// environment is sampled through from inside (none unless the skeleton found them; FrameBlock).
struct SceneLights {
    uint count;
    uint environment;        // index of the HOLLOW_LIGHT_ENVIRONMENT entry, HOLLOW_INVALID_INDEX if none
    uint sun;                // index of the HOLLOW_LIGHT_SUN entry, HOLLOW_INVALID_INDEX if none
    uvec2 environmentSize;   // texels of the map: width (longitude), height (latitude)
    float environmentRotation; // radians about +y
    uint cameraSeesInfinite;   // 1: camera rays see the environment and the sun (the descriptor's background)
    uint windowCount;
    // Of the sky seen from points inside that see a window, the share seen through other openings (the
    // skeleton's window coverage, 1 - it): what light samples keep of the sky's and the sun's weight by
    // power where the windows say they do not reach (light_groups.h).
    float skyBesideWindows;
};
HOLLOW_STATIC_ASSERT_SIZE(SceneLights, 36);

// Constants of one render, uploaded once.
struct FrameUniforms {
    vec3 cameraPosition;
    float tanHalfFovY;
    vec3 cameraForward;
    float aspect;
    vec3 cameraRight;
    uint width;
    vec3 cameraUp;
    uint height;
    SceneLights lights;
    uint maxDepth;
    uint seed;
    uint flags;
    uint rouletteDepth;
    uint skeletonNodeCount;
    float guideProbability; // c: probability of sampling the skeleton lobe where it is usable
    float guideExponent;    // s: the lobe's cos^s exponent
    vec3 skeletonOrigin;    // nearest-node grid: world position of cell (0, 0, 0)'s corner
    float skeletonCellSize;
    uvec3 skeletonSize;
    float guideLookupOffset; // the grid is read at x + n * offset, on the side the ray came from
    float rouletteFloor;     // Russian roulette survives with at least this probability ...
    uint rouletteFloorDepth; // ... at bounces before this one
    uint copySlots;          // kernels: path state slots per camera path, one per copy splitting may make
    float trialPixelShare;   // the guide field trial's pass: the share of pixels rendering unguided, else 0 ...
    uint trialPixelFlags;    // ... with these flags (shared/trial_pixels.h)
};
HOLLOW_STATIC_ASSERT_SIZE(FrameUniforms, 180);

// The frame's storage buffer: the frame, then the windows its environment light samples go through
// (frame.lights.windowCount of them), read through sceneWindow (scene_access.h) and not kept in the
// frame, which functions take by value: on lavapipe copying 8 windows with it doubled the shade stage.
struct FrameBlock {
    FrameUniforms frame;
    Window windows[HOLLOW_MAX_WINDOWS];
};
HOLLOW_STATIC_ASSERT_SIZE(FrameBlock, 724);

// Per-dispatch values. A pass traces pixels pixelOffset .. pixelOffset + pixelCount - 1 for one sample, or
// for several where the film is small (pathCount / pixelCount samples from sampleIndex on): its camera
// path i is pixel pixelOffset + i % pixelCount's sample sampleIndex + i / pixelCount (lib/pass_paths.glsl).
struct PushConstants {
    uint sampleIndex;
    uint depth;
    uint pixelOffset;
    uint pixelCount;
    uint stage;      // prepare_dispatch: which stage comes next (HOLLOW_DISPATCH_*)
    uint pathCount;  // camera paths in the pass: pixelCount times its samples
};
HOLLOW_STATIC_ASSERT_SIZE(PushConstants, 24);

struct DispatchArgs {
    uint x;
    uint y;
    uint z;
};

#define HOLLOW_DISPATCH_INTERSECT 0
#define HOLLOW_DISPATCH_SHADE 1
#define HOLLOW_DISPATCH_SHADOW 2
#define HOLLOW_DISPATCH_SPLIT 3
#define HOLLOW_DISPATCH_MISS 4
#define HOLLOW_DISPATCH_STAGES 5

// Queue sizes, turned into indirect dispatch arguments by prepare_dispatch between stages.
struct QueueCounters {
    uint rayCount[2];
    uint hitCount;
    uint shadowCount;
    uint splitCount;      // copies the shade stage split off at this depth (SplitCopyWorkItem)
    uint missCount;       // rays that left the scene at this depth (lib/miss_queue.glsl)
    uint nonFiniteCount;
    uint totalRays;       // closest-hit rays traced in this pass
    uint totalShadowRays; // shadow rays traced in this pass
    uint rouletteEnded;   // paths guided roulette ended at a vertex in this pass
    DispatchArgs dispatch[HOLLOW_DISPATCH_STAGES];
    uint splitCopies;     // copies guided roulette added by splitting in this pass
    uint trialPixelPaths;      // of the pass's camera paths, those at the field trial's unguided pixels ...
    uint trialPixelRays;       // ... their closest-hit rays ...
    uint trialPixelShadowRays; // ... and shadow rays (shared/trial_pixels.h)
};
HOLLOW_STATIC_ASSERT_SIZE(QueueCounters, 116);

struct RayWorkItem {
    vec3 origin;
    uint pixel;     // index within the pass
    vec3 direction;
    float mixturePdf;  // density of the bounce that made this ray under its sampling mixture (solid
                       // angle), what emitter hits are MIS-weighted against; 0 for camera rays
};
HOLLOW_STATIC_ASSERT_SIZE(RayWorkItem, 32);

struct HitWorkItem {
    uint ray;       // index in the current ray queue
    uint triangle;
    vec2 barycentrics;
    float t;
};
HOLLOW_STATIC_ASSERT_SIZE(HitWorkItem, 20);

// A shadow ray carries the contribution it adds to its pixel if unoccluded.
struct ShadowWorkItem {
    vec3 origin;
    uint pixel;
    vec3 direction;
    float tMax;
    vec3 radiance;
};
HOLLOW_STATIC_ASSERT_SIZE(ShadowWorkItem, 44);

// Per hit: the skeleton lobe's axis and the probability c of sampling it there (0 where the lobe is
// below the surface, its importance point is hidden, or there is no skeleton), and its exponent s.
struct GuideWorkItem {
    vec3 axis;
    float probability;
    float exponent;
    // The skeleton node whose guide applies (with the guide field: the field leaf the vertex found, for
    // its record); HOLLOW_INVALID_INDEX where the guide falls back.
    uint node;
    // The guide field's leaf (GuideSpatialNode index) whose distribution replaces the lobe, with
    // probability c; HOLLOW_INVALID_INDEX for the skeleton lobe. Then axis is the surface normal the
    // distribution's product with the cosine is taken against.
    uint fieldLeaf;
    // The field leaf's estimate of the radiance a vertex there sends back (luminance); 0 where unknown.
    float outgoingRadiance;
    float directRadiance;  // ... and of the part of it the vertex's light sample brings
};
HOLLOW_STATIC_ASSERT_SIZE(GuideWorkItem, 36);

// Adaptive guiding (--c-skel auto): the c and s of every skeleton node, fixed during a sample.
struct NodeGuide {
    float probability;
    float exponent;
};
HOLLOW_STATIC_ASSERT_SIZE(NodeGuide, 8);

// What adaptive guiding learns from: one record per path, of its first bounce where a guide applies.
// The host turns it into second-moment estimates of every candidate (c, s) (host/film/adaptive_guide.h).
struct GuideRecord {
    uint node;          // HOLLOW_INVALID_INDEX: no record for this path
    float mixturePdf;   // density of the sampled direction under the vertex's own (c, s); 0 if none
    float bsdfPdf;      // its density under BSDF sampling alone
    float direct;       // luminance the vertex adds itself (emission, its light sample), not through it
    vec3 lobePdf;       // its skeleton-lobe density for each candidate exponent (guideExponentCandidates)
    float contribution; // luminance the path gathered through the sampled direction
    float pathRays;     // closest-hit rays the path traced after the first bounce: its cost from there
    float pixelMean;    // luminance of the pixel's estimate before this sample (0 at the first): the
                        // learner weighs the record's variance by it, as relative MSE weighs pixels
};
HOLLOW_STATIC_ASSERT_SIZE(GuideRecord, 40);

// The learned guide field (guide_field.h). Spatial cells form binary trees (Mueller 2017's S-tree), one
// root per skeleton node (HOLLOW_FLAG_FIELD_ON_SKELETON) or one over the scene; each leaf holds a
// quadtree over the equal-area square of directions.
#define HOLLOW_GUIDE_SPATIAL_LEAF 3u
#define HOLLOW_GUIDE_SPATIAL_REDIRECT 4u  // an entry (a skeleton node) that leads to its root, `child`
#define HOLLOW_GUIDE_MAX_QUAD_DEPTH 10u
// Quadtree levels whose quadrants are weighted by the cosine bound (quadrants are 1/64 of the sphere
// after them, and the bound hardly differs between siblings deeper down).
#define HOLLOW_GUIDE_COSINE_LEVELS 3u
// Under HOLLOW_FLAG_FIELD_EXPLORE, where a leaf samples the BSDF alone (c = 0), the share of its vertices
// that explore: they sample the field with HOLLOW_GUIDE_EXPLORE_PROBABILITY and give it records
// (path_vertex.h's vertexStrategy). Only they pay for the field's walks, and the leaf keeps learning, so
// that it can turn itself on again.
#define HOLLOW_GUIDE_OFF_RECORD_SHARE 0.25f
#define HOLLOW_GUIDE_EXPLORE_PROBABILITY 0.5f

struct GuideSpatialNode {
    uint axis;     // 0, 1, 2: interior, split across x, y or z; HOLLOW_GUIDE_SPATIAL_LEAF: a leaf;
                   // HOLLOW_GUIDE_SPATIAL_REDIRECT: an entry whose root is node `child`
    float split;   // interior: the plane; positions at or above it go to child + 1
    uint child;    // interior: the first child; leaf: the root of its quadtree (GuideQuadNode index)
    float guideProbability; // leaf: c, the probability of sampling the field rather than the BSDF
    float outgoingRadiance; // leaf: mean luminance its vertices sent back toward their paths (light
                            // sample and continuation, per unit throughput); 0 until it has learned it
    float directRadiance;   // leaf: the part of outgoingRadiance their light samples brought
    GuidePortal portal;     // leaf: its portal
};
HOLLOW_STATIC_ASSERT_SIZE(GuideSpatialNode, 64);

// One quadtree node: its four quadrants' flux (child i covers x half i & 1, y half i >> 1) and their
// nodes, 0 for a quadrant that is a leaf (a root is never a child).
struct GuideQuadNode {
    vec4 flux;
    uvec4 child;
};
HOLLOW_STATIC_ASSERT_SIZE(GuideQuadNode, 32);

// What the field learns from: one path vertex whose continuation was drawn, and the radiance that came
// back through it (field_record.h).
struct GuideFieldRecord {
    vec3 direction;     // the continuation, world space
    uint leaf;          // the spatial leaf (GuideSpatialNode index) the vertex looked up, in this pass's field
    float radiance;     // luminance of the incident radiance estimate along it (not the vertex's own NEE)
    float mixturePdf;   // its density under the vertex's mixture
    float guidePdf;     // ... under the field's quadtree alone (0 where it had nothing above the surface)
    float portalPdf;    // ... under the leaf's portal alone (0 where it has none, or the direction misses it)
    float bsdfPdf;      // ... under the BSDF alone
    float bsdfCosine;   // luminance of f * |cos| toward it
    float outgoing;     // luminance of what the vertex sent back (light sample and continuation) per unit
                        // of the throughput that reached it
    float direct;       // ... of that, what its light sample brought
};
HOLLOW_STATIC_ASSERT_SIZE(GuideFieldRecord, 48);

// A recorded vertex whose path is still being traced (field_record.h): its record, radiance still 0, and
// what finishing it needs.
struct FieldVertex {
    GuideFieldRecord record;
    vec3 radianceBefore;  // the path's radiance after the vertex's own emission and light sample (the
                          // kernels: before the light sample, which the host adds where it arrived)
    vec3 throughputAfter; // the continuation's throughput
    vec3 ownLight;        // what the vertex's light sample added (the kernels: would add, unoccluded)
    vec3 throughputIn;    // the throughput that reached the vertex
    uint spare;           // kernels: the copy slots after the vertex's own that its continuation's copies
                          // may take (guided_roulette.h): what it gathers is in all of them
};
HOLLOW_STATIC_ASSERT_SIZE(FieldVertex, 100);

// The kernels keep the field vertices of the first HOLLOW_FIELD_RECORDED_DEPTHS bounces of each camera
// path's first copy (the one that is never split off), one layer per bounce (vertex of bounce d of path i
// at d * pathCount + i); deeper vertices, and the copies splitting adds, give no record.
#define HOLLOW_FIELD_RECORDED_DEPTHS 12u

// From field pass HOLLOW_FIELD_THINNED_PASS on (the field fixed; pass k holds samples 2^k - 1 ..
// 2^(k+1) - 2), a pass takes records from about HOLLOW_FIELD_RECORDED_PATHS of its camera paths where it
// holds more, drawn at random, but from no fewer than the pass before it did, nor fewer than
// HOLLOW_FIELD_LEAST_RECORDED_SHARE of them (shared/field_record_share.h).
#define HOLLOW_FIELD_THINNED_PASS 5u
#define HOLLOW_FIELD_RECORDED_PATHS 65536.0f
#define HOLLOW_FIELD_LEAST_RECORDED_SHARE 0.0625f
// The guide field trial's pixel trial: field pass 3, samples 7-14, of which about this many camera paths
// render unguided (shared/trial_pixels.h).
#define HOLLOW_TRIAL_PIXEL_FIRST_SAMPLE 7u
#define HOLLOW_TRIAL_PIXEL_END_SAMPLE 15u
#define HOLLOW_TRIAL_PIXEL_SAMPLES 32768.0f
#define HOLLOW_TRIAL_PIXEL_MOST_SHARE 0.5f

// Per path of a pass, what the kernels keep of the guide field and guided roulette.
struct PathFieldState {
    uint recordedDepths;  // bit d: the vertex of bounce d holds a field vertex
    float estimate;       // guided roulette's I (pathEstimate)
    uint usedSlots;       // bit c: copy slot c of the camera path holds a copy's radiance
    uint litDepths;       // bit d: the light sample of bounce d's field vertex arrived (was not occluded)
};
HOLLOW_STATIC_ASSERT_SIZE(PathFieldState, 16);

// Per copy slot of a pass (copy slot c of camera path i at c * pathCount + i: lib/copy_slots.glsl): the copy's
// random-number branch and the slots after its own that its own copies may take (guided_roulette.h).
struct PathCopy {
    uint branch;
    uint spare;
};
HOLLOW_STATIC_ASSERT_SIZE(PathCopy, 8);

// A copy guided roulette split off at a vertex (guided_roulette.h), other than the vertex's first: the
// shade stage queues it and scatter_split_copies scatters it. On SIMD hardware a loop over a vertex's
// copies runs as often as its row's largest count, so one splitting lane had its whole row scatter
// twice: on corridor-1 about 7 % of vertices split, and the shade stage took 18 % longer per vertex.
struct SplitCopyWorkItem {
    uint hit;           // the vertex, in the hit queue (whose ray is still in the current ray queue)
    uint copy;          // which copy, 1 .. copies - 1
    PathCopy arrived;   // the arriving copy's state, which the vertex's first copy overwrites with its
                        // continuation's
    vec3 throughput;    // the throughput that reached the vertex (likewise overwritten)
    uint copies;        // the roulette decision (guided_roulette.h RouletteDecision)
    float weight;
    float survival;
};
HOLLOW_STATIC_ASSERT_SIZE(SplitCopyWorkItem, 40);

HOLLOW_END
#endif
