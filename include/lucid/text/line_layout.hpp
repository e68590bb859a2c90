// Single-line layout: the pen advances in double precision by hmtx advances
// plus (optionally) pair kerning. No rounding happens here; placement onto
// the pixel grid is glyph_placement's job.
#pragma once

#include <lucid/export.hpp>

#include <string_view>
#include <vector>

#include <lucid/text/font.hpp>

namespace lucid {

struct LineLayoutOptions {
    bool kerning = true;
};

struct PositionedGlyph {
    GlyphId glyph;
    double x;  // glyph origin relative to the line origin, pixels
};

struct LineLayout {
    std::vector<PositionedGlyph> glyphs;
    double advance = 0;   // pen position after the last glyph
    double ascent = 0;    // pixels above the baseline (positive)
    double descent = 0;   // pixels below the baseline (positive)
    double line_gap = 0;
};

// Lays out UTF-32 text. `size_px` must pass check_font_size().
LUCID_API Result<LineLayout> layout_line(const Font& font, double size_px, std::u32string_view text,
                               const LineLayoutOptions& options = {});

}  // namespace lucid
