// glTF materials and their textures to Hollow's material model (metallic-roughness plus
// KHR_materials_emissive_strength, KHR_materials_specular and KHR_materials_ior).
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tinygltf {
class Model;
}

namespace hollow {

// Appends the model's materials and the textures they use to the scene; primitives without a material
// get the glTF default material, appended last (its index is returned).
std::uint32_t convertMaterials(const tinygltf::Model& model, const std::string& file, Scene& scene);

}  // namespace hollow
