// Plain bytes for what a render learned (film files keep it for exact resume): values and vectors of
// trivially copyable types, written in order and read back in the same order. A reader that runs past
// its end, or finds bytes left over, throws std::runtime_error: the caller names the file.
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace hollow {

class ByteWriter {
public:
    template <typename T>
    void put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }
    template <typename T>
    void putVector(const std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>);
        put(std::uint64_t(values.size()));
        const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
        bytes_.insert(bytes_.end(), p, p + values.size() * sizeof(T));
    }
    std::vector<std::uint8_t> take() { return std::move(bytes_); }

private:
    std::vector<std::uint8_t> bytes_;
};

class ByteReader {
public:
    explicit ByteReader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}
    template <typename T>
    T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        T value;
        std::memcpy(&value, take(sizeof(T)), sizeof(T));
        return value;
    }
    template <typename T>
    std::vector<T> getVector() {
        static_assert(std::is_trivially_copyable_v<T>);
        const auto count = get<std::uint64_t>();
        if (count > (bytes_.size() - at_) / sizeof(T)) throw std::runtime_error("learned state: truncated");
        std::vector<T> values(count);
        std::memcpy(values.data(), take(count * sizeof(T)), count * sizeof(T));
        return values;
    }
    void expectEnd() const {
        if (at_ != bytes_.size()) throw std::runtime_error("learned state: bytes left over");
    }

private:
    const std::uint8_t* take(std::size_t n) {
        if (n > bytes_.size() - at_) throw std::runtime_error("learned state: truncated");
        const std::uint8_t* p = bytes_.data() + at_;
        at_ += n;
        return p;
    }
    const std::vector<std::uint8_t>& bytes_;
    std::size_t at_ = 0;
};

}  // namespace hollow
