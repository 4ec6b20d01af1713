#include "guide/pass_records.h"

#include <algorithm>
#include <bit>

#include <tbb/parallel_for.h>

#include "shared/field_vertex_finish.h"

namespace hollow {
namespace {

// What path p's used copy slots 0 .. last gathered, added in slot order.
glm::vec3 gatheredThrough(const glm::vec3* slotRadiance, std::uint32_t pathCount, std::uint32_t p,
                          std::uint32_t usedSlots, std::uint32_t last) {
    glm::vec3 radiance(0.0f);
    for (std::uint32_t c = 0; c <= last; ++c) {
        if ((usedSlots >> c) & 1u) {
            radiance += slotRadiance[std::size_t(c) * pathCount + p];
        }
    }
    return radiance;
}

}  // namespace

void gatherPassRecords(const gpu::PathFieldState* states, const gpu::FieldVertex* vertices,
                       const glm::vec3* slotRadiance, std::uint32_t pathCount, std::vector<gpu::GuideFieldRecord>& records) {
    // Where each path's records begin, and how many layers hold any vertex.
    std::vector<std::uint32_t> first(std::size_t(pathCount) + 1u);
    std::uint32_t depths = 0;
    for (std::uint32_t p = 0; p < pathCount; ++p) {
        const std::uint32_t recorded = states[p].recordedDepths;
        first[p + 1] = first[p] + std::uint32_t(std::popcount(recorded));
        depths = std::max<std::uint32_t>(depths, std::bit_width(recorded));
    }
    records.resize(first[pathCount]);
    // Blocks of paths on the threads (the device idles meanwhile), each read layer by layer.
    constexpr std::uint32_t kBlock = 8192;
    tbb::parallel_for(std::uint32_t(0), (pathCount + kBlock - 1) / kBlock, [&](std::uint32_t block) {
        const std::uint32_t begin = block * kBlock, end = std::min(pathCount, begin + kBlock);
        for (std::uint32_t d = 0; d < depths; ++d) {
            const gpu::FieldVertex* layer = vertices + std::size_t(d) * pathCount;
            const std::uint32_t below = (1u << d) - 1u;
            for (std::uint32_t p = begin; p < end; ++p) {
                const gpu::PathFieldState& s = states[p];
                if (((s.recordedDepths >> d) & 1u) == 0u) continue;
                gpu::FieldVertex v = layer[p];
                // Its light sample as field_vertices.glsl left it: in the vertex, marked where it arrived.
                if ((s.litDepths >> d) & 1u) {
                    v.radianceBefore += v.ownLight;
                } else {
                    v.ownLight = glm::vec3(0.0f);
                }
                const std::uint32_t used = s.usedSlots | 1u;
                const glm::vec3 through = gatheredThrough(slotRadiance, pathCount, p, used,
                                                          std::min<std::uint32_t>(v.spare, std::bit_width(used) - 1u));
                records[first[p] + std::uint32_t(std::popcount(s.recordedDepths & below))] =
                    gpu::finishFieldVertex(v, through);
            }
        }
    });
}

}  // namespace hollow
