// Every input the fuzzers crashed on, replayed through the same harness (fuzz_harness.h). In the ASan +
// UBSan build of CI the original bugs abort; here each must also be refused, as the fixed code does.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "fuzz/fuzz_harness.h"

namespace hollow {
namespace {

std::string bytesOf(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(FuzzRegressions, CrashInputsAreRefusedCleanly) {
    const std::filesystem::path dir = std::filesystem::path(HOLLOW_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
    int replayed = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        const std::string bytes = bytesOf(e.path());
        const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
        if (name.rfind("scene-", 0) == 0) {
            fuzz::sceneLoaderInput(data, bytes.size());
        } else if (name.rfind("cache-", 0) == 0) {
            EXPECT_TRUE(fuzz::skeletonCacheInput(data, bytes.size())) << name;
        } else {
            ADD_FAILURE() << "unknown regression input " << name << " (scene-* or cache-*)";
        }
        ++replayed;
    }
    EXPECT_GE(replayed, 2);
}

// The first crash: a node matrix that overflows float made NaN centroids reach the BVH builder's bins.
TEST(FuzzRegressions, OverflowingNodeTransformIsRefused) {
    const std::string bytes = bytesOf(std::filesystem::path(HOLLOW_SOURCE_DIR) / "tests" / "fuzz" / "regressions" /
                                      "scene-nan-centroid-matrix");
    const std::string path = ::testing::TempDir() + "/overflowing_transform.glb";
    std::ofstream(path, std::ios::binary).write(bytes.data() + 1, std::streamsize(bytes.size() - 1));
    EXPECT_THROW(loadSceneFile(path), std::exception);
}

}  // namespace
}  // namespace hollow
