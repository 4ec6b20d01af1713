// Compute pipelines sharing one descriptor set of buffers (binding numbers from layout.h: storage buffers,
// then uniform buffers) and one push-constant block, plus the dispatch and barrier helpers every stage
// uses.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "vk/buffer.h"

namespace hollow::vk {

struct ShaderCode {
    const char* name;
    const std::uint32_t* words;
    std::size_t bytes;
};

// Bindings 0 .. storage - 1 are storage buffers, uniformFirst .. uniformFirst + uniform - 1 uniform
// buffers (uniformFirst at least storage), and texelFirst .. texelFirst + texel - 1 uniform texel buffers
// (texelFirst past the uniform ones), each read through its Buffer's texelView.
struct Bindings {
    std::uint32_t storage = 0;
    std::uint32_t uniformFirst = 0;
    std::uint32_t uniform = 0;
    std::uint32_t texelFirst = 0;
    std::uint32_t texel = 0;
    std::uint32_t end() const {  // past the last
        return texel > 0 ? texelFirst + texel : uniform > 0 ? uniformFirst + uniform : storage;
    }
};

// The set owns its descriptor pool and set; its layouts and pipelines are the context's
// (Context::compiledPipelines), shared by every set made from the same shaders and constants.
struct PipelineSet {
    Bindings bindings;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    std::vector<VkPipeline> pipelines;  // in the order of the ShaderCode list
    std::vector<std::string> names;
};

// specialization[i] is the value of every shader's constant_id i (32-bit: uint, or 0/1 for bool). The
// pipelines are compiled once per context for the same shaders, constants, compiled flags and bindings.
// compiled[i] false leaves shader i's pipeline VK_NULL_HANDLE (one its user never binds: compiling
// costs lavapipe up to a fifth of a second a kernel); empty compiles them all.
PipelineSet createPipelineSet(Context& ctx, Bindings bindingCounts, std::uint32_t pushConstantBytes,
                              const std::vector<ShaderCode>& shaders,
                              const std::vector<std::uint32_t>& specialization = {},
                              const std::vector<bool>& compiled = {});
void destroyPipelineSet(Context& ctx, PipelineSet& set);

// bindings[i] is bound at binding i (bindings.size() == the set's Bindings::end()); every binding of the
// set must have a buffer (a uniform one within maxUniformBufferRange, a texel one with its texelView), the
// numbers between its storage, uniform and texel ones none.
void bindBuffers(Context& ctx, PipelineSet& set, const std::vector<const Buffer*>& bindings);

void bindPipeline(VkCommandBuffer cmd, const PipelineSet& set, std::size_t pipeline);
void pushConstants(VkCommandBuffer cmd, const PipelineSet& set, const void* data, std::uint32_t bytes);
std::uint32_t groupCount(std::uint32_t threads, std::uint32_t groupSize);

// Makes every earlier compute and transfer write visible to later compute reads and indirect dispatches.
void computeBarrier(VkCommandBuffer cmd);

// Copies `bytes` of `from` into a readback buffer after every earlier compute write, visible to the host
// once the submission's fence has signalled.
void recordReadback(VkCommandBuffer cmd, const Buffer& from, const Buffer& readback, VkDeviceSize bytes);

}  // namespace hollow::vk
