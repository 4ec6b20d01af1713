// Local topology of a voxel for the (26, 6) connectivity pair (26 for the void, 6 for the solid):
// x is simple (removable without changing components, tunnels or cavities) iff T26(x) = 1 and
// T6bar(x) = 1 (Bertrand & Malandain 1994; Couprie & Bertrand, IEEE PAMI 31(4), 2009). x is a 1-D
// isthmus (a curve or junction voxel) iff T26(x) >= 2.
#pragma once
#include <cstdint>
#include <vector>

namespace hollow {

// Bit of neighbour (dx, dy, dz) in a 26-bit neighbourhood mask; the centre has no bit.
inline int neighbourBit(int dx, int dy, int dz) {
    int i = (dz + 1) * 9 + (dy + 1) * 3 + (dx + 1);
    return i < 13 ? i : i - 1;
}

struct LocalTopology {
    int t26 = 0;    // 26-components of object voxels in N26 minus the centre
    int t6bar = 0;  // 6-components of background in N18 minus the centre, 6-adjacent to the centre
    bool simple() const { return t26 == 1 && t6bar == 1; }
    bool isthmus() const { return t26 >= 2; }
};

LocalTopology localTopology(std::uint32_t mask26);

// Lazily filled table over all 2^26 masks (64 MiB of address space, touched only where used); safe to
// query from several threads (entries are pure functions of the mask, written atomically).
class SimplePointTable {
public:
    SimplePointTable();
    bool simple(std::uint32_t mask) const { return entry(mask) & kSimple; }
    bool isthmus(std::uint32_t mask) const { return entry(mask) & kIsthmus; }

private:
    static constexpr std::uint8_t kKnown = 1, kSimple = 2, kIsthmus = 4;
    std::uint8_t entry(std::uint32_t mask) const;
    mutable std::vector<std::uint8_t> table_;
};

}  // namespace hollow
