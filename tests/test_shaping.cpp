// Shaped layout (text/shaped_layout.cpp) against HarfBuzz itself: glyph ids
// and positions of Arabic, Hebrew, Devanagari, Bengali, Thai and Latin with
// ligatures, in Debian's Noto fonts, equal what hb_shape gives for the same
// string shaped whole (the oracle opens its own HarfBuzz face from the
// file). Then what layout adds around shaping: bidi order, right-to-left
// alignment, mirrored brackets, UAX #14 wrapping, ellipsis.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <lucid/text/font_fallback.hpp>
#include <lucid/text/text_hit_test.hpp>
#include <lucid/text/text_layout.hpp>

#include "support/harfbuzz_oracle.hpp"
#include "support/test_fonts.hpp"
#include "text/line_breaks.hpp"

namespace lucid {
namespace {

using test::noto;

// The layout's glyphs of line 0 in visual order, relative to its baseline
// and its leftmost pen.
std::vector<test::OracleGlyph> visual(const TextLayout& layout, GlyphId space_glyph) {
    const TextLine& line = layout.lines.at(0);
    std::vector<TextGlyph> glyphs(layout.glyphs.begin() + line.first_glyph,
                                  layout.glyphs.begin() + line.first_glyph + line.glyph_count);
    // Text order to visual: a single-direction line is one run, reversed when right-to-left.
    if (!glyphs.empty() && (glyphs.front().level & 1)) std::reverse(glyphs.begin(), glyphs.end());
    std::vector<test::OracleGlyph> out;
    for (const TextGlyph& g : glyphs) {
        if (g.advance == 0 && g.glyph == space_glyph) continue;  // a caret stop inside a ligature, not HarfBuzz's
        out.push_back({g.glyph, g.x - line.x, g.y - line.baseline});
    }
    return out;
}

struct OracleCase {
    const char* font;
    const char* text;
};

const OracleCase oracle_corpus[] = {
    {"NotoSansArabic-Regular.ttf", "مرحبا بالعالم"},
    {"NotoSansArabic-Regular.ttf", "السلام عليكم ورحمة الله"},
    {"NotoSansArabic-Regular.ttf", "بِسْمِ ٱللَّٰهِ ٱلرَّحْمَٰنِ"},
    {"NotoSansArabic-Regular.ttf", "لا إله إلا"},
    {"NotoNaskhArabic-Regular.ttf", "كتب الطالب الدرس"},
    {"NotoSansHebrew-Regular.ttf", "שלום עולם"},
    {"NotoSansHebrew-Regular.ttf", "שָׁלוֹם עֲלֵיכֶם"},
    {"NotoSansDevanagari-Regular.ttf", "नमस्ते दुनिया"},
    {"NotoSansDevanagari-Regular.ttf", "क्षत्रिय हिन्दी श्री"},
    {"NotoSansDevanagari-Regular.ttf", "किताब पढ़ो र्क"},
    {"NotoSansBengali-Regular.ttf", "আমার সোনার বাংলা"},
    {"NotoSansBengali-Regular.ttf", "ক্ষমা বিজ্ঞান"},
    {"NotoSansThai-Regular.ttf", "สวัสดีชาวโลก"},
    {"NotoSansThai-Regular.ttf", "น้ำใจ ภาษาไทย"},
    {"NotoSans-Regular.ttf", "office affine fluffy"},
    {"NotoSans-Regular.ttf", "Ligatures: fi fl ffi ffl"},
};

TEST(Shaping, GlyphsAndPositionsEqualHarfBuzzOnTheCorpus) {
    for (const double size : {11.0, 16.0, 23.5}) {
        for (const OracleCase& c : oracle_corpus) {
            SCOPED_TRACE(std::string(c.font) + ": " + c.text);
            const Font font = test::load_font(noto(c.font));
            auto fonts = FontFallback::create({&font});
            ASSERT_TRUE(fonts);
            auto layout = layout_text(*fonts, c.text, size);
            ASSERT_TRUE(layout);
            ASSERT_EQ(layout->lines.size(), 1u);
            const auto expected = test::oracle(noto(c.font), c.text, size);
            const auto got = visual(*layout, font.glyph_for(U' '));
            ASSERT_EQ(got.size(), expected.size());
            for (std::size_t i = 0; i < got.size(); ++i) {
                EXPECT_EQ(got[i].glyph, expected[i].glyph) << "glyph " << i;
                EXPECT_NEAR(got[i].x, expected[i].x, 1e-9) << "glyph " << i;
                EXPECT_NEAR(got[i].y, expected[i].y, 1e-9) << "glyph " << i;
            }
        }
    }
}

TEST(Shaping, TheCorpusReallyShapes) {
    // Not a tautology check: each script's defining feature shows in the output.
    const Font latin = test::load_font(noto("NotoSans-Regular.ttf"));
    auto fonts = FontFallback::create({&latin});
    auto office = layout_text(*fonts, "office", 16);
    ASSERT_EQ(office->glyphs.size(), 6u) << "o, the ffi ligature and its two inner caret stops, c, e";
    EXPECT_EQ(office->glyphs[1].cluster, 1u);
    EXPECT_EQ(office->glyphs[2].cluster, 2u);
    EXPECT_EQ(office->glyphs[3].cluster, 3u);
    EXPECT_EQ(office->glyphs[2].advance, 0);
    EXPECT_NEAR(office->glyphs[2].x - office->glyphs[1].x, office->glyphs[1].advance / 3, 1e-9);
    // The caret goes between the f's, a third into the ligature.
    EXPECT_NEAR(caret_rect(*office, Caret{2}).x, office->glyphs[2].x, 1e-9);
    TextLayoutOptions simple;
    simple.shaping = Shaping::simple;
    EXPECT_EQ(layout_text(*fonts, "office", 16, simple)->glyphs.size(), 6u);

    const Font arabic = test::load_font(noto("NotoSansArabic-Regular.ttf"));
    auto arabic_fonts = FontFallback::create({&arabic});
    auto joined = layout_text(*arabic_fonts, "بب", 16);  // beh twice: initial and final forms
    ASSERT_EQ(joined->glyphs.size(), 2u);
    EXPECT_NE(joined->glyphs[0].glyph, arabic.glyph_for(U'ب'));
    EXPECT_NE(joined->glyphs[0].glyph, joined->glyphs[1].glyph);

    auto marks = layout_text(*arabic_fonts, "بِ", 16);  // kasra below beh: a y offset
    ASSERT_EQ(marks->glyphs.size(), 2u);
    EXPECT_NE(marks->glyphs[1].y, marks->lines[0].baseline);
}

TEST(Shaping, ARightToLeftParagraphAlignsRightAndReadsRightToLeft) {
    const Font font = test::load_font(noto("NotoSansHebrew-Regular.ttf"));
    auto fonts = FontFallback::create({&font});
    TextLayoutOptions o;
    o.max_width = 300;
    auto layout = layout_text(*fonts, "שלום", 20, o);
    ASSERT_TRUE(layout);
    const TextLine& line = layout->lines[0];
    EXPECT_TRUE(line.rtl);
    EXPECT_TRUE(line.bidi);
    EXPECT_NEAR(line.x + line.width, 300, 1e-9);
    ASSERT_EQ(line.glyph_count, 4u);
    for (std::size_t i = 1; i < 4; ++i) {
        EXPECT_LT(layout->glyphs[i].x, layout->glyphs[i - 1].x) << "the first letter is rightmost";
        EXPECT_EQ(layout->glyphs[i].level, 1);
    }
    o.align = TextAlign::left;
    EXPECT_EQ(layout_text(*fonts, "שלום", 20, o)->lines[0].x, 0);
}

TEST(Shaping, MixedRunsAreInVisualOrder) {
    const Font latin = test::load_font(noto("NotoSans-Regular.ttf"));  // no Arabic: DejaVu Sans has some
    const Font arabic = test::load_font(noto("NotoSansArabic-Regular.ttf"));
    auto fonts = FontFallback::create({&latin, &arabic});
    const std::string text = "Version 2.0 — مرحبا";
    auto layout = layout_text(*fonts, text, 16);
    ASSERT_TRUE(layout);
    const TextLine& line = layout->lines[0];
    EXPECT_FALSE(line.rtl);
    EXPECT_TRUE(line.bidi);
    const std::size_t arabic_start = text.find("م");
    double latin_right = 0, arabic_left = 1e9;
    std::vector<TextGlyph> arabic_glyphs;
    for (const TextGlyph& g : layout->glyphs) {
        if (g.cluster < arabic_start) {
            EXPECT_EQ(g.level, 0);
            EXPECT_EQ(g.font, 0);
            latin_right = std::max(latin_right, g.x + g.advance);
        } else {
            EXPECT_EQ(g.level, 1);
            EXPECT_EQ(g.font, 1);
            arabic_left = std::min(arabic_left, g.x);
            arabic_glyphs.push_back(g);
        }
    }
    EXPECT_NEAR(arabic_left, latin_right, 1e-9) << "the Arabic word follows the Latin text on the right";
    // The Arabic run is HarfBuzz's own shaping of the word.
    std::reverse(arabic_glyphs.begin(), arabic_glyphs.end());
    const auto expected = test::oracle(noto("NotoSansArabic-Regular.ttf"), "مرحبا", 16);
    ASSERT_EQ(arabic_glyphs.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(arabic_glyphs[i].glyph, expected[i].glyph);
        EXPECT_NEAR(arabic_glyphs[i].x - arabic_left, expected[i].x, 1e-9);
    }
}

TEST(Shaping, BracketsMirrorInRightToLeftRuns) {
    const Font font = test::load_font(noto("NotoSansHebrew-Regular.ttf"));
    auto fonts = FontFallback::create({&font});
    const std::string text = "שלום (עולם)";
    auto layout = layout_text(*fonts, text, 16);
    ASSERT_TRUE(layout);
    const std::size_t open = text.find('(');
    const auto g = std::find_if(layout->glyphs.begin(), layout->glyphs.end(),
                                [&](const TextGlyph& glyph) { return glyph.cluster == open; });
    ASSERT_NE(g, layout->glyphs.end());
    EXPECT_EQ(g->glyph, font.glyph_for(U')')) << "'(' in a right-to-left run shows as ')'";
}

TEST(Shaping, WrapsAtUax14OpportunitiesInThai) {
    const Font font = test::load_font(noto("NotoSansThai-Regular.ttf"));
    auto fonts = FontFallback::create({&font});
    const std::string text = "ภาษาไทยเป็นภาษาที่ไม่มีช่องว่างระหว่างคำ";  // no spaces: the dictionary finds words
    TextLayoutOptions o;
    o.max_width = 90;
    auto layout = layout_text(*fonts, text, 16, o);
    ASSERT_TRUE(layout);
    ASSERT_GT(layout->lines.size(), 2u);
    std::vector<std::uint32_t> breaks;
    line_break_opportunities(text, breaks);
    for (std::size_t i = 1; i < layout->lines.size(); ++i) {
        const TextLine& line = layout->lines[i];
        EXPECT_TRUE(std::find(breaks.begin(), breaks.end(), line.begin) != breaks.end()) << "line " << i;
        EXPECT_TRUE(layout->lines[i - 1].wrapped);
        EXPECT_LE(layout->lines[i - 1].width, 90.0);
        EXPECT_EQ(layout->lines[i - 1].end, line.begin);
    }
    EXPECT_EQ(layout->lines.back().end, text.size());
}

TEST(Shaping, CjkWrapsBetweenCharacters) {
    const Font font = test::load_font(test::dejavu_sans());  // no CJK glyphs: .notdef boxes, still laid out
    auto fonts = FontFallback::create({&font});
    const std::string text = "日本語のテキストを折り返す";
    TextLayoutOptions o;
    o.max_width = 40;
    auto layout = layout_text(*fonts, text, 16, o);
    ASSERT_TRUE(layout);
    EXPECT_GT(layout->lines.size(), 3u);
    for (const TextLine& line : layout->lines) EXPECT_LE(line.width, 40.0);
}

TEST(Shaping, EllipsisEndsARightToLeftLineOnItsLeft) {
    const Font font = test::load_font(noto("NotoSansArabic-Regular.ttf"));
    const Font latin = test::load_font(test::dejavu_sans());
    auto fonts = FontFallback::create({&font, &latin});
    TextLayoutOptions o;
    o.max_width = 60;
    o.max_lines = 1;
    o.ellipsis = true;
    auto layout = layout_text(*fonts, "السلام عليكم ورحمة الله وبركاته", 16, o);
    ASSERT_TRUE(layout);
    ASSERT_EQ(layout->lines.size(), 1u);
    const TextLine& line = layout->lines[0];
    EXPECT_TRUE(layout->truncated);
    EXPECT_TRUE(line.ellipsis);
    EXPECT_LE(line.width, 60.0 + 1e-9);
    const TextGlyph& ellipsis = layout->glyphs[line.first_glyph + line.glyph_count - 1];
    EXPECT_EQ(ellipsis.level, 1);
    for (std::uint32_t i = 0; i + 1 < line.glyph_count; ++i) {
        EXPECT_GT(layout->glyphs[line.first_glyph + i].x, ellipsis.x) << "the ellipsis is leftmost";
    }
}

TEST(Shaping, MeasureAndLinesAgreeWithTheLayout) {
    const Font font = test::load_font(noto("NotoSansDevanagari-Regular.ttf"));
    auto fonts = FontFallback::create({&font});
    const std::string text = "नमस्ते दुनिया क्षत्रिय हिन्दी श्री\nकिताब पढ़ो";
    TextLayoutOptions o;
    o.max_width = 80;
    auto layout = layout_text(*fonts, text, 16, o);
    auto size = measure_text(*fonts, text, 16, o);
    ASSERT_TRUE(layout && size);
    EXPECT_EQ(size->width, layout->width);
    EXPECT_EQ(size->height, layout->height);
    EXPECT_EQ(size->lines, layout->lines.size());
    std::vector<TextLine> lines;
    double line_height = 0;
    ASSERT_TRUE(layout_text_lines(lines, line_height, *fonts, text, 16, o));
    ASSERT_EQ(lines.size(), layout->lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        EXPECT_EQ(lines[i].begin, layout->lines[i].begin);
        EXPECT_EQ(lines[i].x, layout->lines[i].x);
    }
}

TEST(Shaping, InvalidUtf8InShapedTextStaysReadable) {
    const Font font = test::load_font(noto("NotoSansArabic-Regular.ttf"));
    auto fonts = FontFallback::create({&font});
    const std::string text = "مر\xFF\xC0حبا\xE2\x82";
    auto layout = layout_text(*fonts, text, 16);
    ASSERT_TRUE(layout);
    EXPECT_EQ(layout->lines.size(), 1u);
    EXPECT_EQ(layout->lines[0].end, text.size());
    EXPECT_GE(layout->glyphs.size(), 5u);
}

}  // namespace
}  // namespace lucid

namespace lucid {
namespace {

// The bidi caret rules (text_hit_test.hpp) on a real shaped layout.
TEST(Shaping, CaretsOnARightToLeftLineMoveOnScreen) {
    const Font font = test::load_font(noto("NotoSansHebrew-Regular.ttf"));
    auto fonts = FontFallback::create({&font});
    const std::string text = "שלום";  // four letters of two bytes
    auto layout = layout_text(*fonts, text, 20);
    ASSERT_TRUE(layout);
    const TextLine& line = layout->lines[0];
    // The text's start is on the right, its end on the left.
    EXPECT_NEAR(caret_rect(*layout, Caret{0}).x, line.x + line.width, 1e-9);
    EXPECT_NEAR(caret_rect(*layout, Caret{text.size()}).x, line.x, 1e-9);
    // Left arrow from the start moves one letter on, in the text.
    EXPECT_EQ(caret_visual_left(*layout, Caret{0}).index, 2u);
    EXPECT_EQ(caret_visual_right(*layout, Caret{2}).index, 0u);
    // A click right of the line is the start; left of it, the end.
    EXPECT_EQ(hit_test(*layout, line.x + line.width + 5, 5)->index, 0u);
    EXPECT_EQ(hit_test(*layout, line.x - 5, 5)->index, text.size());
}

}  // namespace
}  // namespace lucid
