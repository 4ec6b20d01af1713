#include "app/skeleton_ply.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace hollow {

void writePly(const std::string& path, const std::vector<glm::vec3>& vertices,
              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
              const std::vector<PlyProperty>& properties) {
    for (const PlyProperty& p : properties) {
        if (p.values.size() != vertices.size()) {
            throw std::logic_error("PLY property " + p.name + " has " + std::to_string(p.values.size()) +
                                   " values for " + std::to_string(vertices.size()) + " vertices");
        }
    }
    std::string temp = path + ".partial";
    {
        std::ofstream out(temp);
        out << "ply\nformat ascii 1.0\nelement vertex " << vertices.size() << "\nproperty float x\nproperty float y\n"
            << "property float z\n";
        for (const PlyProperty& p : properties) out << "property float " << p.name << '\n';
        out << "element edge " << edges.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            out << vertices[i].x << ' ' << vertices[i].y << ' ' << vertices[i].z;
            for (const PlyProperty& p : properties) out << ' ' << p.values[i];
            out << '\n';
        }
        for (const auto& [a, b] : edges) out << a << ' ' << b << '\n';
        if (!out) throw std::runtime_error(path + ": cannot write PLY");
    }
    std::filesystem::rename(temp, path);
}

}  // namespace hollow
