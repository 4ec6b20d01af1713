// Local topology of a voxel in its 26-neighbourhood on cases with known answers.
#include <gtest/gtest.h>
#include "skeleton/simple_points.h"
#include "skeleton/grid_neighbours.h"

namespace hollow::test {
namespace {

TEST(SimplePoints, SpotChecks) {
    EXPECT_FALSE(localTopology(0).simple()) << "an isolated voxel is not simple";
    EXPECT_FALSE(localTopology(0x3ffffff).simple()) << "the inside of a block is not simple";
    std::uint32_t end = 1u << neighbourBit(1, 0, 0);
    EXPECT_TRUE(localTopology(end).simple()) << "the end of a line is simple";
    std::uint32_t middle = end | (1u << neighbourBit(-1, 0, 0));
    EXPECT_FALSE(localTopology(middle).simple());
    EXPECT_TRUE(localTopology(middle).isthmus()) << "the middle of a line is a 1-D isthmus";
    // A voxel of a flat 3x3 sheet's centre: removing it would open a hole (T6bar = 2).
    std::uint32_t sheet = 0;
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
            if (dx || dy) sheet |= 1u << neighbourBit(dx, dy, 0);
    EXPECT_EQ(localTopology(sheet).t6bar, 2);
}

}  // namespace
}  // namespace hollow::test
