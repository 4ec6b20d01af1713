// The environment map's sampling tables (layout in shaders/shared/environment.h): a piecewise-constant
// 2-D distribution over its texels, proportional to luminance x sin(theta) at the texel's row.
#pragma once
#include <vector>

#include "scene/scene.h"

namespace hollow {

// The marginal over rows, then each row's conditional over columns, as cumulative tables. Rows that
// are black get a uniform conditional (never chosen: the marginal gives them no probability).
std::vector<float> environmentCdfTables(const EnvironmentMap& map);

// The integral of the map's luminance over the sphere (per steradian summed): what it sends toward a
// point, for the light list's selection by power.
double environmentLuminanceIntegral(const EnvironmentMap& map);

}  // namespace hollow
