// Plain-bytes archives for the formats Hollow writes itself (skeleton cache, a film's learned state).
// ArchiveWriter and ArchiveReader take the same field() calls, so one field list, a template over the
// archive, defines a format for both directions. Values and vectors of trivially copyable types and
// strings are stored as their bytes, vectors and strings after a 64-bit count; a bool as one byte, 0 or
// 1 (another byte read into a bool would be undefined). A reader that would run past its end, or read a
// bool of another byte, throws std::runtime_error; callers name the file.
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace hollow {

class ArchiveWriter {
public:
    static constexpr bool reading = false;
    template <typename T>
    void field(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        raw(&v, sizeof(T));
    }
    template <typename T>
    void field(const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        field(std::uint64_t(v.size()));
        raw(v.data(), v.size() * sizeof(T));
    }
    void field(bool v) { field(std::uint8_t(v ? 1u : 0u)); }
    void field(const std::string& s) {
        field(std::uint64_t(s.size()));
        raw(s.data(), s.size());
    }
    // The count of elements the caller transfers one by one next.
    std::size_t count(std::size_t n, std::size_t /*limit*/) {
        field(std::uint64_t(n));
        return n;
    }
    const std::string& data() const { return out_; }

private:
    void raw(const void* p, std::size_t n) {
        if (n) out_.append(static_cast<const char*>(p), n);
    }
    std::string out_;
};

class ArchiveReader {
public:
    static constexpr bool reading = true;
    explicit ArchiveReader(std::string_view data) : data_(data) {}
    template <typename T>
    void field(T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        raw(&v, sizeof(T));
    }
    template <typename T>
    void field(std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        v.resize(elements(sizeof(T)));
        raw(v.data(), v.size() * sizeof(T));
    }
    void field(bool& v) {
        std::uint8_t byte = 0;
        field(byte);
        if (byte > 1u) throw std::runtime_error("a flag that is neither 0 nor 1");
        v = byte != 0u;
    }
    void field(std::string& s) {
        s.resize(elements(1));
        raw(s.data(), s.size());
    }
    // The count the writer stored; refused past `limit`.
    std::size_t count(std::size_t /*current*/, std::size_t limit) {
        std::uint64_t n = 0;
        field(n);
        if (n > limit) throw std::runtime_error("a count past its limit");
        return std::size_t(n);
    }
    bool atEnd() const { return pos_ == data_.size(); }

private:
    // An element count, refused when the remaining bytes cannot hold that many elements.
    std::size_t elements(std::size_t elementBytes) {
        std::uint64_t n = 0;
        field(n);
        if (n > (data_.size() - pos_) / elementBytes) throw std::runtime_error("truncated array");
        return std::size_t(n);
    }
    void raw(void* p, std::size_t n) {
        if (n == 0) return;  // an empty vector's data() may be null
        if (n > data_.size() - pos_) throw std::runtime_error("truncated");
        std::memcpy(p, data_.data() + pos_, n);
        pos_ += n;
    }
    std::string_view data_;
    std::size_t pos_ = 0;
};

// The bytes of `value` under its field list: transfer(archive, value) makes the field() calls.
template <typename T, typename Transfer>
std::string archived(const T& value, Transfer transfer) {
    ArchiveWriter w;
    transfer(w, value);
    return w.data();
}

// `start` with `bytes` read into it by the same field list, which must read them to their end (else
// std::runtime_error): for restores that leave their object as it was unless the bytes are whole.
template <typename T, typename Transfer>
T unarchived(T start, const std::string& bytes, Transfer transfer) {
    ArchiveReader r(bytes);
    transfer(r, start);
    if (!r.atEnd()) throw std::runtime_error("bytes left over");
    return start;
}

}  // namespace hollow
