// The skeleton cache: a round trip, a stale key and a corrupt file.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "scene/error.h"
#include "scene/scene_descriptor.h"
#include "skeleton/skeleton_cache.h"
#include "support/void_grids.h"

namespace hollow::test {
namespace {

TEST(SkeletonCache, RoundTripStaleAndCorrupt) {
    Scene scene = corridorOne();
    SkeletonOptions o;
    o.voxelize.gridMax = 96;
    std::string dir = (std::filesystem::temp_directory_path() / ("hollow_cache_test_" + std::to_string(::getpid()))).string();
    std::filesystem::remove_all(dir);
    std::string status;
    SkeletonPrecompute first = cachedSkeleton(scene, o, dir, status);
    EXPECT_NE(status.find("computed (no cache file)"), std::string::npos) << status;
    SkeletonPrecompute second = cachedSkeleton(scene, o, dir, status);
    EXPECT_NE(status.find("loaded from cache"), std::string::npos) << status;
    EXPECT_EQ(first.nearestNode.node, second.nearestNode.node);
    EXPECT_EQ(first.importance.points, second.importance.points);
    EXPECT_EQ(first.graph.edges.size(), second.graph.edges.size());
    EXPECT_EQ(first.dilation, second.dilation);
    EXPECT_EQ(first.cameraCutOff, second.cameraCutOff);
    EXPECT_EQ(first.portals.openingOfNode, second.portals.openingOfNode);
    EXPECT_EQ(first.portals.portalOfNode, second.portals.portalOfNode);
    ASSERT_EQ(first.portals.portals.size(), second.portals.portals.size());
    for (std::size_t i = 0; i < first.portals.portals.size(); ++i) {
        EXPECT_EQ(first.portals.portals[i].corner, second.portals.portals[i].corner);
        EXPECT_EQ(first.portals.portals[i].edgeU, second.portals.portals[i].edgeU);
    }

    // Other parameters: another key, so another entry.
    SkeletonOptions other = o;
    other.nodeSpacing = 6.0f;
    EXPECT_NE(skeletonCacheKey(scene, o), skeletonCacheKey(scene, other));
    // Another camera may take another dilation (precomputeSkeleton): another key too.
    Scene moved = scene;
    moved.camera = Camera{};
    moved.camera->position = glm::vec3(1.0f, 1.0f, 20.0f);
    EXPECT_NE(skeletonCacheKey(scene, o), skeletonCacheKey(moved, o));
    std::string why;
    std::uint64_t key = skeletonCacheKey(scene, o);
    char name[32];
    std::snprintf(name, sizeof(name), "%016llx.skel", static_cast<unsigned long long>(key));
    std::string path = dir + "/" + name;
    EXPECT_FALSE(readSkeletonCache(path, key + 1, why).has_value());
    EXPECT_NE(why.find("stale"), std::string::npos) << why;

    // A flipped byte in the payload and a truncated file are both detected, then rebuilt.
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(200);
        char c = 0;
        f.read(&c, 1);
        f.seekp(200);
        c = char(c ^ 0x5a);
        f.write(&c, 1);
    }
    EXPECT_FALSE(readSkeletonCache(path, key, why).has_value());
    EXPECT_NE(why.find("corrupt"), std::string::npos) << why;
    std::filesystem::resize_file(path, 20);
    EXPECT_FALSE(readSkeletonCache(path, key, why).has_value());
    cachedSkeleton(scene, o, dir, status);
    EXPECT_NE(status.find("computed"), std::string::npos) << status;
    EXPECT_TRUE(readSkeletonCache(path, key, why).has_value()) << why;
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hollow::test
