#include "gpu/wavefront.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "guide/pass_records.h"
#include "guide/render_field.h"
#include "vk/check.h"

namespace hollow {
namespace {

constexpr VkDeviceSize dispatchOffset(int stage) {
    return offsetof(gpu::QueueCounters, dispatch) + sizeof(gpu::DispatchArgs) * VkDeviceSize(stage);
}

// Passes start at, and never shrink below, this many paths: fewer would pay each bounce's fixed cost
// several times per sample.
constexpr std::uint32_t kMinPassPaths = 65536;
// The kernels' descriptor set (shared/layout.h's bindings).
constexpr vk::Bindings kBindings{HOLLOW_BINDING_COUNT, BINDING_FRAME, HOLLOW_UNIFORM_BINDING_COUNT,
                                 BINDING_TEXEL_BVH_NODES, HOLLOW_TEXEL_BINDING_COUNT};

// A pass holds at most this many samples of each pixel (where the film is small enough for several).
constexpr std::uint32_t kMaxPassSamples = 64;

// The camera paths of as many samples of the whole film as a pass may hold.
std::uint64_t filmPassPaths(const IntegratorSettings& s) { return std::uint64_t(s.width) * s.height * kMaxPassSamples; }

// Camera paths per pass: the queues and path state hold maxPathsPerPass copy slots, copySlots per path.
std::uint32_t passCapacity(const IntegratorSettings& s) {
    std::uint32_t paths = std::max(1u, s.maxPathsPerPass / copySlots(s));
    return std::uint32_t(std::min<std::uint64_t>({filmPassPaths(s), paths, s.sampler.learnsField() ? kFieldPassPaths : paths}));
}

// Bounces recorded per submission; between submissions the pass checks whether any path is left.
constexpr std::uint32_t kDepthsPerSubmit = 8;

// Enough queries for every dispatch of one submission: camera + film + 8 per depth (a prepare_dispatch
// before each of intersect, shade, shadow and the skeleton lobe's guide rays or the field's split
// copies), two timestamps each.
constexpr std::uint32_t kTimestampCapacity = 2 * (2 + 8 * kDepthsPerSubmit) + 8;

// The kernels a render with pipeline constants `spec` may dispatch: the skeleton lobe's guide rays only
// where the lobe guides, the split copies only where the field learns (on lavapipe each of the two
// took 0.03-0.1 s to compile, in renders that never ran it).
std::vector<bool> kernelsDispatched(const std::vector<std::uint32_t>& spec) {
    std::vector<bool> used(kKernelCount, true);
    used[kTraceGuideRays] = spec[HOLLOW_SPEC_SKELETON_GUIDE] != 0;
    used[kScatterSplitCopies] = spec[HOLLOW_SPEC_GUIDE_FIELD] != 0;
    used[kShadeMisses] = spec[HOLLOW_SPEC_LIGHTS_AT_INFINITY] != 0;
    return used;
}

// A storage buffer the kernels may also read through a uniform texel view of 16-byte texels (the guide
// field's nodes: kFieldInTexels).
vk::Buffer createTexelReadBuffer(vk::Context& ctx, const char* name, VkDeviceSize size) {
    vk::Buffer b = vk::createBuffer(ctx, name, size, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
    try {
        vk::createTexelView(ctx, b, VK_FORMAT_R32G32B32A32_UINT, 16);
    } catch (...) {
        vk::destroyBuffer(ctx, b);
        throw;
    }
    return b;
}

// Buffers of at least `bytes`, from `initial`, grown by doubling: the descriptor set is rewritten only
// when one grows.
bool ensureCapacity(vk::Context& ctx, vk::Buffer& buffer, const char* name, VkDeviceSize bytes, VkDeviceSize initial) {
    if (buffer.buffer && buffer.size >= bytes) {
        return false;
    }
    VkDeviceSize size = buffer.buffer ? buffer.size : initial;
    while (size < bytes) size *= 2;
    vk::destroyBuffer(ctx, buffer);
    buffer = createTexelReadBuffer(ctx, name, size);
    return true;
}

}  // namespace

WavefrontIntegrator::WavefrontIntegrator(vk::Context& ctx, const SceneTables& tables, const GpuScene& scene,
                                         const IntegratorSettings& settings)
    : ctx_(ctx),
      scene_(scene),
      settings_(settings),
      passCapacity_(passCapacity(settings)),
      passPaths_(std::min(passCapacity_, kMinPassPaths)),  // grows to the device's speed
      learningFrame_(true),
      field_(renderField(settings, tables)),
      trial_(renderTrial(settings, kGpuFieldVertexCost)),
      timer_(ctx, kTimestampCapacity) {
    stats_.kernelSeconds.assign(kKernelCount, 0.0);
    try {
        createBuffers();
        const std::vector<std::uint32_t> spec = specialization();
        pipelines_ = vk::createPipelineSet(ctx, kBindings, sizeof(gpu::PushConstants), wavefrontShaders(),
                                           spec, kernelsDispatched(spec));
        bindAll();
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = ctx.commandPool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        HOLLOW_VK_CHECK(vkAllocateCommandBuffers(ctx.device, &alloc, &cmd_));
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        HOLLOW_VK_CHECK(vkCreateFence(ctx.device, &fenceInfo, nullptr, &fence_));
    } catch (...) {
        release();
        throw;
    }
}

WavefrontIntegrator::~WavefrontIntegrator() { release(); }

void WavefrontIntegrator::release() {
    if (ctx_.device) {
        vkDeviceWaitIdle(ctx_.device);
    }
    if (fence_) {
        vkDestroyFence(ctx_.device, fence_, nullptr);
        fence_ = VK_NULL_HANDLE;
    }
    if (cmd_) {
        vkFreeCommandBuffers(ctx_.device, ctx_.commandPool, 1, &cmd_);
        cmd_ = VK_NULL_HANDLE;
    }
    destroyBuffers();
    vk::destroyPipelineSet(ctx_, pipelines_);
}

// Path copies a pass can hold (every queue's length): copySlots per camera path.
VkDeviceSize WavefrontIntegrator::copySlotCapacity() const {
    return VkDeviceSize(passCapacity_) * copySlots(settings_);
}

void WavefrontIntegrator::createBuffers() {
    const VkDeviceSize n = copySlotCapacity();
    const VkDeviceSize pixels = VkDeviceSize(settings_.width) * settings_.height;
    frame_ = vk::createBuffer(ctx_, "frame uniforms", sizeof(gpu::FrameBlock), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    uploadFrame(frameUniforms(initialGuideStage(settings_)));
    counters_ = vk::createBuffer(ctx_, "queue counters", sizeof(gpu::QueueCounters),
                                 VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    countersReadback_ = vk::createReadbackBuffer(ctx_, "queue counters (host copy)", sizeof(gpu::QueueCounters));
    rayQueue_[0] = vk::createBuffer(ctx_, "ray queue 0", n * sizeof(gpu::RayWorkItem));
    rayQueue_[1] = vk::createBuffer(ctx_, "ray queue 1", n * sizeof(gpu::RayWorkItem));
    hitQueue_ = vk::createBuffer(ctx_, "hit queue", n * sizeof(gpu::HitWorkItem));
    shadowQueue_ = vk::createBuffer(ctx_, "shadow queue", n * sizeof(gpu::ShadowWorkItem));
    throughput_ = vk::createBuffer(ctx_, "path throughput", n * sizeof(glm::vec3));
    radiance_ = vk::createBuffer(ctx_, "path radiance", n * sizeof(glm::vec3));
    pathCopies_ = vk::createBuffer(ctx_, "path copies", n * sizeof(gpu::PathCopy));
    filmSum_ = vk::createBuffer(ctx_, "film sums", pixels * sizeof(glm::vec4));
    filmSquares_ = vk::createBuffer(ctx_, "film squares", pixels * sizeof(glm::vec4));
    createSkeletonBuffers();
    createFieldBuffers();
    vk::submitAndWait(ctx_, [&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, filmSum_.buffer, 0, VK_WHOLE_SIZE, 0);
        vkCmdFillBuffer(cmd, filmSquares_.buffer, 0, VK_WHOLE_SIZE, 0);
    });
}

// Importance points and the nearest-node grid (as bricks, see nearest_node_lookup.h), plus one guide
// per hit where the skeleton lobe guides, or the queue of copies guided roulette splits off where the
// field does (one binding: layout.h BINDING_SPLIT_QUEUE); 16-byte placeholders otherwise.
void WavefrontIntegrator::createSkeletonBuffers() {
    createAdaptiveGuideBuffers();
    if (field_) {
        guidesOrSplitCopies_ = vk::createBuffer(ctx_, "split copies", copySlotCapacity() * sizeof(gpu::SplitCopyWorkItem));
    } else if (settings_.guided()) {
        guidesOrSplitCopies_ = vk::createBuffer(ctx_, "guides", copySlotCapacity() * sizeof(gpu::GuideWorkItem));
    } else {
        guidesOrSplitCopies_ = vk::createBuffer(ctx_, "guides (unused)", 16);
    }
    if (!settings_.guided()) {
        importancePoints_ = vk::createBuffer(ctx_, "importance points (unused)", 16);
        nearestNodeGrid_ = vk::createBuffer(ctx_, "nearest-node grid (unused)", 16);
        return;
    }
    const SkeletonPrecompute& k = *settings_.guide.skeleton;
    importancePoints_ = vk::createBufferWith(ctx_, "importance points", k.importance.points);
    nearestNodeGrid_ = vk::createBufferWith(ctx_, "nearest-node grid", k.nearestNodeBricks.words);
}

// The guide field's root grid and nodes (the nodes sized by uploadField),
// and per path of a pass its field vertices and state; placeholders without a field.
void WavefrontIntegrator::createFieldBuffers() {
    if (!field_ || field_->rootGridWords().empty()) {
        guideRootGrid_ = vk::createBuffer(ctx_, "guide field root grid (unused)", 16);
    } else {
        guideRootGrid_ = vk::createBufferWith(ctx_, "guide field root grid", field_->rootGridWords());
    }
    if (!field_) {
        guideSpatialNodes_ = createTexelReadBuffer(ctx_, "guide field spatial nodes (unused)", 16);
        guideQuadNodes_ = createTexelReadBuffer(ctx_, "guide field quadtree nodes (unused)", 32);
        fieldVertices_ = vk::createBuffer(ctx_, "field vertices (unused)", sizeof(gpu::FieldVertex));
        pathFieldStates_ = vk::createBuffer(ctx_, "path field states (unused)", sizeof(gpu::PathFieldState));
        return;
    }
    const VkDeviceSize n = passCapacity_;
    fieldVertices_ = vk::createBuffer(ctx_, "field vertices", n * HOLLOW_FIELD_RECORDED_DEPTHS * sizeof(gpu::FieldVertex));
    pathFieldStates_ = vk::createBuffer(ctx_, "path field states", n * sizeof(gpu::PathFieldState));
    uploadField();
}

// The field as the next pass samples it (between passes: no kernel is running).
void WavefrontIntegrator::uploadField() {
    const std::vector<gpu::GuideSpatialNode>& spatial = field_->spatialNodes();
    const std::vector<gpu::GuideQuadNode>& quads = field_->quadNodes();
    const VkDeviceSize spatialBytes = spatial.size() * sizeof(gpu::GuideSpatialNode);
    const VkDeviceSize quadBytes = quads.size() * sizeof(gpu::GuideQuadNode);
    // Where the kernels read them through texel views, the buffers are the field's bound from the start:
    // llvmpipe compiles a kernel again for a texel view of another size (Sponza 64x64, guide: two more
    // variants of evaluate_materials and scatter_split_copies by sample 5 than an 8x8 render makes, 0.5 s
    // each where Mesa's cache had none), so a growing field recompiled them mid-render, and a warm-up
    // on a small film could not compile them. Memory a field does not fill is never touched. (Within the
    // storage range, as a bound buffer must be.)
    const VkDeviceSize bound =
        std::min<VkDeviceSize>(field_->maxBytes(), ctx_.properties.limits.maxStorageBufferRange);
    const VkDeviceSize initial = readsFieldThroughTexels() ? bound : VkDeviceSize(4096);
    bool grown = ensureCapacity(ctx_, guideSpatialNodes_, "guide field spatial nodes", spatialBytes, initial);
    grown = ensureCapacity(ctx_, guideQuadNodes_, "guide field quadtree nodes", quadBytes, initial) || grown;
    vk::uploadBuffer(ctx_, guideSpatialNodes_, spatial.data(), spatialBytes);
    vk::uploadBuffer(ctx_, guideQuadNodes_, quads.data(), quadBytes);
    if (grown && pipelines_.set) {
        bindAll();
    }
}

// The pass's field vertices, finished with what their paths gathered, path by path and bounce by bounce:
// the order does not depend on how the pixels were split into passes.
void WavefrontIntegrator::learnFieldFromPass(std::uint32_t firstSample, std::uint32_t pathCount) {
    std::vector<gpu::PathFieldState> statesCopy;
    const gpu::PathFieldState* states = vk::hostView(ctx_, pathFieldStates_, pathCount, statesCopy);
    std::uint32_t depths = 0, slots = 0;  // layers holding any vertex, copy slots holding any radiance
    for (std::uint32_t p = 0; p < pathCount; ++p) {
        depths = std::max<std::uint32_t>(depths, std::bit_width(states[p].recordedDepths));
        slots = std::max<std::uint32_t>(slots, std::bit_width(states[p].usedSlots));
    }
    if (depths == 0) {
        return;
    }
    std::vector<gpu::FieldVertex> verticesCopy;
    std::vector<glm::vec3> radianceCopy;
    const gpu::FieldVertex* vertices = vk::hostView(ctx_, fieldVertices_, std::size_t(depths) * pathCount, verticesCopy);
    const glm::vec3* slotRadiance = vk::hostView(ctx_, radiance_, std::size_t(slots) * pathCount, radianceCopy);
    gatherPassRecords(states, vertices, slotRadiance, pathCount, passRecords_);
    field_->add(passRecords_.data(), passRecords_.size(), fieldRecordWeight(settings_, fieldTrial(), firstSample));
}

// Adaptive guiding: every node's c and s, and one learning record per path of the pass (placeholders
// otherwise). Starting guides, when given, are used as they are and nothing is learned.
void WavefrontIntegrator::createAdaptiveGuideBuffers() {
    adaptive_ = adaptiveGuideFor(settings_);
    if (!adaptive_) {
        nodeGuideBuffer_ = vk::createBuffer(ctx_, "node guides (unused)", 16);
        guideRecords_ = vk::createBuffer(ctx_, "guide records (unused)", 16);
        return;
    }
    nodeGuideBuffer_ = vk::createBufferWith(ctx_, "node guides", adaptive_->nodeGuides());
    guideRecords_ = vk::createBuffer(ctx_, "guide records", VkDeviceSize(passCapacity_) * sizeof(gpu::GuideRecord));
}

void WavefrontIntegrator::learnFromPass(std::uint32_t pathCount) {
    if (!adaptive_ || !adaptive_->learning()) {
        return;
    }
    std::vector<gpu::GuideRecord> copy;
    adaptive_->add(vk::hostView(ctx_, guideRecords_, pathCount, copy), pathCount);  // in path order: deterministic
}

// Adaptive guiding's node guides as the next sample reads them (between samples).
void WavefrontIntegrator::uploadNodeGuides() {
    const std::vector<gpu::NodeGuide>& g = adaptive_->nodeGuides();
    vk::uploadBuffer(ctx_, nodeGuideBuffer_, g.data(), g.size() * sizeof(gpu::NodeGuide));
}

// The frame at adaptive guiding's stage, as this backend renders the field (render_field.h).
gpu::FrameUniforms WavefrontIntegrator::frameUniforms(GuideStage stage) const {
    return withField(makeFrameUniforms(settings_, scene_.lightSummary, stage), guideField(), kGpuOffLeavesExplore);
}

// The frame and its windows (FrameBlock).
void WavefrontIntegrator::uploadFrame(const gpu::FrameUniforms& f) {
    gpu::FrameBlock block = frameBlock(f, frameWindows(settings_, scene_.lightSummary));
    vk::uploadBuffer(ctx_, frame_, &block, sizeof(block));
}

// The frame's flags for adaptive guiding's stage (records while learning, no lookups once retired).
void WavefrontIntegrator::uploadAdaptiveFrame() {
    uploadFrame(frameUniforms(adaptive_->stage()));
    learningFrame_ = adaptive_->learning();
}

void WavefrontIntegrator::destroyBuffers() {
    for (vk::Buffer* b : {&frame_, &counters_, &countersReadback_, &rayQueue_[0], &rayQueue_[1], &hitQueue_, &shadowQueue_,
                          &throughput_, &radiance_, &filmSum_, &filmSquares_, &importancePoints_,
                          &nearestNodeGrid_, &guidesOrSplitCopies_, &nodeGuideBuffer_, &guideRecords_, &guideSpatialNodes_, &guideRootGrid_,
                          &guideQuadNodes_, &fieldVertices_, &pathFieldStates_, &pathCopies_}) {
        vk::destroyBuffer(ctx_, *b);
    }
}

// On a CPU device the field's nodes are read through texel views of their buffers (layout.h's texel
// bindings), wherever a view can hold all of a storage buffer: the guided vertex's quadtree walk and leaf
// lookup then gather a texel per lane instead of reading word by word, lane by lane.
bool WavefrontIntegrator::readsFieldThroughTexels() const {
    const VkPhysicalDeviceLimits& limits = ctx_.properties.limits;
    return field_ && settings_.cpuDeviceReads && ctx_.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU &&
           VkDeviceSize(limits.maxTexelBufferElements) * 16 >= limits.maxStorageBufferRange;
}

// On lavapipe the four-wide tree read through texel buffers traverses 1.1-1.7x faster than either tree
// read as storage buffers, or than the two-wide one from uniform buffers (closest-hit kernel, every scene
// of scenes/: README's performance section). GPUs keep the two-wide one until it is measured there.
bool WavefrontIntegrator::traversesWideBvh() const {
    return settings_.bvh == BvhWidth::Four || (settings_.bvh == BvhWidth::Auto && scene_.inTexels);
}

// An environment or a sun: rays that leave the scene bring light back (shade_misses).
bool WavefrontIntegrator::hasLightsAtInfinity() const {
    return scene_.lightSummary.environment != HOLLOW_INVALID_INDEX || scene_.lightSummary.sun != HOLLOW_INVALID_INDEX;
}

// What the render may use (lib/bindings.glsl's pipeline constants): its kernels hold nothing else.
std::vector<std::uint32_t> WavefrontIntegrator::specialization() const {
    std::vector<std::uint32_t> s(HOLLOW_SPEC_COUNT);
    s[HOLLOW_SPEC_WIDE_BVH] = traversesWideBvh();
    s[HOLLOW_SPEC_LIGHTS_AT_INFINITY] = hasLightsAtInfinity();
    s[HOLLOW_SPEC_GUIDE_FIELD] = field_ && !(trial_ && trial_->retired());
    s[HOLLOW_SPEC_SKELETON_GUIDE] = !field_ && settings_.guided();
    s[HOLLOW_SPEC_GUIDE_RECORDS] = adaptive_ && adaptive_->learning();
    specializeForScene(scene_, s);
    // Only where the kernels read the field: a retired field's kernels are then a bsdf render's, which
    // the bench's warm-up of pt+nee has compiled (a Vulkan context compiles a set once).
    s[HOLLOW_SPEC_FIELD_IN_TEXELS] = s[HOLLOW_SPEC_GUIDE_FIELD] && readsFieldThroughTexels();
    s[HOLLOW_SPEC_WINDOWS] = std::uint32_t(frameWindows(settings_, scene_.lightSummary).size());  // the frame's windowCount
    return s;
}

// Once the trial has retired the field, the kernels are compiled again without it: with the field's
// code in them and its flag off they ran the rest of the render 8.6 % slower on lavapipe (Cornell box,
// 64x64, 385 samples: evaluate_materials +17 %). Between samples, so no command is in flight.
void WavefrontIntegrator::respecialize() {
    const std::vector<std::uint32_t> spec = specialization();
    vk::PipelineSet plain = vk::createPipelineSet(ctx_, kBindings, sizeof(gpu::PushConstants),
                                                  wavefrontShaders(), spec, kernelsDispatched(spec));
    vk::destroyPipelineSet(ctx_, pipelines_);
    pipelines_ = std::move(plain);
    pipelinesHoldField_ = false;
    bindAll();
}

void WavefrontIntegrator::bindAll() {
    std::vector<const vk::Buffer*> b(kBindings.end(), nullptr);
    bindSceneBuffers(scene_, b);
    b[BINDING_FRAME] = &frame_;
    b[BINDING_COUNTERS] = &counters_;
    b[BINDING_RAY_QUEUE_0] = &rayQueue_[0];
    b[BINDING_RAY_QUEUE_1] = &rayQueue_[1];
    b[BINDING_HIT_QUEUE] = &hitQueue_;
    b[BINDING_SHADOW_QUEUE] = &shadowQueue_;
    b[BINDING_PATH_THROUGHPUT] = &throughput_;
    b[BINDING_PATH_RADIANCE] = &radiance_;
    b[BINDING_FILM_SUM] = &filmSum_;
    b[BINDING_FILM_SQUARES] = &filmSquares_;
    b[BINDING_IMPORTANCE_POINTS] = &importancePoints_;
    b[BINDING_NEAREST_NODE_GRID] = &nearestNodeGrid_;
    b[BINDING_GUIDES] = &guidesOrSplitCopies_;
    b[BINDING_NODE_GUIDES] = &nodeGuideBuffer_;
    b[BINDING_GUIDE_RECORDS] = &guideRecords_;
    b[BINDING_GUIDE_SPATIAL_NODES] = &guideSpatialNodes_;
    b[BINDING_GUIDE_QUAD_NODES] = &guideQuadNodes_;
    b[BINDING_FIELD_VERTICES] = &fieldVertices_;
    b[BINDING_PATH_FIELD_STATES] = &pathFieldStates_;
    b[BINDING_PATH_COPIES] = &pathCopies_;
    b[BINDING_GUIDE_ROOT_GRID] = &guideRootGrid_;
    b[BINDING_TEXEL_GUIDE_SPATIAL_NODES] = &guideSpatialNodes_;
    b[BINDING_TEXEL_GUIDE_QUAD_NODES] = &guideQuadNodes_;
    vk::bindBuffers(ctx_, pipelines_, b);
}

void WavefrontIntegrator::dispatch(VkCommandBuffer cmd, Kernel kernel, const gpu::PushConstants& push,
                                   std::uint32_t threads) {
    vk::bindPipeline(cmd, pipelines_, kernel);
    vk::pushConstants(cmd, pipelines_, &push, sizeof(push));
    timer_.begin(cmd, kernel);
    vkCmdDispatch(cmd, vk::groupCount(threads, HOLLOW_WORKGROUP_SIZE), 1, 1);
    timer_.end(cmd);
    vk::computeBarrier(cmd);
}

// prepare_dispatch sizes every stage from its queue counter (`stage`, the one to run next, picks which
// totals it adds to).
void WavefrontIntegrator::prepareStages(VkCommandBuffer cmd, const gpu::PushConstants& push, int stage) {
    gpu::PushConstants p = push;
    p.stage = std::uint32_t(stage);
    dispatch(cmd, kPrepareDispatch, p, 1);
}

// A stage as the last prepareStages sized it, run indirectly.
void WavefrontIntegrator::dispatchPrepared(VkCommandBuffer cmd, Kernel kernel, const gpu::PushConstants& push,
                                           int stage) {
    vk::bindPipeline(cmd, pipelines_, kernel);
    vk::pushConstants(cmd, pipelines_, &push, sizeof(push));
    timer_.begin(cmd, kernel);
    vkCmdDispatchIndirect(cmd, counters_.buffer, dispatchOffset(stage));
    timer_.end(cmd);
    vk::computeBarrier(cmd);
}

void WavefrontIntegrator::dispatchIndirect(VkCommandBuffer cmd, Kernel kernel, const gpu::PushConstants& push,
                                           int stage) {
    prepareStages(cmd, push, stage);
    dispatchPrepared(cmd, kernel, push, stage);
}

void WavefrontIntegrator::recordDepth(VkCommandBuffer cmd, gpu::PushConstants push) {
    std::uint32_t next = (push.depth + 1) & 1u;
    // The next ray queue was the input of the previous depth, which is finished: reuse it.
    vkCmdFillBuffer(cmd, counters_.buffer, offsetof(gpu::QueueCounters, rayCount) + 4 * next, 4, 0);
    // Hits, shadows, splits and misses, adjacent counters.
    constexpr VkDeviceSize kDepthCountersBegin = offsetof(gpu::QueueCounters, hitCount);
    constexpr VkDeviceSize kDepthCountersEnd = offsetof(gpu::QueueCounters, missCount) + sizeof(std::uint32_t);
    static_assert(kDepthCountersEnd - kDepthCountersBegin == 4 * sizeof(std::uint32_t));
    vkCmdFillBuffer(cmd, counters_.buffer, kDepthCountersBegin, kDepthCountersEnd - kDepthCountersBegin, 0);
    vk::computeBarrier(cmd);
    dispatchIndirect(cmd, kIntersectClosest, push, HOLLOW_DISPATCH_INTERSECT);
    // The misses, the lobe's rays and the shade stage all run on what intersect_closest queued, and none
    // changes a count: sized once.
    prepareStages(cmd, push, HOLLOW_DISPATCH_SHADE);
    if (hasLightsAtInfinity()) {
        dispatchPrepared(cmd, kShadeMisses, push, HOLLOW_DISPATCH_MISS);
    }
    // The skeleton lobe's occlusion rays, off once adaptive guiding retires; the field traces none, and
    // the shade stage looks it up itself.
    if (!field_ && settings_.guided() && !(adaptive_ && adaptive_->retired())) {
        dispatchPrepared(cmd, kTraceGuideRays, push, HOLLOW_DISPATCH_SHADE);
    }
    dispatchPrepared(cmd, kEvaluateMaterials, push, HOLLOW_DISPATCH_SHADE);
    // Guided roulette's split copies (only while the field learns), before the shadow rays they add to.
    if (samplesUseField()) {
        dispatchIndirect(cmd, kScatterSplitCopies, push, HOLLOW_DISPATCH_SPLIT);
    }
    dispatchIndirect(cmd, kTraceShadowRays, push, HOLLOW_DISPATCH_SHADOW);
}

// Records commands with `record`, submits them and waits; the kernel timer covers them.
void WavefrontIntegrator::submit(const std::function<void(VkCommandBuffer)>& record) {
    HOLLOW_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    HOLLOW_VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    timer_.reset(cmd_);
    record(cmd_);
    HOLLOW_VK_CHECK(vkEndCommandBuffer(cmd_));
    VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    info.commandBufferCount = 1;
    info.pCommandBuffers = &cmd_;
    HOLLOW_VK_CHECK(vkResetFences(ctx_.device, 1, &fence_));
    HOLLOW_VK_CHECK(vkQueueSubmit(ctx_.queue, 1, &info, fence_));
    HOLLOW_VK_CHECK(vkWaitForFences(ctx_.device, 1, &fence_, VK_TRUE, UINT64_MAX));
    timer_.collect();
}

// One pass: camera rays, the bounces, the film update, for pixels pixelOffset .. + pixelCount - 1 and
// samples sampleIndex .. + samples - 1. The bounces go in submissions of kDepthsPerSubmit,
// and after each the next ray queue's size is read back: once no path is left, the empty depths up to
// --max-depth are not recorded at all (with 64 bounces their fixed cost was most of a pass's).
gpu::QueueCounters WavefrontIntegrator::tracePass(std::uint32_t sampleIndex, std::uint32_t samples,
                                                  std::uint32_t pixelOffset, std::uint32_t pixelCount) {
    const std::uint32_t pathCount = pixelCount * samples;
    const gpu::PushConstants push{sampleIndex, 0, pixelOffset, pixelCount, 0, pathCount};
    gpu::QueueCounters counters{};
    bool filmUpdated = false;
    for (std::uint32_t first = 0; first <= settings_.maxDepth && !filmUpdated; first += kDepthsPerSubmit) {
        const std::uint32_t end = std::min(first + kDepthsPerSubmit, settings_.maxDepth + 1);
        filmUpdated = end == settings_.maxDepth + 1;
        submit([&](VkCommandBuffer cmd) {
            if (first == 0) {
                vkCmdFillBuffer(cmd, counters_.buffer, 0, VK_WHOLE_SIZE, 0);
                vk::computeBarrier(cmd);
                dispatch(cmd, kGenerateCameraRays, push, pathCount);
            }
            for (std::uint32_t depth = first; depth < end; ++depth) {
                gpu::PushConstants p = push;
                p.depth = depth;
                recordDepth(cmd, p);
            }
            if (filmUpdated) dispatch(cmd, kUpdateFilm, push, pixelCount);
            vk::recordReadback(cmd, counters_, countersReadback_, sizeof(counters));
        });
        std::memcpy(&counters, countersReadback_.mapped, sizeof(counters));
        if (counters.rayCount[end & 1u] == 0) break;  // no path reaches depth `end`
    }
    if (!filmUpdated) {
        submit([&](VkCommandBuffer cmd) {
            dispatch(cmd, kUpdateFilm, push, pixelCount);
            vk::recordReadback(cmd, counters_, countersReadback_, sizeof(counters));
        });
        std::memcpy(&counters, countersReadback_.mapped, sizeof(counters));
    }
    return counters;
}

// Whether the field still learns: it has one that the trial has not retired.
bool WavefrontIntegrator::fieldLearns() const { return field_ && !(trial_ && trial_->retired()); }

// Whether the samples now rendering use the field (look it up, record, split): not the trial's unguided
// half, nor any sample once it retired the field (those render unguided too).
bool WavefrontIntegrator::samplesUseField() const { return field_ && fieldStage_ != GuideStage::Unguided; }

// Camera paths a pass may hold now. A field render's passes hold at most passCapacity_ (its field
// vertices, and every path's copy slots), but a sample without the field (the trial's unguided half,
// and every sample once the trial retired it) stores no field vertex and never splits: it takes one
// copy slot, so its passes may use them all. (A retired Cornell box at 64x64 ran 16 samples per pass
// against a bsdf render's 32, 23 % slower per sample.)
std::uint32_t WavefrontIntegrator::pathCapacity() const {
    if (!field_ || samplesUseField()) return passCapacity_;
    return std::uint32_t(std::min<std::uint64_t>(copySlotCapacity(), filmPassPaths(settings_)));
}

// How many of samples first .. first + most - 1 the next pass can hold: those between which nothing
// happens on the host (adaptive guiding's learning step, a field pass's end, the field trial reading the
// film or changing how samples render), as many as take about a pass's time (passPaths_); 1 where one
// sample takes several passes.
std::uint32_t WavefrontIntegrator::samplesInPass(std::uint32_t first, std::uint32_t most) const {
    if (adaptive_ && adaptive_->learning()) return 1;
    const std::uint32_t pixels = settings_.width * settings_.height;
    const std::uint32_t fit = std::min(most, nextPassPaths() / pixels);
    std::uint32_t samples = 1;
    while (samples < fit && !(fieldLearns() && endsFieldPass(first + samples - 1)) &&
           !(trial_ && trial_->readsFilm(first + samples))) {
        ++samples;
    }
    return samples;
}

std::uint32_t WavefrontIntegrator::renderSamples(std::uint32_t first, std::uint32_t most,
                                                 const std::function<void(double)>& onPass) {
    // Random numbers depend on (pixel, sample) only, every pixel's path is traced within one pass and
    // the film adds a pixel's samples in order, so how the samples and pixels are split into passes
    // changes nothing in the image.
    constexpr double kTargetPassSeconds = 0.25;
    const std::uint32_t pixels = settings_.width * settings_.height;
    const RenderStats before = stats_;
    if (trial_) {
        const GuideStage stage = trialStage(
            *trial_, first, [&] { return downloadFilm(); }, [&](const FilmSums& film) { uploadFilm(film); });
        if (stage != fieldStage_) {
            fieldStage_ = stage;
            uploadFrame(frameUniforms(stage));
        }
        if (trial_->retired() && pipelinesHoldField_) {
            respecialize();
        }
    }
    const std::uint32_t samples = samplesInPass(first, std::max(1u, most));
    // An unguided sample leaves no records (nor resets the paths' field states: none are read), and once
    // the trial has retired the field, its passes end no more.
    const bool recordsField = samplesUseField();
    const bool learns = fieldLearns();
    for (std::uint32_t offset = 0, count = 0; offset < pixels; offset += count) {
        count = std::min(nextPassPaths(), pixels - offset);  // all of them where the pass holds several samples
        const std::uint32_t paths = count * samples;
        auto start = std::chrono::steady_clock::now();
        const gpu::QueueCounters counters = tracePass(first, samples, offset, count);
        stats_.cameraPaths += paths;
        stats_.wavefrontPasses++;
        stats_.rays += counters.totalRays;
        stats_.shadowRays += counters.totalShadowRays;
        stats_.nonFiniteSamples += counters.nonFiniteCount;
        stats_.rouletteEnded += counters.rouletteEnded;
        stats_.splitCopies += counters.splitCopies;
        stats_.trialPixels += {counters.trialPixelPaths, counters.trialPixelRays, counters.trialPixelShadowRays};
        learnFromPass(paths);
        if (recordsField) {
            learnFieldFromPass(first, paths);
        }
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (seconds > 0.0) {
            double fit = double(paths) * kTargetPassSeconds / seconds;
            const std::uint32_t capacity = pathCapacity();
            passPaths_ = std::uint32_t(std::clamp(fit, double(std::min(kMinPassPaths, capacity)), double(capacity)));
        }
        if (onPass) onPass(double(samples) * double(offset + count) / double(pixels));
    }
    // Between samples, never during one: each sample's estimator has fixed parameters.
    for (std::uint32_t i = 0; i < samples; ++i) {
        if (adaptive_ && adaptive_->endSample()) {
            uploadNodeGuides();
        }
    }
    if (trial_) trial_->afterSample(first, before, stats_);  // the pass's samples are all on one side of it
    if (learns && endsFieldPass(first + samples - 1)) {
        field_->endPass();
        uploadField();
    }
    if (adaptive_ && !adaptive_->learning() && learningFrame_) {
        uploadAdaptiveFrame();
    }
    for (const auto& [kernel, seconds] : timer_.secondsPerKernel()) {
        stats_.kernelSeconds[kernel] = seconds;
    }
    return samples;
}

FilmSums WavefrontIntegrator::readFilm() {
    FilmSums film = downloadFilm();
    film.learned = field_ ? fieldLearnedState(*field_, fieldTrial()) : adaptive_ ? adaptive_->learnedState() : std::string();
    return film;
}

FilmSums WavefrontIntegrator::downloadFilm() {
    FilmSums film = emptyFilm(settings_.width, settings_.height);
    std::vector<glm::vec4> sum(film.sum.size()), squares(film.sum.size());
    vk::downloadBuffer(ctx_, filmSum_, sum.data(), sum.size() * sizeof(glm::vec4));
    vk::downloadBuffer(ctx_, filmSquares_, squares.data(), squares.size() * sizeof(glm::vec4));
    for (std::size_t i = 0; i < sum.size(); ++i) {
        film.sum[i] = glm::dvec4(sum[i]);
        film.squares[i] = glm::dvec4(squares[i]);
    }
    return film;
}

void WavefrontIntegrator::uploadFilm(const FilmSums& film) {
    std::vector<glm::vec4> sum(film.sum.size()), squares(film.sum.size());
    for (std::size_t i = 0; i < sum.size(); ++i) {
        sum[i] = glm::vec4(film.sum[i]);
        squares[i] = glm::vec4(film.squares[i]);
    }
    vk::uploadBuffer(ctx_, filmSum_, sum.data(), sum.size() * sizeof(glm::vec4));
    vk::uploadBuffer(ctx_, filmSquares_, squares.data(), squares.size() * sizeof(glm::vec4));
}

void WavefrontIntegrator::loadFilm(const FilmSums& film) {
    uploadFilm(film);
    if (field_) {
        restoreFieldLearned(*field_, trial_ ? &*trial_ : nullptr, film.learned);
        uploadField();
    }
    if (adaptive_ && !film.learned.empty()) {
        restoreLearned(*adaptive_, film.learned);
        uploadNodeGuides();
        uploadAdaptiveFrame();
    }
}

}  // namespace hollow
