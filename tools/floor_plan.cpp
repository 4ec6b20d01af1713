#include "tools/floor_plan.h"

namespace hollow::tools {
namespace {

bool open(const FloorPlan& plan, int col, int row) {
    if (row < 0 || row >= int(plan.rows.size()) || col < 0 || col >= int(plan.rows[std::size_t(row)].size())) {
        return false;
    }
    return plan.rows[std::size_t(row)][std::size_t(col)] != '#';
}

float ceilingOf(const FloorPlan& plan, int col, int row) {
    char c = plan.rows[std::size_t(row)][std::size_t(col)];
    return c == 'd' ? plan.doorHeight : plan.height;
}

// Wall pieces on the cell's side toward (dc, dr), from the neighbour's ceiling (0 if solid) up to ours.
void addSide(GltfWriter& w, const FloorPlan& plan, int col, int row, int dc, int dr, std::uint32_t material) {
    float top = ceilingOf(plan, col, row);
    float bottom = open(plan, col + dc, row + dr) ? ceilingOf(plan, col + dc, row + dr) : 0.0f;
    if (bottom >= top) {
        return;
    }
    const float c = plan.cell;
    glm::vec3 base(float(col) * c, bottom, float(row) * c);
    glm::vec3 up(0.0f, top - bottom, 0.0f);
    glm::vec3 along;
    if (dc != 0) {
        base.x += dc > 0 ? c : 0.0f;
        along = glm::vec3(0, 0, c);
    } else {
        base.z += dr > 0 ? c : 0.0f;
        along = glm::vec3(c, 0, 0);
    }
    // Front faces point into the open cell (it matters for one-sided emitters such as the furnace).
    glm::vec3 inward = -glm::vec3(float(dc), 0.0f, float(dr));
    if (glm::dot(glm::cross(along, up), inward) > 0.0f) {
        w.addQuad(base, along, up, material);
    } else {
        w.addQuad(base, up, along, material);
    }
}

}  // namespace

void addFloorPlan(GltfWriter& w, const FloorPlan& plan, const PlanMaterials& m) {
    const float c = plan.cell;
    for (int row = 0; row < int(plan.rows.size()); ++row) {
        for (int col = 0; col < int(plan.rows[std::size_t(row)].size()); ++col) {
            if (!open(plan, col, row)) {
                continue;
            }
            glm::vec3 corner(float(col) * c, 0.0f, float(row) * c);
            w.addQuad(corner, glm::vec3(0, 0, c), glm::vec3(c, 0, 0), m.floor);  // faces +y
            glm::vec3 top = corner + glm::vec3(0.0f, ceilingOf(plan, col, row), 0.0f);
            w.addQuad(top, glm::vec3(c, 0, 0), glm::vec3(0, 0, c), m.ceiling);  // faces -y
            addSide(w, plan, col, row, 1, 0, m.wall);
            addSide(w, plan, col, row, -1, 0, m.wall);
            addSide(w, plan, col, row, 0, 1, m.wall);
            addSide(w, plan, col, row, 0, -1, m.wall);
        }
    }
}

}  // namespace hollow::tools
