// Validation of untrusted font files before stb_truetype sees them.
// stb_truetype reads tables without bounds checks, so every table it will
// read is checked here first: offsets and lengths inside the file, counts
// consistent, composite-glyph recursion bounded, glyph data inside its table.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <span>
#include <vector>

#include <lucid/text/error.hpp>

namespace lucid {

struct FontValidation {
    std::uint32_t face_offset = 0;        // offset of the face's table directory (for stbtt_InitFont)
    std::vector<std::uint32_t> bad_glyphs; // sorted glyph ids whose outline data is damaged:
                                           // Font treats them as empty instead of parsing them
};

// Validates face `face_index` of a TrueType/OpenType file or collection (.ttc).
// Errors have ErrorCode::corrupt_font and name the table and the problem,
// e.g. "font table 'hmtx' is 120 bytes but numberOfHMetrics=400 needs 1600".
LUCID_API Result<FontValidation> validate_font(std::span<const std::uint8_t> file, int face_index);

}  // namespace lucid
