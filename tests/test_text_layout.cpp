#include <lucid/text/text_layout.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "support/generated_text.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>

using namespace lucid;

namespace {

// At 16 px DejaVu Sans (2048 units per em) scales by exactly 1/128, so sums
// of advances are exact in double and the expectations below are exact.
constexpr double size = 16;
constexpr double scale = 1.0 / 128;

const Font& sans() {
    static const Font font = test::load_font(test::dejavu_sans());
    return font;
}
const Font& liberation() {
    static const Font font = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    return font;
}
const Font& serif() {
    static const Font font = test::load_font(test::dejavu("DejaVuSerif.ttf"));
    return font;
}

FontFallback chain(std::vector<const Font*> fonts) { return std::move(FontFallback::create(std::move(fonts))).value(); }

int units(const Font& font, char32_t c) { return font.advance_units(font.glyph_for(c)); }
int units(char32_t c) { return units(sans(), c); }

// The advance of `s` in DejaVu Sans at 16 px, without kerning.
double width_of(std::u32string_view s) {
    int sum = 0;
    for (char32_t c : s) sum += units(c);
    return sum * scale;
}

TextLayoutOptions unkerned() {
    TextLayoutOptions o;
    o.kerning = false;
    return o;
}

TextLayoutOptions wrapped_at(double max_width) {
    TextLayoutOptions o = unkerned();
    o.max_width = max_width;
    return o;
}

TextLayout lay(std::string_view text, const TextLayoutOptions& options = unkerned()) {
    FontFallback fonts = chain({&sans()});
    auto layout = layout_text(fonts, text, size, options);
    EXPECT_TRUE(layout) << layout.error().message;
    return std::move(layout).value();
}

struct Span {
    std::size_t begin, end;
    bool operator==(const Span&) const = default;
};
std::ostream& operator<<(std::ostream& os, const Span& s) { return os << '[' << s.begin << ',' << s.end << ')'; }

std::vector<Span> line_spans(const TextLayout& layout) {
    std::vector<Span> spans;
    for (const TextLine& line : layout.lines) spans.push_back({line.begin, line.end});
    return spans;
}

std::vector<std::uint32_t> clusters(const TextLayout& layout) {
    std::vector<std::uint32_t> out;
    for (const TextGlyph& g : layout.glyphs) out.push_back(g.cluster);
    return out;
}

// Liberation Sans with its head.unitsPerEm rewritten to 1000: a real font
// whose units differ from DejaVu's 2048.
Font liberation_with_1000_units_per_em() {
    std::ifstream in(test::liberation("LiberationSans-Regular.ttf"), std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t tables = (bytes[4] << 8) | bytes[5];
    for (std::size_t i = 0; i < tables; ++i) {
        const std::size_t record = 12 + 16 * i;
        if (std::memcmp(&bytes[record], "head", 4) != 0) continue;
        const std::size_t head = (std::size_t{bytes[record + 8]} << 24) | (bytes[record + 9] << 16) |
                                 (bytes[record + 10] << 8) | bytes[record + 11];
        bytes[head + 18] = 1000 >> 8;
        bytes[head + 19] = 1000 & 0xFF;
    }
    auto font = Font::load_memory(std::move(bytes), 0, "Liberation Sans, 1000 units per em");
    if (!font) {
        ADD_FAILURE() << font.error().message;
        std::abort();
    }
    return std::move(font).value();
}

}  // namespace

// [SECTION] One line: positions, clusters, decoding

TEST(TextLayout, EmptyTextIsOneEmptyLine) {
    const TextLayout layout = lay("");
    ASSERT_EQ(layout.lines.size(), 1u);
    EXPECT_TRUE(layout.glyphs.empty());
    EXPECT_EQ(layout.lines[0].begin, 0u);
    EXPECT_EQ(layout.lines[0].end, 0u);
    EXPECT_EQ(layout.lines[0].width, 0.0);
    EXPECT_EQ(layout.width, 0.0);
    EXPECT_EQ(layout.height, layout.line_height);
    EXPECT_FALSE(layout.truncated);
}

TEST(TextLayout, PositionsAreExactSumsOfAdvances) {
    const TextLayout layout = lay("hello");
    ASSERT_EQ(layout.glyphs.size(), 5u);
    double x = 0;
    for (std::size_t i = 0; i < 5; ++i) {
        const TextGlyph& g = layout.glyphs[i];
        EXPECT_EQ(g.x, x);
        EXPECT_EQ(g.glyph, sans().glyph_for(U"hello"[i]));
        EXPECT_EQ(g.font, 0);
        EXPECT_EQ(g.cluster, i);
        EXPECT_EQ(g.advance, units(U"hello"[i]) * scale);
        EXPECT_EQ(g.y, layout.lines[0].baseline);
        x += g.advance;
    }
    EXPECT_EQ(layout.lines[0].width, width_of(U"hello"));
    EXPECT_EQ(layout.width, width_of(U"hello"));
}

TEST(TextLayout, DefaultLineHeightIsAscentPlusDescentPlusLineGap) {
    // DejaVu Sans: ascent 1901, descent -483, line gap 0.
    const TextLayout layout = lay("a\nb");
    EXPECT_EQ(layout.line_height, (1901 + 483) * scale);
    EXPECT_EQ(layout.lines[0].top, 0.0);
    EXPECT_EQ(layout.lines[0].baseline, 1901 * scale);
    EXPECT_EQ(layout.lines[1].top, layout.line_height);
    EXPECT_EQ(layout.lines[1].baseline, layout.line_height + 1901 * scale);
    EXPECT_EQ(layout.lines[1].ascent, 1901 * scale);
    EXPECT_EQ(layout.lines[1].descent, 483 * scale);
    EXPECT_EQ(layout.height, 2 * layout.line_height);
}

// Found by fuzz_font: a font whose hhea line gap is -32768 units (with
// ascent 800 and descent -200 at 1000 units per em) had a negative line
// height, so its lines went up. Negative parts now count as 0.
TEST(TextLayout, AHostileLineGapNeverMakesTheLineHeightNegative) {
    std::ifstream in(std::string(LUCID_TEST_DATA_DIR) + "/../fuzz/regressions/fuzz_font/hhea-line-gap-negative.ttf",
                     std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(bytes.empty());
    const Font font = test::load_font(std::move(bytes), "line gap -32768");
    auto chain = FontFallback::create({&font});
    ASSERT_TRUE(chain);
    auto layout = layout_text(*chain, "A\nA", 10);
    ASSERT_TRUE(layout);
    EXPECT_DOUBLE_EQ(layout->line_height, (800 + 200) * 10 / 1000.0);
    EXPECT_DOUBLE_EQ(layout->lines[1].top, layout->line_height);
    EXPECT_GT(layout->height, 0);
}

TEST(TextLayout, TheLineGapIsSplitAboveAndBelowTheLine) {
    // Liberation Sans: ascent 1854, descent -434, line gap 67.
    FontFallback fonts = chain({&liberation()});
    auto layout = layout_text(fonts, "a", size, {});
    ASSERT_TRUE(layout);
    EXPECT_EQ(layout->line_height, (1854 + 434 + 67) * scale);
    EXPECT_EQ(layout->lines[0].baseline, 33.5 * scale + 1854 * scale);
}

TEST(TextLayout, AnExplicitLineHeightCentresTheLeading) {
    TextLayoutOptions o = unkerned();
    o.line_height = 30;
    const TextLayout layout = lay("a\nb", o);
    EXPECT_EQ(layout.line_height, 30.0);
    EXPECT_EQ(layout.lines[1].top, 30.0);
    EXPECT_EQ(layout.lines[1].baseline, 30 + (30 - 2384 * scale) / 2 + 1901 * scale);
}

TEST(TextLayout, MultiByteCharactersKeepTheirByteOffsets) {
    const TextLayout layout = lay("a\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80z");  // a é € 😀 z
    EXPECT_EQ(clusters(layout), (std::vector<std::uint32_t>{0, 1, 3, 6, 10}));
    EXPECT_EQ(layout.lines[0].end, 11u);
}

TEST(TextLayout, InvalidBytesBecomeReplacementCharacters) {
    const TextLayout layout = lay("a\xFF\xC3z");  // a stray byte, then a lead byte cut short
    ASSERT_EQ(layout.glyphs.size(), 4u);
    EXPECT_EQ(clusters(layout), (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(layout.glyphs[1].glyph, sans().glyph_for(replacement_character));
    EXPECT_EQ(layout.glyphs[2].glyph, sans().glyph_for(replacement_character));
    EXPECT_EQ(layout.glyphs[3].glyph, sans().glyph_for(U'z'));
}

TEST(TextLayout, CombiningMarksBelongToTheirBaseCluster) {
    // e + U+0301 + U+0327, then x; U+20D7 and U+FE20 ranges too.
    const std::string_view text = "e\xCC\x81\xCC\xA7x\xE2\x83\x97y\xEF\xB8\xA0";
    TextLayoutOptions simple;
    simple.shaping = Shaping::simple;
    EXPECT_EQ(clusters(lay(text, simple)), (std::vector<std::uint32_t>{0, 0, 0, 5, 5, 9, 9}));
    // Shaped, HarfBuzz composes e + U+0327 into U+0229; the clusters stay.
    std::vector<std::uint32_t> shaped = clusters(lay(text));
    shaped.erase(std::unique(shaped.begin(), shaped.end()), shaped.end());
    EXPECT_EQ(shaped, (std::vector<std::uint32_t>{0, 5, 9}));
}

TEST(TextLayout, ZwjJoinsTheNextCharacterAndUncoveredJoinersDrawNothing) {
    FontFallback with_joiner = chain({&sans()});      // has U+200D (zero width)
    FontFallback without_joiner = chain({&liberation()});
    ASSERT_NE(sans().glyph_for(0x200D), 0u);
    ASSERT_EQ(liberation().glyph_for(0x200D), 0u);
    ASSERT_EQ(liberation().glyph_for(0xFE0F), 0u);
    const std::string_view text = "a\xE2\x80\x8D" "b\xEF\xB8\x8F" "c";  // a ZWJ b VS16 c
    TextLayoutOptions simple;
    simple.shaping = Shaping::simple;
    auto shown = layout_text(with_joiner, text, size, simple);
    auto hidden = layout_text(without_joiner, text, size, simple);
    ASSERT_TRUE(shown && hidden);
    EXPECT_EQ(clusters(*shown), (std::vector<std::uint32_t>{0, 0, 0, 0, 8}));
    EXPECT_EQ(clusters(*hidden), (std::vector<std::uint32_t>{0, 0, 8}));
    // Shaped, HarfBuzz hides default ignorables whatever the font has.
    for (FontFallback* fonts : {&with_joiner, &without_joiner}) {
        auto shaped = layout_text(*fonts, text, size, {});
        ASSERT_TRUE(shaped);
        EXPECT_EQ(clusters(*shaped), (std::vector<std::uint32_t>{0, 0, 8}));
    }
}

// [SECTION] Kerning and fallback

TEST(TextLayout, KerningMovesTheNextGlyphAndIsPartOfTheAdvance) {
    const GlyphId A = sans().glyph_for(U'A'), V = sans().glyph_for(U'V');
    const int kern = sans().kerning_units(A, V);
    ASSERT_LT(kern, 0);
    TextLayoutOptions on;
    const TextLayout kerned = lay("AV", on);
    EXPECT_EQ(kerned.glyphs[1].x, (units(U'A') + kern) * scale);
    EXPECT_EQ(kerned.glyphs[0].advance, (units(U'A') + kern) * scale);
    EXPECT_EQ(kerned.glyphs[1].advance, units(U'V') * scale);
    EXPECT_EQ(kerned.width, (units(U'A') + kern + units(U'V')) * scale);
    const TextLayout plain = lay("AV", unkerned());
    EXPECT_EQ(plain.glyphs[1].x, units(U'A') * scale);
}

TEST(TextLayout, KerningIsDroppedAtAWrap) {
    TextLayoutOptions o;
    o.max_width = width_of(U"A") + 1;  // "AV" cannot fit: a break between characters
    const TextLayout layout = lay("AV", o);
    ASSERT_EQ(layout.lines.size(), 2u);
    EXPECT_EQ(layout.glyphs[0].advance, units(U'A') * scale);
    EXPECT_EQ(layout.lines[0].width, units(U'A') * scale);
    EXPECT_EQ(layout.glyphs[1].x, 0.0);
}

TEST(TextLayout, KerningNeverPairsGlyphsOfDifferentFonts) {
    // DejaVu Serif kerns F + U+01E3; Liberation Sans has F but not U+01E3.
    ASSERT_NE(serif().kerning_units(serif().glyph_for(U'F'), serif().glyph_for(0x01E3)), 0);
    ASSERT_EQ(liberation().glyph_for(0x01E3), 0u);
    FontFallback mixed = chain({&liberation(), &serif()});
    auto layout = layout_text(mixed, "F\xC7\xA3", size, {});
    ASSERT_TRUE(layout);
    ASSERT_EQ(layout->glyphs[1].font, 1);
    EXPECT_EQ(layout->glyphs[1].x, units(liberation(), U'F') * scale);
    EXPECT_EQ(layout->glyphs[0].advance, units(liberation(), U'F') * scale);
}

TEST(TextLayout, FallbackGlyphsComeFromTheFirstFontThatHasThem) {
    FontFallback fonts = chain({&liberation(), &sans()});
    TextLayoutOptions simple = unkerned();
    simple.shaping = Shaping::simple;  // shaped, Liberation composes á itself (below)
    auto layout = layout_text(fonts, "a\xCC\x81z\nz", size, simple);  // a + U+0301 (not in Liberation), z
    ASSERT_TRUE(layout);
    ASSERT_EQ(layout->glyphs.size(), 4u);
    EXPECT_EQ(layout->glyphs[0].font, 0);
    EXPECT_EQ(layout->glyphs[1].font, 1);
    EXPECT_EQ(layout->glyphs[1].glyph, sans().glyph_for(0x0301));
    EXPECT_EQ(layout->glyphs[1].x, units(liberation(), U'a') * scale);
    EXPECT_EQ(layout->glyphs[2].x, (units(liberation(), U'a') + units(0x0301)) * scale);
    // Line 0 uses DejaVu (taller), line 1 only Liberation; spacing stays Liberation's.
    EXPECT_EQ(layout->lines[0].ascent, 1901 * scale);
    EXPECT_EQ(layout->lines[0].descent, 483 * scale);
    EXPECT_EQ(layout->lines[1].ascent, 1854 * scale);
    EXPECT_EQ(layout->lines[1].descent, 434 * scale);
    auto shaped = layout_text(fonts, "a\xCC\x81z", size, unkerned());
    ASSERT_TRUE(shaped);
    ASSERT_EQ(shaped->glyphs.size(), 2u);
    EXPECT_EQ(shaped->glyphs[0].glyph, liberation().glyph_for(0xE1)) << "á, composed in the base's font";
    EXPECT_EQ(shaped->glyphs[0].font, 0);
    EXPECT_EQ(layout->lines[1].top, (1854 + 434 + 67) * scale);
}

TEST(TextLayout, FontsOfAnotherUnitsPerEmKeepExactPositions) {
    const Font other = liberation_with_1000_units_per_em();
    ASSERT_EQ(sans().glyph_for(0xF005), 0u);
    ASSERT_NE(other.glyph_for(0xF005), 0u);
    FontFallback fonts = chain({&sans(), &other});
    auto layout = layout_text(fonts, "a\xEF\x80\x85" "bc", size, unkerned());  // a U+F005 b c
    ASSERT_TRUE(layout);
    ASSERT_EQ(layout->glyphs[1].font, 1);
    const double pua = units(other, 0xF005) * (size / 1000);
    EXPECT_EQ(layout->glyphs[1].advance, pua);
    EXPECT_EQ(layout->glyphs[2].x, 1255 * scale + pua);
    EXPECT_EQ(layout->glyphs[3].x, (1255 + 1300) * scale + pua);
}

// [SECTION] Line breaks and wrapping

TEST(TextLayout, EveryKindOfNewlineEndsALine) {
    const TextLayout layout = lay("a\nb\r\nc\rd\xE2\x80\xA8" "e\xE2\x80\xA9" "f");
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 1}, {2, 3}, {5, 6}, {7, 8}, {11, 12}, {15, 16}}));
    for (const TextLine& line : layout.lines) {
        EXPECT_EQ(line.glyph_count, 1u);
        EXPECT_FALSE(line.wrapped);
    }
    EXPECT_EQ(layout.glyphs[1].x, 0.0);
}

TEST(TextLayout, TextEndingWithANewlineHasAnEmptyLastLine) {
    const TextLayout layout = lay("ab\n");
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 2}, {3, 3}}));
    EXPECT_EQ(layout.lines[1].glyph_count, 0u);
    EXPECT_EQ(layout.lines[1].first_glyph, 2u);
}

TEST(TextLayout, WrapsAtTheLastSpaceThatFits) {
    // "aaa bbb" is 8316 units, "aaa bbb ccc" 12345.
    const TextLayout layout = lay("aaa bbb ccc", wrapped_at(9000 * scale));
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 8}, {8, 11}}));
    const TextLine& first = layout.lines[0];
    EXPECT_TRUE(first.wrapped);
    EXPECT_EQ(first.width, 8316 * scale);
    EXPECT_EQ(first.hang, 651 * scale);
    EXPECT_EQ(first.glyph_count, 8u);
    EXPECT_FALSE(layout.lines[1].wrapped);
    EXPECT_EQ(layout.lines[1].width, 3 * 1126 * scale);
    EXPECT_EQ(layout.glyphs[8].x, 0.0);
    EXPECT_EQ(layout.glyphs[8].y, layout.lines[1].baseline);
    EXPECT_EQ(layout.width, 8316 * scale);
}

TEST(TextLayout, AWidthExactlyFittingTheTextDoesNotWrap) {
    const TextLayout layout = lay("aaa bbb", wrapped_at(8316 * scale));
    EXPECT_EQ(layout.lines.size(), 1u);
}

TEST(TextLayout, AllSpacesAtAWrapHang) {
    // Six spaces after "aaa": all stay on line 0, beyond the width if need be.
    const TextLayout layout = lay("aaa      bbb", wrapped_at(5000 * scale));
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 9}, {9, 12}}));
    EXPECT_EQ(layout.lines[0].width, 3765 * scale);
    EXPECT_EQ(layout.lines[0].hang, 6 * 651 * scale);
}

TEST(TextLayout, SpacesBeforeAHardBreakCountInTheWidth) {
    const TextLayout layout = lay("aaa  \nb", wrapped_at(9000 * scale));
    EXPECT_EQ(layout.lines[0].width, (3765 + 2 * 651) * scale);
    EXPECT_EQ(layout.lines[0].hang, 0.0);
    EXPECT_FALSE(layout.lines[0].wrapped);
}

TEST(TextLayout, SpacesBeforeAHardBreakHangPastTheBox) {
    // "aaa" + 3 spaces is 5718 units; the box is 4500: 1 space fits, 2 hang.
    TextLayoutOptions o = wrapped_at(4500 * scale);
    o.align = TextAlign::right;
    const TextLayout layout = lay("aaa   \nb", o);
    EXPECT_EQ(layout.lines[0].width, 4500 * scale);
    EXPECT_EQ(layout.lines[0].hang, (5718 - 4500) * scale);
    EXPECT_EQ(layout.lines[0].x, 0.0);
    const TextLayout no_box = lay("aaa   \nb");
    EXPECT_EQ(no_box.lines[0].width, 5718 * scale);
    EXPECT_EQ(no_box.lines[0].hang, 0.0);
}

TEST(TextLayout, WrapsAfterAHyphen) {
    const TextLayout layout = lay("aaa-bbb", wrapped_at((3765 + 739 + 100) * scale));
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 4}, {4, 7}}));
    EXPECT_EQ(layout.lines[0].width, (3765 + 739) * scale);
    EXPECT_EQ(layout.lines[0].hang, 0.0);
}

TEST(TextLayout, AHyphenAfterASpaceIsNoBreakOpportunity) {
    // "aa -b" needs 5200 units; the break goes after the space, not the hyphen.
    const TextLayout layout = lay("aa -bbb", wrapped_at(5000 * scale));
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 3}, {3, 7}}));
}

TEST(TextLayout, AWordLongerThanTheLineBreaksBetweenCharacters) {
    const TextLayout layout = lay("aaaaaaaaaa", wrapped_at(3.5 * 1255 * scale));
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 3}, {3, 6}, {6, 9}, {9, 10}}));
    EXPECT_TRUE(layout.lines[0].wrapped);
    EXPECT_EQ(layout.lines[0].width, 3 * 1255 * scale);
    EXPECT_EQ(layout.lines[0].hang, 0.0);
}

TEST(TextLayout, ALongWordNeverBreaksInsideACluster) {
    // e + U+0301 four times: one cluster per line at 1.5 e.
    const TextLayout marks = lay("e\xCC\x81" "e\xCC\x81" "e\xCC\x81" "e\xCC\x81", wrapped_at(1.5 * 1260 * scale));
    EXPECT_EQ(line_spans(marks), (std::vector<Span>{{0, 3}, {3, 6}, {6, 9}, {9, 12}}));
    EXPECT_EQ(marks.lines[1].glyph_count, 1u) << "shaped: e + U+0301 composes into é";
    // é (2 bytes) three times.
    const TextLayout bytes = lay("\xC3\xA9\xC3\xA9\xC3\xA9", wrapped_at(1.5 * 1260 * scale));
    EXPECT_EQ(line_spans(bytes), (std::vector<Span>{{0, 2}, {2, 4}, {4, 6}}));
}

TEST(TextLayout, AClusterWiderThanTheLineStaysAloneAndOverflows) {
    const TextLayout narrow = lay("ab", wrapped_at(1));
    EXPECT_EQ(line_spans(narrow), (std::vector<Span>{{0, 1}, {1, 2}}));
    EXPECT_EQ(narrow.lines[0].width, 1255 * scale);
    const TextLayout zero = lay("ab c", wrapped_at(0));
    EXPECT_EQ(line_spans(zero), (std::vector<Span>{{0, 1}, {1, 3}, {3, 4}}));
    EXPECT_EQ(zero.lines[1].hang, 651 * scale);
}

TEST(TextLayout, WithoutWrappingOnlyNewlinesBreak) {
    TextLayoutOptions o = wrapped_at(10);
    o.wrap = false;
    const TextLayout layout = lay("aaa bbb\nccc", o);
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 7}, {8, 11}}));
    EXPECT_FALSE(layout.truncated);
}

// [SECTION] Tabs

TEST(TextLayout, ATabMovesToTheNextStopInSpaces) {
    const TextLayout layout = lay("a\tb");  // default: 4 spaces
    const double stop = 4 * 651 * scale;
    EXPECT_EQ(layout.glyphs[1].glyph, sans().glyph_for(U' '));
    EXPECT_EQ(layout.glyphs[1].x, 1255 * scale);
    EXPECT_EQ(layout.glyphs[1].advance, stop - 1255 * scale);
    EXPECT_EQ(layout.glyphs[2].x, stop);
    const TextLayout past = lay("aaa\tb");  // 3765 units is past the first stop (2604)
    EXPECT_EQ(past.glyphs[4].x, 2 * stop);
}

TEST(TextLayout, ATabInPixelsMovesStrictlyRight) {
    TextLayoutOptions o = unkerned();
    o.tab = {50, TabUnit::px};
    const TextLayout layout = lay("\t\ta\tb", o);
    EXPECT_EQ(layout.glyphs[1].x, 50.0);
    EXPECT_EQ(layout.glyphs[2].x, 100.0);
    EXPECT_EQ(layout.glyphs[3].x, 100 + 1255 * scale);
    EXPECT_EQ(layout.glyphs[4].x, 150.0);
}

TEST(TextLayout, TabsHangAndBreakLikeSpaces) {
    TextLayoutOptions o = wrapped_at(60);
    o.tab = {50, TabUnit::px};
    const TextLayout layout = lay("aaa\tbbb", o);
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 4}, {4, 7}}));
    EXPECT_EQ(layout.lines[0].width, 3765 * scale);
    EXPECT_EQ(layout.lines[0].hang, 50 - 3765 * scale);
}

// [SECTION] Alignment

TEST(TextLayout, AlignmentIgnoresHangingSpaces) {
    const double box = 9000 * scale;
    for (const auto& [align, share] : {std::pair{TextAlign::center, 0.5}, std::pair{TextAlign::right, 1.0}}) {
        TextLayoutOptions o = wrapped_at(box);
        o.align = align;
        const TextLayout layout = lay("aaa bbb ccc", o);
        const double offset = (box - 8316 * scale) * share;
        EXPECT_EQ(layout.lines[0].x, offset);
        EXPECT_EQ(layout.glyphs[0].x, offset);
        EXPECT_EQ(layout.glyphs[7].x, offset + 8316 * scale);  // the hanging space
        EXPECT_EQ(layout.lines[1].x, (box - 3378 * scale) * share);
    }
}

TEST(TextLayout, WithoutAWidthAlignmentUsesTheWidestLine) {
    TextLayoutOptions o = unkerned();
    o.align = TextAlign::right;
    const TextLayout right = lay("aa\naaaa", o);
    EXPECT_EQ(right.lines[0].x, 2 * 1255 * scale);
    EXPECT_EQ(right.lines[1].x, 0.0);
    o.align = TextAlign::center;
    const TextLayout centre = lay("aa\naaaa", o);
    EXPECT_EQ(centre.lines[0].x, 1255 * scale);
    EXPECT_EQ(centre.glyphs[1].x, 2 * 1255 * scale);
}

TEST(TextLayout, ALineWiderThanTheBoxStartsAtZero) {
    TextLayoutOptions o = wrapped_at(1);
    o.align = TextAlign::right;
    const TextLayout layout = lay("a", o);
    EXPECT_EQ(layout.lines[0].x, 0.0);
}

// [SECTION] Truncation

TEST(TextLayout, MaxLinesDropsTheRest) {
    TextLayoutOptions o = unkerned();
    o.max_lines = 2;
    const TextLayout layout = lay("a\nb\nc", o);
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 1}, {2, 3}}));
    EXPECT_TRUE(layout.truncated);
    EXPECT_FALSE(layout.lines[1].ellipsis);
    const TextLayout fits = lay("a\nb", o);
    EXPECT_FALSE(fits.truncated);
}

TEST(TextLayout, TheLastVisibleLineEndsInAnEllipsisThatFits) {
    // Line 0 would be "aaa bbb " (8316 + hang); with "…" (2048) only
    // "aaa b" (5716) fits in 9000.
    TextLayoutOptions o = wrapped_at(9000 * scale);
    o.max_lines = 1;
    o.ellipsis = true;
    const TextLayout layout = lay("aaa bbb ccc", o);
    ASSERT_EQ(layout.lines.size(), 1u);
    const TextLine& line = layout.lines[0];
    EXPECT_TRUE(line.ellipsis);
    EXPECT_TRUE(layout.truncated);
    EXPECT_EQ(line.end, 5u);
    EXPECT_EQ(line.glyph_count, 6u);
    const TextGlyph& dots = layout.glyphs.back();
    EXPECT_EQ(dots.glyph, sans().glyph_for(0x2026));
    EXPECT_EQ(dots.x, 5716 * scale);
    EXPECT_EQ(dots.cluster, 5u);
    EXPECT_EQ(line.width, (5716 + 2048) * scale);
    EXPECT_LE(line.width, 9000 * scale);
}

TEST(TextLayout, SpacesBeforeTheEllipsisAreDropped) {
    TextLayoutOptions o = wrapped_at((3765 + 2048 + 100) * scale);
    o.max_lines = 1;
    o.ellipsis = true;
    const TextLayout layout = lay("aaa bbb", o);
    EXPECT_EQ(layout.lines[0].end, 3u);
    EXPECT_EQ(layout.lines[0].glyph_count, 4u);
    EXPECT_EQ(layout.glyphs.back().x, 3765 * scale);
}

TEST(TextLayout, WithoutWrappingEveryWideLineGetsAnEllipsis) {
    TextLayoutOptions o = wrapped_at(5000 * scale);  // room for 2 a and the ellipsis
    o.wrap = false;
    o.ellipsis = true;
    const TextLayout layout = lay("aaaaaaa\nbb\naaaaaaa", o);
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 2}, {8, 10}, {11, 13}}));
    EXPECT_TRUE(layout.lines[0].ellipsis);
    EXPECT_FALSE(layout.lines[1].ellipsis);
    EXPECT_TRUE(layout.lines[2].ellipsis);
    EXPECT_EQ(layout.lines[0].width, (2 * 1255 + 2048) * scale);
    EXPECT_TRUE(layout.truncated);
}

TEST(TextLayout, WhenNothingFitsOnlyTheEllipsisShows) {
    TextLayoutOptions o = wrapped_at(10);  // less than the ellipsis (16 px)
    o.wrap = false;
    o.ellipsis = true;
    const TextLayout layout = lay("aaa", o);
    ASSERT_EQ(layout.glyphs.size(), 1u);
    EXPECT_EQ(layout.lines[0].end, 0u);
    EXPECT_EQ(layout.glyphs[0].x, 0.0);
    EXPECT_EQ(layout.lines[0].width, 16.0);
}

TEST(TextLayout, MaxLinesWithoutAWidthAppendsTheEllipsis) {
    TextLayoutOptions o = unkerned();
    o.max_lines = 1;
    o.ellipsis = true;
    const TextLayout layout = lay("ab\ncd", o);
    EXPECT_EQ(line_spans(layout), (std::vector<Span>{{0, 2}}));
    EXPECT_EQ(layout.glyphs.back().x, (1255 + 1300) * scale);
}

// [SECTION] Bad input, measuring, reuse

TEST(TextLayout, RejectsBadNumbersWithASentence) {
    FontFallback fonts = chain({&sans()});
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    struct Case {
        double size;
        TextLayoutOptions options;
        const char* says;
    };
    std::vector<Case> cases;
    for (double bad : {nan, inf, -1.0, 0.0}) cases.push_back({bad, {}, "font size"});
    for (double bad : {nan, inf, -inf, -0.5}) {
        TextLayoutOptions o;
        o.max_width = bad;
        cases.push_back({size, o, "max width"});
    }
    for (double bad : {nan, inf, -1.0}) {
        TextLayoutOptions o;
        o.line_height = bad;
        cases.push_back({size, o, "line height"});
    }
    for (double bad : {nan, inf, 0.0, -4.0}) {
        TextLayoutOptions o;
        o.tab.value = bad;
        cases.push_back({size, o, "tab width"});
    }
    TextLayout reused = lay("left over");
    for (const Case& c : cases) {
        const Status status = layout_text(reused, fonts, "text", c.size, c.options);
        ASSERT_FALSE(status) << c.says;
        EXPECT_EQ(status.error().code, ErrorCode::invalid_argument);
        EXPECT_NE(status.error().message.find(c.says), std::string::npos) << status.error().message;
        EXPECT_TRUE(reused.lines.empty() && reused.glyphs.empty());
        auto measured = measure_text(fonts, "text", c.size, c.options);
        ASSERT_FALSE(measured);
        EXPECT_EQ(measured.error().code, ErrorCode::invalid_argument);
    }
}

TEST(TextLayout, MeasureAgreesWithLayout) {
    FontFallback fonts = chain({&sans(), &liberation()});
    std::vector<TextLayoutOptions> variants(6);
    variants[1].max_width = 100;
    variants[2].max_width = 100;
    variants[2].max_lines = 2;
    variants[2].ellipsis = true;
    variants[3].max_width = 50;
    variants[3].wrap = false;
    variants[3].ellipsis = true;
    variants[4].line_height = 21.5;
    variants[4].tab = {30, TabUnit::px};
    variants[5].max_width = 0;
    const std::string_view text = "The quick\tbrown fox\njumps over the lazy dog,\r\nsaid a-very-long-hyphenated "
                                  "word. e\xCC\x81\xF0\x9F\x98\x80\n";
    for (const TextLayoutOptions& o : variants) {
        auto layout = layout_text(fonts, text, size, o);
        auto measured = measure_text(fonts, text, size, o);
        ASSERT_TRUE(layout && measured);
        EXPECT_EQ(measured->width, layout->width);
        EXPECT_EQ(measured->height, layout->height);
        EXPECT_EQ(measured->lines, layout->lines.size());
    }
    auto single = measure_text(fonts, "hello", size, unkerned());
    ASSERT_TRUE(single);
    EXPECT_EQ(single->width, width_of(U"hello"));
    EXPECT_EQ(single->lines, 1u);
}

TEST(TextLayout, AReusedLayoutHoldsOnlyTheNewText) {
    FontFallback fonts = chain({&sans()});
    TextLayout layout;
    TextLayoutOptions o = wrapped_at(50);
    o.max_lines = 1;
    o.ellipsis = true;
    ASSERT_TRUE(layout_text(layout, fonts, "a long text that wraps and is truncated", size, o));
    ASSERT_TRUE(layout_text(layout, fonts, "ab", size, unkerned()));
    const TextLayout fresh = lay("ab");
    EXPECT_EQ(line_spans(layout), line_spans(fresh));
    EXPECT_EQ(clusters(layout), clusters(fresh));
    EXPECT_EQ(layout.width, fresh.width);
    EXPECT_FALSE(layout.truncated);
    EXPECT_FALSE(layout.lines[0].ellipsis);
}

// [SECTION] Scale and precision

TEST(TextLayout, OneMillionGlyphsLayOutQuickly) {
    std::string text;
    const std::string_view words = "Lorem ipsum dolor sit amet, consectetur adipiscing elit; sed do eiusmod. ";
    while (text.size() < 1000000) text += words;
    text.resize(1000000);
    FontFallback fonts = chain({&sans()});
    TextLayoutOptions o;
    o.max_width = 400;
    TextLayout layout;
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(layout_text(layout, fonts, text, size, o));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("[ timing ] 1,000,000 glyphs wrapped at 400 px: %.1f ms, %zu lines\n", ms, layout.lines.size());
    RecordProperty("layout_ms", static_cast<int>(std::lround(ms)));
    EXPECT_EQ(layout.glyphs.size(), 1000000u);
    EXPECT_GT(layout.lines.size(), 10000u);
    for (const TextLine& line : layout.lines) ASSERT_LE(line.width, 400.0);
    EXPECT_EQ(layout.lines.back().end, text.size());
    auto measured = measure_text(fonts, text, size, o);
    ASSERT_TRUE(measured);
    EXPECT_EQ(measured->lines, layout.lines.size());
}

TEST(TextLayout, PositionsStayExactFarFromTheOrigin) {
    // One line of a million glyphs: the pen sums integer units, so the last
    // origin is exact, 9.8 million px out.
    const TextLayout line = lay(std::string(1000000, 'a'));
    EXPECT_EQ(line.glyphs.back().x, 999999.0 * 1255 * scale);
    EXPECT_EQ(line.width, 1000000.0 * 1255 * scale);
    // A hundred thousand lines: each top is index * line height, not a sum.
    const TextLayout lines = lay(std::string(99999, '\n'));
    ASSERT_EQ(lines.lines.size(), 100000u);
    EXPECT_EQ(lines.lines.back().top, 99999 * lines.line_height);
    EXPECT_EQ(lines.lines.back().baseline, 99999 * lines.line_height + 1901 * scale);
}

// [SECTION] Invariants over generated text

namespace {

using test::generated_text;

TextLayoutOptions generated_options(std::uint32_t i) {
    TextLayoutOptions o;
    const double widths[] = {-1, 0, 30, 80};
    if (widths[i % 4] >= 0) o.max_width = widths[i % 4];
    o.wrap = i / 4 % 2 == 0;
    o.ellipsis = i / 8 % 2 == 0;
    o.max_lines = i / 16 % 3;
    o.align = static_cast<TextAlign>(i / 48 % 3);
    return o;
}

}  // namespace

TEST(TextLayout, GeneratedTextKeepsTheLineAndClusterInvariants) {
    FontFallback fonts = chain({&sans()});
    std::uint32_t seed = 12345;
    for (std::uint32_t i = 0; i < 2000; ++i) {
        const std::string text = generated_text(seed);
        const TextLayoutOptions o = generated_options(i);
        auto layout = layout_text(fonts, text, size, o);
        ASSERT_TRUE(layout);
        SCOPED_TRACE(testing::Message() << "case " << i << " text '" << text << "'");
        ASSERT_FALSE(layout->lines.empty());
        std::size_t glyph = 0;
        for (std::size_t n = 0; n < layout->lines.size(); ++n) {
            const TextLine& line = layout->lines[n];
            if (n > 0) {
                ASSERT_GT(line.begin, layout->lines[n - 1].begin);
            }
            ASSERT_LE(line.begin, line.end);
            ASSERT_LE(line.end, text.size());
            ASSERT_EQ(line.first_glyph, glyph);
            glyph += line.glyph_count;
            const std::uint32_t text_glyphs = line.glyph_count - (line.ellipsis ? 1 : 0);
            const TextGlyph* g = layout->glyphs.data() + line.first_glyph;
            for (std::uint32_t k = 0; k < text_glyphs; ++k) {
                ASSERT_GE(g[k].cluster, line.begin);
                ASSERT_LT(g[k].cluster, line.end);
                ASSERT_GE(g[k].cluster, k > 0 ? g[k - 1].cluster : 0);
                ASSERT_EQ(g[k].y, line.baseline);
            }
            if (line.ellipsis) {
                ASSERT_EQ(g[text_glyphs].cluster, line.end);
                if (o.max_width && text_glyphs > 0) {
                    ASSERT_LE(line.width, *o.max_width);
                }
            }
            // A wrapped paragraph's lines fit, unless a line's text is one
            // cluster (plus hanging spaces): that one may overflow.
            std::uint32_t second = 0;
            while (second < text_glyphs && g[second].cluster == g[0].cluster) ++second;
            const bool one_cluster = second == text_glyphs || g[second].x - line.x >= line.width;
            if (o.max_width && o.wrap && !one_cluster) {
                ASSERT_LE(line.width, *o.max_width);
            }
        }
        ASSERT_EQ(glyph, layout->glyphs.size());
        if (o.max_lines != 0) {
            ASSERT_LE(layout->lines.size(), o.max_lines);
        }
        auto measured = measure_text(fonts, text, size, o);
        ASSERT_TRUE(measured);
        ASSERT_EQ(measured->width, layout->width);
        ASSERT_EQ(measured->lines, layout->lines.size());
    }
}

namespace {

// layout_text_lines: layout_text()'s lines, field for field, without glyphs.
TEST(TextLayoutLines, AreLayoutTextsLinesWithoutTheGlyphs) {
    FontFallback fonts = chain({&liberation()});
    std::vector<TextLine> lines;
    for (std::uint32_t s = 1; s <= 150; ++s) {
        std::uint32_t seed = s;
        const std::string text = test::generated_text(seed) + test::generated_text(seed);
        for (const TextAlign align : {TextAlign::left, TextAlign::center, TextAlign::right}) {
            for (const std::optional<double> width : {std::optional<double>{}, std::optional<double>{30.0}}) {
                TextLayoutOptions options;
                options.max_width = width;
                options.align = align;
                const TextLayout layout = layout_text(fonts, text, size, options).value();
                double line_height = -1;
                ASSERT_TRUE(layout_text_lines(lines, line_height, fonts, text, size, options));
                EXPECT_EQ(line_height, layout.line_height);
                ASSERT_EQ(lines.size(), layout.lines.size()) << "seed " << s;
                for (std::size_t i = 0; i < lines.size(); ++i) {
                    const TextLine &a = lines[i], &b = layout.lines[i];
                    EXPECT_EQ(a.begin, b.begin);
                    EXPECT_EQ(a.end, b.end);
                    EXPECT_EQ(a.first_glyph, b.first_glyph);
                    EXPECT_EQ(a.glyph_count, b.glyph_count);
                    EXPECT_EQ(a.wrapped, b.wrapped);
                    EXPECT_EQ(a.x, b.x);
                    EXPECT_EQ(a.top, b.top);
                    EXPECT_EQ(a.baseline, b.baseline);
                    EXPECT_EQ(a.width, b.width);
                    EXPECT_EQ(a.hang, b.hang);
                }
            }
        }
    }
    TextLayoutOptions bad;
    bad.max_width = -1;
    double line_height = 5;
    EXPECT_FALSE(layout_text_lines(lines, line_height, fonts, "abc", size, bad));
    EXPECT_TRUE(lines.empty());
    EXPECT_EQ(line_height, 0);
}

}  // namespace

namespace {

// The public cluster-boundary functions scan back only to the nearest
// cluster start (text/text_layout.cpp, cluster_restart); the layout decodes
// forward from the text's start. On texts of marks, ZWJ sequences, variation
// selectors, truncated and invalid sequences and every line break, both
// must find the same boundaries: the layout's glyph clusters, line begins
// and line ends.
TEST(ClusterBoundaries, AreTheLayoutsClustersOnHostileTexts) {
    FontFallback fonts = chain({&sans()});
    static const char* const extra[] = {"\xE2\x80\x8D", "a\xE2\x80\x8D" "b", "\xF0\x9F\x91\xA8", "\xE2\x80", "\xEF\xB8\x8F",
                                        "\xCC\x81", "\xE2\x80\x8D ", "\xC0", "\xF5", "\x80\x80", "\xE0\x80", "\r", "xyz",
                                        // runs of bytes inside no sequence, after leads that end early or late
                                        "\xBC\xBC\xBC\xBC\xBC\xBC\xBC", "\xE2\x80\x80\x80\x80\x80", "\xF0\x9F\x80\x80\x80\x80",
                                        "\xF0\x9F\x80", "\xFF\xFE\x80", "\xC1\x80\xBF", "\xE2\x80\x8D\x80\x80"};
    for (std::uint32_t s = 1; s <= 300; ++s) {
        std::uint32_t seed = s;
        std::string text = test::generated_text(seed);
        for (int i = 0; i < 12; ++i) {
            seed = seed * 1664525u + 1013904223u;
            text += extra[(seed >> 8) % std::size(extra)];
            if ((seed >> 20) % 3 == 0) text += test::generated_text(seed);
        }
        TextLayoutOptions options;
        options.wrap = false;
        options.shaping = Shaping::simple;  // a glyph per code point: every boundary has one (shaped: below)
        const TextLayout layout = layout_text(fonts, text, size, options).value();
        TextLayoutOptions shaped_options;
        shaped_options.wrap = false;
        shaped_options.shaping = Shaping::full;
        const TextLayout shaped = layout_text(fonts, text, size, shaped_options).value();
        for (const TextGlyph& g : shaped.glyphs) {
            ASSERT_TRUE(is_cluster_boundary(text, g.cluster)) << "seed " << s << " shaped cluster " << g.cluster;
        }
        std::vector<bool> boundary(text.size() + 1, false);
        boundary[0] = boundary[text.size()] = true;
        for (const TextGlyph& g : layout.glyphs) boundary[g.cluster] = true;
        for (const TextLine& l : layout.lines) boundary[l.begin] = boundary[l.end] = true;
        std::size_t previous = 0;
        for (std::size_t i = 0; i <= text.size(); ++i) {
            ASSERT_EQ(is_cluster_boundary(text, i), boundary[i]) << "seed " << s << " byte " << i;
            if (i > 0) {
                ASSERT_EQ(previous_cluster_boundary(text, i), previous) << "seed " << s << " byte " << i;
            }
            if (boundary[i]) previous = i;
        }
        for (std::size_t i = 0; i < text.size(); ++i) {
            std::size_t next = i + 1;
            while (!boundary[next]) ++next;
            ASSERT_EQ(next_cluster_boundary(text, i), next) << "seed " << s << " byte " << i;
        }
    }
}

// A long run of bytes inside no UTF-8 sequence is a run of one-byte
// clusters (each a U+FFFD), and each query on it looks back a few bytes
// only: scanning back to the run's start made these 400,000 queries cost
// the run's length each (about 10^10 steps, minutes; now well under a
// second).
TEST(ClusterBoundaries, ALongRunOfStrayBytesIsOneByteClusters) {
    std::string text(200'000, '\xBC');
    text.replace(100'000, 3, "\xE2\x82\xAC");  // a euro sign in the middle: one cluster of 3 bytes
    for (std::size_t i = 1; i <= text.size(); ++i) {
        const bool inside_euro = i == 100'001 || i == 100'002;
        ASSERT_EQ(is_cluster_boundary(text, i), !inside_euro) << "byte " << i;
        ASSERT_EQ(previous_cluster_boundary(text, i), i == 100'003 ? 100'000 : (inside_euro ? 100'000 : i - 1))
            << "byte " << i;
    }
}

}  // namespace
