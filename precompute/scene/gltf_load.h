// glTF 2.0 (.gltf and .glb) to a Scene: the default scene's node hierarchy flattened to world-space
// triangles, with materials, textures, KHR_lights_punctual lights and the first perspective camera.
#pragma once
#include <string>

#include "scene/scene.h"

namespace hollow {

// Throws InputError naming the file, the element and the reason on any malformed input.
Scene loadGltf(const std::string& path);

}  // namespace hollow
