// A TrueType glyph's outline for stb_truetype's rasterizer, in half font
// units. stbtt_GetGlyphShape computes each implied on-curve point (halfway
// between two consecutive off-curve points) as (a + b) >> 1 in whole font
// units, so it loses half a unit whenever a + b is odd: 60 % of the implied
// points of DejaVu Sans, up to 11 levels of coverage along an edge at 48 px
// (docs/ACCURACY.md). With every coordinate doubled, each implied point is
// exactly a + b. The vertices are the ones stbtt_GetGlyphShape lists, in its
// order, so stbtt_Rasterize draws the same outline at half the scale.
//
// Only whole-unit inputs are exact in half units: simple glyphs, and
// composites whose components are placed by offsets. Scaled or rotated
// components (stb transforms them in float) and CFF outlines are not
// handled: the caller rasterizes stb's own vertices for those.
#pragma once

#include <optional>
#include <vector>

#include "text/stb_truetype.hpp"

#include <lucid/text/font.hpp>

namespace lucid {

// nullopt: not handled (see above), or a doubled coordinate would not fit
// stb's 16-bit vertices. An empty vector: a glyph without an outline.
std::optional<std::vector<stbtt_vertex>> half_unit_outline(const Font& font, GlyphId glyph);

}  // namespace lucid
