// Issue #18: the exact mode (TextQuality::exact) and the default's
// Catmull-Rom shift, held to the figures on a sample of the
// accuracy corpus of docs/ACCURACY.md, with the same measurement
// (tools/lucid_report/line_error): the exact mode within 0.1 level of the
// 8-bit floor; the default at or below 1.0 level and, at every size and in
// every font, closer to exact than the linear shift it replaced. Then the
// exact mode's phases at the extremes: pens near a million pixels,
// fractions that round up to the next pixel, fractional sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "support/corpus_session.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"

using namespace lucid;
using namespace lucid::report;
namespace ref = lucid::reference;

namespace {

constexpr const char* sample = "Hamburgefonstiv AVA 0.1";
constexpr double max_exact_above_floor = 0.1;  // issue #18
constexpr double max_default_mean = 1.0;       // issue #18

TextStyle exact_style() {
    TextStyle s;
    s.quality = TextQuality::exact;
    return s;
}
TextStyle linear_style() {
    TextStyle s;
    s.shift_kernel = ShiftKernel::linear;
    return s;
}

class ExactMode : public test::CorpusSessionTest {
protected:
    struct Line {
        ref::ErrorStats floor, standard, linear, exact;
    };
    // One line measured the three ways, and the 8-bit floor of its reference.
    Line measure(const std::string& font_path, double size, double pen, const ColourCase& colours) {
        const LineCase c = line_case(font_path, size, pen, colours, decode_utf8(sample));
        auto prepared = prepare_line_reference(c);
        EXPECT_TRUE(prepared) << prepared.error().message;
        if (!prepared) return {};
        Line out;
        out.floor = quantization_floor(*prepared);
        const auto run = [&](const TextStyle& style) {
            auto m = measure_line(*session_, c, *prepared, style);
            EXPECT_TRUE(m) << m.error().message;
            return m ? m->stats : ref::ErrorStats{};
        };
        out.standard = run(TextStyle{});
        out.linear = run(linear_style());
        out.exact = run(exact_style());
        return out;
    }
};

const std::string fonts[] = {test::dejavu_sans(), test::dejavu("DejaVuSerif.ttf"),
                             test::liberation("LiberationSansNarrow-Regular.ttf")};

// 144 lines: three of the corpus's five fonts, four of its eight sizes,
// three of its pens, its four colour cases.
TEST_F(ExactMode, IsWithinATenthOfALevelOfTheFloorAndTheDefaultWithinOneLevel) {
    ref::ErrorSummary floor, standard, linear, exact;
    std::map<double, ref::ErrorSummary> standard_by_size, linear_by_size;
    std::map<std::string, ref::ErrorSummary> standard_by_font, linear_by_font;
    for (const std::string& f : fonts) {
        for (double size : {7.5, 12.0, 24.5, 48.0}) {
            for (double pen : {4.0, 4.25, 4.77}) {
                for (const ColourCase& colours : colour_cases) {
                    const Line l = measure(f, size, pen, colours);
                    floor.add(l.floor);
                    standard.add(l.standard);
                    linear.add(l.linear);
                    exact.add(l.exact);
                    standard_by_size[size].add(l.standard);
                    linear_by_size[size].add(l.linear);
                    standard_by_font[f].add(l.standard);
                    linear_by_font[f].add(l.linear);
                    // No line of the exact mode is far from its own floor either.
                    EXPECT_LT(l.exact.mean_abs, l.floor.mean_abs + 4 * max_exact_above_floor) << f << " " << size << " " << pen;
                }
            }
        }
    }
    std::printf("floor %.3f, exact %.3f (+%.3f), default %.3f, linear %.3f levels over %d lines\n", floor.mean(),
                exact.mean(), exact.mean() - floor.mean(), standard.mean(), linear.mean(), floor.lines);
    EXPECT_LE(exact.mean(), floor.mean() + max_exact_above_floor);  // measured +0.08
    EXPECT_LE(standard.mean(), max_default_mean);                   // measured 0.8
    for (const auto& [size, e] : standard_by_size) EXPECT_LT(e.mean(), linear_by_size.at(size).mean()) << size << " px";
    for (const auto& [f, e] : standard_by_font) EXPECT_LT(e.mean(), linear_by_font.at(f).mean()) << f;
}

// Sizes between the 1/64 px steps close sizes share at standard quality:
// the exact mode rasterizes each at its own size (RasterSettings::exact_size).
TEST_F(ExactMode, StaysNearTheFloorAtFractionalSizes) {
    ref::ErrorSummary floor, exact;
    for (double size : {10.71, 13.37, 17.93, 31.113}) {
        for (double pen : {4.1, 4.6}) {
            const Line l = measure(fonts[0], size, pen, dark_on_light);
            floor.add(l.floor);
            exact.add(l.exact);
        }
    }
    std::printf("fractional sizes: floor %.3f, exact %.3f (+%.3f)\n", floor.mean(), exact.mean(),
                exact.mean() - floor.mean());
    EXPECT_LE(exact.mean(), floor.mean() + max_exact_above_floor);
}

// The same line at x and at a million pixels further right: the same atlas
// entries at the same phases, moved by exactly a million pixels, with no
// shift left to the shader. Different pens get different phases.
TEST(ExactPhases, AreTheSameAtAMillionPixels) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    auto line = layout_line(font, 13.37, U"Wavy AVA 0.1 fij");
    ASSERT_TRUE(line);
    for (double fraction : {0.0, 0.3, 0.999, 0.9995}) {
        SCOPED_TRACE(fraction);
        DrawList near, far;
        ASSERT_TRUE(near.add_text(cache, font, 13.37, *line, 4 + fraction, 20, exact_style()).ok());
        ASSERT_TRUE(far.add_text(cache, font, 13.37, *line, 1e6 + 4 + fraction, 20, exact_style()).ok());
        const auto a = near.flattened(), b = far.flattened();
        ASSERT_EQ(a.size(), b.size());
        ASSERT_FALSE(a.empty());
        for (std::size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(static_cast<double>(b[k].x) - a[k].x, 1e6) << k;
            EXPECT_EQ(b[k].y, a[k].y) << k;
            EXPECT_EQ(b[k].atlas_x, a[k].atlas_x) << k;
            EXPECT_EQ(b[k].atlas_y, a[k].atlas_y) << k;
            EXPECT_EQ(a[k].param0, 0.0f) << k;
            EXPECT_EQ(b[k].param0, 0.0f) << k;
        }
    }
    // A fifth of a pixel further: the first glyph's phase (its entry) changes.
    DrawList a, b;
    ASSERT_TRUE(a.add_text(cache, font, 13.37, *line, 1e6 + 4.1, 20, exact_style()).ok());
    ASSERT_TRUE(b.add_text(cache, font, 13.37, *line, 1e6 + 4.3, 20, exact_style()).ok());
    const Instance first_a = a.flattened().front(), first_b = b.flattened().front();
    EXPECT_TRUE(first_a.atlas_x != first_b.atlas_x || first_a.atlas_y != first_b.atlas_y);
}

TEST(ExactPhases, RoundToTheNearestPhaseAndCarryIntoTheNextPixel) {
    EXPECT_EQ(exact_phase(0.0f).variant.index, 0);
    EXPECT_EQ(exact_phase(0.5f).variant.index, exact_phases_per_px / 2);
    EXPECT_EQ(exact_phase(1.0f / exact_phases_per_px * 0.49f).variant.index, 0);
    EXPECT_EQ(exact_phase(1.0f / exact_phases_per_px * 0.51f).variant.index, 1);
    const ExactPhase last = exact_phase(1.0f - 0.4f / exact_phases_per_px);
    EXPECT_EQ(last.variant.index, 0);
    EXPECT_EQ(last.carry, 1);
    EXPECT_EQ(exact_phase(1.0f - 0.6f / exact_phases_per_px).variant.index, exact_phases_per_px - 1);
    EXPECT_EQ(exact_phase(1.0f - 0.6f / exact_phases_per_px).carry, 0);
    for (float bad : {std::nanf(""), INFINITY, -INFINITY}) {
        EXPECT_EQ(exact_phase(bad).variant.index, 0);
        EXPECT_EQ(exact_phase(bad).carry, 0);
    }
    EXPECT_EQ(exact_phase(0.25f).variant.count, exact_phases_per_px);
    EXPECT_EQ(exact_phase(0.25f).variant.spacing, ShiftSpacing::pixel);
}

// The cache keys exact phases and exact sizes apart from standard entries,
// and refuses phases outside the grid.
TEST(ExactPhases, HaveTheirOwnCacheEntries) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    const GlyphId a = font.glyph_for(U'a');
    RasterSettings exact_size;
    exact_size.exact_size = true;
    ASSERT_TRUE(cache.get_or_insert(font, a, 13.37).ok());
    ASSERT_TRUE(cache.get_or_insert(font, a, 13.375).ok());  // the same 1/64 px step
    EXPECT_EQ(cache.size(), 1u);
    ASSERT_TRUE(cache.get_or_insert(font, a, 13.37, exact_size).ok());
    ASSERT_TRUE(cache.get_or_insert(font, a, 13.375, exact_size).ok());
    EXPECT_EQ(cache.size(), 3u);
    const ShiftVariant phase{7, exact_phases_per_px, ShiftSpacing::pixel};
    ASSERT_TRUE(cache.get_or_insert(font, a, 13.37, exact_size, phase).ok());
    EXPECT_EQ(cache.size(), 4u);
    // Phase 144 of 576 is the quarter pixel of the 1/4 px grid: one entry.
    ASSERT_TRUE(cache.get_or_insert(font, a, 12, {}, ShiftVariant{144, exact_phases_per_px, ShiftSpacing::pixel}).ok());
    ASSERT_TRUE(cache.get_or_insert(font, a, 12, {}, ShiftVariant{1, 4, ShiftSpacing::pixel}).ok());
    EXPECT_EQ(cache.size(), 5u);
    auto outside = cache.get_or_insert(font, a, 12, {}, ShiftVariant{exact_phases_per_px, exact_phases_per_px,
                                                                     ShiftSpacing::pixel});
    ASSERT_FALSE(outside);
    EXPECT_EQ(outside.error().code, ErrorCode::invalid_argument);
    EXPECT_FALSE(cache.get_or_insert(font, a, 12, {}, ShiftVariant{0, exact_phases_per_px, ShiftSpacing::subpixel}));
}

TEST(ExactPhases, AStyleWithAnUnknownQualityOrKernelIsRefused) {
    TextStyle s;
    s.quality = static_cast<TextQuality>(7);
    EXPECT_EQ(check_text_style(s).error().code, ErrorCode::invalid_argument);
    s = TextStyle{};
    s.shift_kernel = static_cast<ShiftKernel>(9);
    EXPECT_EQ(check_text_style(s).error().code, ErrorCode::invalid_argument);
}

}  // namespace
