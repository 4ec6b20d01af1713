#include "app/fault_injection.h"

#include <cstdlib>
#include <limits>

#include "vk/check.h"

namespace hollow {

namespace {

// The sample (1-based) the environment asks a lost device at; 0: none.
std::uint32_t deviceLostAt() {
    static const std::uint32_t lostAt = [] {
        const char* n = std::getenv("HOLLOW_INJECT_DEVICE_LOST");
        return n ? std::uint32_t(std::strtoul(n, nullptr, 10)) : 0u;
    }();
    return lostAt;
}

}  // namespace

void injectFaultsBeforeSample(std::uint32_t sampleNumber) {
    if (deviceLostAt() != 0 && sampleNumber == deviceLostAt()) {
        throw vk::VulkanError("injected device loss (HOLLOW_INJECT_DEVICE_LOST)", VK_ERROR_DEVICE_LOST);
    }
}

std::uint32_t samplesBeforeInjectedFault(std::uint32_t sampleNumber) {
    if (deviceLostAt() == 0 || sampleNumber > deviceLostAt()) return std::numeric_limits<std::uint32_t>::max();
    return deviceLostAt() - sampleNumber;
}

}  // namespace hollow
