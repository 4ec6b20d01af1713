// The four-wide BVH the kernels traverse with --bvh 4, and by default on a CPU device: the binned-SAH
// binary tree collapsed so that every node holds up to four children's boxes (each step of a ray reads
// one node and tests four boxes, where the binary tree reads three nodes to test two). On lavapipe it
// traces 1.1-1.7x faster than the binary tree with its nodes read through texel buffers (layout.h), and
// at 0.8-0.9x of it from storage buffers, so GPUs keep the binary tree until it is measured there.
#pragma once
#include <vector>

#include "shared/layout.h"

namespace hollow {

struct WideBvh {
    std::vector<gpu::WideBvhNode> nodes;  // node 0 is the root
    std::uint32_t maxDepth = 0;           // nodes from the root to the deepest, the root counted
};

// Collapses a binary BVH (node 0 the root, children adjacent): an inner node's slots start as its two
// children, and the child of largest surface area that is an inner node is replaced by its own two
// while there are fewer than four. The leaves and their triangle ranges are the binary tree's. Throws
// std::runtime_error if the traversal stack (HOLLOW_WIDE_BVH_STACK_SIZE) could overflow or a leaf does not
// fit the traversal's packed stack entries.
WideBvh collapseToWide(const std::vector<gpu::BvhNode>& binary);

}  // namespace hollow
