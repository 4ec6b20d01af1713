// ASCII PLY of a graph (element vertex: x y z and optional float properties, element edge: vertex1
// vertex2), written to a temporary file and renamed. `hollow skeleton` writes the skeleton and its
// importance points with it; `hollow render --guide-ply` the nodes with the c and s they ended with.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace hollow {

struct PlyProperty {
    std::string name;
    std::vector<float> values;  // one per vertex
};

void writePly(const std::string& path, const std::vector<glm::vec3>& vertices,
              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
              const std::vector<PlyProperty>& properties = {});

}  // namespace hollow
