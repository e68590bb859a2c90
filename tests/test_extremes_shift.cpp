// Issue #6, stability at the extremes: shift continuity. Moving text by a
// tiny amount must change its pixels by a tiny amount, on the GPU path,
// including across a whole-pixel boundary (where the shift wraps from
// almost 1 to 0 and the bitmap moves one pixel) and at negative pens.
//
// The bound, derived: the LCD filter [8 77 86 77 8]/256 makes neighbouring
// subpixels differ by at most 86/256 of full coverage (a step edge). A shift
// of d px moves every sample by 3d subpixels, so a coverage moves by at most
// 3d * 86/256 ~= 1.01 d: 0.026 of an 8-bit level for d = 1e-4 px. Blending
// is linear in coverage with |fg - bg| <= 255 levels, and the 8-bit
// roundings (llvmpipe rounds both blend sources, then the result) can turn
// that into at most one level. So: at most 1 level per 1e-4 px step, for
// every curve whose slope keeps 0.026 * slope below one level (linear
// adjustments up to +-10: slope 11, 0.29 level).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"

namespace lucid {
namespace {

constexpr Rgba8 ink{20, 20, 30, 255};
constexpr Rgba8 paper{250, 250, 245, 255};
constexpr int target_w = 72, target_h = 24;
constexpr double step_px = 1e-4;

struct Sweep {
    int worst_step = 0;   // largest change of one channel between consecutive steps
    int total_change = 0; // between the first and the last step: the sweep really moved the text
};

class ExtremesShift : public test::GlTest {
protected:
    std::vector<std::uint8_t> frame_at(double pen, const TextStyle& style) {
        DrawList list;
        auto ok = list.add_text(cache_, font_, 16, *line_, pen, 17, style);
        EXPECT_TRUE(ok) << ok.error().message;
        return render(list, atlas_, target_w, target_h, paper);
    }

    // Pens first + k * step for k in [0, steps]: k * step, not a running
    // sum, so no error accumulates over the sweep.
    Sweep sweep(double first, int steps, const TextStyle& style) {
        Sweep s;
        const auto start = frame_at(first, style);
        auto previous = start;
        for (int k = 1; k <= steps; ++k) {
            auto frame = frame_at(first + k * step_px, style);
            s.worst_step = std::max(s.worst_step, test::max_channel_difference(frame, previous));
            previous = std::move(frame);
        }
        s.total_change = test::max_channel_difference(previous, start);
        return s;
    }

    static TextStyle style_with(CoverageCurve curve, float adjust) {
        TextStyle style;
        style.color = ink;
        style.curve = curve;
        style.coverage_adjust = adjust;
        return style;
    }

    const Font font_ = test::load_font(test::dejavu_sans());
    // H first: its stem keeps the ink on the target at pens just below 0.
    Result<LineLayout> line_ = layout_line(font_, 16, U"HW@o");
    GlyphAtlas atlas_;
    GlyphCache cache_{atlas_};
};

TEST_F(ExtremesShift, StepsOfATenThousandthAcrossAWholePixelChangeNoChannelByMoreThanOneLevel) {
    // 10.99 .. 11.01: the shift runs 0.99 -> 0.9999, wraps to 0 at 11, -> 0.01.
    const Sweep s = sweep(10.99, 200, style_with(CoverageCurve::linear, 0));
    RecordProperty("worst_step", s.worst_step);
    RecordProperty("total_change", s.total_change);
    EXPECT_LE(s.worst_step, 1);
    EXPECT_GE(s.total_change, 3);  // 0.02 px does move the edges
}

TEST_F(ExtremesShift, StepsOfATenThousandthAcrossPenZeroChangeNoChannelByMoreThanOneLevel) {
    // -0.01 .. 0.01: floor (not truncation) must split negative pens, or the
    // glyph would jump a pixel at 0.
    const Sweep s = sweep(-0.01, 200, style_with(CoverageCurve::linear, 0));
    RecordProperty("worst_step", s.worst_step);
    EXPECT_LE(s.worst_step, 1);
    EXPECT_GE(s.total_change, 3);
}

TEST_F(ExtremesShift, StrongestLinearAdjustmentsKeepStepsWithinOneLevel) {
    // Slope 11 (or 11 towards 0 for -10): 0.29 level per step before rounding.
    for (float k : {-max_linear_coverage_adjust, max_linear_coverage_adjust}) {
        SCOPED_TRACE(k);
        const Sweep s = sweep(10.99, 200, style_with(CoverageCurve::linear, k));
        RecordProperty("worst_step_linear_" + std::to_string(k), s.worst_step);
        EXPECT_LE(s.worst_step, 1);
    }
}

TEST_F(ExtremesShift, PowCurvesAreHoelderContinuousInTheShift) {
    // pow(c, e) with e < 1 is infinitely steep at c = 0: a coverage moving
    // from 0 to dc becomes dc^e. With dc <= 1.01e-4 per step (see the top),
    // a step changes a channel by at most 255 * (1.01e-4)^e + 1 levels:
    // 102 for e = 0.1, 3.6 for e = 0.5, 1.0 (plus rounding) for e >= 1.
    for (float e : {min_pow_coverage_exponent, 0.5f, 1.0f, 2.0f, max_pow_coverage_exponent}) {
        SCOPED_TRACE(e);
        const Sweep s = sweep(10.99, 200, style_with(CoverageCurve::pow, e));
        const double bound = 255.0 * std::pow(1.01e-4, std::min(1.0, static_cast<double>(e))) + 1.0;
        RecordProperty("worst_step_pow_" + std::to_string(e), s.worst_step);
        EXPECT_LE(s.worst_step, std::floor(bound));
    }
}

TEST_F(ExtremesShift, PensWithinATenMillionthOfAWholePixelRenderLikeIt) {
    // 1 - 1e-7 is about the largest fraction below 1 that float keeps apart
    // from 1 (its ulp there is 6e-8): the last shift before the wrap.
    line_ = layout_line(font_, 16, U"H");  // one glyph, its origin on the pen
    ASSERT_TRUE(line_);
    const TextStyle style = style_with(CoverageCurve::linear, 0);
    const auto at_whole = frame_at(11.0, style);
    EXPECT_LE(test::max_channel_difference(frame_at(11.0 - 1e-7, style), at_whole), 1);
    EXPECT_LE(test::max_channel_difference(frame_at(11.0 + 1e-7, style), at_whole), 1);
    // Closer than float can tell from 1: the shift rounds to 1.0f, which
    // place_glyph turns into the next pixel with shift 0, the very instance
    // drawn at 11 (never a shift of 1, which would read past the bitmap).
    DrawList below, whole;
    ASSERT_TRUE(below.add_text(cache_, font_, 16, *line_, 11.0 - 1e-9, 17, style));
    ASSERT_TRUE(whole.add_text(cache_, font_, 16, *line_, 11.0, 17, style));
    ASSERT_EQ(below.size(), 1u);
    ASSERT_EQ(whole.size(), 1u);
    const Instance a = below.flattened()[0], b = whole.flattened()[0];
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.param0, 0.0f);
    EXPECT_EQ(b.param0, 0.0f);
    EXPECT_EQ(test::max_channel_difference(frame_at(11.0 - 1e-9, style), at_whole), 0);
}

}  // namespace
}  // namespace lucid
