// How close to exact a text's glyphs are drawn: a TextStyle setting
// (lucid/gfx/draw_list.hpp), a node's and a theme font role's (lucid/ui/).
#pragma once

#include <cstdint>

namespace lucid {

// docs/ACCURACY.md, "Subpixel positioning", measures both.
enum class TextQuality : std::uint8_t {
    // One raster per glyph and size (or per shift variant), moved to the
    // pen's fraction by the shader's shift.
    standard,
    // Each glyph rasterized at its own pen's fraction, rounded to
    // 1/exact_phases_per_px px (lucid/text/glyph_raster.hpp), nothing left
    // to the shader; curve flatness at most exact_flatness_px and the size
    // kept exact (RasterSettings::exact_size). Within 0.1 level of the
    // 8-bit floor on the accuracy corpus, for up to one atlas entry per
    // glyph of a text instead of one per glyph and size. Halos keep the
    // standard path (their blur hides the shift); on stacked stripes the
    // phases run across and the shader still shifts the baseline's fraction down.
    exact,
};

}  // namespace lucid
