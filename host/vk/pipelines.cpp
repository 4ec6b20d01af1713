#include "vk/pipelines.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "vk/check.h"

namespace hollow::vk {
namespace {

VkPipeline createPipeline(Context& ctx, VkPipelineLayout layout, const ShaderCode& code,
                          const std::vector<std::uint32_t>& specialization) {
    std::vector<VkSpecializationMapEntry> entries(specialization.size());
    for (std::uint32_t i = 0; i < entries.size(); ++i) {
        entries[i] = {i, i * std::uint32_t(sizeof(std::uint32_t)), sizeof(std::uint32_t)};
    }
    VkSpecializationInfo spec{std::uint32_t(entries.size()), entries.data(),
                              specialization.size() * sizeof(std::uint32_t), specialization.data()};
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = code.bytes;
    moduleInfo.pCode = code.words;
    VkShaderModule module;
    HOLLOW_VK_CHECK(vkCreateShaderModule(ctx.device, &moduleInfo, nullptr, &module));
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = specialization.empty() ? nullptr : &spec;
    info.layout = layout;
    VkPipeline pipeline;
    VkResult r = vkCreateComputePipelines(ctx.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(ctx.device, module, nullptr);
    HOLLOW_VK_CHECK(r);
    return pipeline;
}

// The set's binding numbers: its storage buffers', then its uniform buffers', then its texel buffers'.
std::vector<std::uint32_t> bindingNumbers(const Bindings& b) {
    std::vector<std::uint32_t> numbers;
    for (std::uint32_t i = 0; i < b.storage; ++i) numbers.push_back(i);
    for (std::uint32_t i = 0; i < b.uniform; ++i) numbers.push_back(b.uniformFirst + i);
    for (std::uint32_t i = 0; i < b.texel; ++i) numbers.push_back(b.texelFirst + i);
    return numbers;
}

VkDescriptorType descriptorType(const Bindings& b, std::uint32_t binding) {
    if (binding < b.storage) return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    if (b.texel > 0 && binding >= b.texelFirst) return VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
}

// What a set is made from, as bytes: the shaders (their code is the program's, so its address names it),
// the specialization, which are compiled, the bindings and the push constants.
std::string pipelineKey(Bindings b, std::uint32_t pushConstantBytes, const std::vector<ShaderCode>& shaders,
                        const std::vector<std::uint32_t>& specialization, const std::vector<bool>& compiled) {
    std::string key;
    auto add = [&key](const auto& value) { key.append(reinterpret_cast<const char*>(&value), sizeof(value)); };
    add(b.storage), add(b.uniformFirst), add(b.uniform), add(b.texelFirst), add(b.texel), add(pushConstantBytes);
    for (std::size_t i = 0; i < shaders.size(); ++i) {
        add(shaders[i].words), add(shaders[i].bytes);
        add(compiled.empty() || compiled[i]);
    }
    for (std::uint32_t v : specialization) add(v);
    return key;
}

CompiledPipelines compilePipelines(Context& ctx, Bindings bindingCounts, std::uint32_t pushConstantBytes,
                                   const std::vector<ShaderCode>& shaders,
                                   const std::vector<std::uint32_t>& specialization, const std::vector<bool>& compiled) {
    CompiledPipelines c;
    try {
        std::vector<VkDescriptorSetLayoutBinding> bindings;
        for (std::uint32_t i : bindingNumbers(bindingCounts)) {
            bindings.push_back({i, descriptorType(bindingCounts, i), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
        }
        VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        setInfo.bindingCount = std::uint32_t(bindings.size());
        setInfo.pBindings = bindings.data();
        HOLLOW_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &setInfo, nullptr, &c.setLayout));
        VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
        VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layoutInfo.setLayoutCount = 1;
        layoutInfo.pSetLayouts = &c.setLayout;
        layoutInfo.pushConstantRangeCount = 1;
        layoutInfo.pPushConstantRanges = &range;
        HOLLOW_VK_CHECK(vkCreatePipelineLayout(ctx.device, &layoutInfo, nullptr, &c.layout));
        for (std::size_t i = 0; i < shaders.size(); ++i) {
            const bool compile = compiled.empty() || compiled[i];
            c.pipelines.push_back(compile ? createPipeline(ctx, c.layout, shaders[i], specialization) : VK_NULL_HANDLE);
        }
    } catch (...) {
        destroyCompiledPipelines(ctx.device, c);
        throw;
    }
    return c;
}

}  // namespace

PipelineSet createPipelineSet(Context& ctx, Bindings bindingCounts, std::uint32_t pushConstantBytes,
                              const std::vector<ShaderCode>& shaders, const std::vector<std::uint32_t>& specialization,
                              const std::vector<bool>& compiled) {
    if (!compiled.empty() && compiled.size() != shaders.size()) {
        throw std::logic_error("createPipelineSet: one compiled flag per shader");
    }
    if (bindingCounts.uniform > 0 && bindingCounts.uniformFirst < bindingCounts.storage) {
        throw std::logic_error("createPipelineSet: uniform bindings among the storage ones");
    }
    if (bindingCounts.texel > 0 && bindingCounts.texelFirst < std::max(bindingCounts.storage,
                                                                         bindingCounts.uniformFirst + bindingCounts.uniform)) {
        throw std::logic_error("createPipelineSet: texel bindings among the buffer ones");
    }
    const std::string key = pipelineKey(bindingCounts, pushConstantBytes, shaders, specialization, compiled);
    auto found = ctx.compiledPipelines.find(key);
    if (found == ctx.compiledPipelines.end()) {
        found = ctx.compiledPipelines
                    .emplace(key, compilePipelines(ctx, bindingCounts, pushConstantBytes, shaders, specialization, compiled))
                    .first;
    }
    PipelineSet set;
    set.bindings = bindingCounts;
    set.setLayout = found->second.setLayout;
    set.layout = found->second.layout;
    set.pipelines = found->second.pipelines;
    for (const ShaderCode& shader : shaders) set.names.push_back(shader.name);
    std::vector<VkDescriptorPoolSize> poolSizes{{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bindingCounts.storage}};
    if (bindingCounts.uniform > 0) poolSizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, bindingCounts.uniform});
    if (bindingCounts.texel > 0) poolSizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, bindingCounts.texel});
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = std::uint32_t(poolSizes.size());
    poolInfo.pPoolSizes = poolSizes.data();
    HOLLOW_VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &set.pool));
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = set.pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &set.setLayout;
    VkResult r = vkAllocateDescriptorSets(ctx.device, &alloc, &set.set);
    if (r != VK_SUCCESS) {
        vkDestroyDescriptorPool(ctx.device, set.pool, nullptr);
        HOLLOW_VK_CHECK(r);
    }
    return set;
}

// The pipelines and layouts stay with the context (Context::compiledPipelines).
void destroyPipelineSet(Context& ctx, PipelineSet& set) {
    if (set.pool) vkDestroyDescriptorPool(ctx.device, set.pool, nullptr);
    set = PipelineSet{};
}

void bindBuffers(Context& ctx, PipelineSet& set, const std::vector<const Buffer*>& bindings) {
    if (bindings.size() != set.bindings.end()) {
        throw std::logic_error("bindBuffers: " + std::to_string(bindings.size()) + " bindings for a set of " +
                               std::to_string(set.bindings.end()));
    }
    const std::vector<std::uint32_t> numbers = bindingNumbers(set.bindings);
    std::vector<VkDescriptorBufferInfo> infos(numbers.size());
    std::vector<VkWriteDescriptorSet> writes(numbers.size());
    for (std::size_t k = 0; k < numbers.size(); ++k) {
        const std::uint32_t i = numbers[k];
        if (!bindings[i] || !bindings[i]->buffer) {
            throw std::logic_error("binding " + std::to_string(i) + " has no buffer");
        }
        // A buffer past maxStorageBufferRange is one the kernels read through its device address
        // (createAddressedBuffer) and never through this binding, which only has to be valid.
        VkDeviceSize range = bindings[i]->size;
        const VkDescriptorType type = descriptorType(set.bindings, i);
        if (type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER && range > ctx.properties.limits.maxStorageBufferRange &&
            bindings[i]->address != 0) {
            range = ctx.properties.limits.maxStorageBufferRange;
        }
        if (type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER && range > ctx.properties.limits.maxUniformBufferRange) {
            throw std::logic_error("uniform binding " + std::to_string(i) + " is past maxUniformBufferRange");
        }
        if (type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER && !bindings[i]->texelView) {
            throw std::logic_error("texel binding " + std::to_string(i) + " has no texel view");
        }
        infos[k] = {bindings[i]->buffer, 0, range};
        writes[k] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[k].dstSet = set.set;
        writes[k].dstBinding = i;
        writes[k].descriptorCount = 1;
        writes[k].descriptorType = type;
        if (type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER) {
            writes[k].pTexelBufferView = &bindings[i]->texelView;
        } else {
            writes[k].pBufferInfo = &infos[k];
        }
    }
    vkUpdateDescriptorSets(ctx.device, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void bindPipeline(VkCommandBuffer cmd, const PipelineSet& set, std::size_t pipeline) {
    if (set.pipelines.at(pipeline) == VK_NULL_HANDLE) {
        throw std::logic_error("kernel " + set.names[pipeline] + " was not compiled for this render");
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, set.pipelines.at(pipeline));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, set.layout, 0, 1, &set.set, 0, nullptr);
}

void pushConstants(VkCommandBuffer cmd, const PipelineSet& set, const void* data, std::uint32_t bytes) {
    vkCmdPushConstants(cmd, set.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, bytes, data);
}

std::uint32_t groupCount(std::uint32_t threads, std::uint32_t groupSize) {
    return (threads + groupSize - 1) / groupSize;
}

void computeBarrier(VkCommandBuffer cmd) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                            VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT |
                             VK_PIPELINE_STAGE_TRANSFER_BIT,
                         0, 1, &barrier, 0, nullptr, 0, nullptr);
}

void recordReadback(VkCommandBuffer cmd, const Buffer& from, const Buffer& readback, VkDeviceSize bytes) {
    VkMemoryBarrier toCopy{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toCopy.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    toCopy.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &toCopy, 0, nullptr, 0, nullptr);
    VkBufferCopy region{0, 0, bytes};
    vkCmdCopyBuffer(cmd, from.buffer, readback.buffer, 1, &region);
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0,
                         nullptr, 0, nullptr);
}

}  // namespace hollow::vk
