// A wavefront pass's guide field records, gathered from the kernels' field vertices (layout.h: the vertex
// of bounce d of camera path i at d * pathCount + i) into the order the field learns them in: path by
// path, and bounce by bounce within a path, so that what it learns does not depend on how the samples
// were split into passes.
#pragma once
#include <cstdint>
#include <vector>

#include "shared/layout.h"

namespace hollow {

// records: resized to the pass's recorded vertices (its capacity kept from pass to pass, so that a pass's
// tens of megabytes are not allocated, and faulted in, again). The layers are read one after the other,
// each in path order: read path by path, every vertex was a cache miss a layer away from the one before
// (Sponza 64x64, 95 spp, lavapipe: 0.10 s of host time in which the device idled).
void gatherPassRecords(const gpu::PathFieldState* states, const gpu::FieldVertex* vertices, std::uint32_t pathCount,
                       std::vector<gpu::GuideFieldRecord>& records);

}  // namespace hollow
