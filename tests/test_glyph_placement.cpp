#include <lucid/text/glyph_placement.hpp>

#include <gtest/gtest.h>

using namespace lucid;

TEST(GlyphPlacement, PositivePenSplitsIntoPixelAndShift) {
    const GlyphPlacement p = place_glyph(10.25, -2);
    EXPECT_EQ(p.pixel_x, 8.0);
    EXPECT_EQ(p.shift, 0.25f);
}

TEST(GlyphPlacement, WholePenHasNoShift) {
    const GlyphPlacement p = place_glyph(3.0, 1);
    EXPECT_EQ(p.pixel_x, 4.0);
    EXPECT_EQ(p.shift, 0.0f);
}

TEST(GlyphPlacement, NegativePenUsesFloorNotTruncation) {
    // Truncation would give pixel 0 and shift -0.25: a shift the shader cannot do.
    const GlyphPlacement p = place_glyph(-0.25, -2);
    EXPECT_EQ(p.pixel_x, -3.0);
    EXPECT_EQ(p.shift, 0.75f);
    const GlyphPlacement q = place_glyph(-7.5, 0);
    EXPECT_EQ(q.pixel_x, -8.0);
    EXPECT_EQ(q.shift, 0.5f);
}

TEST(GlyphPlacement, FractionThatRoundsToOneMovesToTheNextPixel) {
    const GlyphPlacement tiny_negative = place_glyph(-1e-17, 0);
    EXPECT_EQ(tiny_negative.pixel_x, 0.0);
    EXPECT_EQ(tiny_negative.shift, 0.0f);
    const GlyphPlacement almost_whole = place_glyph(2.99999999999, 0);
    EXPECT_EQ(almost_whole.pixel_x, 3.0);
    EXPECT_EQ(almost_whole.shift, 0.0f);
}

TEST(GlyphPlacement, ShiftStaysBelowOneForTheLargestFloatBelowOne) {
    const GlyphPlacement p = place_glyph(5.0 + 0.99999994, 0);  // nextafter(1.f, 0) ~ 0.99999994
    EXPECT_LT(p.shift, 1.0f);
    EXPECT_GE(p.shift, 0.0f);
}

TEST(GlyphPlacement, LargeOriginsKeepTheFraction) {
    const GlyphPlacement p = place_glyph(1e9 + 0.375, 0);
    EXPECT_EQ(p.pixel_x, 1e9);
    EXPECT_EQ(p.shift, 0.375f);
}

TEST(GlyphPlacement, WithoutSubpixelPositioningTheOriginSnapsToNearest) {
    EXPECT_EQ(place_glyph(10.49, 0, false).pixel_x, 10.0);
    EXPECT_EQ(place_glyph(10.5, 0, false).pixel_x, 11.0);
    EXPECT_EQ(place_glyph(-0.6, -2, false).pixel_x, -3.0);
    EXPECT_EQ(place_glyph(10.75, 0, false).shift, 0.0f);
}
