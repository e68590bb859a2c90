// Shaped text's pixels against the exact reference (tests/reference), the
// reference placed by HarfBuzz itself (tests/support/harfbuzz_oracle.hpp,
// independent of Lucid's layout) and Lucid drawing its own shaped layout
// through the GL path: within the accuracy corpus's bounds
// (tools/lucid_report/line_error.hpp). Arabic, Hebrew and Latin ligatures
// in Noto fonts, at four sizes and four pen fractions. The strings need no
// y offsets (the reference places glyphs on the baseline); the test checks
// that they have none.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <lucid/text/font_fallback.hpp>
#include <lucid/text/text_layout.hpp>
#include <lucid/text/utf8.hpp>

#include "support/corpus_session.hpp"
#include "support/harfbuzz_oracle.hpp"
#include "support/test_fonts.hpp"

namespace lucid {
namespace {

namespace report = lucid::report;
namespace ref = lucid::reference;

using test::noto;

struct PixelCase {
    const char* font;
    const char* text;
};
const PixelCase pixel_cases[] = {
    {"NotoSansArabic-Regular.ttf", "مرحبا بالعالم"},
    {"NotoSansArabic-Regular.ttf", "السلام عليكم"},
    {"NotoSansHebrew-Regular.ttf", "שלום עולם"},
    {"NotoSans-Regular.ttf", "office affine fluffy"},
};

// Lucid's shaped line 0 as the draw list's LineLayout: glyphs left to right,
// x from the line's left edge (the caret stops inside ligatures left out).
LineLayout visual_line(const TextLayout& layout, const Font& font) {
    const TextLine& line = layout.lines.at(0);
    LineLayout out;
    const GlyphId space = font.glyph_for(U' ');
    for (std::uint32_t i = 0; i < line.glyph_count; ++i) {
        const TextGlyph& g = layout.glyphs[line.first_glyph + i];
        if (g.advance == 0 && g.glyph == space) continue;
        out.glyphs.push_back({g.glyph, g.x - line.x});
    }
    std::sort(out.glyphs.begin(), out.glyphs.end(),
              [](const PositionedGlyph& a, const PositionedGlyph& b) { return a.x < b.x; });
    out.advance = line.width;
    out.ascent = line.ascent;
    out.descent = line.descent;
    return out;
}

class ShapingPixelsTest : public test::CorpusSessionTest {};

TEST_F(ShapingPixelsTest, ShapedLinesAreCloseToTheExactReferencePlacedByHarfBuzz) {
    double sum = 0, psnr = 0;
    int lines = 0;
    for (const PixelCase& p : pixel_cases) {
        const std::string path = noto(p.font);
        const Font& font = CorpusSessionTest::font(path).font();
        auto chain = FontFallback::create({&font});
        ASSERT_TRUE(chain);
        for (const double size : {12.0, 16.0, 20.0, 24.5}) {
            const auto placed = test::oracle(path, p.text, size);
            ASSERT_FALSE(placed.empty());
            auto layout = layout_text(*chain, p.text, size);
            ASSERT_TRUE(layout);
            ASSERT_EQ(layout->lines.size(), 1u);
            const LineLayout line = visual_line(*layout, font);
            ASSERT_EQ(line.glyphs.size(), placed.size()) << p.text;
            for (const double pen : {4.0, 4.25, 4.5, 4.77}) {
                SCOPED_TRACE(std::string(p.font) + " " + std::to_string(size) + " px, pen " + std::to_string(pen) +
                             ": " + p.text);
                report::LineCase c = line_case(path, size, pen, report::dark_on_light, decode_utf8(p.text));
                for (const test::OracleGlyph& g : placed) {
                    ASSERT_EQ(g.y, 0) << "a y offset: the reference draws on the baseline only";
                    c.placed.push_back({static_cast<int>(g.glyph), g.x});
                }
                auto prepared = report::prepare_line_reference(c);
                ASSERT_TRUE(prepared) << prepared.error().message;
                auto measured = report::measure_line(*session_, c, *prepared, TextStyle{}, &line);
                ASSERT_TRUE(measured) << measured.error().message;
                const ref::ErrorStats& s = measured->stats;
                EXPECT_LT(s.mean_abs, report::max_line_mean_error);
                sum += s.mean_abs;
                psnr += s.pixels == 0 || s.mean_abs == 0 ? 99.0 : s.psnr_db;
                ++lines;
            }
        }
    }
    std::printf("%d shaped lines: mean %.3f levels, mean PSNR %.1f dB\n", lines, sum / lines, psnr / lines);
    EXPECT_LT(sum / lines, report::max_corpus_mean_error);
    EXPECT_GT(psnr / lines, report::min_corpus_psnr_db);
}

}  // namespace
}  // namespace lucid
