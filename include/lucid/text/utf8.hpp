// UTF-8 decoding. Invalid input never stops decoding: each maximal invalid
// subpart becomes U+FFFD (the Unicode "substitution of maximal subparts"
// practice), and nothing is ever read past the end of the input.
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace lucid {

inline constexpr char32_t replacement_character = 0xFFFD;

struct Utf8Step {
    char32_t code_point;  // U+FFFD for an invalid sequence
    std::size_t length;   // bytes consumed, >= 1
    bool valid;
};

// Decodes one code point starting at text[offset] (offset < text.size()).
LUCID_API Utf8Step decode_utf8_step(std::string_view text, std::size_t offset);

// Decodes the whole string, replacing invalid sequences by U+FFFD.
LUCID_API std::u32string decode_utf8(std::string_view text);

// Byte offset of the first invalid sequence, or nullopt for valid UTF-8.
LUCID_API std::optional<std::size_t> find_invalid_utf8(std::string_view text);

// Appends the UTF-8 encoding of `code_point`; a surrogate or a value above
// U+10FFFF, which UTF-8 cannot carry, appends U+FFFD instead.
LUCID_API void append_utf8(std::string& out, char32_t code_point);

// `text` with each maximal invalid subpart replaced by U+FFFD, as decoding
// reads it (valid text comes back unchanged).
LUCID_API std::string repair_utf8(std::string_view text);

}  // namespace lucid
