// Placing a glyph bitmap on the pixel grid: the pen is split with floor (not
// truncation, which is wrong for negative x) into a whole pixel and a
// fraction; the fraction becomes the shader's subpixel shift. The bitmap's
// own box (GlyphBitmap::left) is used, never lsb * scale.
#pragma once

#include <lucid/export.hpp>

namespace lucid {

struct GlyphPlacement {
    double pixel_x;  // left edge of the bitmap on the target, a whole number
    float shift;     // subpixel shift to the right in [0, 1) pixels
};

// pen_x: the glyph origin on the target, in pixels. Without subpixel
// positioning the origin snaps to the nearest whole pixel.
LUCID_API GlyphPlacement place_glyph(double pen_x, int bitmap_left, bool subpixel_positioning = true);

}  // namespace lucid
