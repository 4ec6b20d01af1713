// Builds closed interiors from an ASCII floor plan on a square grid, so corridors, doors and rooms are
// easy to read and edit. Cells: '#' solid, '.' room, 'd' doorway (lower ceiling, the lintel), 'L' a
// light well: the ceiling rises by wellDepth and its top is the area light. Rows run along +z, columns
// along +x.
#pragma once
#include <string>
#include <vector>

#include "gltf_writer.h"

namespace hollow::tools {

struct FloorPlan {
    std::vector<std::string> rows;
    float cell = 0.5f;
    float height = 2.5f;
    float doorHeight = 2.0f;
    float wellDepth = 1.0f;
};

struct PlanMaterials {
    std::uint32_t floor;
    std::uint32_t wall;
    std::uint32_t ceiling;
    std::uint32_t light;
};

void addFloorPlan(GltfWriter& writer, const FloorPlan& plan, const PlanMaterials& materials);

}  // namespace hollow::tools
