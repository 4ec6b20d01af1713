// A hash of everything that decides a render's samples: the scene tables, the frame constants (camera,
// film size, depth, seed, NEE, guide parameters) and the skeleton's importance points. Two films can be
// combined, and a cached reference reused, only when their keys agree.
#pragma once
#include <cstdint>

#include "film/integrator_settings.h"
#include "scene/scene_tables.h"

namespace hollow {

std::uint64_t renderKey(const SceneTables& tables, const IntegratorSettings& settings);

}  // namespace hollow
