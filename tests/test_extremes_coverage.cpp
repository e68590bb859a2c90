// Issue #6, stability at the extremes: coverage adjustment. At every
// accepted adjustment (linear slope deltas in [-10, 10], pow exponents in
// [0.1, 10]) the adjusted coverage stays in [0, 1] and is never NaN, in the
// CPU model (gfx/shading_model) and in GL's pixels, where no pixel may leave
// the range that blending the text colour over the background can produce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>

namespace lucid {
namespace {

using shading::Vec3;

struct Adjustment {
    CoverageCurve curve;
    float value;
};

// The limits, the neutral values and +-1, as the issue lists them.
std::vector<Adjustment> extreme_adjustments() {
    std::vector<Adjustment> out;
    for (float k : {0.0f, 1.0f, -1.0f, 10.0f, -10.0f}) out.push_back({CoverageCurve::linear, k});
    for (float e : {0.1f, 0.2f, 0.5f, 1.0f, 2.0f, 5.0f, 10.0f}) out.push_back({CoverageCurve::pow, e});
    return out;
}

// Every accepted adjustment, densely: 2001 slopes and 801 exponents (log-spaced).
std::vector<Adjustment> dense_adjustments() {
    std::vector<Adjustment> out;
    for (int i = -1000; i <= 1000; ++i) out.push_back({CoverageCurve::linear, static_cast<float>(i) / 100.0f});
    for (int i = 0; i <= 800; ++i) {
        const float e = std::clamp(static_cast<float>(std::pow(10.0, -1.0 + i / 400.0)), min_pow_coverage_exponent,
                                   max_pow_coverage_exponent);
        out.push_back({CoverageCurve::pow, e});
    }
    return out;
}

// Coverages in [0, 1]: the ends, the smallest floats, the 8-bit levels and
// a 1/4096 grid between them, and the floats just inside 1.
std::vector<float> dense_coverages() {
    std::vector<float> c = {0.0f, std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(), 1e-30f,
                            1e-10f, 1e-7f};
    for (int i = 0; i <= 4096; ++i) c.push_back(static_cast<float>(i) / 4096.0f);
    for (int i = 0; i <= 255; ++i) c.push_back(static_cast<float>(i) / 255.0f);
    c.push_back(std::nextafter(1.0f, 0.0f));
    c.push_back(1.0f - 1e-7f);
    std::sort(c.begin(), c.end());
    return c;
}

float adjusted(float c, const Adjustment& a) {
    return shading::adjust_coverage({c, c, c}, a.value, a.curve == CoverageCurve::pow)[0];
}

TEST(ExtremesCoverage, EveryAcceptedAdjustmentPassesTheStyleCheck) {
    TextStyle style;
    for (const Adjustment& a : dense_adjustments()) {
        style.curve = a.curve;
        style.coverage_adjust = a.value;
        EXPECT_TRUE(check_text_style(style)) << a.value;
    }
}

TEST(ExtremesCoverage, AdjustedCoverageStaysInZeroToOneWithoutNaNAndNeverDecreases) {
    const auto coverages = dense_coverages();
    for (const Adjustment& a : dense_adjustments()) {
        float previous = 0.0f;
        for (float c : coverages) {
            const float v = adjusted(c, a);
            ASSERT_FALSE(std::isnan(v)) << a.value << " at " << c;
            ASSERT_GE(v, 0.0f) << a.value << " at " << c;
            ASSERT_LE(v, 1.0f) << a.value << " at " << c;
            ASSERT_GE(v, previous) << a.value << " at " << c;  // more ink never shows less
            previous = v;
        }
    }
}

TEST(ExtremesCoverage, NoCoverageAndFullCoverageAreFixedPointsOfEveryAdjustment) {
    for (const Adjustment& a : dense_adjustments()) {
        EXPECT_EQ(adjusted(0.0f, a), 0.0f) << a.value;  // nothing stays nothing
        EXPECT_EQ(adjusted(1.0f, a), 1.0f) << a.value;  // a filled pixel stays filled
    }
}

TEST(ExtremesCoverage, NeutralAdjustmentsAreExactlyTheIdentity) {
    for (float c : dense_coverages()) {
        EXPECT_EQ(adjusted(c, {CoverageCurve::linear, 0.0f}), c);
        EXPECT_EQ(adjusted(c, {CoverageCurve::pow, 1.0f}), c);
    }
}

TEST(ExtremesCoverage, BolderAdjustmentsNeverThinAndThinnerNeverBolden) {
    // linear > 0 and pow < 1 are bolder, linear < 0 and pow > 1 thinner;
    // 1e-6 allows for float rounding in 1 - (1 - c)(1 - k).
    for (const Adjustment& a : dense_adjustments()) {
        const bool bolder = a.curve == CoverageCurve::linear ? a.value >= 0 : a.value <= 1;
        for (float c : dense_coverages()) {
            const float v = adjusted(c, a);
            if (bolder) ASSERT_GE(v, c - 1e-6f) << a.value << " at " << c;
            else ASSERT_LE(v, c + 1e-6f) << a.value << " at " << c;
        }
    }
}

TEST(ExtremesCoverage, ShiftThenAdjustStaysInZeroToOneForEveryShift) {
    // The shader's whole glyph path: resampling between neighbouring
    // subpixels (the cubic overshoots; a float mix may exceed 1 by an ulp), then the curve.
    const std::vector<float> shifts = {0.0f, 1e-7f, 1.0f / 3, 0.5f, 2.0f / 3, std::nextafter(1.0f, 0.0f)};
    const std::vector<float> levels = {0.0f, 1.0f / 255, 0.5f, 254.0f / 255, 1.0f};
    for (const Adjustment& a : extreme_adjustments()) {
        for (float s : shifts) {
            for (float p : levels) {
                for (float q : levels) {
                    for (ShiftKernel kernel : {ShiftKernel::cubic, ShiftKernel::linear}) {
                        // Alternating neighbours: where the cubic overshoots most.
                        const Vec3 shifted = shading::shifted_coverage({q, p, q}, {p, q, p}, {q, p, q}, {p, q, p}, s, kernel);
                        const Vec3 v = shading::adjust_coverage(shifted, a.value, a.curve == CoverageCurve::pow);
                        for (float x : v) ASSERT_TRUE(x >= 0.0f && x <= 1.0f) << a.value << " shift " << s << ": " << x;
                    }
                }
            }
        }
    }
}

// Channel values of text and background that keep 0 and 255 outside every
// channel's blend range: a NaN (stored as 0) or an infinity (255) shows.
constexpr Rgba8 text_colour{60, 180, 120, 255};
constexpr Rgba8 translucent_text{60, 180, 120, 140};
constexpr Rgba8 background{200, 40, 90, 255};

class ExtremesCoverageGl : public test::GlTest {
protected:
    // Glyphs of every shape at fractional pens, one style. Each glyph is
    // 4 px clear of the next, so every pixel is blended at most once: two
    // overlapping translucent glyphs would rightly go beyond one blend's range.
    DrawList scene(GlyphCache& cache, const Font& font, const TextStyle& style) {
        DrawList list;
        double row_pen = 0.7, baseline = 14;
        for (const char* text : {"Wavy@gj", "iIl1.,", "AVW{}%&"}) {
            double pen = row_pen;
            for (char32_t c : decode_utf8(text)) {
                auto line = layout_line(font, 13.5, std::u32string(1, c));
                EXPECT_TRUE(line);
                auto ok = list.add_text(cache, font, 13.5, *line, pen, baseline, style);
                EXPECT_TRUE(ok) << ok.error().message;
                pen += line->advance + 4.137;
            }
            row_pen += 3.377;
            baseline += 17.4;  // more than the ascent plus the descent
        }
        return list;
    }
};

// What blending can produce in one channel, in levels: straight colour f
// with alpha a over an opaque background b. Subpixel and grayscale text is
// f a c + b (1 - a c) for a coverage c in [0, 1]: between b and f a + b (1 - a).
// Single alpha weighs the channel's c with the pixel's mean m, which lies in
// [c / 3, (c + 2) / 3]: f a c + b (1 - a m) is linear in c for either end of m.
struct Range {
    double lo, hi;
};
Range blend_range(TextRender mode, double f, double a, double b) {
    if (mode != TextRender::single_alpha) return {std::min(b, f * a + b * (1 - a)), std::max(b, f * a + b * (1 - a))};
    const double lo = std::min(b * (1 - 2 * a / 3), f * a + b * (1 - a));
    const double hi = std::max(b, f * a + b * (1 - a / 3));
    return {lo, hi};
}

// The 8-bit roundings between the real-valued blend and a stored pixel:
// src0 (half a level), src1 (half a level of the weight, times b <= 1) and
// the result (half a level).
constexpr double rounding_slack = 1.5;

// Channels outside their blend range by more than the rounding slack, plus
// alpha values that are not 255 (an opaque target must stay opaque).
int outside_blend_range(const std::vector<std::uint8_t>& rgba, TextRender mode, Rgba8 fg) {
    const double f[3] = {double(fg.r), double(fg.g), double(fg.b)}, b[3] = {double(background.r), double(background.g),
                                                                            double(background.b)};
    int outside = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        for (int ch = 0; ch < 3; ++ch) {
            const Range r = blend_range(mode, f[ch], fg.a / 255.0, b[ch]);
            outside += rgba[i + ch] < r.lo - rounding_slack || rgba[i + ch] > r.hi + rounding_slack;
        }
        outside += rgba[i + 3] != 255;
    }
    return outside;
}

TEST(ExtremesCoverage, TheBlendRangesLeaveNoRoomForNaNOrInfinity) {
    // A NaN reaches an unorm8 target as 0 and an infinity as 255; both must
    // lie outside every range the test accepts, slack included.
    for (TextRender mode : {TextRender::subpixel, TextRender::grayscale, TextRender::single_alpha}) {
        for (Rgba8 fg : {text_colour, translucent_text}) {
            const double f[3] = {double(fg.r), double(fg.g), double(fg.b)};
            const double b[3] = {double(background.r), double(background.g), double(background.b)};
            for (int ch = 0; ch < 3; ++ch) {
                const Range r = blend_range(mode, f[ch], fg.a / 255.0, b[ch]);
                EXPECT_GT(r.lo - rounding_slack, 1.0);
                EXPECT_LT(r.hi + rounding_slack, 254.0);
            }
        }
    }
}

TEST_F(ExtremesCoverageGl, NoPixelLeavesTheBlendRangeOfTextAndBackgroundAtAnyExtremeAdjustment) {
    // Both GL and the CPU model, which rounds like llvmpipe's fixed-point
    // blender (measured at the extremes: 1 level outside the real range at
    // most, e.g. 59 where opaque text is 60).
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    const int w = 140, h = 54;
    for (const TextRender mode : {TextRender::subpixel, TextRender::grayscale, TextRender::single_alpha}) {
        for (const Rgba8 colour : {text_colour, translucent_text}) {
            for (const Adjustment& a : extreme_adjustments()) {
                SCOPED_TRACE(testing::Message() << "mode " << int(mode) << " alpha " << int(colour.a)
                                                << (a.curve == CoverageCurve::pow ? " pow " : " linear ") << a.value);
                TextStyle style;
                style.color = colour;
                style.render = mode;
                style.curve = a.curve;
                style.coverage_adjust = a.value;
                DrawList list = scene(cache, font, style);
                const auto gl = render(list, atlas, w, h, background);
                shading::CpuFramebuffer cpu(w, h, background, BlendSpace::perceptual);
                cpu.draw(list.flattened(), atlas, list.clips());
                EXPECT_EQ(outside_blend_range(gl, mode, colour), 0);
                EXPECT_EQ(outside_blend_range(cpu.rgba(), mode, colour), 0);
                EXPECT_LE(test::max_channel_difference(gl, cpu.rgba()), 1);
                int changed = 0;
                for (std::size_t i = 0; i < gl.size(); i += 4) changed += gl[i] != background.r || gl[i + 1] != background.g;
                EXPECT_GT(changed, 30);  // the text is there, even at its thinnest (linear -10: ~60 pixels)
            }
        }
    }
}

}  // namespace
}  // namespace lucid
