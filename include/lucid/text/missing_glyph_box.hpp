// The stand-in for a glyph that cannot be drawn: GlyphCache draws it where
// no atlas page can hold a glyph's bitmap, so the text shows that a glyph
// is missing, as a font's own .notdef box does, instead of failing.
#pragma once

#include <lucid/export.hpp>

#include <lucid/text/glyph_raster.hpp>

namespace lucid {

// A hollow square the size of the em at `size_px`: round(size_px) px on a
// side (at least 2), its left edge on the glyph origin and its bottom on the
// baseline, with lines max(1, round(side / 16)) px thick at full coverage in
// every subpixel (no filter: whole pixels have no colour fringes). Padded
// like a rasterized glyph. size_px is checked by the caller (check_font_size).
LUCID_API GlyphBitmap missing_glyph_box(double size_px);

}  // namespace lucid
