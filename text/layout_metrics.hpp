// What every line of a layout shares, for both layout paths (text_layout.cpp's
// simple engine and shaped_layout.cpp): the line height, the baseline's
// place in the line box, the space and tab widths, the ellipsis. Private to text/.
#pragma once

#include <lucid/text/font_fallback.hpp>
#include <lucid/text/text_layout.hpp>

namespace lucid {

struct LayoutMetrics {
    double line_height = 0;
    double baseline_offset = 0;  // from a line box's top to its baseline
    FallbackGlyph space;
    double space_advance = 0;
    double tab_width = 0;        // px
    FallbackGlyph ellipsis;
    double ellipsis_width = 0;
};

// `size_px` and `options` already checked. Resolving the space and the
// ellipsis may append a font to the chain (a FallbackSource).
LayoutMetrics layout_metrics(FontFallback& fonts, double size_px, const TextLayoutOptions& options);

}  // namespace lucid
