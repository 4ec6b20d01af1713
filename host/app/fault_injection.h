// Test only: faults a CLI test asks for through the environment, kept out of the render types. With
// HOLLOW_INJECT_DEVICE_LOST=N a render job fails as a lost device would instead of rendering its N-th
// sample (1-based), so the rescue path (the last film copy, exit 4) can be tested on any driver.
#pragma once
#include <cstdint>

namespace hollow {

// Throws vk::VulkanError(VK_ERROR_DEVICE_LOST) when the environment asks for a loss at this sample.
void injectFaultsBeforeSample(std::uint32_t sampleNumber);

// How many samples from sampleNumber on may render in one go before the injected loss (all of them
// where none is asked for).
std::uint32_t samplesBeforeInjectedFault(std::uint32_t sampleNumber);

}  // namespace hollow
