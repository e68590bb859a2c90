// A glyph's raster in two steps, for the glyph cache's work budget
// (lucid/text/glyph_cache.hpp): plan_glyph_raster reads the outline and
// settles the bitmap's box, so what the raster will cost is known before any
// pixel is touched; rasterize() then draws it. rasterize_glyph is the two
// in one (lucid/text/glyph_raster.hpp). The font's warnings about clipped
// or damaged glyphs are given by the plan.
#pragma once

#include <cstdint>
#include <vector>

#include "text/stb_truetype.hpp"

#include <lucid/text/glyph_raster.hpp>

namespace lucid {

class GlyphRasterPlan {
public:
    // glyph_raster_overhead_work plus one per raster sample; 0 for a glyph
    // without an outline.
    std::uint64_t work() const;
    GlyphBitmap rasterize() const;

private:
    friend Result<GlyphRasterPlan> plan_glyph_raster(const Font&, GlyphId, double, const RasterSettings&, double);

    const Font* font_ = nullptr;
    RasterSettings settings_;
    std::vector<stbtt_vertex> vertices_;  // empty: nothing to draw
    double scale_ = 0;                    // px per vertex unit, at 1x
    float shift_x_ = 0;                   // the offset in raster samples
    int left_ = 0, top_ = 0, width_ = 0, height_ = 0;
    bool cut_sideways_ = false;   // the outline is clipped to the columns before stb sees it
    bool clear_padding_ = false;  // clipped: stb may have drawn into the padding
};

// The same arguments and errors as rasterize_glyph.
Result<GlyphRasterPlan> plan_glyph_raster(const Font& font, GlyphId glyph, double size_px,
                                          const RasterSettings& settings, double offset_px);

}  // namespace lucid
