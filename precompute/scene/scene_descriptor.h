// Scene descriptors: a JSON file that names a glTF and adds or overrides camera, lights, materials and
// render settings (format in the README). Unknown keys are errors, so a typo never goes unnoticed.
#pragma once
#include <string>

#include "scene/scene.h"

namespace hollow {

// Loads a descriptor (.json) or a bare glTF (.gltf, .glb).
Scene loadSceneFile(const std::string& path);

}  // namespace hollow
