#include "skeleton/portals.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hollow {
namespace {

// A cross-section larger than this many cells is a room's, not an opening's.
constexpr std::size_t kMaxPortalCells = 50000;
// Slices tried on either side of the opening's own, beyond the dilation: a wall's voxels are a cell or
// two thick, and the node need not sit in them.
constexpr int kSliceReach = 3;
// An opening's cross-section is at most 1 / kNarrowing of the widest slice tried around it.
constexpr std::size_t kNarrowing = 4;

// The 4-connected void of one axis-aligned slice through `start`: its cell count and box; closed where it
// stays off the grid's border and under kMaxPortalCells.
struct Slice {
    std::size_t cells = 0;
    glm::ivec3 lo{0}, hi{0};
    bool closed = false;
};

Slice floodSlice(const ByteGrid& v, int axis, glm::ivec3 start) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const glm::ivec3 size = v.shape.size;
    const std::size_t sliceCells = static_cast<std::size_t>(size[b]) * static_cast<std::size_t>(size[c]);
    std::vector<std::uint8_t> seen(sliceCells, 0);
    auto seenAt = [&](glm::ivec3 p) -> std::uint8_t& { return seen[std::size_t(p[c]) * std::size_t(size[b]) + std::size_t(p[b])]; };
    Slice s;
    s.lo = s.hi = start;
    s.closed = true;
    std::vector<glm::ivec3> stack{start};
    seenAt(start) = 1;
    while (!stack.empty()) {
        glm::ivec3 p = stack.back();
        stack.pop_back();
        if (++s.cells > kMaxPortalCells) return Slice{};
        s.lo = glm::min(s.lo, p);
        s.hi = glm::max(s.hi, p);
        for (int k = 0; k < 4; ++k) {
            glm::ivec3 q = p;
            q[k < 2 ? b : c] += (k % 2 == 0) ? 1 : -1;
            if (!v.shape.contains(q)) return Slice{};  // open to the grid's border
            if (seenAt(q) || !v.at(q.x, q.y, q.z)) continue;
            seenAt(q) = 1;
            stack.push_back(q);
        }
    }
    return s;
}

// The neighbour of `at` of least path cost to the light, or `at` itself where none is lower.
std::uint32_t downhill(const std::vector<std::vector<std::uint32_t>>& adjacent, const std::vector<float>& cost,
                       std::uint32_t at) {
    std::uint32_t next = at;
    for (std::uint32_t m : adjacent[at]) {
        if (cost[m] < cost[next]) next = m;
    }
    return next;
}

int mainAxis(glm::vec3 d) {
    glm::vec3 a = glm::abs(d);
    return a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
}

// The narrowest closed slice across the descent's main axis near the opening node, as a rectangle grown
// back by the dilation; none where every slice is open.
bool portalAt(const SkeletonGraph& g, const ImportancePoints& imp, const std::vector<std::vector<std::uint32_t>>& adjacent,
              const ByteGrid& v, int dilation, std::uint32_t o, SkeletonPortal& out) {
    const std::uint32_t next = downhill(adjacent, imp.pathCost, o);
    if (next == o) return false;
    const int axis = mainAxis(g.nodes[next].position - g.nodes[o].position);
    const glm::ivec3 at = v.shape.coords(g.nodes[o].voxel);
    Slice best;
    std::size_t widest = 0;  // of the slices tried, an open one counting as the widest there is
    for (int k = -(kSliceReach + dilation); k <= kSliceReach + dilation; ++k) {
        glm::ivec3 s = at;
        s[axis] += k;
        if (!v.shape.contains(s) || !v.at(s.x, s.y, s.z)) continue;
        Slice slice = floodSlice(v, axis, s);
        widest = std::max(widest, slice.closed ? slice.cells : std::numeric_limits<std::size_t>::max());
        if (slice.closed && (!best.closed || slice.cells < best.cells)) best = slice;
    }
    // No narrower than the void on either side: a room's cross-section, not an opening.
    if (!best.closed || best.cells * kNarrowing > widest) return false;
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const float h = v.shape.cellSize, grow = (float(dilation) + 0.5f) * h;
    glm::vec3 lo = v.shape.origin + glm::vec3(best.lo) * h - grow;
    glm::vec3 hi = v.shape.origin + glm::vec3(best.hi + 1) * h + grow;
    lo[axis] = hi[axis] = v.shape.origin[axis] + (float(best.lo[axis]) + 0.5f) * h;
    out.corner = lo;
    out.edgeU = glm::vec3(0.0f);
    out.edgeV = glm::vec3(0.0f);
    out.edgeU[b] = hi[b] - lo[b];
    out.edgeV[c] = hi[c] - lo[c];
    out.openingNode = o;
    return true;
}

// n's opening, and the largest radius on the way before it, n's included.
struct OpeningOnTheWay {
    std::uint32_t node;
    float widest;
};

bool within(const Bounds* inside, glm::vec3 p) {
    return !inside || (glm::all(glm::greaterThanEqual(p, inside->min)) && glm::all(glm::lessThanEqual(p, inside->max)));
}

OpeningOnTheWay openingOnTheWay(const SkeletonGraph& graph, const ImportancePoints& importance,
                                const std::vector<std::vector<std::uint32_t>>& adjacent, const Bounds* inside,
                                std::uint32_t n) {
    OpeningOnTheWay opening{n, graph.nodes[n].radius};
    float least = std::numeric_limits<float>::infinity();
    float widest = graph.nodes[n].radius;
    std::uint32_t at = n;
    for (std::size_t steps = 0; steps < graph.nodes.size() && at != importance.lightNode; ++steps) {
        const std::uint32_t next = downhill(adjacent, importance.pathCost, at);
        if (next == at) break;  // no way down: unreachable or a local minimum
        at = next;
        if (at == importance.lightNode || !within(inside, graph.nodes[at].position)) break;
        if (graph.nodes[at].radius < least) {
            least = graph.nodes[at].radius;
            opening = {at, widest};
        }
        widest = std::max(widest, graph.nodes[at].radius);
    }
    return opening;
}

}  // namespace

SkeletonPortals findPortals(const SkeletonGraph& graph, const ImportancePoints& importance, const ByteGrid& voidCells,
                            int dilation, const Bounds* inside) {
    const auto adjacent = nodeNeighbours(graph);
    SkeletonPortals out;
    out.portalOfNode.assign(graph.nodes.size(), kNoPortal);
    out.openingOfNode.resize(graph.nodes.size());
    constexpr std::uint32_t kNotTried = kNoPortal - 1;
    std::vector<std::uint32_t> portalOfOpening(graph.nodes.size(), kNotTried);
    for (std::uint32_t n = 0; n < graph.nodes.size(); ++n) {
        const OpeningOnTheWay w = openingOnTheWay(graph, importance, adjacent, inside, n);
        out.openingOfNode[n] = w.node;
        if (w.node == n || !(graph.nodes[w.node].radius < 0.5f * w.widest)) continue;
        std::uint32_t& p = portalOfOpening[w.node];
        if (p == kNotTried) {
            SkeletonPortal portal;
            p = portalAt(graph, importance, adjacent, voidCells, dilation, w.node, portal) ? std::uint32_t(out.portals.size())
                                                                                          : kNoPortal;
            if (p != kNoPortal) out.portals.push_back(portal);
        }
        out.portalOfNode[n] = p;
    }
    return out;
}

}  // namespace hollow
