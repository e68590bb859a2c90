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

#include "gfx/draw_list.hpp"
#include "gfx/shading_model.hpp"
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include "text/utf8.hpp"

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
    // The shader's whole glyph path: interpolation between neighbouring
    // subpixels (whose float mix may exceed 1 by an ulp), then the curve.
    const std::vector<float> shifts = {0.0f, 1e-7f, 1.0f / 3, 0.5f, 2.0f / 3, std::nextafter(1.0f, 0.0f)};
    const std::vector<float> levels = {0.0f, 1.0f / 255, 0.5f, 254.0f / 255, 1.0f};
    for (const Adjustment& a : extreme_adjustments()) {
        for (float s : shifts) {
            for (float p : levels) {
                for (float q : levels) {
                    const Vec3 shifted = shading::shifted_coverage({p, q, p}, {q, p, q}, s);
                    const Vec3 v = shading::adjust_coverage(shifted, a.value, a.curve == CoverageCurve::pow);
                    for (float x : v) ASSERT_TRUE(x >= 0.0f && x <= 1.0f) << a.value << " shift " << s << ": " << x;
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
    // Glyphs of every shape at several fractional pens, one style.
    DrawList scene(GlyphCache& cache, const Font& font, const TextStyle& style) {
        DrawList list;
        double pen = 0.7;
        for (const char* text : {"Wavy@gj", "iIl1 .,", "AVW{}%&"}) {
            auto line = layout_line(font, 13.5, decode_utf8(text));
            EXPECT_TRUE(line);
            auto ok = list.add_text(cache, font, 13.5, *line, pen, 14 + pen * 4, style);
            EXPECT_TRUE(ok) << ok.error().message;
            pen += 7.377;
        }
        return list;
    }
};

TEST_F(ExtremesCoverageGl, NoPixelLeavesTheBlendRangeOfTextAndBackgroundAtAnyExtremeAdjustment) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    const int w = 120, h = 44;
    for (const TextRender render_mode : {TextRender::subpixel, TextRender::grayscale, TextRender::single_alpha}) {
        for (const Rgba8 colour : {text_colour, translucent_text}) {
            for (const Adjustment& a : extreme_adjustments()) {
                SCOPED_TRACE(testing::Message() << "mode " << int(render_mode) << " alpha " << int(colour.a)
                                                << (a.curve == CoverageCurve::pow ? " pow " : " linear ") << a.value);
                TextStyle style;
                style.color = colour;
                style.render = render_mode;
                style.curve = a.curve;
                style.coverage_adjust = a.value;
                DrawList list = scene(cache, font, style);
                const auto gl = render(list, atlas, w, h, background);
                const std::uint8_t fg[3] = {colour.r, colour.g, colour.b}, bg[3] = {background.r, background.g, background.b};
                int outside = 0, changed = 0;
                for (std::size_t i = 0; i < gl.size(); i += 4) {
                    for (int ch = 0; ch < 3; ++ch) {
                        const int v = gl[i + ch];
                        outside += v < std::min(fg[ch], bg[ch]) || v > std::max(fg[ch], bg[ch]);
                        if (v < std::min(fg[ch], bg[ch]) || v > std::max(fg[ch], bg[ch])) if (render_mode != TextRender::single_alpha) printf("DBG ch %d v %d fg %d bg %d px %zu,%zu\n", ch, v, fg[ch], bg[ch], (i/4)%w, (i/4)/w);
                        changed += v != bg[ch];
                    }
                    outside += gl[i + 3] != 255;  // an opaque target stays opaque
                }
                EXPECT_EQ(outside, 0);
                EXPECT_GT(changed, 1000);  // the text is there
                // And the pixels are the CPU model's, within one level.
                shading::CpuFramebuffer cpu(w, h, background, BlendSpace::perceptual);
                cpu.draw(list.flattened(), atlas, list.clips());
                EXPECT_LE(test::max_channel_difference(gl, cpu.rgba()), 1);
            }
        }
    }
}

}  // namespace
}  // namespace lucid
