#include "text/layout_metrics.hpp"

#include <algorithm>

#include "text/layout_chars.hpp"

namespace lucid {

LayoutMetrics layout_metrics(FontFallback& fonts, double size_px, const TextLayoutOptions& options) {
    LayoutMetrics out;
    const Font& primary = fonts.primary();
    const double scale = primary.scale_for_size(size_px);
    const FontMetrics& m = primary.metrics();
    const double natural = (m.ascent - m.descent) * scale;
    // A hostile hhea (found by fuzz_font: lineGap -32768) made the sum
    // negative, and lines went up; negative parts count as 0, and a font
    // with nothing left gets its em.
    double font_line = natural + m.line_gap * scale;
    if (!(font_line > 0)) font_line = std::max(natural, 0.0) + std::max(m.line_gap * scale, 0.0);
    if (!(font_line > 0)) font_line = size_px;
    out.line_height = options.line_height > 0 ? options.line_height : font_line;
    out.baseline_offset = (out.line_height - natural) / 2 + m.ascent * scale;

    out.space = fonts.resolve(U' ');
    out.space_advance = out.space.advance_units * fonts.font(out.space.font).scale_for_size(size_px);
    out.tab_width = options.tab.unit == TabUnit::px ? options.tab.value : options.tab.value * out.space_advance;

    out.ellipsis = fonts.resolve(layout_chars::horizontal_ellipsis);
    out.ellipsis_width = out.ellipsis.advance_units * fonts.font(out.ellipsis.font).scale_for_size(size_px);
    return out;
}

}  // namespace lucid
