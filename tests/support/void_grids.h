// Synthetic voids with known answers for the skeleton tests: solid grids with carved boxes, Betti numbers
// computed independently of the thinning, and the topology checks every thinning test makes.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "skeleton/thinning.h"
#include "skeleton/voxel_grid.h"

namespace hollow::test {

// A grid of the given size, all solid; carve() opens boxes of void (inclusive corners).
ByteGrid solidGrid(int x, int y, int z);
void carve(ByteGrid& g, glm::ivec3 lo, glm::ivec3 hi, std::uint8_t value = 1);

struct Betti {
    int b0 = 0, b1 = 0, b2 = 0;
};

// Independent of the thinning: b0 from 26-components, b2 from 6-components of the complement that do not
// touch the border, b1 = b0 + b2 - chi with chi = V - E + F - C of the union of closed unit cubes.
Betti betti(const ByteGrid& g);

// The curve skeleton of a void with the default options.
ThinningResult skeletonOf(const ByteGrid& v);

// Voxels by number of 26-neighbours in the skeleton.
struct Degrees {
    int ends = 0, regular = 0, junctions = 0, isolated = 0;
};
Degrees degrees(const ByteGrid& k);

// The skeleton and its graph have the void's components and independent cycles; nodes lie in the void.
void expectSameTopology(const ByteGrid& v, const ByteGrid& k);

// The repository's corridor-1 scene, the skeleton tests' real case.
Scene corridorOne();

}  // namespace hollow::test
