#include "app/fault_injection.h"

#include <cstdlib>

#include "vk/check.h"

namespace hollow {

void injectFaultsBeforeSample(std::uint32_t sampleNumber) {
    static const std::uint32_t lostAt = [] {
        const char* n = std::getenv("HOLLOW_INJECT_DEVICE_LOST");
        return n ? std::uint32_t(std::strtoul(n, nullptr, 10)) : 0u;
    }();
    if (lostAt != 0 && sampleNumber == lostAt) {
        throw vk::VulkanError("injected device loss (HOLLOW_INJECT_DEVICE_LOST)", VK_ERROR_DEVICE_LOST);
    }
}

}  // namespace hollow
