#include <lucid/text/text_line_index.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "support/generated_text.hpp"
#include "support/prose.hpp"
#include "support/test_fonts.hpp"

using namespace lucid;

namespace {

constexpr double size = 16;

// Liberation Sans has kerning pairs ("AV", "Te"), which a line end drops.
struct Fonts {
    Font sans = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    FontFallback chain = std::move(FontFallback::create({&sans})).value();
};
Fonts& fonts() {
    static Fonts f;
    return f;
}

TextLayoutOptions wrapped_at(std::optional<double> width) {
    TextLayoutOptions o;
    o.max_width = width;
    o.wrap = width.has_value();
    return o;
}

std::vector<IndexedLine> expected_lines(std::string_view text, const TextLayoutOptions& options) {
    auto layout = layout_text(fonts().chain, text, size, options);
    EXPECT_TRUE(layout) << layout.error().message;
    std::vector<IndexedLine> out;
    for (const TextLine& l : layout->lines) out.push_back({l.begin, l.end, l.wrapped});
    return out;
}

std::string describe(const std::vector<IndexedLine>& lines) {
    std::string s;
    for (const IndexedLine& l : lines) {
        s += "[" + std::to_string(l.begin) + "," + std::to_string(l.end) + (l.wrapped ? ")w " : ") ");
    }
    return s;
}

// Generated pieces (every line break, tabs, hyphens, marks, invalid bytes,
// a kerning pair) strung into a text of several paragraphs.
std::string generated(std::uint32_t& seed, int parts) {
    std::string text;
    for (int i = 0; i < parts; ++i) text += test::generated_text(seed);
    return text;
}

const std::optional<double> widths[] = {std::nullopt, 0.0, 7.0, 40.0, 123.5};

TEST(TextLineIndex, LinesAreLayoutTextsOnGeneratedTexts) {
    for (std::uint32_t s = 1; s <= 200; ++s) {
        std::uint32_t seed = s;
        const std::string text = generated(seed, 1 + static_cast<int>(s % 6));
        for (const auto& width : widths) {
            TextLineIndex index;
            ASSERT_TRUE(index.reset(fonts().chain, text, size, wrapped_at(width)));
            const auto expected = expected_lines(text, wrapped_at(width));
            ASSERT_EQ(index.lines(), expected) << "seed " << s << " width " << width.value_or(-1) << "\n  "
                                               << describe(index.lines()) << "\n  " << describe(expected);
            EXPECT_EQ(index.text_size(), text.size());
            EXPECT_EQ(index.height(), layout_text(fonts().chain, text, size, wrapped_at(width))->height);
        }
    }
}

// Random edits anywhere (any byte offset, so also inside a UTF-8 sequence
// or a \r\n, and pieces that join the cluster before them): after each the
// index equals a fresh layout of the new text.
TEST(TextLineIndex, EveryEditLeavesTheLinesOfAFreshLayout) {
    static const char* const pieces[] = {"a", " ", "  ", "-", "\t", "\n", "\r", "\xCC\x81", "AV", "Te",
                                         "word ", "\xE2\x80\xA8", "\xA8", "longerword", ""};
    for (std::uint32_t s = 1; s <= 60; ++s) {
        std::uint32_t seed = s * 7919;
        std::string text = generated(seed, 8);
        auto next = [&seed] { return seed = seed * 1664525u + 1013904223u, seed >> 8; };
        for (const auto& width : widths) {
            const TextLayoutOptions options = wrapped_at(width);
            TextLineIndex index;
            ASSERT_TRUE(index.reset(fonts().chain, text, size, options));
            std::string edited = text;
            for (int e = 0; e < 40; ++e) {
                const std::size_t at = edited.empty() ? 0 : next() % (edited.size() + 1);
                const std::size_t removed = next() % 3 == 0 ? std::min<std::size_t>(next() % 6, edited.size() - at) : 0;
                const std::string inserted = pieces[next() % std::size(pieces)];
                edited.replace(at, removed, inserted);
                ASSERT_TRUE(index.update(fonts().chain, edited, at, removed, inserted.size()));
                const auto expected = expected_lines(edited, index.options());
                ASSERT_EQ(index.lines(), expected)
                    << "seed " << s << " width " << width.value_or(-1) << " edit " << e << ": " << removed
                    << " bytes at " << at << " for \"" << inserted << "\"\n  " << describe(index.lines()) << "\n  "
                    << describe(expected);
            }
        }
    }
}

// A paragraph far longer than a slice: built and edited in slices cut
// inside it, with the same lines as one layout of the whole.
TEST(TextLineIndex, ParagraphsLongerThanASliceAreCutAtClustersAndStillExact) {
    // Prose with its line breaks made spaces, kerning pairs, marks and
    // hyphens: one paragraph of 300 KB.
    std::string flat = test::prose(300 * 1024);
    for (std::size_t i = 0; i < flat.size(); ++i) {
        if (flat[i] == '\n') flat[i] = ' ';
        if (i % 997 == 0) flat.insert(i, "Te\xCC\x81 AV-");
    }
    ASSERT_EQ(flat.find('\n'), std::string::npos);
    // The simple path's cuts: a shaped paragraph is laid out whole (below).
    TextLayoutOptions options = wrapped_at(90.0);
    options.shaping = Shaping::simple;
    TextLineIndex index;
    ASSERT_TRUE(index.reset(fonts().chain, flat, size, options));
    ASSERT_EQ(index.lines(), expected_lines(flat, options));
    for (std::size_t at : {std::size_t{0}, flat.size() / 3, flat.size() / 2 + 17, flat.size()}) {
        flat.insert(at, "xyzzy ");
        ASSERT_TRUE(index.update(fonts().chain, flat, at, 0, 6));
        EXPECT_LT(index.laid_out_bytes(), 8u * 1024) << "at " << at;  // a few slices, not the paragraph
        ASSERT_EQ(index.lines(), expected_lines(flat, options)) << "at " << at;
    }
}

// Shaped lines depend on their whole paragraph (bidi levels, line break
// context): an edit lays the paragraph out again from its start, never
// from a cut inside it, and the lines stay exactly a fresh layout's.
TEST(TextLineIndex, AShapedParagraphIsLaidOutWholeAndStaysExact) {
    std::string flat = test::prose(20 * 1024);
    for (std::size_t i = 0; i < flat.size(); ++i) {
        if (flat[i] == '\n') flat[i] = ' ';
        if (i % 997 == 0) flat.insert(i, "Te\xCC\x81 AV-");  // the mark needs shaping
    }
    const TextLayoutOptions options = wrapped_at(90.0);
    TextLineIndex index;
    ASSERT_TRUE(index.reset(fonts().chain, flat, size, options));
    EXPECT_EQ(index.options().shaping, Shaping::full);
    ASSERT_EQ(index.lines(), expected_lines(flat, options));
    for (std::size_t at : {std::size_t{0}, flat.size() / 3, flat.size()}) {
        flat.insert(at, "xyzzy ");
        ASSERT_TRUE(index.update(fonts().chain, flat, at, 0, 6));
        EXPECT_GE(index.laid_out_bytes(), flat.size()) << "at " << at;
        ASSERT_EQ(index.lines(), expected_lines(flat, options)) << "at " << at;
    }
}

TEST(TextLineIndex, AnEditThatBringsShapingLaysEverythingOutShaped) {
    std::string text = "plain words\nand more plain words\n";
    const TextLayoutOptions options = wrapped_at(60.0);
    TextLineIndex index;
    ASSERT_TRUE(index.reset(fonts().chain, text, size, options));
    EXPECT_EQ(index.options().shaping, Shaping::simple);
    text.insert(3, "\xCC\x81");
    ASSERT_TRUE(index.update(fonts().chain, text, 3, 0, 2));
    EXPECT_EQ(index.options().shaping, Shaping::full);
    EXPECT_EQ(index.lines(), expected_lines(text, options));
}

// What an edit costs: the lines it touches, not the text.
TEST(TextLineIndex, AnEditInAMegabyteLaysOutAFewLines) {
    std::string text = test::prose(1 << 20);
    const TextLayoutOptions options = wrapped_at(300.0);
    TextLineIndex index;
    ASSERT_TRUE(index.reset(fonts().chain, text, size, options));
    EXPECT_EQ(index.laid_out_bytes(), text.size());
    const std::size_t at = text.size() / 2;
    text.insert(at, "x");
    ASSERT_TRUE(index.update(fonts().chain, text, at, 0, 1));
    EXPECT_LT(index.laid_out_bytes(), 2500u);  // the first slice: 1 KB and the paragraph it ends in
    text.erase(at, 1);
    ASSERT_TRUE(index.update(fonts().chain, text, at, 1, 0));
    TextLineIndex fresh;
    ASSERT_TRUE(fresh.reset(fonts().chain, text, size, options));
    EXPECT_EQ(index.lines(), fresh.lines());
    // A line break typed in the middle splits one paragraph.
    text.insert(at, "\n");
    const std::size_t before = index.size();
    ASSERT_TRUE(index.update(fonts().chain, text, at, 0, 1));
    EXPECT_EQ(index.size(), before + 1);
    ASSERT_TRUE(fresh.reset(fonts().chain, text, size, options));
    EXPECT_EQ(index.lines(), fresh.lines());
}

TEST(TextLineIndex, LinesOfCaretsAndPointsAreTheLayoutsOwn) {
    for (std::uint32_t s = 1; s <= 40; ++s) {
        std::uint32_t seed = s;
        const std::string text = generated(seed, 4);
        const TextLayoutOptions options = wrapped_at(40.0);
        const TextLayout layout = layout_text(fonts().chain, text, size, options).value();
        TextLineIndex index;
        ASSERT_TRUE(index.reset(fonts().chain, text, size, options));
        for (std::size_t i = 0; i <= text.size() + 1; ++i) {
            for (const CaretAffinity a : {CaretAffinity::downstream, CaretAffinity::upstream}) {
                ASSERT_EQ(index.line_of(Caret{i, a}), caret_line(layout, Caret{i, a})) << "seed " << s << " at " << i;
            }
        }
        for (double y : {-5.0, 0.0, 0.5, layout.line_height - 0.01, layout.line_height, 3.7 * layout.line_height,
                         layout.height + 100}) {
            const std::size_t row = index.line_at_y(y);
            ASSERT_LT(row, layout.lines.size());
            EXPECT_EQ(caret_line(layout, hit_test(layout, 0, y).value()), row) << "y " << y;
        }
        EXPECT_EQ(index.line_at_y(std::nan("")), 0u);
    }
}

// A window of lines laid out alone has the whole layout's glyphs, moved by
// its first line's begin and top (its last line may differ in width and in
// its wrapped flag: it ends the window's text).
TEST(TextLineIndex, AWindowOfLinesHasTheWholeLayoutsGlyphs) {
    const std::string text = test::prose(20000);
    const TextLayoutOptions options = wrapped_at(250.0);
    const TextLayout whole = layout_text(fonts().chain, text, size, options).value();
    TextLineIndex index;
    ASSERT_TRUE(index.reset(fonts().chain, text, size, options));
    TextLayout window;
    const std::size_t first = 37, count = 12;
    ASSERT_TRUE(layout_lines(window, fonts().chain, text, index, first, count));
    ASSERT_EQ(window.lines.size(), count);
    const std::size_t base = index.line(first).begin;
    for (std::size_t i = 0; i + 1 < count; ++i) {
        const TextLine& a = window.lines[i];
        const TextLine& b = whole.lines[first + i];
        EXPECT_EQ(a.begin + base, b.begin);
        EXPECT_EQ(a.end + base, b.end);
        EXPECT_EQ(a.wrapped, b.wrapped);
        EXPECT_EQ(a.width, b.width);
        ASSERT_EQ(a.glyph_count, b.glyph_count);
        for (std::uint32_t g = 0; g < a.glyph_count; ++g) {
            const TextGlyph& ga = window.glyphs[a.first_glyph + g];
            const TextGlyph& gb = whole.glyphs[b.first_glyph + g];
            EXPECT_EQ(ga.x, gb.x);
            EXPECT_DOUBLE_EQ(ga.y + index.line_height() * static_cast<double>(first), gb.y);
            EXPECT_EQ(ga.cluster + base, gb.cluster);
            EXPECT_EQ(ga.glyph, gb.glyph);
        }
    }
    // Clamped to the index.
    ASSERT_TRUE(layout_lines(window, fonts().chain, text, index, index.size() + 5, 3));
    EXPECT_EQ(window.lines.size(), 1u);
    ASSERT_TRUE(layout_lines(window, fonts().chain, text, index, index.size() - 2, 100));
    EXPECT_EQ(window.lines.size(), 2u);
    // Another text than the indexed one is refused, not read past.
    EXPECT_FALSE(layout_lines(window, fonts().chain, std::string_view(text).substr(0, 100), index, 30, 2));
}

TEST(TextLineIndex, RefusesCutTextAndEditsThatDoNotFit) {
    TextLineIndex index;
    TextLayoutOptions cut = wrapped_at(100.0);
    cut.max_lines = 2;
    auto refused = index.reset(fonts().chain, "a b c", size, cut);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, ErrorCode::invalid_argument);
    EXPECT_NE(refused.error().message.find("max_lines"), std::string::npos) << refused.error().message;
    EXPECT_TRUE(index.empty());
    TextLayoutOptions nan_width = wrapped_at(std::nan(""));
    EXPECT_FALSE(index.reset(fonts().chain, "a", size, nan_width));

    ASSERT_TRUE(index.reset(fonts().chain, "one two\nthree", size, wrapped_at(100.0)));
    const auto before = index.lines();
    auto wrong = index.update(fonts().chain, "one two\nthree!", 3, 0, 5);  // says 5 bytes, gives 1
    ASSERT_FALSE(wrong);
    EXPECT_EQ(wrong.error().code, ErrorCode::invalid_argument);
    EXPECT_NE(wrong.error().message.find("does not turn"), std::string::npos) << wrong.error().message;
    EXPECT_EQ(index.lines(), before);
    EXPECT_FALSE(index.update(fonts().chain, "x", 50, 0, 0));  // past the text
    EXPECT_EQ(index.lines(), before);
}

TEST(TextLineIndex, EmptyTextHasOneEmptyLine) {
    TextLineIndex index;
    ASSERT_TRUE(index.reset(fonts().chain, "", size, wrapped_at(50.0)));
    ASSERT_EQ(index.size(), 1u);
    EXPECT_EQ(index.line(0), (IndexedLine{0, 0, false}));
    EXPECT_GT(index.line_height(), 0);
    ASSERT_TRUE(index.update(fonts().chain, "\n", 0, 0, 1));
    EXPECT_EQ(index.lines(), (std::vector<IndexedLine>{{0, 0, false}, {1, 1, false}}));
    ASSERT_TRUE(index.update(fonts().chain, "", 0, 1, 0));
    EXPECT_EQ(index.lines(), (std::vector<IndexedLine>{{0, 0, false}}));
}

}  // namespace
