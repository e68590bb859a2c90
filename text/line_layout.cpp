#include <lucid/text/line_layout.hpp>

namespace lucid {

Result<LineLayout> layout_line(const Font& font, double size_px, std::u32string_view text,
                               const LineLayoutOptions& options) {
    if (auto size_ok = check_font_size(size_px); !size_ok) return size_ok.error();
    const double scale = font.scale_for_size(size_px);
    LineLayout out;
    out.ascent = font.metrics().ascent * scale;
    out.descent = -font.metrics().descent * scale;
    out.line_gap = font.metrics().line_gap * scale;
    out.glyphs.reserve(text.size());

    // Integer font units are summed exactly and scaled once per glyph, so
    // a long line accumulates no rounding error.
    long long pen_units = 0;
    GlyphId previous = 0;
    bool has_previous = false;
    for (char32_t cp : text) {
        const GlyphId glyph = font.glyph_for(cp);
        if (options.kerning && has_previous) pen_units += font.kerning_units(previous, glyph);
        out.glyphs.push_back({glyph, static_cast<double>(pen_units) * scale});
        pen_units += font.advance_units(glyph);
        previous = glyph;
        has_previous = true;
    }
    out.advance = static_cast<double>(pen_units) * scale;
    return out;
}

}  // namespace lucid
