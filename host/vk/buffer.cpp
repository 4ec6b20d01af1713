#include "vk/buffer.h"

#include <algorithm>
#include <cstring>

#include "vk/check.h"

namespace hollow::vk {
namespace {

std::string mib(VkDeviceSize bytes) {
    return std::to_string(bytes / (1024 * 1024)) + " MiB (" + std::to_string(bytes) + " bytes)";
}

std::uint32_t findMemoryType(const Context& ctx, std::uint32_t typeBits, VkMemoryPropertyFlags wanted) {
    for (std::uint32_t i = 0; i < ctx.memoryProperties.memoryTypeCount; ++i) {
        if ((typeBits & (1u << i)) && (ctx.memoryProperties.memoryTypes[i].propertyFlags & wanted) == wanted) {
            return i;
        }
    }
    return UINT32_MAX;
}

Buffer allocate(Context& ctx, const std::string& name, VkDeviceSize size, VkBufferUsageFlags usage,
                bool hostOnly) {
    const bool addressed = (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) != 0;
    Buffer b;
    b.name = name;
    b.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    HOLLOW_VK_CHECK(vkCreateBuffer(ctx.device, &info, nullptr, &b.buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device, b.buffer, &req);
    const VkMemoryPropertyFlags hostFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    std::uint32_t type = findMemoryType(ctx, req.memoryTypeBits,
                                        hostOnly ? hostFlags : hostFlags | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (type == UINT32_MAX && !hostOnly) {
        type = findMemoryType(ctx, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    }
    if (type == UINT32_MAX) {
        vkDestroyBuffer(ctx.device, b.buffer, nullptr);
        throw DeviceLimitError("no suitable memory type for buffer '" + name + "'");
    }
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    if (addressed) {
        alloc.pNext = &flags;
    }
    VkResult r = vkAllocateMemory(ctx.device, &alloc, nullptr, &b.memory);
    if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY) {
        vkDestroyBuffer(ctx.device, b.buffer, nullptr);
        throw DeviceLimitError("out of device memory allocating " + mib(size) + " for buffer '" + name + "'");
    }
    HOLLOW_VK_CHECK(r);
    HOLLOW_VK_CHECK(vkBindBufferMemory(ctx.device, b.buffer, b.memory, 0));
    if ((ctx.memoryProperties.memoryTypes[type].propertyFlags & hostFlags) == hostFlags) {
        HOLLOW_VK_CHECK(vkMapMemory(ctx.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    }
    if (addressed) {
        VkBufferDeviceAddressInfo where{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
        where.buffer = b.buffer;
        b.address = vkGetBufferDeviceAddress(ctx.device, &where);
    }
    return b;
}

template <typename Copy>
void throughStaging(Context& ctx, VkDeviceSize size, Copy&& copy) {
    Buffer staging = allocate(ctx, "staging", size,
                              VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    try {
        copy(staging);
    } catch (...) {
        destroyBuffer(ctx, staging);
        throw;
    }
    destroyBuffer(ctx, staging);
}

void copyBuffer(Context& ctx, VkBuffer from, VkBuffer to, VkDeviceSize size) {
    submitAndWait(ctx, [&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, size};
        vkCmdCopyBuffer(cmd, from, to, 1, &region);
    });
}

void checkLimit(const Context& ctx, const std::string& name, VkDeviceSize size, VkDeviceSize limit,
                const char* what) {
    if (size > limit) {
        throw DeviceLimitError("buffer '" + name + "' needs " + mib(size) + " but " + ctx.info.name +
                               " allows at most " + mib(limit) + " " + what);
    }
}

constexpr VkBufferUsageFlags kStorageUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

}  // namespace

Buffer createBuffer(Context& ctx, const std::string& name, VkDeviceSize size, VkBufferUsageFlags extraUsage) {
    checkLimit(ctx, name, size, ctx.properties.limits.maxStorageBufferRange, "per storage buffer (maxStorageBufferRange)");
    checkLimit(ctx, name, size, ctx.maxMemoryAllocationSize, "per allocation (maxMemoryAllocationSize)");
    return allocate(ctx, name, size, kStorageUsage | extraUsage, false);
}

Buffer createAddressedBuffer(Context& ctx, const std::string& name, VkDeviceSize size) {
    checkLimit(ctx, name, size, ctx.maxMemoryAllocationSize, "per allocation (maxMemoryAllocationSize)");
    return allocate(ctx, name, size,
                    kStorageUsage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                    false);
}

bool createTexelView(Context& ctx, Buffer& buffer, VkFormat format, VkDeviceSize texelBytes) {
    const VkDeviceSize texels = buffer.size / texelBytes;
    if (texels == 0) {
        throw std::logic_error("buffer '" + buffer.name + "' holds no whole texel of " + std::to_string(texelBytes) +
                               " bytes");
    }
    const VkDeviceSize viewed = std::min<VkDeviceSize>(texels, ctx.properties.limits.maxTexelBufferElements);
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = buffer.buffer;
    info.format = format;
    info.offset = 0;
    info.range = viewed * texelBytes;
    HOLLOW_VK_CHECK(vkCreateBufferView(ctx.device, &info, nullptr, &buffer.texelView));
    return viewed == texels;
}

Buffer createReadbackBuffer(Context& ctx, const std::string& name, VkDeviceSize size) {
    return allocate(ctx, name, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
}

void destroyBuffer(Context& ctx, Buffer& buffer) {
    if (buffer.texelView) {
        vkDestroyBufferView(ctx.device, buffer.texelView, nullptr);
    }
    if (buffer.memory) {
        if (buffer.mapped) {
            vkUnmapMemory(ctx.device, buffer.memory);
        }
        vkFreeMemory(ctx.device, buffer.memory, nullptr);
    }
    if (buffer.buffer) {
        vkDestroyBuffer(ctx.device, buffer.buffer, nullptr);
    }
    buffer = Buffer{};
}

void uploadBuffer(Context& ctx, Buffer& buffer, const void* data, VkDeviceSize size) {
    if (size > buffer.size) {
        throw std::logic_error("upload of " + std::to_string(size) + " bytes overruns buffer '" + buffer.name + "'");
    }
    if (buffer.mapped) {
        std::memcpy(buffer.mapped, data, size);
        return;
    }
    throughStaging(ctx, size, [&](Buffer& staging) {
        std::memcpy(staging.mapped, data, size);
        copyBuffer(ctx, staging.buffer, buffer.buffer, size);
    });
}

void downloadBuffer(Context& ctx, const Buffer& buffer, void* data, VkDeviceSize size) {
    if (size > buffer.size) {
        throw std::logic_error("download of " + std::to_string(size) + " bytes overruns buffer '" + buffer.name + "'");
    }
    if (buffer.mapped) {
        std::memcpy(data, buffer.mapped, size);
        return;
    }
    throughStaging(ctx, size, [&](Buffer& staging) {
        copyBuffer(ctx, buffer.buffer, staging.buffer, size);
        std::memcpy(data, staging.mapped, size);
    });
}

}  // namespace hollow::vk
