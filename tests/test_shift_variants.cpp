// Cached shift variants (issue #6): which raster a pen fraction uses, where
// the glyph lands, what the cache keys on, and that the GL path draws what
// the CPU model says and gets closer to the exact reference.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/glyph_placement.hpp>
#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"

namespace lucid {
namespace {

constexpr ShiftSpacing spacings[] = {ShiftSpacing::subpixel, ShiftSpacing::pixel};

// ---- split_shift ------------------------------------------------------------

TEST(SplitShift, OneVariantLeavesTheWholeShiftToTheShader) {
    for (float s : {0.0f, 0.125f, 0.5f, 0.999f}) {
        const SplitShift split = split_shift(s, 1);
        EXPECT_EQ(split.variant, (ShiftVariant{0, 1, ShiftSpacing::subpixel}));
        EXPECT_EQ(split.remainder, s);
    }
}

TEST(SplitShift, PixelSpacingPicksFloorOfFractionTimesCount) {
    EXPECT_EQ(split_shift(0.5f, 2, ShiftSpacing::pixel).variant.index, 1);
    EXPECT_EQ(split_shift(0.5f, 2, ShiftSpacing::pixel).remainder, 0.0f);
    EXPECT_EQ(split_shift(0.25f, 4, ShiftSpacing::pixel).variant.index, 1);
    EXPECT_EQ(split_shift(0.25f, 4, ShiftSpacing::pixel).remainder, 0.0f);
    const SplitShift s = split_shift(0.7f, 4, ShiftSpacing::pixel);  // 0.7 * 4 = 2.8
    EXPECT_EQ(s.variant.index, 2);
    EXPECT_EQ(s.remainder, 0.7f - 0.5f);  // exact in float
    EXPECT_EQ(split_shift(0.999f, 3, ShiftSpacing::pixel).variant.index, 2);
}

TEST(SplitShift, SubpixelSpacingPicksByThePhaseWithinTheSubpixel) {
    // 0.5 px = 1.5 subpixels: phase 0.5, so variant 2 of 4 (offset 2/12 px) and 1/3 px left.
    const SplitShift half = split_shift(0.5f, 4);
    EXPECT_EQ(half.variant.index, 2);
    EXPECT_FLOAT_EQ(half.remainder, 1.0f / 3.0f);
    // 0.7 px = 2.1 subpixels: phase 0.1, variant 0; the shader shifts all of it.
    const SplitShift s = split_shift(0.7f, 4);
    EXPECT_EQ(s.variant.index, 0);
    EXPECT_EQ(s.remainder, 0.7f);
    EXPECT_DOUBLE_EQ(shift_variant_offset_px({1, 4, ShiftSpacing::subpixel}), 1.0 / 12.0);
    EXPECT_DOUBLE_EQ(shift_variant_offset_px({3, 4, ShiftSpacing::pixel}), 0.75);
}

TEST(SplitShift, OffsetPlusRemainderIsTheShiftForEveryCountAndSpacing) {
    for (ShiftSpacing spacing : spacings) {
        for (int n = 1; n <= max_shift_variants; ++n) {
            for (int k = 0; k < 4096; ++k) {
                const float s = static_cast<float>(k) / 4096.0f;  // exact
                const SplitShift split = split_shift(s, n, spacing);
                ASSERT_EQ(split.variant.count, n);
                ASSERT_GE(split.variant.index, 0);
                ASSERT_LT(split.variant.index, n);
                ASSERT_GE(split.remainder, 0.0f);
                ASSERT_LT(split.remainder, 1.0f);
                // Rounding the remainder to float is the only error.
                ASSERT_NEAR(shift_variant_offset_px(split.variant) + split.remainder, s, 6e-8) << n << " " << k;
                // What is left for the shader's interpolation: below 1/n of a subpixel, or of a pixel.
                const double left = spacing == ShiftSpacing::pixel ? split.remainder
                                                                   : split.remainder * 3 - std::floor(split.remainder * 3 + 1e-6);
                ASSERT_LT(left, 1.0 / n + 1e-6) << n << " " << k;
            }
        }
    }
}

TEST(SplitShift, CountsOutsideTheRangeAreClampedAndNonFiniteShiftsAreZero) {
    EXPECT_EQ(split_shift(0.9f, 0).variant.count, 1);
    EXPECT_EQ(split_shift(0.9f, 9).variant.count, max_shift_variants);
    for (float bad : {std::nanf(""), INFINITY, -INFINITY}) {
        const SplitShift s = split_shift(bad, 4);
        EXPECT_EQ(s.variant.index, 0);
        EXPECT_EQ(s.remainder, 0.0f);
    }
}

// ---- rasterize_glyph's offset ----------------------------------------------

TEST(RasterOffset, AThirdOfAPixelMovesTheCoverageByOneSubpixel) {
    const Font font = test::load_font(test::dejavu_sans());
    RasterSettings raw;
    raw.mode = RasterMode::lcd_unfiltered;
    for (char32_t c : std::u32string(U"oHgW&")) {
        const GlyphId g = font.glyph_for(c);
        auto base = rasterize_glyph(font, g, 17, raw);
        auto moved = rasterize_glyph(font, g, 17, raw, 1.0 / 3.0);
        ASSERT_TRUE(base && moved);
        ASSERT_EQ(base->height, moved->height);
        ASSERT_EQ(base->top, moved->top);
        // Subpixel column s of a bitmap sits at 3 * left + s from the origin.
        int worst = 0;
        for (int y = 0; y < base->height; ++y) {
            for (int s = 0; s < base->width * 3; ++s) {
                const int at = 3 * base->left + s + 1 - 3 * moved->left;
                const int m = at >= 0 && at < moved->width * 3 ? moved->rgb[static_cast<std::size_t>(y) * moved->width * 3 + at] : 0;
                worst = std::max(worst, std::abs(m - int{base->rgb[static_cast<std::size_t>(y) * base->width * 3 + s]}));
            }
        }
        EXPECT_LE(worst, 1) << "glyph " << static_cast<int>(c);  // stb's float rounding of the moved vertices
    }
}

TEST(RasterOffset, OffsetsOutsideAPixelAreRejected) {
    const Font font = test::load_font(test::dejavu_sans());
    for (double bad : {-0.01, 1.0, 7.0, std::nan("")}) {
        auto r = rasterize_glyph(font, font.glyph_for(U'o'), 16, {}, bad);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, ErrorCode::invalid_argument);
        EXPECT_NE(r.error().message.find("raster offset"), std::string::npos);
    }
}

// ---- the cache key ----------------------------------------------------------

TEST(ShiftVariantCache, VariantsAtOneOffsetShareAnEntryAndOthersDoNot) {
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId o = font.glyph_for(U'o');
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, {}, {1, 2, ShiftSpacing::pixel}));     // 1/2 px
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, {}, {2, 4, ShiftSpacing::pixel}));     // 1/2 px: a hit
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, {}, {1, 2, ShiftSpacing::subpixel}));  // 1/6 px
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, {}, {2, 4, ShiftSpacing::subpixel}));  // 1/6 px: a hit
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, {}, {1, 3, ShiftSpacing::pixel}));     // 1/3 px
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, {}, {0, 4, ShiftSpacing::pixel}));     // 0: the plain raster
    ASSERT_TRUE(cache.get_or_insert(font, o, 16));                                      // 0: a hit
    EXPECT_EQ(cache.stats().misses, 4u);
    EXPECT_EQ(cache.stats().hits, 3u);
}

TEST(ShiftVariantCache, VariantsThatDoNotExistAreRejected) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    for (ShiftVariant bad : {ShiftVariant{2, 2}, ShiftVariant{0, 5}, ShiftVariant{-1, 2}, ShiftVariant{0, 0},
                             ShiftVariant{0, 2, static_cast<ShiftSpacing>(9)}}) {
        auto r = cache.get_or_insert(font, font.glyph_for(U'o'), 16, {}, bad);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, ErrorCode::invalid_argument);
        EXPECT_NE(r.error().message.find("shift variant"), std::string::npos) << r.error().message;
    }
    EXPECT_EQ(cache.size(), 0u);
}

TEST(ShiftVariantStyle, CountsOutsideOneToFourAreRejected) {
    TextStyle style;
    for (int n : {0, -1, 5}) {
        style.shift_variants = n;
        auto ok = check_text_style(style);
        ASSERT_FALSE(ok);
        EXPECT_NE(ok.error().message.find("shift variants must be 1 to 4"), std::string::npos);
    }
    style.shift_variants = 4;
    style.shift_spacing = static_cast<ShiftSpacing>(3);
    EXPECT_FALSE(check_text_style(style));
    style.shift_spacing = ShiftSpacing::pixel;
    EXPECT_TRUE(check_text_style(style));
}

// ---- placement --------------------------------------------------------------

TEST(ShiftVariantPlacement, TheOutlineLandsOnThePenWithEveryVariantCount) {
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId h = font.glyph_for(U'H');
    LineLayout line;
    line.glyphs.push_back({h, 0.0});
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    for (ShiftSpacing spacing : spacings) {
        for (int n = 1; n <= max_shift_variants; ++n) {
            TextStyle style;
            style.shift_variants = n;
            style.shift_spacing = spacing;
            for (double pen : {10.0, 10.05, 10.2, 10.5, 10.61, 10.97, -0.25, -7.9, 1e6 + 0.375}) {
                DrawList list;
                ASSERT_TRUE(list.add_text(cache, font, 16, line, pen, 12, style));
                ASSERT_EQ(list.size(), 1u);
                const Instance in = list.flattened()[0];
                const GlyphPlacement whole = place_glyph(pen, 0);
                const SplitShift split = split_shift(whole.shift, n, spacing);
                auto cached = cache.get_or_insert(font, h, 16, {}, split.variant);
                ASSERT_TRUE(cached);
                // The bitmap's own box, of the variant's own raster, at the pen's whole pixel.
                EXPECT_EQ(in.x, whole.pixel_x + cached->left) << pen;
                EXPECT_EQ(in.atlas_x, cached->rect.x);
                EXPECT_EQ(in.atlas_y, cached->rect.y);
                EXPECT_EQ(in.param0, split.remainder);
                // The outline's origin: the bitmap's left edge back to the origin, then the raster's offset and the shader's shift.
                EXPECT_NEAR(in.x - cached->left + shift_variant_offset_px(split.variant) + in.param0, pen, 1e-6) << pen;
            }
        }
    }
}

// ---- the GL path ------------------------------------------------------------

class ShiftVariantGl : public test::GlTest {
protected:
    std::vector<std::uint8_t> draw(double pen, const TextStyle& style, bool against_model) {
        DrawList list;
        EXPECT_TRUE(list.add_text(cache_, font_, 15, *line_, pen, 16, style));
        auto gpu = render(list, atlas_, 180, 22, paper_);
        if (against_model) {
            shading::CpuFramebuffer cpu(180, 22, paper_, BlendSpace::perceptual);
            cpu.draw(list.flattened(), atlas_);
            EXPECT_LE(test::max_channel_difference(gpu, cpu.rgba()), 1) << pen;
        }
        return gpu;
    }
    static TextStyle variants(int n, ShiftSpacing spacing) {
        TextStyle style;
        style.color = {20, 20, 30, 255};
        style.shift_variants = n;
        style.shift_spacing = spacing;
        return style;
    }
    const Font font_ = test::load_font(test::dejavu_sans());
    Result<LineLayout> line_ = layout_line(font_, 15, U"Hamburgefonstiv 0.1");
    GlyphAtlas atlas_;
    GlyphCache cache_{atlas_};
    Rgba8 paper_{250, 250, 245, 255};
};

TEST_F(ShiftVariantGl, PixelsMatchTheShadingModelForEveryVariantCount) {
    for (ShiftSpacing spacing : spacings)
        for (int n = 1; n <= max_shift_variants; ++n)
            for (double pen : {3.0, 3.17, 3.5, 3.83}) (void)draw(pen, variants(n, spacing), true);
}

TEST_F(ShiftVariantGl, AThirdOfAPixelGridDrawsWhatTheShaderAloneDraws) {
    // The shader's shift is exact at whole subpixels, so rasters at 1/3 and
    // 2/3 px add nothing: the pixel grid of 3 variants is the plain path.
    for (double pen : {3.0, 3.2, 3.4, 3.5, 3.71, 3.9}) {
        const auto plain = draw(pen, variants(1, ShiftSpacing::subpixel), false);
        const auto thirds = draw(pen, variants(3, ShiftSpacing::pixel), false);
        EXPECT_LE(test::max_channel_difference(plain, thirds), 1) << pen;
    }
}

TEST_F(ShiftVariantGl, FourVariantsPerSubpixelAreCloserToTheExactReference) {
    auto font = report::open_corpus_font(report::corpus_fonts[0], LUCID_DEJAVU_DIR, LUCID_LIBERATION_DIR);
    ASSERT_TRUE(font) << font.error().message;
    auto gl = HeadlessSession::create();
    ASSERT_TRUE(gl) << gl.error().message;
    reference::ErrorSummary one, four;
    for (double size : {12.0, 16.0}) {
        for (double fraction : {0.1, 0.3, 0.5, 0.7, 0.9}) {
            report::LineCase c;
            c.font = &*font;
            c.size_px = size;
            c.pen_x = report::line_margin_px + fraction;
            c.text = decode_utf8("Hamburgefonstiv AVA 0.1");
            auto prepared = report::prepare_line_reference(c);
            ASSERT_TRUE(prepared) << prepared.error().message;
            auto a = report::measure_line(**gl, c, *prepared, variants(1, ShiftSpacing::subpixel));
            auto b = report::measure_line(**gl, c, *prepared, variants(4, ShiftSpacing::subpixel));
            ASSERT_TRUE(a && b);
            one.add(a->stats);
            four.add(b->stats);
        }
    }
    RecordProperty("one_raster_mean", std::to_string(one.mean()));
    RecordProperty("four_variants_mean", std::to_string(four.mean()));
    // Measured on llvmpipe: 2.19 against 1.36 levels (docs/ACCURACY.md, "Subpixel positioning").
    EXPECT_LT(four.mean(), 0.8 * one.mean()) << one.mean() << " " << four.mean();
}

}  // namespace
}  // namespace lucid
