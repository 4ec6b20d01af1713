// CI must never pass by skipping every GPU test: under CI=true a usable Vulkan device is required.
#include <cstdlib>

#include <gtest/gtest.h>

#include "vk/context.h"

TEST(Environment, LavapipePresent) {
    std::vector<hollow::vk::DeviceInfo> devices;
    try {
        devices = hollow::vk::listDevices(false);
    } catch (const std::exception& e) {
        if (std::getenv("CI")) {
            FAIL() << e.what();
        }
        GTEST_SKIP() << e.what();
    }
    bool usable = false;
    for (const auto& d : devices) {
        usable = usable || d.suitable;
    }
    if (!usable && !std::getenv("CI")) {
        GTEST_SKIP() << "no usable Vulkan device";
    }
    EXPECT_TRUE(usable) << "no usable Vulkan device (install mesa-vulkan-drivers for lavapipe)";
}
