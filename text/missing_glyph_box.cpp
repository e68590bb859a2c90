#include <lucid/text/missing_glyph_box.hpp>

#include <algorithm>
#include <cmath>

namespace lucid {

GlyphBitmap missing_glyph_box(double size_px) {
    const int side = std::max(2, static_cast<int>(std::lround(size_px)));
    const int line = std::max(1, static_cast<int>(std::lround(side / 16.0)));
    GlyphBitmap out;
    out.left = -glyph_pad_left_px;
    out.top = -side;
    out.width = side + glyph_pad_left_px + glyph_pad_right_px;
    out.height = side;
    out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 0);
    for (int y = 0; y < side; ++y) {
        const bool across = y < line || y >= side - line;  // the top and bottom lines
        for (int x = 0; x < side; ++x) {
            if (!across && x >= line && x < side - line) continue;  // inside the box
            const std::size_t at = (static_cast<std::size_t>(y) * out.width + glyph_pad_left_px + x) * 3;
            std::fill_n(out.rgb.begin() + static_cast<std::ptrdiff_t>(at), 3, std::uint8_t{255});
        }
    }
    return out;
}

}  // namespace lucid
