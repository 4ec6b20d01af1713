// Always-on VkResult checking: a failed call throws VulkanError naming the call, the result and the place.
#pragma once
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace hollow::vk {

class VulkanError : public std::runtime_error {
public:
    VulkanError(const std::string& what, VkResult result) : std::runtime_error(what), result_(result) {}
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

// A device cannot hold what was asked (a limit or memory); the message gives the numbers.
class DeviceLimitError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

const char* resultName(VkResult result);
[[noreturn]] void throwVulkanError(const char* expr, VkResult result, const char* file, int line);

}  // namespace hollow::vk

#define HOLLOW_VK_CHECK(expr)                                                  \
    do {                                                                       \
        VkResult hollowResult_ = (expr);                                       \
        if (hollowResult_ != VK_SUCCESS) {                                     \
            ::hollow::vk::throwVulkanError(#expr, hollowResult_, __FILE__, __LINE__); \
        }                                                                      \
    } while (0)
