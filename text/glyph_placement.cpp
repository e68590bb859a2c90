#include <lucid/text/glyph_placement.hpp>

#include <cmath>

namespace lucid {

GlyphPlacement place_glyph(double pen_x, int bitmap_left, bool subpixel_positioning) {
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
