#include "scene/gltf_accessors.h"

#include <cstring>
#include <tiny_gltf.h>

#include "scene/error.h"

namespace hollow {
namespace {

std::string accessorName(int index) { return "accessors[" + std::to_string(index) + "]"; }

std::size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

// A validated view of an accessor's bytes: element i's components start at data + i * stride.
struct AccessorView {
    const unsigned char* data = nullptr;
    std::size_t count = 0;
    std::size_t stride = 0;
    int componentType = 0;
    bool normalized = false;
};

AccessorView viewAccessor(const tinygltf::Model& model, int index, int expectedType, const std::string& file) {
    const std::string name = accessorName(index);
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        throw InputError(file, name, "accessor index out of range (" + std::to_string(model.accessors.size()) +
                                         " accessors)");
    }
    const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
    if (acc.type != expectedType) {
        throw InputError(file, name, "unexpected accessor type " + std::to_string(acc.type));
    }
    if (acc.sparse.isSparse) {
        throw InputError(file, name, "sparse accessors are not supported");
    }
    std::size_t csize = componentSize(acc.componentType);
    if (csize == 0) {
        throw InputError(file, name, "invalid componentType " + std::to_string(acc.componentType));
    }
    if (acc.count > kMaxAccessorElements) {
        throw InputError(file, name, "count " + std::to_string(acc.count) + " exceeds the limit of " +
                                         std::to_string(kMaxAccessorElements));
    }
    if (acc.bufferView < 0 || static_cast<std::size_t>(acc.bufferView) >= model.bufferViews.size()) {
        throw InputError(file, name, "bufferView " + std::to_string(acc.bufferView) + " out of range");
    }
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(acc.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
        throw InputError(file, name, "bufferView's buffer " + std::to_string(view.buffer) + " out of range");
    }
    const std::vector<unsigned char>& bytes = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    std::size_t components = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(
        static_cast<std::uint32_t>(acc.type)));
    std::size_t elementSize = csize * components;
    std::size_t stride = view.byteStride != 0 ? view.byteStride : elementSize;
    if (stride < elementSize) {
        throw InputError(file, name, "byteStride " + std::to_string(stride) + " smaller than the element");
    }
    std::uint64_t viewEnd = std::uint64_t(view.byteOffset) + view.byteLength;
    if (viewEnd > bytes.size()) {
        throw InputError(file, name, "bufferView extends past the end of its buffer (" +
                                         std::to_string(viewEnd) + " > " + std::to_string(bytes.size()) + ")");
    }
    if (acc.count > 0) {
        std::uint64_t need = std::uint64_t(acc.byteOffset) + std::uint64_t(stride) * (acc.count - 1) + elementSize;
        if (need > view.byteLength) {
            throw InputError(file, name, "needs " + std::to_string(need) + " bytes but its bufferView has " +
                                             std::to_string(view.byteLength));
        }
    }
    AccessorView out;
    out.data = bytes.data() + view.byteOffset + acc.byteOffset;
    out.count = acc.count;
    out.stride = stride;
    out.componentType = acc.componentType;
    out.normalized = acc.normalized;
    return out;
}

// One component as float, applying glTF's normalized-integer rules.
float readComponent(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0f : float(p[0]);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            float v = float(static_cast<std::int8_t>(p[0]));
            return normalized ? glm::max(v / 127.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0f : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? glm::max(float(v) / 32767.0f, -1.0f) : float(v);
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return float(v);
        }
    }
}

template <int N>
std::vector<glm::vec<N, float>> readFloatAccessor(const tinygltf::Model& model, int index, int type,
                                                  const std::string& file) {
    AccessorView view = viewAccessor(model, index, type, file);
    std::size_t csize = componentSize(view.componentType);
    std::vector<glm::vec<N, float>> out(view.count);
    for (std::size_t i = 0; i < view.count; ++i) {
        const unsigned char* element = view.data + i * view.stride;
        for (int c = 0; c < N; ++c) {
            float v = readComponent(element + std::size_t(c) * csize, view.componentType, view.normalized);
            if (!std::isfinite(v)) {
                throw InputError(file, accessorName(index),
                                 "element " + std::to_string(i) + " is not finite (NaN or Inf)");
            }
            out[i][c] = v;
        }
    }
    return out;
}

}  // namespace

std::vector<glm::vec3> readVec3Accessor(const tinygltf::Model& model, int accessor, const std::string& file) {
    return readFloatAccessor<3>(model, accessor, TINYGLTF_TYPE_VEC3, file);
}

std::vector<glm::vec2> readVec2Accessor(const tinygltf::Model& model, int accessor, const std::string& file) {
    return readFloatAccessor<2>(model, accessor, TINYGLTF_TYPE_VEC2, file);
}

std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int accessor,
                                             const std::string& file) {
    AccessorView view = viewAccessor(model, accessor, TINYGLTF_TYPE_SCALAR, file);
    if (view.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        view.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        view.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        throw InputError(file, accessorName(accessor), "indices must be unsigned byte, short or int");
    }
    std::vector<std::uint32_t> out(view.count);
    for (std::size_t i = 0; i < view.count; ++i) {
        const unsigned char* p = view.data + i * view.stride;
        std::uint32_t v = 0;
        std::memcpy(&v, p, componentSize(view.componentType));  // little-endian host
        out[i] = v;
    }
    return out;
}

}  // namespace hollow
