// Paths of the system fonts the tests use (Debian's fonts-dejavu-core and
// fonts-liberation; CMake checks they exist) and a loader that fails loudly.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <lucid/text/font.hpp>

namespace lucid::test {

inline std::string dejavu(const char* file) { return std::string(LUCID_DEJAVU_DIR) + "/" + file; }
inline std::string liberation(const char* file) { return std::string(LUCID_LIBERATION_DIR) + "/" + file; }
inline std::string dejavu_sans() { return dejavu("DejaVuSans.ttf"); }
#ifdef LUCID_NOTO_DIR
inline std::string noto(const char* file) { return std::string(LUCID_NOTO_DIR) + "/" + file; }  // fonts-noto-core
#endif

// A font made in memory (tests/broken_fonts), named for its messages.
inline Font load_font(std::vector<std::uint8_t> bytes, const char* name) {
    auto font = Font::load_memory(std::move(bytes), 0, name);
    if (!font) {
        ADD_FAILURE() << font.error().message;
        std::abort();
    }
    return std::move(font).value();
}

inline Font load_font(const std::string& path) {
    auto font = Font::load_file(path);
    if (!font) {
        ADD_FAILURE() << font.error().message;
        std::abort();
    }
    return std::move(font).value();
}

}  // namespace lucid::test
