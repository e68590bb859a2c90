// TextArea through the event API: wrapping at the viewport's width, Enter,
// Up/Down/PageUp/PageDown by lines of the layout (keeping the column),
// Home/End on wrapped lines, vertical scrolling by caret, wheel and
// scrollbar, multi-line selection by mouse, dirty tracking, and pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/text_area.hpp>

namespace lucid {
namespace {

using test::WidgetHarness;
using widgets::TextArea;

const ui::Node& node_of(WidgetHarness& h, ui::NodeId id) { return *h.ctx.tree().get(id); }

// The layout of the whole text at the viewport's width: what the widget's
// lines, carets and windows must agree with.
TextLayout whole(WidgetHarness& h, const TextArea& a) {
    const float width = node_of(h, a.viewport()).rect.width;
    return layout_text(h.ui_fonts, a.text(), h.ctx.theme().font(ui::FontRoleName::body).size_px, {.max_width = width})
        .value();
}

// Absolute point of the caret stop `caret` (middle of its line), as drawn last.
std::pair<float, float> stop_point(WidgetHarness& h, const TextArea& a, Caret caret) {
    const ui::Node& v = node_of(h, a.viewport());
    const CaretRect r = caret_rect(whole(h, a), caret);
    return {static_cast<float>(v.abs_x - a.scroll_x() + r.x),
            static_cast<float>(v.abs_y - a.scroll_y() + r.top + r.height / 2)};
}

std::string numbered_lines(int count) {
    std::string text;
    for (int i = 0; i < count; ++i) text += (i ? "\n" : "") + std::string("line ") + std::to_string(i);
    return text;
}

constexpr const char* paragraph =
    "A text area wraps its text at the width of its viewport, and the caret moves by the lines that "
    "wrapping made, keeping its column where it can.";

TEST(WidgetTextArea, WrapsAtTheViewportWidth) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), paragraph);
    h.frame();
    const ui::Node& v = node_of(h, area.viewport());
    const ui::Theme& th = h.ctx.theme();
    // The fixed area: its viewport is the box less padding, gap and scrollbar.
    EXPECT_FLOAT_EQ(v.rect.width, TextArea::default_width - 2 * th.padding - th.padding / 2 - th.scrollbar_width);
    EXPECT_FLOAT_EQ(v.rect.height, TextArea::default_height - 2 * th.padding);
    const auto expected =
        layout_text(h.ui_fonts, paragraph, th.font(ui::FontRoleName::body).size_px, {.max_width = v.rect.width})
            .value();
    ASSERT_GT(expected.lines.size(), 2u);
    const TextLayout& drawn = node_of(h, area.text_node()).text_layout;
    ASSERT_EQ(area.lines().size(), expected.lines.size());
    ASSERT_EQ(drawn.lines.size(), expected.lines.size());
    for (std::size_t i = 0; i < expected.lines.size(); ++i) {
        EXPECT_EQ(area.lines().line(i).begin, expected.lines[i].begin);
        EXPECT_EQ(area.lines().line(i).end, expected.lines[i].end);
        EXPECT_EQ(drawn.lines[i].begin, expected.lines[i].begin);
    }
    // A wider area rewraps, and the widget's copy follows in the same frame.
    ASSERT_TRUE(area.set_size(ui::Size::px(500), ui::Size::px(160)));
    h.frame();
    EXPECT_EQ(area.lines().size(), node_of(h, area.text_node()).text_layout.lines.size());
    EXPECT_LT(area.lines().size(), expected.lines.size());
    // A grown (not fixed) area works the same way, from its laid-out size.
    ASSERT_TRUE(area.set_size(ui::Size::percent(50), ui::Size::px(160)));
    h.frame();
    const TextLayout& grown = node_of(h, area.text_node()).text_layout;
    EXPECT_EQ(area.lines().size(), grown.lines.size());
    EXPECT_EQ(area.view_layout().width, grown.width);
}

TEST(WidgetTextArea, EnterInsertsALineBreak) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root());
    int changes = 0;
    area.on_change = [&](std::string_view) { ++changes; };
    h.frame();
    h.click(h.center(area.node()).first, h.center(area.node()).second);
    EXPECT_EQ(h.ctx.input().focused(), area.node());
    h.type("one");
    h.key(ui::Key::enter);
    h.type("two");
    EXPECT_EQ(area.text(), "one\ntwo");
    EXPECT_EQ(area.caret(), 7u);
    EXPECT_EQ(area.lines().size(), 2u);
    EXPECT_EQ(changes, 7);
    h.key(ui::Key::z, ui::mod_control);  // the typed "two"
    EXPECT_EQ(area.text(), "one\n");
    h.key(ui::Key::backspace);  // the line break, one step
    EXPECT_EQ(area.text(), "one");
}

TEST(WidgetTextArea, UpAndDownKeepTheColumn) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), "a longer first line\nab\nanother longer line");
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(area.node()));
    ASSERT_TRUE(area.select(10, 10));  // after "a longer f"
    const double goal = area.caret_rect_of(Caret{10}).x;
    EXPECT_EQ(goal, caret_rect(whole(h, area), Caret{10}).x);
    h.key(ui::Key::down);
    EXPECT_EQ(area.caret(), 22u);  // the end of "ab"
    h.key(ui::Key::down);
    // Back to the column of the first line: the stop nearest the goal x.
    const Caret expected = caret_move_lines(whole(h, area), Caret{10}, 2, goal).value();
    EXPECT_EQ(area.caret(), expected.index);
    EXPECT_GT(area.caret(), 23u + 5);
    h.key(ui::Key::up, ui::mod_shift);
    h.key(ui::Key::up, ui::mod_shift);
    EXPECT_EQ(area.caret(), 10u);
    EXPECT_EQ(area.anchor(), expected.index);
    h.key(ui::Key::up);  // past the first line: the start
    EXPECT_EQ(area.caret(), 0u);
    h.key(ui::Key::end, ui::mod_control);
    EXPECT_EQ(area.caret(), area.text().size());
    h.key(ui::Key::home, ui::mod_control);
    EXPECT_EQ(area.caret(), 0u);
}

TEST(WidgetTextArea, HomeAndEndWorkOnWrappedLines) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), paragraph);
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(area.node()));
    const TextLayout full = whole(h, area);
    const TextLine& second = full.lines[1];
    ASSERT_TRUE(second.wrapped);
    ASSERT_TRUE(area.select(second.begin + 3, second.begin + 3));
    h.key(ui::Key::end);
    EXPECT_EQ(area.caret(), second.end);
    h.frame();
    // Drawn at the end of the second line (upstream), not the start of the third.
    const CaretRect end_of_second = area.caret_rect_of(Caret{second.end, CaretAffinity::upstream});
    const CaretRect expected_end = caret_rect(full, Caret{second.end, CaretAffinity::upstream});
    EXPECT_EQ(end_of_second.x, expected_end.x);
    EXPECT_EQ(end_of_second.top, expected_end.top);
    EXPECT_EQ(end_of_second.line, 1u);
    EXPECT_FLOAT_EQ(node_of(h, area.caret_node()).rect.y, static_cast<float>(end_of_second.top));
    EXPECT_FLOAT_EQ(node_of(h, area.caret_node()).rect.x, static_cast<float>(end_of_second.x));
    h.key(ui::Key::home);
    EXPECT_EQ(area.caret(), second.begin);
}

TEST(WidgetTextArea, CaretStaysVisibleWhileScrolling) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), numbered_lines(40));
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(area.node()));
    const float view = node_of(h, area.viewport()).rect.height;
    const float lh = area.line_height();
    ASSERT_GT(area.content_height(), view);
    h.key(ui::Key::end, ui::mod_control);
    EXPECT_FLOAT_EQ(area.scroll_y(), static_cast<float>(area.content_height()) - view);
    h.frame();
    const auto caret_inside = [&] {
        const ui::Node& c = node_of(h, area.caret_node());
        const ui::Node& v = node_of(h, area.viewport());
        return c.abs_y >= v.abs_y - 1e-3 && c.abs_y + c.rect.height <= v.abs_y + v.rect.height + 1e-3;
    };
    EXPECT_TRUE(caret_inside());
    // Up inside the view does not scroll; past its top it scrolls by the line.
    const float bottom_scroll = area.scroll_y();
    h.key(ui::Key::up);
    EXPECT_EQ(area.scroll_y(), bottom_scroll);
    const auto visible_lines = static_cast<int>(std::floor(view / lh));
    for (int i = 0; i < visible_lines + 3; ++i) {
        h.key(ui::Key::up);
        h.frame();
        EXPECT_TRUE(caret_inside()) << "after " << i + 2 << " lines up";
    }
    EXPECT_LT(area.scroll_y(), bottom_scroll);
    // PageUp/PageDown move by the lines that fit.
    const std::size_t line_before = area.caret_rect_of(Caret{area.caret()}).line;
    h.key(ui::Key::page_up);
    EXPECT_EQ(area.caret_rect_of(Caret{area.caret()}).line, line_before - visible_lines);
    h.frame();
    EXPECT_TRUE(caret_inside());
    h.key(ui::Key::page_down, ui::mod_shift);
    EXPECT_EQ(area.caret_rect_of(Caret{area.caret()}).line, line_before);
    h.key(ui::Key::home, ui::mod_control);
    EXPECT_EQ(area.scroll_y(), 0.0f);
}

TEST(WidgetTextArea, WheelAndScrollbarScrollTheView) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), numbered_lines(40));
    h.frame();
    const float lh = area.line_height();
    const auto [cx, cy] = h.center(area.viewport());
    h.scroll(cx, cy, -1);  // one wheel step down
    EXPECT_FLOAT_EQ(area.scroll_y(), TextArea::wheel_lines * lh);
    h.frame();
    EXPECT_FLOAT_EQ(node_of(h, area.viewport()).box.scroll_y, area.scroll_y());
    // The bar shows it.
    const float view = node_of(h, area.viewport()).rect.height;
    EXPECT_DOUBLE_EQ(area.scrollbar().content(), area.content_height());
    EXPECT_DOUBLE_EQ(area.scrollbar().viewport(), view);
    EXPECT_DOUBLE_EQ(area.scrollbar().position(), area.scroll_y());
    // Scrolling never passes the ends.
    for (int i = 0; i < 50; ++i) h.scroll(cx, cy, -1);
    EXPECT_FLOAT_EQ(area.scroll_y(), static_cast<float>(area.content_height()) - view);
    for (int i = 0; i < 50; ++i) h.scroll(cx, cy, 1);
    EXPECT_EQ(area.scroll_y(), 0.0f);
    // Dragging the thumb down to the bottom of the track scrolls to the end.
    h.frame();
    const ui::Node& thumb = node_of(h, area.scrollbar().thumb());
    const ui::Node& track = node_of(h, area.scrollbar().node());
    const float tx = static_cast<float>(thumb.abs_x + thumb.rect.width / 2);
    const float ty = static_cast<float>(thumb.abs_y + thumb.rect.height / 2);
    h.drag(tx, ty, tx, static_cast<float>(track.abs_y + track.rect.height) + 50);
    EXPECT_FLOAT_EQ(area.scroll_y(), static_cast<float>(area.content_height()) - view);
    // Text that fits does not take the wheel: the event goes to the parent.
    TextArea& small = h.ctx.make<TextArea>(h.ctx.root(), "short");
    h.frame();
    const auto [sx, sy] = h.center(small.viewport());
    h.scroll(sx, sy, -1);
    EXPECT_EQ(small.scroll_y(), 0.0f);
}

TEST(WidgetTextArea, MouseSelectsAcrossLines) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), "first line\nsecond line\nthird line");
    h.frame();
    // 0 first line 10 \n 11 second line 22 \n 23 third line 33
    const auto [x0, y0] = stop_point(h, area, Caret{6});
    const auto [x1, y1] = stop_point(h, area, Caret{29});
    h.drag(x0, y0, x1, y1);
    EXPECT_EQ(area.selected_text(), "line\nsecond line\nthird ");
    h.frame();
    ASSERT_EQ(area.highlight().shown(), 3u);  // one rect per line, behind the text
    std::vector<TextRect> rects;
    selection_rects(whole(h, area), 6, 29, rects);
    for (std::size_t i = 0; i < rects.size(); ++i) {
        const ui::Node& r = node_of(h, area.highlight().nodes()[i]);
        EXPECT_FLOAT_EQ(r.rect.x, static_cast<float>(rects[i].x));
        EXPECT_FLOAT_EQ(r.rect.y, static_cast<float>(rects[i].y));
        EXPECT_FLOAT_EQ(r.rect.width, static_cast<float>(rects[i].width));
    }
    // Triple click: the line under the pointer.
    const auto [mx, my] = stop_point(h, area, Caret{14});
    h.ctx.handle(ui::PointerButtonEvent{mx, my, ui::PointerButton::left, true, ui::mod_none, 3});
    h.release(mx, my);
    EXPECT_EQ(area.selected_text(), "second line");
    // A click on the second line places the caret there.
    h.click(mx, my);
    EXPECT_EQ(area.caret(), 14u);
}

TEST(WidgetTextArea, LongSelectionsOnlyHighlightVisibleLines) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), numbered_lines(500));
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(area.node()));
    h.key(ui::Key::a, ui::mod_control);
    h.frame();
    const float view = node_of(h, area.viewport()).rect.height;
    const auto visible = static_cast<std::size_t>(std::ceil(view / area.line_height())) + 1;
    EXPECT_LE(area.highlight().shown(), visible);
    EXPECT_GT(area.highlight().shown(), 0u);
    EXPECT_LE(area.highlight().nodes().size(), visible);
    // Scrolled to the top by the wheel: the rects there are made from the same nodes.
    const auto [cx, cy] = h.center(area.viewport());
    for (int i = 0; i < 200; ++i) h.scroll(cx, cy, 1);
    h.frame();
    EXPECT_EQ(area.scroll_y(), 0.0f);
    EXPECT_LE(area.highlight().nodes().size(), visible);
    EXPECT_FLOAT_EQ(node_of(h, area.highlight().nodes()[0]).rect.y, 0.0f);
}

TEST(WidgetTextArea, EditsNonAsciiByCluster) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root());
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(area.node()));
    h.type("n\xCC\x83o");  // ñ as n + U+0303, o
    h.key(ui::Key::enter);
    h.type("\xE6\x97\xA5");  // 日
    EXPECT_EQ(area.text().size(), 8u);
    h.key(ui::Key::up);  // to line 0, near x of the end of 日
    h.key(ui::Key::home);
    h.key(ui::Key::right);
    EXPECT_EQ(area.caret(), 3u);  // past n + U+0303 in one step
    h.key(ui::Key::backspace);
    EXPECT_EQ(area.text(), "o\n\xE6\x97\xA5");
    h.key(ui::Key::down);
    h.key(ui::Key::end);
    h.key(ui::Key::backspace);
    EXPECT_EQ(area.text(), "o\n");
}

TEST(WidgetTextArea, CaretMoveRepaintsTheCaretOnly) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), "two\nlines");
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(area.node()));
    h.frame();
    EXPECT_FALSE(h.frame());
    const std::uint64_t text_paints = node_of(h, area.text_node()).paint_count;
    h.key(ui::Key::up);
    EXPECT_TRUE(h.frame());
    // The caret only moved: its instances are translated, nothing repaints.
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().translated, 1u);
    EXPECT_LE(h.ctx.ui().stats().layout_calls, 2u);  // the viewport (a boundary) and the caret
    EXPECT_EQ(node_of(h, area.text_node()).paint_count, text_paints);
}

TEST(WidgetTextArea, SizesAreValidated) {
    WidgetHarness h;
    TextArea& area = h.ctx.make<TextArea>(h.ctx.root(), "x");
    EXPECT_FALSE(area.set_size(ui::Size::px(-1), ui::Size::px(10)));
    EXPECT_FALSE(area.set_size(ui::Size::px(10), ui::Size::px(std::nanf(""))));
    h.frame();
    EXPECT_FLOAT_EQ(node_of(h, area.node()).rect.width, TextArea::default_width);
    EXPECT_FLOAT_EQ(node_of(h, area.node()).rect.height, TextArea::default_height);
}

class WidgetTextAreaGl : public test::WidgetGlTest {};

TEST_F(WidgetTextAreaGl, SelectionScrollbarAndClipping) {
    WidgetHarness h(360, 200);
    const ui::NodeId column = h.ctx.tree().create().value();
    ASSERT_TRUE(h.ctx.tree().append_child(h.ctx.root(), column));
    ASSERT_TRUE(h.ctx.tree().set_padding(column, ui::Edges::all(10)));
    TextArea& area = h.ctx.make<TextArea>(column, std::string(paragraph) + "\n" + numbered_lines(12));
    area.set_font(ui::FontRoleName::code);
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(area.node()));
    ASSERT_TRUE(area.select(2, 60));  // across the first two wrapped lines
    const test::WidgetImage image = render_widgets(h, 360, 200, "widget_text_area");

    const ui::Theme& th = h.ctx.theme();
    ASSERT_GE(area.highlight().shown(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const ui::Node& r = node_of(h, area.highlight().nodes()[i]);
        const int x = static_cast<int>(std::ceil(r.abs_x)) + 1, y = static_cast<int>(std::ceil(r.abs_y));
        EXPECT_LE(test::color_distance(image.at(x, y), th.color(ui::ColorRole::selection)), 1) << "rect " << i;
    }
    // The scrollbar's thumb is drawn in its colour (over the track's field colour).
    const ui::Node& thumb = node_of(h, area.scrollbar().thumb());
    const Rgba8 bar = th.color(ui::ColorRole::scrollbar), field = th.color(ui::ColorRole::field);
    const Rgba8 seen = image.at(static_cast<int>(thumb.abs_x + thumb.rect.width / 2),
                                static_cast<int>(thumb.abs_y + thumb.rect.height / 2));
    const auto over = [&](int c, int b) { return (c * bar.a + b * (255 - bar.a) + 127) / 255; };
    EXPECT_LE(test::color_distance(seen, {static_cast<std::uint8_t>(over(bar.r, field.r)),
                                          static_cast<std::uint8_t>(over(bar.g, field.g)),
                                          static_cast<std::uint8_t>(over(bar.b, field.b)), 255}),
              2);
    // Clipping: below the viewport, inside the padding, only the field's fill.
    const ui::Node& v = node_of(h, area.viewport());
    const ui::Node& box = node_of(h, area.node());
    for (int y = static_cast<int>(v.abs_y + v.rect.height) + 1; y < static_cast<int>(box.abs_y + box.rect.height) - 3; ++y) {
        for (int x = static_cast<int>(v.abs_x) + 4; x < static_cast<int>(v.abs_x + v.rect.width); ++x) {
            EXPECT_LE(test::color_distance(image.at(x, y), field), 1) << x << "," << y;
        }
    }
}

}  // namespace
}  // namespace lucid
