// A wavefront pass's guide field records, from the kernels' field vertices (layout.h: the vertex of
// bounce d of camera path i at d * pathCount + i), finished with what their paths gathered and put in the
// order the field learns them in: path by path, and bounce by bounce within a path, so that what it learns
// does not depend on how the samples were split into passes.
#pragma once
#include <cstdint>
#include <vector>

#include "shared/layout.h"

namespace hollow {

// slotRadiance: what each copy slot of the pass gathered (copy slot c of camera path i at c * pathCount +
// i), read only where the path's usedSlots marks it. A vertex is finished (shared/field_record.h) with
// the radiance of its path's used slots 0 .. its spare one, summed in slot order as update_film sums
// them. Finishing here, not in update_film, spares the kernels a pass over every vertex: on lavapipe
// update_film took 0.06-0.09 s of a 64x64, 95-spp guide render (the Cornell box, Sponza) to finish
// them, and the host reads them anyway.
//
// records: resized to the pass's recorded vertices (its capacity kept from pass to pass, so that a pass's
// tens of megabytes are not allocated, and faulted in, again). The layers are read one after the other,
// each in path order: read path by path, every vertex was a cache miss a layer away from the one before.
void gatherPassRecords(const gpu::PathFieldState* states, const gpu::FieldVertex* vertices,
                       const glm::vec3* slotRadiance, std::uint32_t pathCount, std::vector<gpu::GuideFieldRecord>& records);

}  // namespace hollow
