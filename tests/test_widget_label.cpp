// Label: wrapping, max lines and ellipsis sizes against layout_text itself;
// dirty tracking (one label's new text repaints that label only; an idle
// frame does nothing); selection by drag, double click and Ctrl+A, copied
// through the Platform; the highlight follows a rewrap; pixels.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/label.hpp>

namespace lucid {
namespace {

using test::WidgetHarness;
using widgets::Label;

// A column of fixed width (and height: a relayout boundary) under the root.
ui::NodeId make_column(WidgetHarness& h, float width, float height = 400) {
    ui::NodeTree& t = h.ctx.tree();
    const ui::NodeId column = t.create().value();
    EXPECT_TRUE(t.append_child(t.root(), column));
    EXPECT_TRUE(t.set_direction(column, ui::Direction::column));
    EXPECT_TRUE(t.set_width(column, ui::Size::px(width)));
    EXPECT_TRUE(t.set_height(column, ui::Size::px(height)));
    return column;
}

const ui::Node& node_of(WidgetHarness& h, ui::NodeId id) { return *h.ctx.tree().get(id); }

float body_size(WidgetHarness& h) { return h.ctx.theme().font(ui::FontRoleName::body).size_px; }

// The x of the caret stop before byte `index`, in absolute coordinates.
float stop_x(WidgetHarness& h, const Label& label, std::size_t index) {
    const ui::Node& t = node_of(h, label.text_node());
    return static_cast<float>(t.abs_x + caret_rect(t.text_layout, Caret{index}).x);
}

float line_middle(WidgetHarness& h, const Label& label, std::size_t line) {
    const ui::Node& t = node_of(h, label.text_node());
    return static_cast<float>(t.abs_y + (line + 0.5) * t.text_layout.line_height);
}

constexpr const char* long_text = "The quick brown fox jumps over the lazy dog, twice over.";

TEST(WidgetLabel, WrapsAtTheWidthItIsGiven) {
    WidgetHarness h;
    const ui::NodeId column = make_column(h, 120);
    Label& label = h.ctx.make<Label>(column, long_text);
    h.frame();
    const auto expected = layout_text(h.ui_fonts, long_text, body_size(h), {.max_width = 120.0}).value();
    ASSERT_GT(expected.lines.size(), 2u);
    const ui::Node& t = node_of(h, label.text_node());
    EXPECT_EQ(t.text_layout.lines.size(), expected.lines.size());
    EXPECT_FLOAT_EQ(t.rect.height, static_cast<float>(expected.height));
    EXPECT_FLOAT_EQ(node_of(h, label.node()).rect.height, static_cast<float>(expected.height));
    EXPECT_LE(node_of(h, label.node()).rect.width, 120.0f);
    EXPECT_FLOAT_EQ(t.rect.width, static_cast<float>(expected.width));
}

TEST(WidgetLabel, WithoutWrappingItIsOneLine) {
    WidgetHarness h;
    const ui::NodeId column = make_column(h, 120);
    Label& label = h.ctx.make<Label>(column, long_text);
    label.set_wrap(false);
    h.frame();
    const auto natural = measure_text(h.ui_fonts, long_text, body_size(h)).value();
    const ui::Node& t = node_of(h, label.text_node());
    ASSERT_EQ(t.text_layout.lines.size(), 1u);
    EXPECT_DOUBLE_EQ(t.text_layout.width, natural.width);
    EXPECT_FLOAT_EQ(t.rect.height, static_cast<float>(natural.height));
}

TEST(WidgetLabel, MaxLinesWithEllipsis) {
    WidgetHarness h;
    const ui::NodeId column = make_column(h, 120);
    Label& label = h.ctx.make<Label>(column, long_text);
    label.set_max_lines(2);
    label.set_ellipsis(true);
    h.frame();
    const auto expected =
        layout_text(h.ui_fonts, long_text, body_size(h), {.max_width = 120.0, .max_lines = 2, .ellipsis = true})
            .value();
    const ui::Node& t = node_of(h, label.text_node());
    ASSERT_EQ(t.text_layout.lines.size(), 2u);
    EXPECT_TRUE(t.text_layout.truncated);
    EXPECT_TRUE(t.text_layout.lines[1].ellipsis);
    EXPECT_DOUBLE_EQ(t.text_layout.lines[1].width, expected.lines[1].width);
    EXPECT_LE(t.text_layout.lines[1].width, 120.0);
    EXPECT_FLOAT_EQ(node_of(h, label.node()).rect.height, static_cast<float>(2 * t.text_layout.line_height));
    // Without the ellipsis, a single line that does not wrap is cut at the width.
    label.set_max_lines(0);
    label.set_wrap(false);
    h.frame();
    ASSERT_EQ(node_of(h, label.text_node()).text_layout.lines.size(), 1u);
    EXPECT_TRUE(node_of(h, label.text_node()).text_layout.lines[0].ellipsis);
}

TEST(WidgetLabel, ChangingOneLabelRepaintsThatLabelOnly) {
    WidgetHarness h;
    const ui::NodeId column = make_column(h, 300, 590);
    std::vector<Label*> labels;
    for (int i = 0; i < 30; ++i) labels.push_back(&h.ctx.make<Label>(column, "Row " + std::to_string(i)));
    h.frame();
    // Idle: nothing laid out, nothing painted, the list untouched.
    EXPECT_FALSE(h.frame());
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 0u);

    auto counts = [&](std::size_t k) {
        const ui::Node& root = node_of(h, labels[k]->node());
        const ui::Node& text = node_of(h, labels[k]->text_node());
        return std::array<std::uint64_t, 4>{root.paint_count, text.paint_count, root.layout_count, text.layout_count};
    };
    std::vector<std::array<std::uint64_t, 4>> before;
    for (std::size_t k = 0; k < labels.size(); ++k) before.push_back(counts(k));

    labels[17]->set_text("Row 17 changed");
    EXPECT_TRUE(h.frame());
    for (std::size_t k = 0; k < labels.size(); ++k) {
        if (k == 17) continue;
        EXPECT_EQ(counts(k), before[k]) << "label " << k << " was laid out or repainted";
    }
    const auto after = counts(17);
    EXPECT_EQ(after[1], before[17][1] + 1);  // its text node repainted once
    EXPECT_EQ(after[3], before[17][3] + 1);  // and laid out once
    // Its text node, its root (it grew), and the column it sits in (the
    // relayout boundary; it did not move or resize, so it is not repainted).
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 2u);
    EXPECT_FALSE(h.frame());

    // The same text again marks nothing.
    labels[17]->set_text("Row 17 changed");
    EXPECT_FALSE(h.frame());
}

TEST(WidgetLabel, DragSelectsAndCtrlCCopies) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "Hello brave new world");
    label.set_selectable(true);
    h.frame();
    // 0 Hello 5 ' ' 6 brave 11 ' ' 12 new 15
    const float y = line_middle(h, label, 0);
    h.drag(stop_x(h, label, 6), y, stop_x(h, label, 11), y);
    EXPECT_EQ(label.selection_anchor(), 6u);
    EXPECT_EQ(label.selection_caret(), 11u);
    EXPECT_EQ(label.selected_text(), "brave");
    EXPECT_EQ(h.ctx.input().focused(), label.node());
    h.key(ui::Key::c, ui::mod_control);
    EXPECT_EQ(h.platform.clipboard_text(), "brave");

    // The highlight: one rect, behind the text, exactly over the selection.
    h.frame();
    ASSERT_EQ(label.highlight().shown(), 1u);
    const ui::NodeId rect = label.highlight().nodes()[0];
    const ui::Node& r = node_of(h, rect);
    EXPECT_FLOAT_EQ(static_cast<float>(r.abs_x), stop_x(h, label, 6));
    EXPECT_FLOAT_EQ(static_cast<float>(r.abs_x) + r.rect.width, stop_x(h, label, 11));
    EXPECT_FLOAT_EQ(r.rect.height, static_cast<float>(node_of(h, label.text_node()).text_layout.line_height));
    std::vector<ui::NodeId> children;
    ASSERT_TRUE(h.ctx.tree().children(label.node(), children));
    ASSERT_EQ(children.size(), 2u);
    EXPECT_EQ(children[0], rect);  // drawn first: under the text
    EXPECT_EQ(children[1], label.text_node());
}

TEST(WidgetLabel, DragBackwardsAndShiftClickExtend) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "Hello brave new world");
    label.set_selectable(true);
    h.frame();
    const float y = line_middle(h, label, 0);
    h.drag(stop_x(h, label, 15), y, stop_x(h, label, 12), y);
    EXPECT_EQ(label.selected_text(), "new");
    EXPECT_EQ(label.selection_caret(), 12u);
    // Shift+click moves the caret; the anchor stays where the drag began.
    h.click(stop_x(h, label, 21) - 0.5f, y, ui::mod_shift);  // on the right half of "d": the end
    EXPECT_EQ(label.selection_anchor(), 15u);
    EXPECT_EQ(label.selected_text(), " world");
}

TEST(WidgetLabel, DoubleClickSelectsTheWordUnderThePointer) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "Hello brave new world");
    label.set_selectable(true);
    h.frame();
    const float y = line_middle(h, label, 0);
    // On the right half of "v": the nearer caret stop is after it, the word is still "brave".
    const float x = (stop_x(h, label, 9) * 0.2f + stop_x(h, label, 10) * 0.8f);
    h.click(x, y);
    h.ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::left, true, ui::mod_none, 2});
    h.release(x, y);
    EXPECT_EQ(label.selected_text(), "brave");
    h.key(ui::Key::a, ui::mod_control);
    EXPECT_EQ(label.selected_text(), "Hello brave new world");
    h.key(ui::Key::c, ui::mod_control);
    EXPECT_EQ(h.platform.clipboard_text(), "Hello brave new world");
}

TEST(WidgetLabel, SelectionGoesWithFocus) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "Hello brave new world");
    label.set_selectable(true);
    h.frame();
    label.select_all();
    ASSERT_TRUE(h.ctx.input().focus(label.node()));
    h.frame();
    EXPECT_EQ(label.highlight().shown(), 1u);
    h.ctx.input().clear_focus();
    EXPECT_EQ(label.selected_text(), "");
    h.frame();
    EXPECT_EQ(label.highlight().shown(), 0u);
}

TEST(WidgetLabel, SameTextKeepsTheSelection) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "status: ok");
    label.set_selectable(true);
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(label.node()));
    ASSERT_TRUE(label.select(0, 6));
    label.set_text("status: ok");  // refreshed every frame by an application
    EXPECT_EQ(label.selected_text(), "status");
    label.set_text("status: busy");
    EXPECT_EQ(label.selected_text(), "");
}

TEST(WidgetLabel, PlainLabelsLetThePointerThrough) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "Not selectable");
    h.frame();
    const float y = line_middle(h, label, 0);
    h.drag(stop_x(h, label, 0), y, stop_x(h, label, 8), y);
    EXPECT_EQ(label.selected_text(), "");
    EXPECT_FALSE(label.focusable());
    EXPECT_EQ(h.ctx.input().focused(), ui::NodeId{});
    EXPECT_EQ(h.ctx.input().hovered(), ui::NodeId{});  // hover passes to what it sits on
    EXPECT_EQ(h.platform.cursor(), ui::Cursor::arrow);
    label.set_selectable(true);
    h.move(stop_x(h, label, 2), y);
    EXPECT_EQ(h.platform.cursor(), ui::Cursor::text);
}

TEST(WidgetLabel, SelectValidatesOffsets) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "d\xC3\xA9j\xC3\xA0");  // déjà: d é(2) j à(2)
    label.set_selectable(true);
    h.frame();
    EXPECT_FALSE(label.select(0, 2));  // inside é
    EXPECT_FALSE(label.select(0, 99));
    EXPECT_EQ(label.selected_text(), "");
    ASSERT_TRUE(label.select(1, 4));
    EXPECT_EQ(label.selected_text(), "\xC3\xA9j");
}

TEST(WidgetLabel, HighlightFollowsARewrap) {
    WidgetHarness h;
    const ui::NodeId column = make_column(h, 120);
    Label& label = h.ctx.make<Label>(column, long_text);
    label.set_selectable(true);
    h.frame();
    const std::string text = long_text;
    const std::size_t lazy = text.find("lazy");
    ASSERT_TRUE(label.select(lazy, lazy + 4));
    h.frame();
    const auto rect_x = [&] { return static_cast<float>(node_of(h, label.highlight().nodes()[0]).abs_x); };
    const auto rect_y = [&] { return static_cast<float>(node_of(h, label.highlight().nodes()[0]).abs_y); };
    EXPECT_FLOAT_EQ(rect_x(), stop_x(h, label, lazy));
    const float y_narrow = rect_y();
    // Wider: "lazy" moves up and right; the highlight goes with it.
    ASSERT_TRUE(h.ctx.tree().set_width(column, ui::Size::px(400)));
    h.frame();
    const ui::Node& t = node_of(h, label.text_node());
    const CaretRect at = caret_rect(t.text_layout, Caret{lazy});
    EXPECT_FLOAT_EQ(rect_x(), static_cast<float>(t.abs_x + at.x));
    EXPECT_FLOAT_EQ(rect_y(), static_cast<float>(t.abs_y + at.top));
    EXPECT_LT(rect_y(), y_narrow);
}

TEST(WidgetLabel, InvalidUtf8IsShownAndCopiedAsReplacement) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "a\xFF" "b");
    EXPECT_EQ(label.text(), "a\xEF\xBF\xBD" "b");
    label.set_selectable(true);
    label.select_all();
    ASSERT_TRUE(h.ctx.input().focus(label.node()));
    h.key(ui::Key::c, ui::mod_control);
    EXPECT_EQ(h.platform.clipboard_text(), "a\xEF\xBF\xBD" "b");
}

TEST(WidgetLabel, DisabledLabelIsGreyAndIgnoresThePointer) {
    WidgetHarness h;
    Label& label = h.ctx.make<Label>(h.ctx.root(), "Disabled");
    label.set_selectable(true);
    label.set_enabled(false);
    h.frame();
    EXPECT_EQ(node_of(h, label.text_node()).box.text_color, h.ctx.theme().color(ui::ColorRole::text_disabled));
    const float y = line_middle(h, label, 0);
    h.drag(stop_x(h, label, 0), y, stop_x(h, label, 4), y);
    EXPECT_EQ(label.selected_text(), "");
}

class WidgetLabelGl : public test::WidgetGlTest {};

TEST_F(WidgetLabelGl, SelectionIsDrawnBehindTheText) {
    WidgetHarness h(240, 60);
    const ui::NodeId column = make_column(h, 220, 50);
    ASSERT_TRUE(h.ctx.tree().set_padding(column, ui::Edges::all(10)));
    Label& label = h.ctx.make<Label>(column, "Select some of this text");
    label.set_selectable(true);
    Label& heading = h.ctx.make<Label>(column, "Heading, muted", ui::FontRoleName::heading, ui::ColorRole::text_muted);
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(label.node()));
    ASSERT_TRUE(label.select(7, 11));  // "some"
    const test::WidgetImage image = render_widgets(h, 240, 60, "widget_label");

    const Rgba8 selection = h.ctx.theme().color(ui::ColorRole::selection);
    const Rgba8 window = h.ctx.theme().color(ui::ColorRole::window);
    const ui::Node& r = node_of(h, label.highlight().nodes()[0]);
    // The rect's top row is above the glyphs' ink (the line box has leading):
    // pure selection colour there, and window colour just left of the rect.
    const int x0 = static_cast<int>(std::ceil(r.abs_x)) + 1, y0 = static_cast<int>(std::ceil(r.abs_y));
    EXPECT_LE(test::color_distance(image.at(x0, y0), selection), 1);
    EXPECT_LE(test::color_distance(image.at(static_cast<int>(r.abs_x) - 2, y0), window), 1);
    // Text ink over the selection: some pixel in it is far from the selection colour.
    int inked = 0;
    for (int y = y0; y < static_cast<int>(r.abs_y + r.rect.height) - 1; ++y) {
        for (int x = x0; x < static_cast<int>(r.abs_x + r.rect.width) - 1; ++x) {
            if (test::color_distance(image.at(x, y), selection) > 100) ++inked;
        }
    }
    EXPECT_GT(inked, 10);
    // The heading is drawn in its role's colour over the window: its darkest
    // (on dark: brightest) pixel comes close to text_muted.
    const ui::Node& ht = node_of(h, heading.text_node());
    const Rgba8 muted = h.ctx.theme().color(ui::ColorRole::text_muted);
    int best = 255;
    for (int y = static_cast<int>(ht.abs_y); y < static_cast<int>(ht.abs_y + ht.rect.height); ++y) {
        for (int x = static_cast<int>(ht.abs_x); x < static_cast<int>(ht.abs_x + ht.rect.width); ++x) {
            best = std::min(best, test::color_distance(image.at(x, y), muted));
        }
    }
    EXPECT_LE(best, 12);
}

}  // namespace
}  // namespace lucid
