// The raster bound (lucid/text/glyph_raster.hpp): an outline is rasterized
// no further than max_glyph_reach_em from its origin and into no more than
// max_glyph_bitmap_px, the part within is drawn as it would be unclipped,
// the font warns once; and no glyph of a real font comes near the bound.
#include <lucid/text/glyph_raster.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "text/stb_truetype.hpp"

#include "support/test_fonts.hpp"
#include "tests/broken_fonts.hpp"
#include "text/stb_diagnostics.hpp"

using namespace lucid;

namespace {

GlyphBitmap raster(const Font& font, GlyphId glyph, double size, RasterMode mode = RasterMode::lcd) {
    RasterSettings settings;
    settings.mode = mode;
    auto b = rasterize_glyph(font, glyph, size, settings);
    if (!b) {
        ADD_FAILURE() << b.error().message;
        return {};
    }
    return std::move(b).value();
}

std::uint8_t texel(const GlyphBitmap& b, int x, int y, int channel) {  // x, y relative to the origin
    const int col = x - b.left, row = y - b.top;
    if (col < 0 || row < 0 || col >= b.width || row >= b.height) return 0;
    return b.rgb[(static_cast<std::size_t>(row) * b.width + col) * 3 + channel];
}

std::size_t inked(const GlyphBitmap& b) {
    return static_cast<std::size_t>(std::count_if(b.rgb.begin(), b.rgb.end(), [](std::uint8_t v) { return v != 0; }));
}

constexpr GlyphId notdef = 0, square = 1, bar = 3, comb = 4;  // test_fonts::far_reaching_notdef_font()

}  // namespace

// Issue #17's font: glyph 0 spans +-32 em, which at 48 px asked for a
// 3076x3072 bitmap (0.2 s). Now 8 em each way: 768 px and the rounding of
// the box to whole pixels (0.048 px per unit is not exact in binary), plus
// the padding; at 62.5 px (1/16 px per unit, exact) 1000 px exactly.
TEST(GlyphRasterBound, AnOutlineSpanning64EmIsRasterizedWithin8EmOfItsOrigin) {
    const Font font = test::load_font(test_fonts::far_reaching_notdef_font(), "far-reaching.ttf");
    const unsigned asserts_before = stb_assertion_failures();
    const GlyphBitmap at48 = raster(font, notdef, 48);
    EXPECT_LE(at48.width, 2 * 384 + 2 + glyph_pad_left_px + glyph_pad_right_px);
    EXPECT_LE(at48.height, 2 * 384 + 2);
    const GlyphBitmap b = raster(font, notdef, 62.5);
    EXPECT_EQ(b.width, 2 * 500 + glyph_pad_left_px + glyph_pad_right_px);
    EXPECT_EQ(b.height, 2 * 500);
    EXPECT_EQ(b.left, -500 - glyph_pad_left_px);
    EXPECT_EQ(b.top, -500);
    EXPECT_EQ(stb_assertion_failures(), asserts_before);
    for (double size : {12.0, 16.0, 100.0}) {  // the bound scales with the em
        const GlyphBitmap at = raster(font, notdef, size, RasterMode::pixel);
        const int reach_px = static_cast<int>(std::ceil(max_glyph_reach_em * size));
        EXPECT_LE(at.width, 2 * reach_px + 2 + glyph_pad_left_px + glyph_pad_right_px) << size;
        EXPECT_LE(at.height, 2 * reach_px + 2) << size;
    }
}

TEST(GlyphRasterBound, TheFontWarnsOnceForAllItsClippedGlyphs) {
    const Font font = test::load_font(test_fonts::far_reaching_notdef_font(), "far-reaching.ttf");
    EXPECT_TRUE(font.warnings().empty());
    raster(font, square, 48);
    EXPECT_TRUE(font.warnings().empty()) << "a glyph within reach draws as it is";
    for (double size : {48.0, 16.0, 48.0}) raster(font, notdef, size);
    raster(font, bar, 1000);
    const std::vector<std::string> warnings = font.warnings();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "'far-reaching.ttf': glyph 0 reaches 32.0 em from its origin, past the 8 em Lucid rasterizes: it is "
              "drawn clipped to 8 em (the font's other such glyphs are clipped without another warning)");
}

// The specks are clipped away; the square between them is drawn exactly as
// the same square alone (glyph 1) is. At 31.25 px the scale is 1/32, so
// every vertex lands exactly in float and both rasters see the same edges.
TEST(GlyphRasterBound, TheClippedGlyphDrawsThePartWithinReachExactly) {
    const Font font = test::load_font(test_fonts::far_reaching_notdef_font(), "far-reaching.ttf");
    for (RasterMode mode : {RasterMode::lcd, RasterMode::pixel}) {
        const GlyphBitmap clipped = raster(font, notdef, 31.25, mode);
        const GlyphBitmap alone = raster(font, square, 31.25, mode);
        ASSERT_EQ(clipped.width, 2 * 250 + glyph_pad_left_px + glyph_pad_right_px);
        ASSERT_EQ(clipped.height, 2 * 250);
        ASSERT_GT(inked(alone), 0u);
        EXPECT_EQ(inked(clipped), inked(alone));  // nothing but the square
        for (int y = alone.top; y < alone.top + alone.height; ++y)
            for (int x = alone.left; x < alone.left + alone.width; ++x)
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(texel(clipped, x, y, c), texel(alone, x, y, c)) << "at " << x << ", " << y;
        for (int y = 0; y < clipped.height; ++y)  // the padding stays empty, as the shader expects
            for (int s = 0; s < 3 * glyph_pad_left_px; ++s) {
                ASSERT_EQ(clipped.rgb[static_cast<std::size_t>(y) * clipped.width * 3 + s], 0);
                ASSERT_EQ(clipped.rgb[(static_cast<std::size_t>(y) + 1) * clipped.width * 3 - 1 - s], 0);
            }
    }
}

// 400 edges beside the bitmap, spanning all its rows: clipped to its columns
// before stb sees them (text/column_clip.hpp), they add nothing inside, as
// the closed spikes they belong to cover nothing there. (Unclipped, stb drew
// each with a loop over the whole row, for every row: 6 s for 200 spikes at
// 48 px; the pixels are what is asserted, not the time.)
TEST(GlyphRasterBound, EdgesBesideTheBitmapAreClippedAwayExactly) {
    const Font font = test::load_font(test_fonts::far_reaching_notdef_font(), "far-reaching.ttf");
    for (RasterMode mode : {RasterMode::lcd, RasterMode::pixel}) {
        const GlyphBitmap spikes = raster(font, comb, 31.25, mode);
        const GlyphBitmap alone = raster(font, square, 31.25, mode);
        EXPECT_EQ(spikes.left, -250 - glyph_pad_left_px);  // 8 em to the left, to the square's right edge
        EXPECT_EQ(spikes.width, 250 + 19 + glyph_pad_left_px + glyph_pad_right_px);
        ASSERT_GT(inked(alone), 0u);
        EXPECT_EQ(inked(spikes), inked(alone));
        for (int y = alone.top; y < alone.top + alone.height; ++y)
            for (int x = alone.left; x < alone.left + alone.width; ++x)
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(texel(spikes, x, y, c), texel(alone, x, y, c)) << "at " << x << ", " << y;
    }
}

// Cut where the outline is filled: the clipped edge is a full-coverage
// column, the padding beyond it stays empty.
TEST(GlyphRasterBound, AnOutlineCutByTheBoundIsFilledUpToTheCut) {
    const Font font = test::load_font(test_fonts::oversized_glyph_font(), "oversized.ttf");
    const GlyphBitmap b = raster(font, 3, 48, RasterMode::pixel);  // the 125 em bar, at 0.1875 px per unit
    EXPECT_EQ(b.left, -glyph_pad_left_px);
    EXPECT_EQ(b.width, 8 * 48 + glyph_pad_left_px + glyph_pad_right_px);
    EXPECT_EQ(b.top, -12);
    EXPECT_EQ(b.height, 12);
    for (int y = b.top; y < 0; ++y) {
        EXPECT_EQ(texel(b, 0, y, 0), 255);
        EXPECT_EQ(texel(b, 8 * 48 - 1, y, 0), 255);  // the last column within reach
        EXPECT_EQ(texel(b, 8 * 48, y, 0), 0);        // the padding
    }
    ASSERT_EQ(font.warnings().size(), 1u);
    EXPECT_NE(font.warnings()[0].find("glyph 3 reaches 125.0 em"), std::string::npos) << font.warnings()[0];
}

// Within reach but longer than a bitmap may be: the 4091 px (4095 with
// padding) that hold the em square are kept. Scale 1.0 at 1000 px.
TEST(GlyphRasterBound, AGlyphLongerThanTheLargestBitmapKeepsItsEmSquare) {
    const Font font = test::load_font(test_fonts::far_reaching_notdef_font(), "far-reaching.ttf");
    const GlyphBitmap long_bar = raster(font, bar, 1000);  // [0, 6000] x [0, 100] px
    EXPECT_EQ(long_bar.left, -glyph_pad_left_px);
    EXPECT_EQ(long_bar.width, max_glyph_bitmap_px);
    EXPECT_EQ(long_bar.top, -100);
    EXPECT_EQ(long_bar.height, 100);
    EXPECT_EQ(texel(long_bar, 4089, -50, 0), 255);  // the filter's taps all inside
    ASSERT_EQ(font.warnings().size(), 1u);
    EXPECT_EQ(font.warnings()[0],
              "'far-reaching.ttf': glyph 3 at 1000 px needs a 6000x100 px bitmap, more than the 4095 px Lucid "
              "rasterizes: it is drawn clipped to the part around its em square (the font's other such glyphs are "
              "clipped without another warning)");

    // Past reach and past the largest bitmap both ways: the middle 4095 px,
    // which hold the em square and the square inside it.
    const GlyphBitmap big = raster(font, notdef, 1000, RasterMode::pixel);
    EXPECT_EQ(big.width, max_glyph_bitmap_px);
    EXPECT_EQ(big.height, max_glyph_bitmap_px);
    EXPECT_EQ(big.left, -2045 - glyph_pad_left_px);
    EXPECT_EQ(big.top, -2047);
    const GlyphBitmap alone = raster(font, square, 1000, RasterMode::pixel);
    EXPECT_EQ(inked(big), inked(alone));
    EXPECT_EQ(texel(big, 350, -250, 0), 255);
}

// The measurement behind max_glyph_reach_em: how far any glyph of the fonts
// the tests use reaches from its origin, from its outline's points (as the
// rasterizer bounds it). The farthest, 3.59 em, is DejaVu Math TeX Gyre's;
// the bound is more than twice that.
TEST(GlyphRasterBound, NoGlyphOfTheTestFontsComesNearTheBound) {
    std::vector<std::string> paths;
    for (const char* dir : {LUCID_DEJAVU_DIR, LUCID_LIBERATION_DIR, "/usr/share/fonts/opentype/urw-base35"}) {
        if (!std::filesystem::is_directory(dir)) continue;  // URW is optional (tools/dev.sh installs it)
        for (const auto& e : std::filesystem::directory_iterator(dir)) {
            const std::string ext = e.path().extension().string();
            if (ext == ".ttf" || ext == ".otf") paths.push_back(e.path().string());
        }
    }
    ASSERT_GE(paths.size(), 2u);
    double farthest = 0;
    std::string where;
    for (const std::string& path : paths) {
        const Font font = test::load_font(path);
        const double em = font.metrics().units_per_em;
        for (GlyphId g = 0; g < font.glyph_count(); ++g) {
            if (font.glyph_is_damaged(g)) continue;
            stbtt_vertex* v = nullptr;
            const int n = stbtt_GetGlyphShape(&font.stb_info(), static_cast<int>(g), &v);
            for (int i = 0; i < n; ++i) {
                // Control points as the rasterizer's box counts them (stb leaves the others unset).
                std::vector<int> coords = {v[i].x, v[i].y};
                if (v[i].type == STBTT_vcurve || v[i].type == STBTT_vcubic) coords.insert(coords.end(), {v[i].cx, v[i].cy});
                if (v[i].type == STBTT_vcubic) coords.insert(coords.end(), {v[i].cx1, v[i].cy1});
                for (int c : coords) {
                    if (std::abs(c) / em > farthest) {
                        farthest = std::abs(c) / em;
                        where = path + ", glyph " + std::to_string(g);
                    }
                }
            }
            stbtt_FreeShape(&font.stb_info(), v);
        }
    }
    std::printf("the farthest-reaching glyph of %zu faces reaches %.3f em (%s)\n", paths.size(), farthest,
                where.c_str());
    EXPECT_LT(farthest, max_glyph_reach_em / 2) << where;
}

// A glyph whose outline failed validation (here composites that contain
// themselves) is drawn empty, and the font says so once for all of them.
TEST(GlyphRasterBound, DamagedGlyphsAreDrawnEmptyWithOneWarning) {
    using test_fonts::Point;
    const std::vector<Point> square = {{100, 0}, {100, 500}, {600, 500}, {600, 0}};
    const Font font = test::load_font(
        test_fonts::tiny_truetype({test_fonts::simple_glyph({square}), test_fonts::simple_glyph({square}),
                                   test_fonts::composite_glyph({{2}}), test_fonts::composite_glyph({{3}})}),
        "self-containing.ttf");
    ASSERT_TRUE(font.glyph_is_damaged(2));
    ASSERT_TRUE(font.glyph_is_damaged(3));
    EXPECT_TRUE(raster(font, 2, 48).empty());
    EXPECT_TRUE(raster(font, 3, 48).empty());
    EXPECT_FALSE(raster(font, 1, 48).empty());
    ASSERT_EQ(font.warnings().size(), 1u);
    EXPECT_EQ(font.warnings()[0], "'self-containing.ttf': glyph 2's outline failed validation: it is drawn empty "
                                  "(the font's other damaged glyphs are skipped without another warning)");
}
