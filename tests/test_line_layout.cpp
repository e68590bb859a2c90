#include <lucid/text/line_layout.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_fonts.hpp"

using namespace lucid;

TEST(LineLayout, AdvancesByHmtxWithoutRounding) {
    const Font font = test::load_font(test::dejavu_sans());
    const double size = 13.7;
    auto line = layout_line(font, size, U"abc", {false});
    ASSERT_TRUE(line);
    const double s = font.scale_for_size(size);
    const int a = font.advance_units(font.glyph_for(U'a')), b = font.advance_units(font.glyph_for(U'b'));
    ASSERT_EQ(line->glyphs.size(), 3u);
    EXPECT_DOUBLE_EQ(line->glyphs[0].x, 0.0);
    EXPECT_DOUBLE_EQ(line->glyphs[1].x, a * s);
    EXPECT_DOUBLE_EQ(line->glyphs[2].x, (a + b) * s);
}

TEST(LineLayout, KerningOnAppliesThePairAdjustment) {
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId A = font.glyph_for(U'A'), V = font.glyph_for(U'V');
    const int kern = font.kerning_units(A, V);
    ASSERT_LT(kern, 0) << "DejaVu Sans kerns A-V";
    const double s = font.scale_for_size(20);
    auto on = layout_line(font, 20, U"AV", {true});
    auto off = layout_line(font, 20, U"AV", {false});
    ASSERT_TRUE(on && off);
    EXPECT_DOUBLE_EQ(off->glyphs[1].x, font.advance_units(A) * s);
    EXPECT_DOUBLE_EQ(on->glyphs[1].x, (font.advance_units(A) + kern) * s);
    EXPECT_DOUBLE_EQ(off->advance - on->advance, -kern * s);
}

TEST(LineLayout, UnkernedPairsAreUnchangedWithKerningOn) {
    const Font font = test::load_font(test::dejavu_sans());
    ASSERT_EQ(font.kerning_units(font.glyph_for(U'l'), font.glyph_for(U'l')), 0);
    auto on = layout_line(font, 16, U"ll", {true});
    auto off = layout_line(font, 16, U"ll", {false});
    EXPECT_DOUBLE_EQ(on->glyphs[1].x, off->glyphs[1].x);
}

TEST(LineLayout, MissingCharactersBecomeNotdef) {
    const Font font = test::load_font(test::dejavu_sans());
    auto line = layout_line(font, 16, U"\U0010FFFD", {});
    ASSERT_TRUE(line);
    EXPECT_EQ(line->glyphs[0].glyph, 0u);
}

TEST(LineLayout, MetricsScaleWithSize) {
    const Font font = test::load_font(test::dejavu_sans());
    auto line = layout_line(font, 32, U"", {});
    ASSERT_TRUE(line);
    EXPECT_TRUE(line->glyphs.empty());
    EXPECT_DOUBLE_EQ(line->ascent, font.metrics().ascent * 32.0 / font.metrics().units_per_em);
    EXPECT_GT(line->descent, 0);
}

TEST(LineLayout, RejectsInvalidSizes) {
    const Font font = test::load_font(test::dejavu_sans());
    for (double size : {0.0, -1.0, std::nan(""), 1e300}) {
        auto line = layout_line(font, size, U"a", {});
        ASSERT_FALSE(line);
        EXPECT_EQ(line.error().code, ErrorCode::invalid_argument);
    }
}
