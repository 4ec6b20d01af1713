#include "skeleton/simple_points.h"

#include <array>
#include <atomic>
#include <cstdlib>

namespace hollow {
namespace {

struct Offsets {
    std::array<std::array<int, 3>, 26> d;
    std::array<std::uint32_t, 26> adj26{};  // bitmask of 26-adjacent positions, per position
    std::array<std::uint32_t, 26> adj6{};   // bitmask of 6-adjacent positions within N18, per position
    std::uint32_t n18 = 0;                  // positions that are not corners
    std::uint32_t n6 = 0;                   // face neighbours of the centre
    Offsets() {
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (dx || dy || dz) d[std::size_t(neighbourBit(dx, dy, dz))] = {dx, dy, dz};
        for (int i = 0; i < 26; ++i) {
            int l1 = std::abs(d[i][0]) + std::abs(d[i][1]) + std::abs(d[i][2]);
            if (l1 <= 2) n18 |= 1u << i;
            if (l1 == 1) n6 |= 1u << i;
            for (int j = 0; j < 26; ++j) {
                int ex = std::abs(d[i][0] - d[j][0]), ey = std::abs(d[i][1] - d[j][1]),
                    ez = std::abs(d[i][2] - d[j][2]);
                if (i == j || ex > 1 || ey > 1 || ez > 1) continue;
                adj26[std::size_t(i)] |= 1u << j;
                if (ex + ey + ez == 1) adj6[std::size_t(i)] |= 1u << j;
            }
        }
    }
};

const Offsets& offsets() {
    static const Offsets o;
    return o;
}

// Number of components of `set` under `adjacency`, counting only those meeting `required` (if non-zero).
int countComponents(std::uint32_t set, const std::array<std::uint32_t, 26>& adjacency, std::uint32_t required) {
    int components = 0;
    std::uint32_t left = set;
    while (left) {
        std::uint32_t component = left & (~left + 1u);  // lowest set bit
        std::uint32_t frontier = component;
        while (frontier) {
            int i = __builtin_ctz(frontier);
            frontier &= frontier - 1;
            std::uint32_t grow = adjacency[std::size_t(i)] & set & ~component;
            component |= grow;
            frontier |= grow;
        }
        left &= ~component;
        if (!required || (component & required)) {
            ++components;
        }
    }
    return components;
}

}  // namespace

LocalTopology localTopology(std::uint32_t mask26) {
    const Offsets& o = offsets();
    LocalTopology t;
    t.t26 = countComponents(mask26 & 0x3ffffffu, o.adj26, 0);
    std::uint32_t background18 = ~mask26 & o.n18;
    t.t6bar = countComponents(background18, o.adj6, o.n6);
    return t;
}

SimplePointTable::SimplePointTable() : table_(std::size_t(1) << 26, 0) {}

std::uint8_t SimplePointTable::entry(std::uint32_t mask) const {
    std::atomic_ref<std::uint8_t> slot(table_[mask]);
    std::uint8_t e = slot.load(std::memory_order_relaxed);
    if (e & kKnown) {
        return e;
    }
    LocalTopology t = localTopology(mask);
    e = std::uint8_t(kKnown | (t.simple() ? kSimple : 0) | (t.isthmus() ? kIsthmus : 0));
    slot.store(e, std::memory_order_relaxed);
    return e;
}

}  // namespace hollow
