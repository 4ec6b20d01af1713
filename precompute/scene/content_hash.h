// FNV-1a, 64 bit: fast, and enough to tell inputs apart and to catch corruption (cache keys, checksums).
#pragma once
#include <cstddef>
#include <cstdint>

namespace hollow {

class Hash {
public:
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h_ = (h_ ^ p[i]) * 1099511628211ull;
        }
    }
    template <typename T>
    void value(const T& v) { bytes(&v, sizeof(T)); }
    std::uint64_t result() const { return h_; }

private:
    std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace hollow
