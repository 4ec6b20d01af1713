#include "scene/embree_bvh_build.h"

#include <chrono>
#include <memory>
#include <new>

#include "scene/embree_device.h"

namespace hollow {
namespace {

// A node as rtcBuildBVH's callbacks make it, in Embree's thread-local memory (freed with the BVH).
struct BuiltNode {
    bool leaf = false;
    Bounds childBounds[2];
    BuiltNode* child[2] = {nullptr, nullptr};
    std::uint32_t firstPrimitive = 0;  // leaf: into the primitives array, which Embree reorders in place
    std::uint32_t primitiveCount = 0;
};

BuiltNode* allocateNode(RTCThreadLocalAllocator allocator) {
    void* memory = rtcThreadLocalAlloc(allocator, sizeof(BuiltNode), alignof(BuiltNode));
    return new (memory) BuiltNode();
}

void* createNode(RTCThreadLocalAllocator allocator, unsigned int, void*) { return allocateNode(allocator); }

void setNodeChildren(void* node, void** children, unsigned int count, void*) {
    for (unsigned int i = 0; i < count && i < 2; ++i) static_cast<BuiltNode*>(node)->child[i] = static_cast<BuiltNode*>(children[i]);
}

Bounds toBounds(const RTCBounds& b) {
    Bounds out;
    out.extend(glm::vec3(b.lower_x, b.lower_y, b.lower_z));
    out.extend(glm::vec3(b.upper_x, b.upper_y, b.upper_z));
    return out;
}

void setNodeBounds(void* node, const RTCBounds** bounds, unsigned int count, void*) {
    for (unsigned int i = 0; i < count && i < 2; ++i) static_cast<BuiltNode*>(node)->childBounds[i] = toBounds(*bounds[i]);
}

struct BuildContext {
    const RTCBuildPrimitive* primitives = nullptr;
};

void* createLeaf(RTCThreadLocalAllocator allocator, const RTCBuildPrimitive* primitives, size_t count, void* user) {
    BuiltNode* n = allocateNode(allocator);
    n->leaf = true;
    n->firstPrimitive = std::uint32_t(primitives - static_cast<BuildContext*>(user)->primitives);
    n->primitiveCount = std::uint32_t(count);
    return n;
}

// The built tree into the kernels' layout, depth first, each inner node's children side by side.
class Flattener {
public:
    Flattener(const std::vector<RTCBuildPrimitive>& primitives, EmbreeBvh& out) : primitives_(primitives), out_(out) {}

    void node(const BuiltNode* n, const Bounds& bounds, std::uint32_t index) {
        out_.nodes[index].boundsMin = bounds.min;
        out_.nodes[index].boundsMax = bounds.max;
        if (n->leaf) {
            out_.nodes[index].firstChildOrTriangle = std::uint32_t(out_.triangleOrder.size());
            out_.nodes[index].triangleCount = n->primitiveCount;
            for (std::uint32_t i = 0; i < n->primitiveCount; ++i) {
                out_.triangleOrder.push_back(primitives_[n->firstPrimitive + i].primID);
            }
            return;
        }
        const std::uint32_t left = std::uint32_t(out_.nodes.size());
        out_.nodes.resize(out_.nodes.size() + 2);
        out_.nodes[index].firstChildOrTriangle = left;
        out_.nodes[index].triangleCount = 0;
        node(n->child[0], n->childBounds[0], left);
        node(n->child[1], n->childBounds[1], left + 1);
    }

private:
    const std::vector<RTCBuildPrimitive>& primitives_;
    EmbreeBvh& out_;
};

}  // namespace

EmbreeBvh buildBvhWithEmbree(const Scene& scene, unsigned threads) {
    const std::string config = threads > 0 ? "threads=" + std::to_string(threads) : std::string();
    std::unique_ptr<RTCDeviceTy, decltype(&rtcReleaseDevice)> device(newEmbreeDevice(config.c_str()), rtcReleaseDevice);
    std::vector<RTCBuildPrimitive> primitives(scene.triangleCount());
    Bounds all;
    for (std::size_t t = 0; t < primitives.size(); ++t) {
        Bounds b;
        for (std::size_t k = 0; k < 3; ++k) b.extend(scene.positions[3 * t + k]);
        all.extend(b);
        primitives[t] = {b.min.x, b.min.y, b.min.z, 0u, b.max.x, b.max.y, b.max.z, std::uint32_t(t)};
    }
    EmbreeBvh out;
    out.nodes.resize(1);  // a scene without triangles: one empty leaf
    if (primitives.empty()) return out;
    std::unique_ptr<RTCBVHTy, decltype(&rtcReleaseBVH)> bvh(rtcNewBVH(device.get()), rtcReleaseBVH);
    checkEmbreeDevice(device.get(), "rtcNewBVH");
    BuildContext context{primitives.data()};
    RTCBuildArguments args = rtcDefaultBuildArguments();
    args.buildQuality = RTC_BUILD_QUALITY_MEDIUM;
    args.maxBranchingFactor = 2;
    args.maxDepth = kMaxBvhDepth;
    args.maxLeafSize = kMaxLeafTriangles;
    args.traversalCost = kSahTraversalCost;
    args.intersectionCost = kSahIntersectionCost;
    args.bvh = bvh.get();
    args.primitives = primitives.data();
    args.primitiveCount = primitives.size();
    args.primitiveArrayCapacity = primitives.size();
    args.createNode = createNode;
    args.setNodeChildren = setNodeChildren;
    args.setNodeBounds = setNodeBounds;
    args.createLeaf = createLeaf;
    args.userPtr = &context;
    const auto start = std::chrono::steady_clock::now();
    auto* root = static_cast<const BuiltNode*>(rtcBuildBVH(&args));
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    checkEmbreeDevice(device.get(), "rtcBuildBVH");
    if (!root) throw std::runtime_error("Embree: rtcBuildBVH returned no tree");
    Flattener(primitives, out).node(root, all, 0);
    return out;
}

}  // namespace hollow
