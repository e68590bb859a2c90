// The exact reference's filter choice (issue #6): each of Lucid's raster
// modes measured against its own exact counterpart (the same weights, in
// double, over exact subpixel coverage).
#include <gtest/gtest.h>

#include <numeric>

#include "reference/exact_text_reference.hpp"
#include "support/gl_fixture.hpp"
#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"

namespace lucid {
namespace {

namespace ref = lucid::reference;

TEST(ReferenceFilters, LightWeightsAreFreeTypesLightFilter) {
    std::vector<double> impulse(11, 0.0);
    impulse[5] = 1.0;
    const auto out = ref::lcd_filter_rows(impulse, 11, ref::lcd_filter_light_weights);
    const double expected[] = {0, 85 / 256.0, 86 / 256.0, 85 / 256.0, 0};
    for (int k = -2; k <= 2; ++k) EXPECT_EQ(out[static_cast<std::size_t>(5 + k)], expected[k + 2]) << k;
    EXPECT_EQ(std::accumulate(ref::lcd_filter_light_weights.begin(), ref::lcd_filter_light_weights.end(), 0.0), 1.0);
    for (const LcdFilterWeights& w : {lcd_filter_light}) {  // Lucid's own 8-bit weights agree
        for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(w[k] / 256.0, ref::lcd_filter_light_weights[k]);
    }
}

class ReferenceFilterGl : public test::GlTest {};

// Single glyphs at whole-pixel pens: no shader shift, so what is left is the
// raster and the filter, and each mode is closest to its own exact image.
TEST_F(ReferenceFilterGl, EachRasterModeIsClosestToItsOwnExactFilter) {
    auto font = report::open_corpus_font(report::corpus_fonts[0], LUCID_DEJAVU_DIR, LUCID_LIBERATION_DIR);
    ASSERT_TRUE(font) << font.error().message;
    auto gl = HeadlessSession::create();
    ASSERT_TRUE(gl) << gl.error().message;
    struct Pair {
        RasterMode mode;
        ref::ReferenceFilter filter;
    };
    const Pair pairs[] = {{RasterMode::lcd, ref::ReferenceFilter::default_weights},
                          {RasterMode::lcd_light, ref::ReferenceFilter::light},
                          {RasterMode::lcd_unfiltered, ref::ReferenceFilter::none}};
    for (const Pair& p : pairs) {
        ref::ErrorSummary own;
        std::vector<ref::ErrorSummary> others(std::size(pairs));
        for (char32_t c : std::u32string(U"oHemW")) {
            report::LineCase line;
            line.font = &*font;
            line.size_px = 16;
            line.pen_x = report::line_margin_px;
            line.text = std::u32string(1, c);
            TextStyle style;
            style.raster.mode = p.mode;
            for (std::size_t i = 0; i < std::size(pairs); ++i) {
                line.reference.filter = pairs[i].filter;
                auto m = report::measure_line(**gl, line, style);
                ASSERT_TRUE(m) << m.error().message;
                others[i].add(m->stats);
                if (pairs[i].filter == p.filter) own.add(m->stats);
            }
        }
        for (std::size_t i = 0; i < std::size(pairs); ++i) {
            if (pairs[i].filter != p.filter) {
                EXPECT_LT(own.mean(), others[i].mean()) << static_cast<int>(p.mode) << " " << i;
            }
        }
        // Raster and 8-bit error only (measured 0.3 .. 0.9 levels).
        EXPECT_LT(own.mean(), 1.5) << static_cast<int>(p.mode);
    }
}

TEST(ReferenceFilters, FilteringKeepsTheInkAndUnknownFiltersAreRejected) {
    auto font = report::open_corpus_font(report::corpus_fonts[0], LUCID_DEJAVU_DIR, LUCID_LIBERATION_DIR);
    ASSERT_TRUE(font) << font.error().message;
    ref::ReferenceTextOptions o;
    o.size_px = 15;
    o.pen_x = 3.3;
    o.baseline_y = 14;
    const auto ink = [&](ref::ReferenceFilter f) {
        o.filter = f;
        const ref::ReferenceImage img = ref::render_reference_text(font->reference(), U"Hamb", o, 50, 20);
        double sum = 0;
        for (std::size_t i = 0; i < img.rgba.size(); i += 4) sum += 3 - img.rgba[i] - img.rgba[i + 1] - img.rgba[i + 2];
        return sum;
    };
    const double none = ink(ref::ReferenceFilter::none);
    EXPECT_GT(none, 10);
    EXPECT_NEAR(ink(ref::ReferenceFilter::default_weights), none, 1e-9 * none);
    EXPECT_NEAR(ink(ref::ReferenceFilter::light), none, 1e-9 * none);
    o.filter = static_cast<ref::ReferenceFilter>(7);
    std::string error;
    const ref::ReferenceImage bad = ref::render_reference_text(font->reference(), U"Hamb", o, 50, 20, &error);
    EXPECT_EQ(bad.width, 0);
    EXPECT_NE(error.find("filter"), std::string::npos);
}

}  // namespace
}  // namespace lucid
