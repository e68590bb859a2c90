// Random UTF-8 text from pieces that exercise every layout and caret rule
// (spaces, tabs, hyphens, every line break, combining marks, invalid bytes),
// from a fixed-seed generator so failures reproduce.
#pragma once

#include <cstdint>
#include <iterator>
#include <string>

namespace lucid::test {

inline std::string generated_text(std::uint32_t& seed) {
    static const char* const pieces[] = {"a", "b", "W", ".", " ", "  ", "-", "\t", "\n", "\r\n", "\xC3\xA9",
                                         "e\xCC\x81", "\xFF", "\xE2\x82\xAC", "AV", "\xE2\x80\xA8"};
    auto next = [&seed] { return seed = seed * 1664525u + 1013904223u, seed >> 8; };
    std::string text;
    for (std::uint32_t n = next() % 40; n > 0; --n) text += pieces[next() % std::size(pieces)];
    return text;
}

}  // namespace lucid::test
