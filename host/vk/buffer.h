// Storage buffers: device-local memory, mapped directly where the device shares memory with the host
// (lavapipe, integrated GPUs), otherwise filled and read through staging copies.
#pragma once
#include <string>
#include <vector>

#include "vk/context.h"

namespace hollow::vk {

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;  // non-null when host-visible and coherent
    VkDeviceSize size = 0;
    std::string name;
    VkDeviceAddress address = 0;  // where the kernels reach it; createAddressedBuffer's only
    VkBufferView texelView = VK_NULL_HANDLE;  // the kernels' uniform texel buffer of it (createTexelView)
};

// Throws DeviceLimitError when size exceeds maxStorageBufferRange or maxMemoryAllocationSize (names the
// buffer and both numbers). Extra usage bits (indirect, transfer) can be added.
Buffer createBuffer(Context& ctx, const std::string& name, VkDeviceSize size, VkBufferUsageFlags extraUsage = 0);
// A buffer the kernels read through its device address (shared/layout.h SceneArrays), not a binding: its
// size is bounded by maxMemoryAllocationSize (DeviceLimitError names both) and device memory alone. It
// may also be read as a storage buffer, or through a texel view (createTexelView).
Buffer createAddressedBuffer(Context& ctx, const std::string& name, VkDeviceSize size);
// Gives a buffer made with the uniform texel buffer usage (every addressed one) a uniform texel view in
// `format` (texelBytes each, a format every device supports for uniform texel buffers), of as much of it
// as maxTexelBufferElements allows; true where that is all of it.
bool createTexelView(Context& ctx, Buffer& buffer, VkFormat format, VkDeviceSize texelBytes);
// Host-visible memory that copies land in (vk/pipelines.h recordReadback), read through `mapped` once the
// commands have completed: no staging buffer or extra submission per read.
Buffer createReadbackBuffer(Context& ctx, const std::string& name, VkDeviceSize size);
void destroyBuffer(Context& ctx, Buffer& buffer);

void uploadBuffer(Context& ctx, Buffer& buffer, const void* data, VkDeviceSize size);
void downloadBuffer(Context& ctx, const Buffer& buffer, void* data, VkDeviceSize size);

// The buffer's first `count` elements as the host reads them: in place where it is mapped, else
// downloaded into `copy`.
template <typename T>
const T* hostView(Context& ctx, const Buffer& buffer, std::size_t count, std::vector<T>& copy) {
    if (buffer.mapped) {
        return static_cast<const T*>(buffer.mapped);
    }
    copy.resize(count);
    downloadBuffer(ctx, buffer, copy.data(), count * sizeof(T));
    return copy.data();
}

// A buffer made by `create` (createBuffer's signature) holding `data`; one element when it is empty.
template <typename T, typename Create>
Buffer createFilled(Context& ctx, const std::string& name, const std::vector<T>& data, Create&& create) {
    Buffer b = create(ctx, name, sizeof(T) * (data.empty() ? 1 : data.size()));
    if (!data.empty()) {
        try {
            uploadBuffer(ctx, b, data.data(), sizeof(T) * data.size());
        } catch (...) {
            destroyBuffer(ctx, b);
            throw;
        }
    }
    return b;
}

template <typename T>
Buffer createBufferWith(Context& ctx, const std::string& name, const std::vector<T>& data) {
    return createFilled(ctx, name, data, [](Context& c, const std::string& n, VkDeviceSize size) {
        return createBuffer(c, n, size);
    });
}

template <typename T>
Buffer createAddressedBufferWith(Context& ctx, const std::string& name, const std::vector<T>& data) {
    return createFilled(ctx, name, data, createAddressedBuffer);
}

}  // namespace hollow::vk
