// Builds closed interiors from an ASCII floor plan on a square grid, so corridors, doors and rooms are
// easy to read and edit. Cells: '#' solid, '.' room, 'd' doorway (lower ceiling, the lintel). Rows run
// along +z, columns along +x. Lights are added by the caller.
#pragma once
#include <string>
#include <vector>

#include "tools/gltf_writer.h"

namespace hollow::tools {

struct FloorPlan {
    std::vector<std::string> rows;
    float cell = 0.5f;
    float height = 2.5f;
    float doorHeight = 2.0f;
};

struct PlanMaterials {
    std::uint32_t floor;
    std::uint32_t wall;
    std::uint32_t ceiling;
};

void addFloorPlan(GltfWriter& writer, const FloorPlan& plan, const PlanMaterials& materials);

}  // namespace hollow::tools
