#include "vk/check.h"

namespace hollow::vk {

const char* resultName(VkResult result) {
    switch (result) {
#define HOLLOW_RESULT_CASE(r) \
    case r: return #r;
        HOLLOW_RESULT_CASE(VK_SUCCESS)
        HOLLOW_RESULT_CASE(VK_NOT_READY)
        HOLLOW_RESULT_CASE(VK_TIMEOUT)
        HOLLOW_RESULT_CASE(VK_INCOMPLETE)
        HOLLOW_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        HOLLOW_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        HOLLOW_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
        HOLLOW_RESULT_CASE(VK_ERROR_DEVICE_LOST)
        HOLLOW_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        HOLLOW_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        HOLLOW_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        HOLLOW_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        HOLLOW_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        HOLLOW_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        HOLLOW_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        HOLLOW_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
        HOLLOW_RESULT_CASE(VK_ERROR_UNKNOWN)
        HOLLOW_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
#undef HOLLOW_RESULT_CASE
        default: return "VkResult(unknown)";
    }
}

void throwVulkanError(const char* expr, VkResult result, const char* file, int line) {
    throw VulkanError(std::string("Vulkan call failed: ") + expr + " returned " + resultName(result) + " at " +
                          file + ":" + std::to_string(line),
                      result);
}

}  // namespace hollow::vk
