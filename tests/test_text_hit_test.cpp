#include <lucid/text/text_hit_test.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "support/generated_text.hpp"
#include "support/test_fonts.hpp"

using namespace lucid;

namespace {

// DejaVu Sans at 16 px: 1/128 px per unit, exact. a = 1255, b = 1300,
// e = 1260, x = 1212, space = 651 units; U+0301 has no advance.
constexpr double size = 16;
constexpr double scale = 1.0 / 128;
constexpr double a_w = 1255 * scale, b_w = 1300 * scale, space_w = 651 * scale;

const Font& sans() {
    static const Font font = test::load_font(test::dejavu_sans());
    return font;
}

TextLayout lay(std::string_view text, TextLayoutOptions options = {}) {
    options.kerning = false;
    FontFallback fonts = std::move(FontFallback::create({&sans()})).value();
    auto layout = layout_text(fonts, text, size, options);
    EXPECT_TRUE(layout) << layout.error().message;
    return std::move(layout).value();
}

TextLayoutOptions wrapped_at(double width) {
    TextLayoutOptions o;
    o.max_width = width;
    return o;
}

Caret hit(const TextLayout& layout, double x, double y) {
    auto caret = hit_test(layout, x, y);
    EXPECT_TRUE(caret);
    return caret ? *caret : Caret{};
}

constexpr CaretAffinity up = CaretAffinity::upstream;

// "aaa bbb": wraps at 40 px into "aaa " (hanging space) and "bbb".
const std::string_view wrapped_text = "aaa bbb";
TextLayout wrapped() { return lay(wrapped_text, wrapped_at(40)); }

}  // namespace

namespace lucid {
void PrintTo(const Caret& c, std::ostream* os) {
    *os << '{' << c.index << (c.affinity == CaretAffinity::upstream ? " upstream}" : "}");
}
}  // namespace lucid

// [SECTION] Point to caret

TEST(TextHitTest, EachHalfOfAGlyphSelectsItsNearerEdge) {
    const TextLayout layout = lay("ab");
    EXPECT_EQ(hit(layout, a_w / 2 - 0.01, 5), Caret{0});
    EXPECT_EQ(hit(layout, a_w / 2, 5), Caret{1});
    EXPECT_EQ(hit(layout, a_w + b_w / 2 - 0.01, 5), Caret{1});
    EXPECT_EQ(hit(layout, a_w + b_w / 2 + 0.01, 5), Caret{2});
}

TEST(TextHitTest, PointsBeyondTheLineGoToItsEnds) {
    const TextLayout layout = lay("ab\ncd");
    EXPECT_EQ(hit(layout, -100, 5), Caret{0});
    EXPECT_EQ(hit(layout, 1000, 5), Caret{2});
    EXPECT_EQ(hit(layout, 1000, layout.line_height + 1), Caret{5});
}

TEST(TextHitTest, PointsAboveOrBelowAllLinesUseTheFirstOrLastLine) {
    const TextLayout layout = lay("ab\ncd");
    EXPECT_EQ(hit(layout, a_w + 1, -50), Caret{1});
    EXPECT_EQ(hit(layout, a_w + 1, 1e6), Caret{4});
    EXPECT_EQ(hit(layout, 1000, 1e6), Caret{5});
}

TEST(TextHitTest, AClusterWithMarksIsHitAsOne) {
    const TextLayout layout = lay("e\xCC\x81x");  // e + U+0301 (zero advance), x
    const double e_w = 1260 * scale;
    EXPECT_EQ(hit(layout, e_w / 2 - 0.01, 0), Caret{0});
    EXPECT_EQ(hit(layout, e_w / 2 + 0.01, 0), Caret{3});
    EXPECT_EQ(hit(layout, e_w + 0.01, 0), Caret{3});
}

TEST(TextHitTest, PastAWrappedLineTheCaretStaysOnItUpstream) {
    const TextLayout layout = wrapped();
    ASSERT_EQ(layout.lines.size(), 2u);
    ASSERT_TRUE(layout.lines[0].wrapped);
    const Caret after_space = hit(layout, 100, 1);
    EXPECT_EQ(after_space, (Caret{4, up}));
    EXPECT_EQ(caret_line(layout, after_space), 0u);
    EXPECT_EQ(caret_rect(layout, after_space).x, 3 * a_w + space_w);
    const Caret next_line = hit(layout, 0, layout.line_height + 1);
    EXPECT_EQ(next_line, Caret{4});
    EXPECT_EQ(caret_line(layout, next_line), 1u);
    EXPECT_EQ(caret_rect(layout, next_line).x, 0.0);
}

TEST(TextHitTest, TheEllipsisHitsTheEndOfTheText) {
    TextLayoutOptions o = wrapped_at(5000 * scale);
    o.wrap = false;
    o.ellipsis = true;
    const TextLayout layout = lay("aaaaaaa", o);
    ASSERT_TRUE(layout.lines[0].ellipsis);
    const double dots = layout.glyphs.back().x;
    EXPECT_EQ(hit(layout, dots + 1, 0), Caret{2});
    EXPECT_EQ(hit(layout, dots + 15, 0), Caret{2});
    EXPECT_EQ(caret_rect(layout, Caret{2}).x, dots);
}

TEST(TextHitTest, RejectsNonFinitePoints) {
    const TextLayout layout = lay("ab");
    const double inf = std::numeric_limits<double>::infinity();
    for (const auto& [x, y] : {std::pair{std::nan(""), 0.0}, std::pair{0.0, inf}, std::pair{-inf, 0.0}}) {
        auto caret = hit_test(layout, x, y);
        ASSERT_FALSE(caret);
        EXPECT_EQ(caret.error().code, ErrorCode::invalid_argument);
    }
}

TEST(TextHitTest, RelativePointsAtAFarOriginHitTheSameCaret) {
    // The layout never sees its origin; a widget at x = 1e9 subtracts it.
    const TextLayout layout = lay("abc");
    const double origin = 1e9;
    for (const double local : {0.1, a_w / 2 + 0.01, a_w + b_w - 0.5, 40.0}) {
        EXPECT_EQ(hit(layout, (origin + local) - origin, 0), hit(layout, local, 0)) << local;
    }
}

// [SECTION] Caret to position

TEST(TextHitTest, CaretRectsSitAtClusterOrigins) {
    const TextLayout layout = lay("ab\ncd");
    EXPECT_EQ(caret_rect(layout, Caret{0}).x, 0.0);
    EXPECT_EQ(caret_rect(layout, Caret{1}).x, a_w);
    EXPECT_EQ(caret_rect(layout, Caret{2}).x, a_w + b_w);
    const CaretRect second = caret_rect(layout, Caret{4});
    EXPECT_EQ(second.line, 1u);
    EXPECT_EQ(second.top, layout.line_height);
    EXPECT_EQ(second.height, layout.line_height);
    EXPECT_EQ(second.x, 1126 * scale);  // after c
}

TEST(TextHitTest, AnEmptyTextHasACaretAtItsAlignedStart) {
    TextLayoutOptions o = wrapped_at(100);
    o.align = TextAlign::center;
    const TextLayout layout = lay("", o);
    const CaretRect rect = caret_rect(layout, Caret{0});
    EXPECT_EQ(rect.x, 50.0);
    EXPECT_EQ(rect.top, 0.0);
    EXPECT_EQ(rect.height, layout.line_height);
    EXPECT_EQ(hit(layout, 0, 0), Caret{0});
}

TEST(TextHitTest, IndicesInsideAClusterOrABreakSnapBack) {
    const TextLayout layout = lay("a\xC3\xA9\r\nz");  // a é CR LF z
    EXPECT_EQ(caret_rect(layout, Caret{2}).x, a_w);                  // inside é
    EXPECT_EQ(caret_rect(layout, Caret{4}).x, caret_rect(layout, Caret{3}).x);  // between CR and LF
    EXPECT_EQ(caret_rect(layout, Caret{4}).line, 0u);
    EXPECT_EQ(caret_rect(layout, Caret{999}).line, 1u);             // past the text
    EXPECT_EQ(caret_right(layout, Caret{2}), Caret{3});
}

TEST(TextHitTest, HangingSpacesOfARightAlignedLineShowTheCaretAfterThem) {
    TextLayoutOptions o = wrapped_at(40);
    o.align = TextAlign::right;
    const TextLayout layout = lay(wrapped_text, o);
    const TextLine& line = layout.lines[0];
    EXPECT_EQ(line.x, 40 - 3 * a_w);
    EXPECT_EQ(caret_rect(layout, Caret{4, up}).x, line.x + 3 * a_w + space_w);
    EXPECT_EQ(caret_rect(layout, Caret{3}).x, line.x + 3 * a_w);
}

// [SECTION] Selection

TEST(TextHitTest, ASelectionAcrossAWrapCoversTheHangingSpace) {
    const TextLayout layout = wrapped();
    std::vector<TextRect> rects;
    selection_rects(layout, 6, 1, rects);  // either order
    ASSERT_EQ(rects.size(), 2u);
    EXPECT_EQ(rects[0].x, a_w);
    EXPECT_EQ(rects[0].width, 2 * a_w + space_w);
    EXPECT_EQ(rects[0].y, 0.0);
    EXPECT_EQ(rects[0].height, layout.line_height);
    EXPECT_EQ(rects[1].x, 0.0);
    EXPECT_EQ(rects[1].width, 2 * b_w);
    EXPECT_EQ(rects[1].y, layout.line_height);
}

TEST(TextHitTest, ASelectionStartingAtAWrapTouchesOnlyTheNextLine) {
    const TextLayout layout = wrapped();
    std::vector<TextRect> rects;
    selection_rects(layout, 4, 5, rects);
    ASSERT_EQ(rects.size(), 1u);
    EXPECT_EQ(rects[0].y, layout.line_height);
    EXPECT_EQ(rects[0].width, b_w);
}

TEST(TextHitTest, SelectedLineBreaksShowEvenOnEmptyLines) {
    const TextLayout layout = lay("ab\n\ncd");
    std::vector<TextRect> rects;
    selection_rects(layout, 0, 6, rects);
    ASSERT_EQ(rects.size(), 3u);
    EXPECT_EQ(rects[0].width, a_w + b_w + layout.break_width);
    EXPECT_EQ(rects[1].x, 0.0);
    EXPECT_EQ(rects[1].width, layout.break_width);
    EXPECT_EQ(rects[2].width, layout.lines[2].width);
    EXPECT_EQ(layout.break_width, space_w);
}

TEST(TextHitTest, AnEmptySelectionHasNoRectangles) {
    const TextLayout layout = lay("ab");
    std::vector<TextRect> rects{{1, 2, 3, 4}};
    selection_rects(layout, 1, 1, rects);
    EXPECT_TRUE(rects.empty());
}

// [SECTION] Caret movement

TEST(TextHitTest, LeftAndRightStepOverWholeClusters) {
    const TextLayout layout = lay("a\xC3\xA9" "e\xCC\x81x");  // a é e+U+0301 x
    std::vector<std::size_t> right{0};
    for (int i = 0; i < 6; ++i) right.push_back(caret_right(layout, Caret{right.back()}).index);
    EXPECT_EQ(right, (std::vector<std::size_t>{0, 1, 3, 6, 7, 7, 7}));
    std::vector<std::size_t> left{7};
    for (int i = 0; i < 5; ++i) left.push_back(caret_left(layout, Caret{left.back()}).index);
    EXPECT_EQ(left, (std::vector<std::size_t>{7, 6, 3, 1, 0, 0}));
}

TEST(TextHitTest, LeftAndRightCrossALineBreakInOneStep) {
    const TextLayout layout = lay("a\r\nb");
    EXPECT_EQ(caret_right(layout, Caret{1}), Caret{3});
    EXPECT_EQ(caret_left(layout, Caret{3}), Caret{1});
}

TEST(TextHitTest, LeftAndRightAtASoftWrap) {
    const TextLayout layout = wrapped();
    EXPECT_EQ(caret_right(layout, Caret{3}), Caret{4});       // shown at the start of line 1
    EXPECT_EQ(caret_right(layout, Caret{4, up}), Caret{5});
    EXPECT_EQ(caret_left(layout, Caret{4}), Caret{3});
    EXPECT_EQ(caret_left(layout, Caret{4, up}), Caret{3});
}

TEST(TextHitTest, WordMovementSkipsSeparatorsThenAWord) {
    const std::string text = "hello, world  foo_bar\nnext";
    const TextLayout layout = lay(text);
    EXPECT_EQ(caret_word_right(layout, text, Caret{0}), Caret{5});
    EXPECT_EQ(caret_word_right(layout, text, Caret{5}), Caret{12});
    EXPECT_EQ(caret_word_right(layout, text, Caret{12}), Caret{21});
    EXPECT_EQ(caret_word_right(layout, text, Caret{21}), Caret{26});
    EXPECT_EQ(caret_word_right(layout, text, Caret{26}), Caret{26});
    EXPECT_EQ(caret_word_left(layout, text, Caret{26}), Caret{22});
    EXPECT_EQ(caret_word_left(layout, text, Caret{22}), Caret{14});
    EXPECT_EQ(caret_word_left(layout, text, Caret{14}), Caret{7});
    EXPECT_EQ(caret_word_left(layout, text, Caret{3}), Caret{0});
    EXPECT_EQ(caret_word_left(layout, text, Caret{0}), Caret{0});
}

TEST(TextHitTest, WordMovementTreatsMarksAndMultiByteLettersAsWord) {
    const std::string text = "caf\xC3\xA9 e\xCC\x81t\xC3\xA9";  // café étè-ish
    const TextLayout layout = lay(text);
    EXPECT_EQ(caret_word_right(layout, text, Caret{0}), Caret{5});
    EXPECT_EQ(caret_word_right(layout, text, Caret{5}), Caret{text.size()});
    EXPECT_EQ(caret_word_left(layout, text, Caret{text.size()}), Caret{6});
}

TEST(TextHitTest, UpAndDownKeepTheGoalColumn) {
    const TextLayout layout = lay("aaaaaa\na\naaaaaa");
    const Caret start{4};
    const double goal = caret_rect(layout, start).x;
    EXPECT_EQ(goal, 4 * a_w);
    auto down = caret_move_lines(layout, start, 1, goal);
    ASSERT_TRUE(down);
    EXPECT_EQ(*down, Caret{8});  // the end of the short line
    auto again = caret_move_lines(layout, *down, 1, goal);
    ASSERT_TRUE(again);
    EXPECT_EQ(*again, Caret{9 + 4});  // back in column 4
    auto two_up = caret_move_lines(layout, *again, -2, goal);
    ASSERT_TRUE(two_up);
    EXPECT_EQ(*two_up, start);
}

TEST(TextHitTest, UpFromTheFirstLineAndDownFromTheLastGoToTheEnds) {
    const TextLayout layout = lay("abc\ndef");
    EXPECT_EQ(*caret_move_lines(layout, Caret{2}, -1, 20), Caret{0});
    EXPECT_EQ(*caret_move_lines(layout, Caret{5}, 1, 0), Caret{7});
    EXPECT_EQ(*caret_move_lines(layout, Caret{5}, PTRDIFF_MAX, 0), Caret{7});
    EXPECT_EQ(*caret_move_lines(layout, Caret{5}, PTRDIFF_MIN, 0), Caret{0});
    auto bad = caret_move_lines(layout, Caret{0}, 1, std::nan(""));
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().code, ErrorCode::invalid_argument);
}

TEST(TextHitTest, DownOntoAWrappedLineEndStaysOnThatLine) {
    const TextLayout layout = lay("aaa bbb\ncc", wrapped_at(40));
    ASSERT_EQ(layout.lines.size(), 3u);
    auto up_caret = caret_move_lines(layout, Caret{10}, -2, 1000);
    ASSERT_TRUE(up_caret);
    EXPECT_EQ(*up_caret, (Caret{4, up}));
}

TEST(TextHitTest, HomeAndEndOfWrappedAndHardLines) {
    const TextLayout layout = lay("aaa bbb\ncc", wrapped_at(40));
    ASSERT_EQ(layout.lines.size(), 3u);
    EXPECT_EQ(caret_end(layout, Caret{1}), (Caret{4, up}));
    EXPECT_EQ(caret_home(layout, Caret{4, up}), Caret{0});
    EXPECT_EQ(caret_home(layout, Caret{6}), Caret{4});
    EXPECT_EQ(caret_end(layout, Caret{4}), Caret{7});
    EXPECT_EQ(caret_home(layout, Caret{10}), Caret{8});
    EXPECT_EQ(caret_end(layout, Caret{8}), Caret{10});
}

TEST(TextHitTest, AMillionGlyphLineIsSearchedNotScanned) {
    const std::string text(1000000, 'a');
    const TextLayout layout = lay(text);
    EXPECT_EQ(hit(layout, 777777 * a_w + 1, 0), Caret{777777});
    EXPECT_EQ(caret_rect(layout, Caret{999999}).x, 999999 * a_w);
    EXPECT_EQ(caret_rect(layout, Caret{1000000}).x, 1000000 * a_w);
    EXPECT_EQ(caret_right(layout, Caret{500000}), Caret{500001});
}

// [SECTION] Invariants over generated text

namespace {

using test::generated_text;

}  // namespace

TEST(TextHitTest, GeneratedTextWalksAndHitsEveryCaretStop) {
    FontFallback fonts = std::move(FontFallback::create({&sans()})).value();
    std::uint32_t seed = 777;
    for (std::uint32_t i = 0; i < 1000; ++i) {
        const std::string text = generated_text(seed);
        TextLayoutOptions o;
        if (i % 3 != 0) o.max_width = i % 3 == 1 ? 30 : 80;
        o.align = static_cast<TextAlign>(i % 5 % 3);
        o.wrap = i % 7 != 0;
        o.ellipsis = i % 2 == 0;
        o.max_lines = i % 11 % 4;
        auto layout = layout_text(fonts, text, size, o);
        ASSERT_TRUE(layout);
        SCOPED_TRACE(testing::Message() << "case " << i << " text '" << text << "'");
        // Right from 0 visits strictly increasing stops to the end; left retraces them.
        std::vector<std::size_t> stops{0};
        while (stops.size() <= text.size() + layout->lines.size()) {
            const std::size_t next = caret_right(*layout, Caret{stops.back()}).index;
            if (next == stops.back()) break;
            ASSERT_GT(next, stops.back());
            stops.push_back(next);
        }
        ASSERT_EQ(stops.back(), layout->truncated ? layout->lines.back().end : text.size());
        for (std::size_t k = stops.size() - 1; k > 0; --k) {
            ASSERT_EQ(caret_left(*layout, Caret{stops[k]}).index, stops[k - 1]);
        }
        // Every stop is where a click on its caret lands.
        for (const std::size_t s : stops) {
            const CaretRect rect = caret_rect(*layout, Caret{s});
            auto back = hit_test(*layout, rect.x, rect.top + rect.height / 2);
            ASSERT_TRUE(back);
            ASSERT_EQ(back->index, s) << "stop " << s;
            ASSERT_EQ(caret_rect(*layout, *back).line, rect.line);
        }
    }
}
