// Glyph rasterization: stb_truetype at 3x horizontal (or, for displays whose
// subpixels are stacked, vertical) resolution into a padded bitmap, then the
// LCD filter into a second buffer. The result is one RGB bitmap per (font,
// size, glyph, mode, axis, shift variant); the rest of the subpixel shift
// happens later, in the fragment shader.
#pragma once

#include <lucid/export.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <lucid/text/font.hpp>
#include <lucid/text/lcd_filter.hpp>

namespace lucid {

enum class RasterMode : std::uint8_t {
    lcd,             // 3x horizontal, FreeType default filter (the normal mode)
    lcd_light,       // 3x horizontal, FreeType light filter
    lcd_unfiltered,  // 3x horizontal, no filter (colour fringes; for comparison)
    pixel,           // 1x grayscale, replicated into R, G and B (for comparison)
};

// Which way the three samples of a pixel lie (the LCD modes): side by side,
// as on a display with horizontal RGB or BGR stripes, or stacked, as on one
// with vertical stripes (a rotated monitor). A vertical raster is 3x
// vertically and 1x horizontally; the filter runs down the columns; a
// texel's r, g, b are its pixel's top, middle and bottom thirds. Pixel mode
// ignores it.
enum class RasterAxis : std::uint8_t {
    horizontal,
    vertical,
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
    // Horizontal for displays with side-by-side stripes, vertical for stacked
    // ones; DrawList sets it from its text target (lucid/gfx/subpixel_order.hpp).
    RasterAxis axis = RasterAxis::horizontal;
    // Rasterize at the size asked for, to 1/exact_size_steps_per_px px,
    // rather than in the 1/64 px steps (glyph_size_steps_per_px,
    // lucid/text/glyph_cache.hpp) that let close sizes share an entry: at
    // 1/64 px a 13.37 px glyph drawn at 13.375 px is up to 0.003 px off at
    // its far edge, more than the exact mode's phases (TextQuality::exact sets it).
    bool exact_size = false;
    bool operator==(const RasterSettings&) const = default;
};

// stb_truetype's own flatness, for comparisons.
inline constexpr double stb_default_flatness_px = 0.35;

// Whole-pixel padding around every glyph bitmap, along its raster axis (left
// and right; top and bottom for a vertical raster). Left: one pixel that the
// shader shift reads as zero, and one for the filter's spill. Right: one for
// the spill and one so that a shift of almost 1 px loses nothing.
inline constexpr int glyph_pad_left_px = 2;
inline constexpr int glyph_pad_right_px = 2;

// How far from its origin a glyph's outline is rasterized, in ems, in each
// direction (left, right, up and down); what lies beyond is clipped, and the
// font warns once (FontWarning::glyph_clipped), so a hostile outline spanning
// +-32 em costs at most a 16x16 em bitmap instead of a 64x64 em one. Real
// glyphs stay far inside: the farthest-reaching glyph of the 73 faces of
// fonts-dejavu-core, fonts-liberation and fonts-urw-base35 reaches 3.6 em (a
// stretchy glyph of DejaVu Math TeX Gyre; text faces reach at most 2.1 em;
// tests/test_glyph_raster_bound.cpp measures them). Not the font's 'head' box: a
// hostile font writes its own.
inline constexpr double max_glyph_reach_em = 8.0;

// Largest bitmap side the rasterizer makes, in pixels, padding included: a
// glyph that would need more (only at large sizes: one 4 em across at
// 1024 px) keeps the part around its em square, clipped like one past
// max_glyph_reach_em. 4095 fits a 4096-texel atlas page with its one-texel
// gap, and is about what a 4K screen shows. A 1024 px letter is ~1100 px.
inline constexpr int max_glyph_bitmap_px = 4095;

// What rasterizing a glyph costs, in units of one raster sample (3 per
// pixel in the LCD modes, 1 in pixel mode), plus this much for reading and
// flattening its outline: about the 20 us a small glyph takes at 10 ns a
// sample on the machines of docs/PERFORMANCE.md. The glyph cache budgets it
// per frame.
inline constexpr std::uint64_t glyph_raster_overhead_work = 2048;

struct LUCID_API GlyphBitmap {
    int width = 0;    // pixels; 0 for glyphs without an outline (space)
    int height = 0;
    int left = 0;     // bitmap's left edge relative to the glyph origin, whole pixels
    int top = 0;      // top row relative to the baseline, whole pixels, y down
    std::vector<std::uint8_t> rgb;  // width * height * 3, top row first

    bool empty() const { return width == 0 || height == 0; }
};

// Cached shift variants: a glyph may be rasterized at `count` evenly spaced
// horizontal offsets; a shift is served by the variant at or below it, and
// the shader shifts only the remainder. The shader's shift is exact at whole
// subpixels (1/3 px) and interpolates in between, so variants spread across
// one subpixel remove interpolation error, while variants spread across a
// pixel (the classic 1/2, 1/4 px grids) only move it (measured in
// docs/ACCURACY.md, "Subpixel positioning").
inline constexpr int max_shift_variants = 4;
// Pixel spacing may use more (the x phases of text on stacked stripes,
// lucid/gfx/draw_list.hpp): any count up to this that divides
// shift_offset_units_per_px (lucid/text/glyph_cache.hpp), 1, 2, 3, 4, 6, 9 or 12.
inline constexpr int max_pixel_shift_variants = 12;
// Whether `n` pixel-spaced variants have offsets k/n px that are whole
// cache offset units (36 per px): 1, 2, 3, 4, 6, 9 or 12.
constexpr bool valid_pixel_variant_count(int n) { return n >= 1 && n <= max_pixel_shift_variants && 36 % n == 0; }

enum class ShiftSpacing : std::uint8_t {
    subpixel,  // offsets index / (3 count) px: a shift's phase within its subpixel picks the variant
    pixel,     // offsets index / count px: the shift itself picks it (for comparison)
};

// The exact mode's phases (TextQuality::exact, lucid/text/text_quality.hpp):
// a glyph is rasterized at its pen's fraction rounded to 1/576 px, with no
// shift left to the shader (docs/ACCURACY.md measures the mode). Chosen by
// measurement while the mode was made (a CPU model of the pipeline on 192
// lines of the accuracy corpus): 1/576 px came within 0.005 level of
// unrounded offsets, while any shader shift of the rest, linear or cubic,
// stays first order in it (it resamples samples a subpixel apart). A
// multiple of every other variant grid (36 units per px).
inline constexpr int exact_phases_per_px = 576;
// What TextQuality::exact asks of the curve flatness at most: 0.001 px,
// the finest docs/ACCURACY.md measures (1.6x the default's raster cost);
// the same model put it 0.03 level below 0.005 px in the exact mode's error.
inline constexpr double exact_flatness_px = 0.001;
inline constexpr int exact_size_steps_per_px = 65536;

struct ShiftVariant {
    int index = 0;  // 0 .. count - 1
    int count = 1;  // 1 .. max_shift_variants (pixel spacing: max_pixel_shift_variants, or
                    // exact_phases_per_px); 1: one raster
    ShiftSpacing spacing = ShiftSpacing::subpixel;
    bool operator==(const ShiftVariant&) const = default;
};

// The variant's raster offset in px: index / (3 count) or index / count.
inline double shift_variant_offset_px(ShiftVariant v) {
    const int per_px = v.spacing == ShiftSpacing::subpixel ? 3 : 1;
    return static_cast<double>(v.index) / (per_px * v.count);
}

struct SplitShift {
    ShiftVariant variant;
    float remainder;  // what the shader still shifts: [0, 1) px, and below 1 / count px with pixel spacing
};
// shift in [0, 1) px (a GlyphPlacement's); variants in 1..max_shift_variants
// (values outside are clamped; a shift that is not finite counts as 0). offset + remainder == shift up to float
// rounding, so the glyph lands where its pen says.
// Inline: paint and translation split every glyph's shift, and as calls the
// small structs went through the stack (store-forwarding stalls; 17 % of a
// resize frame in bench_vs_imgui's profile).
inline SplitShift split_shift(float shift, int variants, ShiftSpacing spacing = ShiftSpacing::subpixel) {
    const int n = std::clamp(variants, 1, max_shift_variants);
    const double s = std::isfinite(shift) ? std::clamp(static_cast<double>(shift), 0.0, 1.0) : 0.0;
    // One raster (the default): the shader shifts it all. What the general
    // path computes for n == 1, without its floors and division.
    if (n == 1) return {ShiftVariant{0, 1, spacing}, static_cast<float>(s)};
    // The part of the shift that the variants divide: its phase within a
    // subpixel, or the shift itself. s * 3 is exact in double (a float has
    // 24 bits), so the chosen offset never exceeds the shift.
    const double divided = spacing == ShiftSpacing::subpixel ? s * 3 - std::floor(s * 3) : s;
    const int index = std::min(static_cast<int>(std::floor(divided * n)), n - 1);
    const ShiftVariant v{index, n, spacing};
    return {v, static_cast<float>(std::max(s - shift_variant_offset_px(v), 0.0))};
}

// The exact mode's raster for a pen fraction `shift` in [0, 1) px: the
// fraction rounded to the nearest 1/exact_phases_per_px px, and `carry` 1
// when that is the next whole pixel (its phase 0). Nothing is left to the
// shader. A shift that is not finite counts as 0.
struct ExactPhase {
    ShiftVariant variant;
    int carry = 0;
};
inline ExactPhase exact_phase(float shift) {
    const double s = std::isfinite(shift) ? std::clamp(static_cast<double>(shift), 0.0, 1.0) : 0.0;
    const int phase = static_cast<int>(std::lround(s * exact_phases_per_px));
    if (phase >= exact_phases_per_px) return {ShiftVariant{0, exact_phases_per_px, ShiftSpacing::pixel}, 1};
    return {ShiftVariant{phase, exact_phases_per_px, ShiftSpacing::pixel}, 0};
}

// offset_px: draws the outline that much to the right of its origin, in
// [0, 1) px (stb_truetype's subpixel shift, applied at the raster's
// horizontal resolution). The bitmap's
// box follows the shifted outline; `left` stays relative to the unshifted
// origin. Cached shift variants (below) are such offsets.
// An outline reaching past max_glyph_reach_em, or needing more than
// max_glyph_bitmap_px, is drawn clipped to them, and the font warns once
// (Font::warnings): never an error, and the work stays bounded.
LUCID_API Result<GlyphBitmap> rasterize_glyph(const Font& font, GlyphId glyph, double size_px,
                                    const RasterSettings& settings = {}, double offset_px = 0.0);

}  // namespace lucid
