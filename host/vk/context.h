// Instance, optional validation, physical-device choice with reasons, and one compute queue.
#pragma once
#include <atomic>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace hollow::vk {

struct ContextOptions {
    bool validation = false;
    std::optional<std::uint32_t> deviceIndex;  // as listed by listDevices(); else the best suitable one
};

struct DeviceInfo {
    std::uint32_t index = 0;
    std::string name;
    std::string type;
    std::uint32_t apiVersion = 0;
    VkDeviceSize maxStorageBufferRange = 0;
    bool suitable = false;
    std::string rejection;  // why it is not suitable
    int rank = 0;           // discrete > integrated > virtual > CPU
};

// Compute pipelines and their layouts as vk/pipelines.h's createPipelineSet made them.
struct CompiledPipelines {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::vector<VkPipeline> pipelines;
};
// Destroys what `compiled` holds (null handles skipped).
void destroyCompiledPipelines(VkDevice device, CompiledPipelines& compiled);

struct Context {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    std::uint32_t queueFamily = 0;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memoryProperties{};
    VkDeviceSize maxMemoryAllocationSize = 0;  // VkPhysicalDeviceMaintenance3Properties: one buffer's bound
    bool timestampsSupported = false;
    DeviceInfo info;
    // Every pipeline set made so far, by what it was made from (createPipelineSet), kept until the context
    // is destroyed: a render that makes one made before (a bench run after its warm-up, the kernels a
    // field trial compiles again once it retires the field) takes it from here. Lavapipe took 0.15 s to
    // make the wavefront's set each time, and its VkPipelineCache keeps nothing between calls.
    std::map<std::string, CompiledPipelines> compiledPipelines;
    // Validation-layer warnings and errors seen so far; any is a failure in tests and with --validate.
    std::atomic<std::uint32_t> validationMessages{0};

    Context() = default;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
};

// Throws with the reasons every device was rejected when none fits.
void createContext(Context& ctx, const ContextOptions& options);
void destroyContext(Context& ctx);

// Instance-level enumeration for `hollow devices`.
std::vector<DeviceInfo> listDevices(bool validation);

// One-shot command buffer: record with the callback, submit and wait.
template <typename Record>
void submitAndWait(Context& ctx, Record&& record);

VkCommandBuffer beginOneShot(Context& ctx);
void endOneShot(Context& ctx, VkCommandBuffer cmd);

template <typename Record>
void submitAndWait(Context& ctx, Record&& record) {
    VkCommandBuffer cmd = beginOneShot(ctx);
    record(cmd);
    endOneShot(ctx, cmd);
}

// RAII owner for tests and commands.
class ScopedContext {
public:
    explicit ScopedContext(const ContextOptions& options) { createContext(ctx_, options); }
    ~ScopedContext() { destroyContext(ctx_); }
    Context& get() { return ctx_; }

private:
    Context ctx_;
};

}  // namespace hollow::vk
