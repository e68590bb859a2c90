// Glyph rasterization: stb_truetype at 3x horizontal resolution into a
// padded bitmap, then the LCD filter into a second buffer. The result is one
// RGB bitmap per (font, size, glyph, mode); subpixel shifts happen later, in
// the fragment shader.
#pragma once

#include <cstdint>
#include <vector>

#include "text/font.hpp"
#include "text/lcd_filter.hpp"

namespace lucid {

enum class RasterMode : std::uint8_t {
    lcd,             // 3x horizontal, FreeType default filter (the normal mode)
    lcd_light,       // 3x horizontal, FreeType light filter
    lcd_unfiltered,  // 3x horizontal, no filter (colour fringes; for comparison)
    pixel,           // 1x grayscale, replicated into R, G and B (for comparison)
};

struct RasterSettings {
    RasterMode mode = RasterMode::lcd;
    // Maximum distance between a curve and its flattened polygon, in pixels.
    // stb_truetype's built-in 0.35 px is measured against its *smaller*
    // (vertical) scale, i.e. 1.05 subpixels at 3x: the largest error in the
    // demo's pipeline. 0.005 px is the cheapest value whose output cannot be
    // told from 0.001 px (within 2 levels; docs/ACCURACY.md, "Curve
    // flatness"), at 1.4x-2.2x stb's raster cost, paid on cache misses only.
    double curve_flatness_px = 0.005;
};

// stb_truetype's own flatness, for comparisons.
inline constexpr double stb_default_flatness_px = 0.35;

// Whole-pixel padding around every glyph bitmap. Left: one pixel that the
// shader shift reads as zero, and one for the filter's spill. Right: one for
// the spill and one so that a shift of almost 1 px loses nothing.
inline constexpr int glyph_pad_left_px = 2;
inline constexpr int glyph_pad_right_px = 2;

// Largest bitmap side accepted, in pixels (a 1024 px glyph is ~1100 px).
inline constexpr int max_glyph_bitmap_px = 4096;

struct GlyphBitmap {
    int width = 0;    // pixels; 0 for glyphs without an outline (space)
    int height = 0;
    int left = 0;     // bitmap's left edge relative to the glyph origin, whole pixels
    int top = 0;      // top row relative to the baseline, whole pixels, y down
    std::vector<std::uint8_t> rgb;  // width * height * 3, top row first

    bool empty() const { return width == 0 || height == 0; }
};

Result<GlyphBitmap> rasterize_glyph(const Font& font, GlyphId glyph, double size_px,
                                    const RasterSettings& settings = {});

}  // namespace lucid
