// Placing a glyph bitmap on the pixel grid: the pen is split with floor (not
// truncation, which is wrong for negative x) into a whole pixel and a
// fraction; the fraction becomes the shader's subpixel shift. The bitmap's
// own box (GlyphBitmap::left) is used, never lsb * scale.
#pragma once

#include <cmath>

namespace lucid {

struct GlyphPlacement {
    double pixel_x;  // left edge of the bitmap on the target, a whole number
    float shift;     // subpixel shift to the right in [0, 1) pixels
};

// pen_x: the glyph origin on the target, in pixels. Without subpixel
// positioning the origin snaps to the nearest whole pixel.
// Inline: paint and translation place every glyph (a call per glyph was 7 %
// of a resize frame in bench_vs_imgui's profile).
inline GlyphPlacement place_glyph(double pen_x, int bitmap_left, bool subpixel_positioning = true) {
    if (!subpixel_positioning) return {std::floor(pen_x + 0.5) + bitmap_left, 0.0f};
    double whole = std::floor(pen_x);
    float shift = static_cast<float>(pen_x - whole);
    // pen_x - floor(pen_x) can round to exactly 1 (tiny negative pen_x, or the
    // conversion to float): that is the next pixel with no shift.
    if (shift >= 1.0f) {
        whole += 1.0;
        shift = 0.0f;
    }
    return {whole + bitmap_left, shift};
}

}  // namespace lucid
