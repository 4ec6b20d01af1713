// A dense grid of cubic cells over the scene bounds, with one byte per cell. Cell (x, y, z) covers
// [origin + h * (x, y, z), origin + h * (x + 1, y + 1, z + 1)).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace hollow {

struct GridShape {
    glm::ivec3 size{0};
    glm::vec3 origin{0.0f};
    float cellSize = 1.0f;
    std::string note;  // set when the cell size was raised to fit a cell budget

    std::size_t cellCount() const { return std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z); }
    std::size_t index(int x, int y, int z) const {
        return (std::size_t(z) * std::size_t(size.y) + std::size_t(y)) * std::size_t(size.x) + std::size_t(x);
    }
    glm::ivec3 coords(std::size_t i) const {
        int x = int(i % std::size_t(size.x));
        std::size_t rest = i / std::size_t(size.x);
        return {x, int(rest % std::size_t(size.y)), int(rest / std::size_t(size.y))};
    }
    bool contains(glm::ivec3 c) const {
        return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < size.x && c.y < size.y && c.z < size.z;
    }
    glm::ivec3 cellOf(glm::vec3 p) const { return glm::ivec3(glm::floor((p - origin) / cellSize)); }
    glm::vec3 center(glm::ivec3 c) const { return origin + (glm::vec3(c) + 0.5f) * cellSize; }
};

struct ByteGrid {
    GridShape shape;
    std::vector<std::uint8_t> cells;

    std::uint8_t& at(int x, int y, int z) { return cells[shape.index(x, y, z)]; }
    std::uint8_t at(int x, int y, int z) const { return cells[shape.index(x, y, z)]; }
};

// Among the cells within `radius` cells of p's (a box), the one holding `value` whose centre is nearest p;
// ivec3(-1) where none does.
inline glm::ivec3 nearestCellHolding(const ByteGrid& grid, glm::vec3 p, int radius, std::uint8_t value) {
    const glm::ivec3 cell = grid.shape.cellOf(p);
    float best = 3.4e38f;
    glm::ivec3 nearest(-1);
    for (int dz = -radius; dz <= radius; ++dz)
        for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx) {
                const glm::ivec3 c = cell + glm::ivec3(dx, dy, dz);
                if (!grid.shape.contains(c) || grid.at(c.x, c.y, c.z) != value) continue;
                const float d = glm::length(grid.shape.center(c) - p);
                if (d < best) {
                    best = d;
                    nearest = c;
                }
            }
    return nearest;
}

}  // namespace hollow
