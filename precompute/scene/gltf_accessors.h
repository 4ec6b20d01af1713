// Bounds-checked reads of glTF accessors: every index, offset, stride and count is validated against the
// buffers before a byte is read, and errors name the accessor.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tinygltf {
class Model;
}

namespace hollow {

// Upper bound on elements one accessor may declare, so a hostile count cannot make us allocate unbounded
// memory before the buffer-size checks run.
inline constexpr std::uint64_t kMaxAccessorElements = 1u << 28;

std::vector<glm::vec3> readVec3Accessor(const tinygltf::Model& model, int accessor, const std::string& file);
std::vector<glm::vec2> readVec2Accessor(const tinygltf::Model& model, int accessor, const std::string& file);
std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int accessor,
                                             const std::string& file);

}  // namespace hollow
