// Visiting a cell's face (6) or full (26) neighbours by index offsets: no coordinate arithmetic except for
// cells on the grid's border, where out-of-grid neighbours are skipped.
#pragma once
#include <array>
#include <cstddef>

#include "skeleton/voxel_grid.h"

namespace hollow {

class GridNeighbours {
public:
    explicit GridNeighbours(const GridShape& s) : shape_(s) {
        std::size_t k = 0, f = 0;
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if (!(dx || dy || dz)) continue;
                    std::ptrdiff_t off = (std::ptrdiff_t(dz) * s.size.y + dy) * s.size.x + dx;
                    delta_[k] = {dx, dy, dz};
                    offset26_[k++] = off;
                    if (std::abs(dx) + std::abs(dy) + std::abs(dz) == 1) {
                        faceDelta_[f] = {dx, dy, dz};
                        offset6_[f++] = off;
                    }
                }
    }

    // Index offsets of the 26 neighbours in the bit order of neighbourBit() (z, then y, then x).
    const std::array<std::ptrdiff_t, 26>& offsets26() const { return offset26_; }

    template <typename Visit>
    void forEach26(std::size_t i, Visit&& visit) const { forEach(i, offset26_, delta_, visit); }
    template <typename Visit>
    void forEach6(std::size_t i, Visit&& visit) const { forEach(i, offset6_, faceDelta_, visit); }

private:
    template <std::size_t N, typename Visit>
    void forEach(std::size_t i, const std::array<std::ptrdiff_t, N>& offsets,
                 const std::array<glm::ivec3, N>& deltas, Visit& visit) const {
        glm::ivec3 c = shape_.coords(i);
        bool interior = c.x > 0 && c.y > 0 && c.z > 0 && c.x < shape_.size.x - 1 && c.y < shape_.size.y - 1 &&
                        c.z < shape_.size.z - 1;
        for (std::size_t k = 0; k < N; ++k) {
            if (interior || shape_.contains(c + deltas[k])) {
                visit(std::size_t(std::ptrdiff_t(i) + offsets[k]));
            }
        }
    }

    GridShape shape_;
    std::array<std::ptrdiff_t, 26> offset26_{};
    std::array<glm::ivec3, 26> delta_{};
    std::array<std::ptrdiff_t, 6> offset6_{};
    std::array<glm::ivec3, 6> faceDelta_{};
};

}  // namespace hollow
