// Small glTF files and descriptors written on the fly, for the scene-loading tests.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hollow::test {

// A folder of its own under the temporary directory, removed with the object.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    // Writes `text` to NAME in the folder; returns its path.
    std::string write(const std::string& name, const std::string& text) const;

private:
    std::filesystem::path path_;
};

// A one-triangle glTF with an emissive material; positions and indices are written as given.
nlohmann::json triangleGltf(const std::vector<float>& positions, const std::vector<std::uint16_t>& indices,
                            int mode = 4);
inline const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// Runs the loader and the table builder; returns the error message, or "" when both succeed.
std::string loadError(const std::string& path);
// The load fails with a message naming the file, the element and the reason.
void expectError(const std::string& path, const std::string& element, const std::string& reason);

// ../shared/scenes beside the repository.
std::string sharedScenes();

}  // namespace hollow::test
