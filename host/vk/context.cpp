#include "vk/context.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "vk/check.h"

namespace hollow::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT type,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* ctx = static_cast<Context*>(user);
    bool counts = (type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) &&
                  severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
    if (counts) {
        ctx->validationMessages++;
    }
    const char* level = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
    std::fprintf(stderr, "vulkan validation %s: %s\n", level, data->pMessage);
    return VK_FALSE;
}

bool hasLayer(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

VkInstance createInstance(bool validation) {
    if (validation && !hasLayer(kValidationLayer)) {
        throw std::runtime_error(std::string("validation requested but ") + kValidationLayer +
                                 " is not installed (Debian: vulkan-validationlayers)");
    }
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "hollow";
    app.apiVersion = VK_API_VERSION_1_2;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    const char* debugExt = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    if (validation) {
        info.enabledLayerCount = 1;
        info.ppEnabledLayerNames = &kValidationLayer;
        info.enabledExtensionCount = 1;
        info.ppEnabledExtensionNames = &debugExt;
    }
    VkInstance instance = VK_NULL_HANDLE;
    VkResult r = vkCreateInstance(&info, nullptr, &instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER) {
        throw VulkanError("no Vulkan 1.2 driver found (Debian: mesa-vulkan-drivers provides lavapipe)", r);
    }
    HOLLOW_VK_CHECK(r);
    return instance;
}

const char* typeName(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
        default: return "other";
    }
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
        default: return 0;
    }
}

std::optional<std::uint32_t> computeQueueFamily(VkPhysicalDevice pd) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &count, families.data());
    for (std::uint32_t i = 0; i < count; ++i) {
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) {
            return i;
        }
    }
    return std::nullopt;
}

DeviceInfo describe(VkPhysicalDevice pd, std::uint32_t index) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(pd, &props);
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    f2.pNext = &f12;
    DeviceInfo d;
    d.index = index;
    d.name = props.deviceName;
    d.type = typeName(props.deviceType);
    d.rank = typeRank(props.deviceType);
    d.apiVersion = props.apiVersion;
    d.maxStorageBufferRange = props.limits.maxStorageBufferRange;
    if (props.apiVersion < VK_API_VERSION_1_2) {
        d.rejection = "needs Vulkan 1.2, has " + std::to_string(VK_API_VERSION_MAJOR(props.apiVersion)) + "." +
                      std::to_string(VK_API_VERSION_MINOR(props.apiVersion));
        return d;
    }
    vkGetPhysicalDeviceFeatures2(pd, &f2);
    if (!f12.scalarBlockLayout) {
        d.rejection = "no scalarBlockLayout feature";
    } else if (!f12.bufferDeviceAddress) {
        d.rejection = "no bufferDeviceAddress feature";
    } else if (!computeQueueFamily(pd)) {
        d.rejection = "no compute queue";
    } else {
        d.suitable = true;
    }
    return d;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    std::uint32_t count = 0;
    HOLLOW_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    HOLLOW_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    return devices;
}

std::uint32_t chooseDevice(const std::vector<DeviceInfo>& infos, const ContextOptions& options) {
    if (options.deviceIndex) {
        std::uint32_t i = *options.deviceIndex;
        if (i >= infos.size()) {
            throw std::runtime_error("--device " + std::to_string(i) + ": only " + std::to_string(infos.size()) +
                                     " Vulkan devices (see `hollow devices`)");
        }
        if (!infos[i].suitable) {
            throw std::runtime_error("--device " + std::to_string(i) + " (" + infos[i].name +
                                     ") is not usable: " + infos[i].rejection);
        }
        return i;
    }
    int best = -1;
    for (const DeviceInfo& d : infos) {
        if (d.suitable && (best < 0 || d.rank > infos[std::size_t(best)].rank)) {
            best = int(d.index);
        }
    }
    if (best < 0) {
        std::string why = "no usable Vulkan device:";
        for (const DeviceInfo& d : infos) {
            why += "\n  [" + std::to_string(d.index) + "] " + d.name + ": " + d.rejection;
        }
        if (infos.empty()) {
            why += " none found (Debian: mesa-vulkan-drivers provides lavapipe)";
        }
        throw std::runtime_error(why);
    }
    return std::uint32_t(best);
}

void createMessenger(Context& ctx) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx.instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) {
        throw std::runtime_error("validation requested but VK_EXT_debug_utils is unavailable");
    }
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    info.pUserData = &ctx;
    HOLLOW_VK_CHECK(create(ctx.instance, &info, nullptr, &ctx.messenger));
}

void createDevice(Context& ctx) {
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = ctx.queueFamily;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    f12.scalarBlockLayout = VK_TRUE;
    f12.bufferDeviceAddress = VK_TRUE;  // the scene's large arrays (shared/layout.h SceneArrays)
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &f12;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    HOLLOW_VK_CHECK(vkCreateDevice(ctx.physicalDevice, &info, nullptr, &ctx.device));
    vkGetDeviceQueue(ctx.device, ctx.queueFamily, 0, &ctx.queue);
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = ctx.queueFamily;
    HOLLOW_VK_CHECK(vkCreateCommandPool(ctx.device, &pool, nullptr, &ctx.commandPool));
}

void initContext(Context& ctx, const ContextOptions& options) {
    ctx.instance = createInstance(options.validation);
    if (options.validation) {
        createMessenger(ctx);
    }
    std::vector<VkPhysicalDevice> devices = physicalDevices(ctx.instance);
    std::vector<DeviceInfo> infos;
    for (std::uint32_t i = 0; i < devices.size(); ++i) {
        infos.push_back(describe(devices[i], i));
    }
    std::uint32_t chosen = chooseDevice(infos, options);
    ctx.physicalDevice = devices[chosen];
    ctx.info = infos[chosen];
    ctx.queueFamily = *computeQueueFamily(ctx.physicalDevice);
    VkPhysicalDeviceMaintenance3Properties maintenance3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &maintenance3;
    vkGetPhysicalDeviceProperties2(ctx.physicalDevice, &properties);
    ctx.properties = properties.properties;
    ctx.maxMemoryAllocationSize = maintenance3.maxMemoryAllocationSize;
    vkGetPhysicalDeviceMemoryProperties(ctx.physicalDevice, &ctx.memoryProperties);
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &count, families.data());
    ctx.timestampsSupported = families[ctx.queueFamily].timestampValidBits > 0;
    createDevice(ctx);
}

}  // namespace

void createContext(Context& ctx, const ContextOptions& options) {
    try {
        initContext(ctx, options);
    } catch (...) {
        destroyContext(ctx);
        throw;
    }
}

void destroyCompiledPipelines(VkDevice device, CompiledPipelines& compiled) {
    for (VkPipeline p : compiled.pipelines) vkDestroyPipeline(device, p, nullptr);
    if (compiled.layout) vkDestroyPipelineLayout(device, compiled.layout, nullptr);
    if (compiled.setLayout) vkDestroyDescriptorSetLayout(device, compiled.setLayout, nullptr);
    compiled = CompiledPipelines{};
}

void destroyContext(Context& ctx) {
    if (ctx.device) {
        vkDeviceWaitIdle(ctx.device);
        if (ctx.commandPool) {
            vkDestroyCommandPool(ctx.device, ctx.commandPool, nullptr);
        }
        for (auto& [key, compiled] : ctx.compiledPipelines) destroyCompiledPipelines(ctx.device, compiled);
        ctx.compiledPipelines.clear();
        vkDestroyDevice(ctx.device, nullptr);
    }
    if (ctx.messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) {
            destroy(ctx.instance, ctx.messenger, nullptr);
        }
    }
    if (ctx.instance) {
        vkDestroyInstance(ctx.instance, nullptr);
    }
    ctx.device = VK_NULL_HANDLE;
    ctx.commandPool = VK_NULL_HANDLE;
    ctx.messenger = VK_NULL_HANDLE;
    ctx.instance = VK_NULL_HANDLE;
}

std::vector<DeviceInfo> listDevices(bool validation) {
    VkInstance instance = createInstance(validation);
    std::vector<DeviceInfo> infos;
    try {
        std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
        for (std::uint32_t i = 0; i < devices.size(); ++i) {
            infos.push_back(describe(devices[i], i));
        }
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return infos;
}

VkCommandBuffer beginOneShot(Context& ctx) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = ctx.commandPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd;
    HOLLOW_VK_CHECK(vkAllocateCommandBuffers(ctx.device, &alloc, &cmd));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    HOLLOW_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    return cmd;
}

void endOneShot(Context& ctx, VkCommandBuffer cmd) {
    HOLLOW_VK_CHECK(vkEndCommandBuffer(cmd));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    HOLLOW_VK_CHECK(vkCreateFence(ctx.device, &fenceInfo, nullptr, &fence));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    VkResult r = vkQueueSubmit(ctx.queue, 1, &submit, fence);
    if (r == VK_SUCCESS) {
        r = vkWaitForFences(ctx.device, 1, &fence, VK_TRUE, UINT64_MAX);
    }
    vkDestroyFence(ctx.device, fence, nullptr);
    vkFreeCommandBuffers(ctx.device, ctx.commandPool, 1, &cmd);
    HOLLOW_VK_CHECK(r);
}

}  // namespace hollow::vk
