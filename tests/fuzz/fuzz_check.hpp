// What every fuzz target in tests/fuzz shares: invariant checks that abort
// (libFuzzer reports an abort as a crash and keeps the input; the ctest
// drivers die the same way), and a reader that turns the first bytes of an
// input into options.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace lucid::fuzz {

[[noreturn]] inline void fail(const char* what, const char* file, int line) {
    std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s\n", file, line, what);
    std::abort();
}

// A byte offset that starts a UTF-8 sequence (or is the end) in valid UTF-8.
inline bool on_utf8_boundary(std::string_view text, std::size_t at) {
    if (at > text.size()) return false;
    return at == text.size() || (static_cast<unsigned char>(text[at]) & 0xC0) != 0x80;
}

// Takes option bytes from the front of an input; past its end every read is 0.
class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t u8() { return at_ < size_ ? data_[at_++] : 0; }
    std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
    // Up to `n` bytes, fewer at the end.
    std::string_view take(std::size_t n) {
        n = n < size_ - at_ ? n : size_ - at_;
        std::string_view s(reinterpret_cast<const char*>(data_ + at_), n);
        at_ += n;
        return s;
    }
    std::string_view rest() { return take(size_ - at_); }
    bool empty() const { return at_ >= size_; }
    std::size_t left() const { return size_ - at_; }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

}  // namespace lucid::fuzz

// Aborts, naming the condition, unless it holds.
#define LUCID_REQUIRE(cond) ((cond) ? (void)0 : ::lucid::fuzz::fail(#cond, __FILE__, __LINE__))
