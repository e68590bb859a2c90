// Hit testing and caret navigation on bidirectional lines (the "visual" rules
// of lucid/text/text_hit_test.hpp), over hand-built layouts: every position
// is a sum of whole pixels, so every expectation is exact.
#include <lucid/text/text_hit_test.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

using namespace lucid;

namespace {

constexpr double row = 10;   // line height
constexpr double gap = 5;    // break width
constexpr std::uint8_t ltr = 0, rtl = 1;
constexpr CaretAffinity up = CaretAffinity::upstream;

TextGlyph glyph(std::uint32_t cluster, double x, double advance, std::uint8_t level) {
    TextGlyph g;
    g.x = x;
    g.advance = advance;
    g.cluster = cluster;
    g.glyph = 1;
    g.level = level;
    return g;
}

struct LineSpec {
    std::size_t begin = 0, end = 0;
    std::vector<TextGlyph> glyphs;  // in text order; with `ellipsis`, the last is the ellipsis
    bool rtl = false;
    double x = 0, width = 0, hang = 0;
    bool wrapped = false, ellipsis = false;
};

// A layout of `lines`, one row each; TextLine::bidi from the glyphs' levels.
TextLayout layout_of(const std::vector<LineSpec>& lines, std::size_t text_size) {
    TextLayout layout;
    layout.line_height = row;
    layout.break_width = gap;
    layout.text_size = text_size;
    for (const LineSpec& spec : lines) {
        TextLine line;
        line.begin = spec.begin;
        line.end = spec.end;
        line.first_glyph = static_cast<std::uint32_t>(layout.glyphs.size());
        line.glyph_count = static_cast<std::uint32_t>(spec.glyphs.size());
        line.ellipsis = spec.ellipsis;
        line.wrapped = spec.wrapped;
        line.rtl = spec.rtl;
        line.bidi = std::ranges::any_of(spec.glyphs, [](const TextGlyph& g) { return g.level > 0; });
        line.x = spec.x;
        line.top = static_cast<double>(layout.lines.size()) * row;
        line.baseline = line.top + 8;
        line.width = spec.width;
        line.hang = spec.hang;
        for (TextGlyph g : spec.glyphs) {
            g.y = line.baseline;
            layout.glyphs.push_back(g);
        }
        layout.lines.push_back(line);
        layout.width = std::max(layout.width, spec.width);
    }
    layout.height = static_cast<double>(layout.lines.size()) * row;
    return layout;
}

// Four right-to-left clusters of two bytes, 10 px each: byte 0 is drawn
// rightmost.
TextLayout rtl_line() {
    return layout_of({{.begin = 0,
                       .end = 8,
                       .glyphs = {glyph(0, 30, 10, rtl), glyph(2, 20, 10, rtl), glyph(4, 10, 10, rtl),
                                  glyph(6, 0, 10, rtl)},
                       .rtl = true,
                       .width = 40}},
                     8);
}

// A left-to-right paragraph: "abc" (bytes 0-2), three right-to-left
// clusters of two bytes (3, 5, 7; drawn 7, 5, 3 from x = 30), "de" (9, 10).
TextLayout mixed_line() {
    return layout_of({{.begin = 0,
                       .end = 11,
                       .glyphs = {glyph(0, 0, 10, ltr), glyph(1, 10, 10, ltr), glyph(2, 20, 10, ltr),
                                  glyph(3, 50, 10, rtl), glyph(5, 40, 10, rtl), glyph(7, 30, 10, rtl),
                                  glyph(9, 60, 10, ltr), glyph(10, 70, 10, ltr)},
                       .width = 80}},
                     11);
}

// A right-to-left paragraph of two lines: bytes 0 and 2, a space at 4 that
// hangs at the soft wrap (left of line.x), then bytes 5 and 7. Right aligned
// in 30 px.
TextLayout wrapped_rtl() {
    return layout_of({{.begin = 0,
                       .end = 5,
                       .glyphs = {glyph(0, 20, 10, rtl), glyph(2, 10, 10, rtl), glyph(4, 5, 5, rtl)},
                       .rtl = true,
                       .x = 10,
                       .width = 20,
                       .hang = 5,
                       .wrapped = true},
                      {.begin = 5,
                       .end = 9,
                       .glyphs = {glyph(5, 20, 10, rtl), glyph(7, 10, 10, rtl)},
                       .rtl = true,
                       .x = 10,
                       .width = 20}},
                     9);
}

Caret hit(const TextLayout& layout, double x, double y = row / 2) {
    auto caret = hit_test(layout, x, y);
    EXPECT_TRUE(caret);
    return caret ? *caret : Caret{};
}

double caret_x(const TextLayout& layout, Caret caret) { return caret_rect(layout, caret).x; }

std::vector<TextRect> selection(const TextLayout& layout, std::size_t a, std::size_t b) {
    std::vector<TextRect> rects;
    selection_rects(layout, a, b, rects);
    return rects;
}

// Where repeated moves go from `from`, the start included.
template <class Move>
std::vector<Caret> walk(const TextLayout& layout, Caret from, int steps, Move move) {
    std::vector<Caret> path{from};
    for (int i = 0; i < steps; ++i) path.push_back(move(layout, path.back()));
    return path;
}

}  // namespace

namespace lucid {
void PrintTo(const Caret& c, std::ostream* os) {
    *os << '{' << c.index << (c.affinity == CaretAffinity::upstream ? " upstream}" : "}");
}
bool operator==(const TextRect& a, const TextRect& b) {
    return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}
void PrintTo(const TextRect& r, std::ostream* os) {
    *os << '{' << r.x << ", " << r.y << ", " << r.width << ", " << r.height << '}';
}
}  // namespace lucid

// [SECTION] Caret to position

TEST(TextHitTestBidi, RightToLeftStopsSitAtTheRightEdgeOfTheirCluster) {
    const TextLayout layout = rtl_line();
    EXPECT_EQ(caret_x(layout, Caret{0}), 40.0);
    EXPECT_EQ(caret_x(layout, Caret{2}), 30.0);
    EXPECT_EQ(caret_x(layout, Caret{4}), 20.0);
    EXPECT_EQ(caret_x(layout, Caret{6}), 10.0);
    EXPECT_EQ(caret_x(layout, Caret{8}), 0.0);   // the line's end: its left end
    EXPECT_EQ(caret_x(layout, Caret{3}), 30.0);  // inside a cluster: its start
}

TEST(TextHitTestBidi, AtADirectionBoundaryTheStopFollowsTheClusterAfterIt) {
    const TextLayout layout = mixed_line();
    EXPECT_EQ(caret_x(layout, Caret{2}), 20.0);
    EXPECT_EQ(caret_x(layout, Caret{3}), 60.0);  // before the run: its right end
    EXPECT_EQ(caret_x(layout, Caret{5}), 50.0);
    EXPECT_EQ(caret_x(layout, Caret{7}), 40.0);
    EXPECT_EQ(caret_x(layout, Caret{9}), 60.0);  // after the run: d's left edge
    EXPECT_EQ(caret_x(layout, Caret{11}), 80.0);
}

TEST(TextHitTestBidi, ALigatureIsOneStopAndAMarkWidensNothing) {
    // Right to left: byte 0; a ligature of bytes 2-5 (two characters, 16 px);
    // byte 6 as a base at 2 px and a mark (bytes 8-9) of no advance.
    const TextLayout layout = layout_of({{.begin = 0,
                                          .end = 10,
                                          .glyphs = {glyph(0, 26, 10, rtl), glyph(2, 10, 16, rtl),
                                                     glyph(6, 0, 10, rtl), glyph(6, 2, 0, rtl)},
                                          .rtl = true,
                                          .width = 36}},
                                        10);
    EXPECT_EQ(caret_x(layout, Caret{0}), 36.0);
    EXPECT_EQ(caret_x(layout, Caret{2}), 26.0);
    EXPECT_EQ(caret_x(layout, Caret{4}), 26.0);  // the ligature's second character: its start
    EXPECT_EQ(caret_x(layout, Caret{6}), 10.0);
    EXPECT_EQ(caret_x(layout, Caret{8}), 10.0);  // the mark: its base's cluster
    EXPECT_EQ(caret_x(layout, Caret{10}), 0.0);
    EXPECT_EQ(hit(layout, 19), Caret{2});   // the ligature's right half: before it
    EXPECT_EQ(hit(layout, 17), Caret{6});   // its left half: after it
    EXPECT_EQ(hit(layout, 6), Caret{6});    // the base's right half
    EXPECT_EQ(hit(layout, 4), Caret{10});   // its left half: the line's end
    EXPECT_EQ(caret_visual_left(layout, Caret{4}), Caret{6});
    EXPECT_EQ(caret_visual_right(layout, Caret{8}), Caret{2});
}

TEST(TextHitTestBidi, ARightToLeftLineEndsLeftOfItsHangingSpaces) {
    const TextLayout layout = wrapped_rtl();
    EXPECT_EQ(caret_x(layout, Caret{4}), 10.0);         // before the space: its right edge
    EXPECT_EQ(caret_x(layout, Caret{5, up}), 5.0);      // after it
    EXPECT_EQ(caret_rect(layout, Caret{5, up}).line, 0u);
    EXPECT_EQ(caret_x(layout, Caret{5}), 30.0);         // downstream: the next line's start
    EXPECT_EQ(caret_rect(layout, Caret{5}).line, 1u);
    EXPECT_EQ(caret_x(layout, Caret{9}), 10.0);
}

TEST(TextHitTestBidi, ARightToLeftEllipsisIsOnTheLeftAndTheEndRightOfIt) {
    const TextLayout layout = layout_of({{.begin = 0,
                                          .end = 4,
                                          .glyphs = {glyph(0, 20, 10, rtl), glyph(2, 10, 10, rtl),
                                                     glyph(4, 0, 10, rtl)},
                                          .rtl = true,
                                          .width = 30,
                                          .ellipsis = true}},
                                        8);
    EXPECT_EQ(caret_x(layout, Caret{4}), 10.0);
    EXPECT_EQ(caret_x(layout, Caret{7}), 10.0);  // cut off: the line's end
    EXPECT_EQ(hit(layout, 5), Caret{4});         // on the ellipsis
    EXPECT_EQ(hit(layout, -3), Caret{4});
    EXPECT_EQ(hit(layout, 12), Caret{4});        // the left half of byte 2
    EXPECT_EQ(hit(layout, 16), Caret{2});
    EXPECT_EQ(selection(layout, 0, 8), (std::vector<TextRect>{{0, 0, 30, row}}));
}

TEST(TextHitTestBidi, AnEmptyRightToLeftLineKeepsItsAlignedPlace) {
    const TextLayout layout = layout_of({{.begin = 0, .rtl = true, .x = 30}}, 0);
    EXPECT_EQ(caret_x(layout, Caret{0}), 30.0);
    EXPECT_EQ(hit(layout, 0), Caret{0});
    EXPECT_EQ(hit(layout, 50), Caret{0});
}

// [SECTION] Point to caret

TEST(TextHitTestBidi, TheRightHalfOfARightToLeftClusterIsBeforeIt) {
    const TextLayout layout = rtl_line();
    EXPECT_EQ(hit(layout, 39), Caret{0});
    EXPECT_EQ(hit(layout, 35), Caret{0});  // the middle: the right half
    EXPECT_EQ(hit(layout, 34), Caret{2});
    EXPECT_EQ(hit(layout, 29), Caret{2});
    EXPECT_EQ(hit(layout, 21), Caret{4});
    EXPECT_EQ(hit(layout, 4), Caret{8});
}

TEST(TextHitTestBidi, PastARightToLeftLineRightIsItsStartAndLeftItsEnd) {
    const TextLayout layout = rtl_line();
    EXPECT_EQ(hit(layout, 40), Caret{0});
    EXPECT_EQ(hit(layout, 1000), Caret{0});
    EXPECT_EQ(hit(layout, -1), Caret{8});
    const TextLayout wrapped = wrapped_rtl();
    EXPECT_EQ(hit(wrapped, 0), (Caret{5, up}));  // left of the hanging space: upstream
    EXPECT_EQ(hit(wrapped, 6), (Caret{5, up}));  // its left half
    EXPECT_EQ(hit(wrapped, 8), Caret{4});        // its right half
    EXPECT_EQ(hit(wrapped, 50), Caret{0});
    EXPECT_EQ(hit(wrapped, 50, row + 1), Caret{5});
    EXPECT_EQ(hit(wrapped, 0, row + 1), Caret{9});
}

TEST(TextHitTestBidi, EveryStopOfARightToLeftLineIsWhereAClickOnItLands) {
    for (const TextLayout& layout : {rtl_line(), wrapped_rtl()}) {
        for (const Caret stop : {Caret{0}, Caret{2}, Caret{4}, Caret{5, up}, Caret{5}, Caret{6}, Caret{7},
                                 Caret{8}, Caret{9}}) {
            if (stop.index > layout.text_size) continue;
            const CaretRect rect = caret_rect(layout, stop);
            const Caret back = hit(layout, rect.x, rect.top + rect.height / 2);
            EXPECT_EQ(caret_rect(layout, back).x, rect.x) << stop.index;
            EXPECT_EQ(caret_rect(layout, back).line, rect.line) << stop.index;
        }
    }
}

TEST(TextHitTestBidi, MixedLineHitsByEachClustersDirection) {
    const TextLayout layout = mixed_line();
    EXPECT_EQ(hit(layout, -1), Caret{0});
    EXPECT_EQ(hit(layout, 14), Caret{1});
    EXPECT_EQ(hit(layout, 25), Caret{3});   // c's right half: after c
    EXPECT_EQ(hit(layout, 31), Caret{9});   // byte 7's left half: after it
    EXPECT_EQ(hit(layout, 38), Caret{7});
    EXPECT_EQ(hit(layout, 41), Caret{7});   // byte 5's left half
    EXPECT_EQ(hit(layout, 52), Caret{5});   // byte 3's left half
    EXPECT_EQ(hit(layout, 55), Caret{3});
    EXPECT_EQ(hit(layout, 62), Caret{9});
    EXPECT_EQ(hit(layout, 76), Caret{11});
    EXPECT_EQ(hit(layout, 85), Caret{11});
}

TEST(TextHitTestBidi, ALeftToRightParagraphStartingRightToLeftStartsOnTheLeft) {
    // Bytes 0, 2, 4 right to left (drawn 4, 2, 0), then 6, 7, 8.
    const TextLayout layout = layout_of({{.begin = 0,
                                          .end = 9,
                                          .glyphs = {glyph(0, 20, 10, rtl), glyph(2, 10, 10, rtl),
                                                     glyph(4, 0, 10, rtl), glyph(6, 30, 10, ltr),
                                                     glyph(7, 40, 10, ltr), glyph(8, 50, 10, ltr)},
                                          .width = 60}},
                                        9);
    EXPECT_EQ(hit(layout, -5), Caret{0});
    EXPECT_EQ(caret_x(layout, Caret{0}), 30.0);
    EXPECT_EQ(hit(layout, 3), Caret{6});  // byte 4's left half: after it
    EXPECT_EQ(hit(layout, 100), Caret{9});
}

TEST(TextHitTestBidi, InAGapBetweenClustersTheNearerOneIsHit) {
    // Byte 0 left to right at 0-10, byte 1 right to left at 30-40.
    const TextLayout layout =
        layout_of({{.begin = 0, .end = 3, .glyphs = {glyph(0, 0, 10, ltr), glyph(1, 30, 10, rtl)}, .width = 40}}, 3);
    EXPECT_EQ(hit(layout, 12), Caret{1});  // nearer byte 0: its right half
    EXPECT_EQ(hit(layout, 27), Caret{3});  // nearer byte 1: its left half, after it
}

TEST(TextHitTestBidi, VerticalMovesHitBidiLinesByTheGoal) {
    const TextLayout layout = wrapped_rtl();
    const double goal = caret_x(layout, Caret{7});
    EXPECT_EQ(goal, 20.0);
    auto above = caret_move_lines(layout, Caret{7}, -1, goal);
    ASSERT_TRUE(above);
    EXPECT_EQ(*above, Caret{2});  // x = 20: the left half of byte 0
    auto below = caret_move_lines(layout, Caret{2}, 1, 31);
    ASSERT_TRUE(below);
    EXPECT_EQ(*below, Caret{5});
}

// [SECTION] Selection

TEST(TextHitTestBidi, ARightToLeftRangeIsOneRectangle) {
    const TextLayout layout = rtl_line();
    EXPECT_EQ(selection(layout, 2, 6), (std::vector<TextRect>{{10, 0, 20, row}}));
    EXPECT_EQ(selection(layout, 8, 0), (std::vector<TextRect>{{0, 0, 40, row}}));
    EXPECT_EQ(selection(layout, 3, 5), (std::vector<TextRect>{{20, 0, 10, row}}));  // snapped to 2 and 4
}

TEST(TextHitTestBidi, AMixedRangeIsOneRectanglePerVisualRun) {
    const TextLayout layout = mixed_line();
    // b, c and bytes 3, 5: x 10-30 and 40-60 (byte 7, at 30-40, is not selected).
    EXPECT_EQ(selection(layout, 1, 7), (std::vector<TextRect>{{10, 0, 20, row}, {40, 0, 20, row}}));
    // An end inside a cluster snaps back to its start: byte 5's is left out.
    EXPECT_EQ(selection(layout, 1, 6), (std::vector<TextRect>{{10, 0, 20, row}, {50, 0, 10, row}}));
    // c, the whole run and d: touching pieces merge.
    EXPECT_EQ(selection(layout, 2, 10), (std::vector<TextRect>{{20, 0, 50, row}}));
    EXPECT_EQ(selection(layout, 4, 8), (std::vector<TextRect>{{40, 0, 20, row}}));  // snapped to 3 and 7
    EXPECT_EQ(selection(layout, 0, 11), (std::vector<TextRect>{{0, 0, 80, row}}));
}

TEST(TextHitTestBidi, PastARightToLeftLineTheBreakIsOnTheLeft) {
    // Two right-to-left lines, a hard break at byte 4, right aligned in 30 px.
    const TextLayout layout =
        layout_of({{.begin = 0,
                    .end = 4,
                    .glyphs = {glyph(0, 20, 10, rtl), glyph(2, 10, 10, rtl)},
                    .rtl = true,
                    .x = 10,
                    .width = 20},
                   {.begin = 5,
                    .end = 9,
                    .glyphs = {glyph(5, 20, 10, rtl), glyph(7, 10, 10, rtl)},
                    .rtl = true,
                    .x = 10,
                    .width = 20}},
                  9);
    EXPECT_EQ(selection(layout, 2, 9), (std::vector<TextRect>{{5, 0, 15, row}, {10, row, 20, row}}));
    EXPECT_EQ(selection(layout, 4, 7), (std::vector<TextRect>{{5, 0, gap, row}, {20, row, 10, row}}));
}

TEST(TextHitTestBidi, PastAMixedLeftToRightLineTheBreakIsOnTheRight) {
    TextLayout layout = mixed_line();
    layout.lines.push_back({});
    layout.lines.back().begin = layout.lines.back().end = 12;
    layout.lines.back().top = row;
    layout.text_size = 12;
    EXPECT_EQ(selection(layout, 5, 12), (std::vector<TextRect>{{30, 0, 20, row}, {60, 0, 20 + gap, row}}));
}

TEST(TextHitTestBidi, ASelectionAcrossARightToLeftWrapCoversTheHangingSpace) {
    const TextLayout layout = wrapped_rtl();
    EXPECT_EQ(selection(layout, 2, 9), (std::vector<TextRect>{{5, 0, 15, row}, {10, row, 20, row}}));
    EXPECT_EQ(selection(layout, 5, 7), (std::vector<TextRect>{{20, row, 10, row}}));
}

// [SECTION] Caret movement

TEST(TextHitTestBidi, VisualMovesOnARightToLeftLineGoAgainstTheText) {
    const TextLayout layout = rtl_line();
    EXPECT_EQ(walk(layout, Caret{0}, 5, caret_visual_left),
              (std::vector<Caret>{{0}, {2}, {4}, {6}, {8}, {8}}));
    EXPECT_EQ(walk(layout, Caret{8}, 5, caret_visual_right),
              (std::vector<Caret>{{8}, {6}, {4}, {2}, {0}, {0}}));
    // The logical moves stay in text order.
    EXPECT_EQ(caret_left(layout, Caret{2}), Caret{0});
    EXPECT_EQ(caret_right(layout, Caret{2}), Caret{4});
}

TEST(TextHitTestBidi, VisualMovesOnAMixedLineVisitStopsLeftToRight) {
    const TextLayout layout = mixed_line();
    // x: 0 10 20 | 40 50 60 | 70 80. At x = 60 (bytes 3 and 9) each move
    // takes the stop nearer in the text.
    EXPECT_EQ(walk(layout, Caret{0}, 8, caret_visual_right),
              (std::vector<Caret>{{0}, {1}, {2}, {7}, {5}, {3}, {10}, {11}, {11}}));
    EXPECT_EQ(walk(layout, Caret{11}, 8, caret_visual_left),
              (std::vector<Caret>{{11}, {10}, {9}, {5}, {7}, {2}, {1}, {0}, {0}}));
    EXPECT_EQ(caret_right(layout, Caret{2}), Caret{3});
}

TEST(TextHitTestBidi, VisualMovesCrossLinesByTheParagraphsDirection) {
    const TextLayout layout = wrapped_rtl();
    // Left in a right-to-left paragraph: forward in the text, to the hanging
    // space's end on line 0 (upstream), then the next line's start.
    EXPECT_EQ(walk(layout, Caret{0}, 7, caret_visual_left),
              (std::vector<Caret>{{0}, {2}, {4}, {5, up}, {5}, {7}, {9}, {9}}));
    EXPECT_EQ(walk(layout, Caret{9}, 7, caret_visual_right),
              (std::vector<Caret>{{9}, {7}, {5}, {5, up}, {4}, {2}, {0}, {0}}));
}

TEST(TextHitTestBidi, AnEmptyRightToLeftLineMovesVisuallyToo) {
    // "AB", an empty line, "CD": all right to left, right aligned in 30 px.
    const TextLayout layout = layout_of({{.begin = 0,
                                          .end = 4,
                                          .glyphs = {glyph(0, 20, 10, rtl), glyph(2, 10, 10, rtl)},
                                          .rtl = true,
                                          .x = 10,
                                          .width = 20},
                                         {.begin = 5, .end = 5, .rtl = true, .x = 30},
                                         {.begin = 6,
                                          .end = 10,
                                          .glyphs = {glyph(6, 20, 10, rtl), glyph(8, 10, 10, rtl)},
                                          .rtl = true,
                                          .x = 10,
                                          .width = 20}},
                                        10);
    EXPECT_EQ(caret_x(layout, Caret{5}), 30.0);
    EXPECT_EQ(caret_visual_left(layout, Caret{5}), Caret{6});
    EXPECT_EQ(caret_visual_right(layout, Caret{5}), Caret{4});
    EXPECT_EQ(caret_visual_left(layout, Caret{4}), Caret{5});
    EXPECT_EQ(caret_visual_right(layout, Caret{6}), Caret{5});
}

TEST(TextHitTestBidi, OnLevelZeroLinesVisualMovesAreTheLogicalOnes) {
    // "ab", a hard break, "cd" wrapped after a hanging space, "ef".
    const TextLayout layout = layout_of({{.begin = 0,
                                          .end = 2,
                                          .glyphs = {glyph(0, 0, 10, ltr), glyph(1, 10, 10, ltr)},
                                          .width = 20},
                                         {.begin = 3,
                                          .end = 6,
                                          .glyphs = {glyph(3, 0, 10, ltr), glyph(4, 10, 10, ltr),
                                                     glyph(5, 20, 5, ltr)},
                                          .width = 20,
                                          .hang = 5,
                                          .wrapped = true},
                                         {.begin = 6,
                                          .end = 8,
                                          .glyphs = {glyph(6, 0, 10, ltr), glyph(7, 10, 10, ltr)},
                                          .width = 20}},
                                        8);
    for (const Caret c : {Caret{0}, Caret{1}, Caret{2}, Caret{3}, Caret{5}, Caret{6, up}, Caret{6}, Caret{7},
                          Caret{8}}) {
        EXPECT_EQ(caret_visual_left(layout, c), caret_left(layout, c)) << c.index;
        EXPECT_EQ(caret_visual_right(layout, c), caret_right(layout, c)) << c.index;
    }
}
