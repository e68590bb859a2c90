// widgets/separator: a theme-thick line spanning its parent, horizontal or
// vertical, with half a gap around it, that takes no clicks.
#include <gtest/gtest.h>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/separator.hpp>

namespace lucid::widgets {
namespace {

// A fixed-size column panel at the root, 200 x 150, padding 10.
ui::NodeId make_panel(test::WidgetHarness& h, ui::Direction direction) {
    ui::NodeTree& t = h.ctx.tree();
    const ui::NodeId panel = t.create().value();
    EXPECT_TRUE(t.append_child(h.ctx.root(), panel).ok());
    EXPECT_TRUE(t.set_width(panel, ui::Size::px(200)).ok());
    EXPECT_TRUE(t.set_height(panel, ui::Size::px(150)).ok());
    EXPECT_TRUE(t.set_padding(panel, ui::Edges::all(10)).ok());
    EXPECT_TRUE(t.set_direction(panel, direction).ok());
    return panel;
}

TEST(Separator, HorizontalSpansTheColumn) {
    test::WidgetHarness h;
    const ui::NodeId panel = make_panel(h, ui::Direction::column);
    Button& a = h.ctx.make<Button>(panel, "Above");
    Separator& line = h.ctx.make<Separator>(panel);
    Button& b = h.ctx.make<Button>(panel, "Below");
    h.frame();
    const ui::Theme& th = h.ctx.theme();
    const ui::NodeRect r = h.box(line.node());
    EXPECT_EQ(r.x, 10);
    EXPECT_EQ(r.width, 180);
    EXPECT_EQ(r.height, th.border_width);
    // Half a gap of space either side.
    EXPECT_EQ(r.y, h.box(a.node()).y + h.box(a.node()).height + th.gap / 2);
    EXPECT_EQ(h.box(b.node()).y, r.y + r.height + th.gap / 2);
    EXPECT_EQ(h.ctx.tree().get(line.node())->box.fill, th.color(ui::ColorRole::separator));
}

TEST(Separator, VerticalSpansTheRow) {
    test::WidgetHarness h;
    const ui::NodeId panel = make_panel(h, ui::Direction::row);
    h.ctx.make<Button>(panel, "Left");
    Separator& line = h.ctx.make<Separator>(panel, Orientation::vertical);
    h.frame();
    const ui::NodeRect r = h.box(line.node());
    EXPECT_EQ(r.width, h.ctx.theme().border_width);
    EXPECT_EQ(r.height, 130);
    EXPECT_EQ(r.y, 10);
}

TEST(Separator, FitLengthStretchesInAFitParent) {
    test::WidgetHarness h;
    ui::NodeTree& t = h.ctx.tree();
    const ui::NodeId column = t.create().value();
    ASSERT_TRUE(t.append_child(h.ctx.root(), column).ok());
    ASSERT_TRUE(t.set_direction(column, ui::Direction::column).ok());
    ASSERT_TRUE(t.set_cross_align(column, ui::CrossAlign::stretch).ok());
    Button& wide = h.ctx.make<Button>(column, "A rather wide button");
    Separator& line = h.ctx.make<Separator>(column);
    ASSERT_TRUE(line.set_length(ui::Size::fit()).ok());
    EXPECT_FALSE(line.set_length(ui::Size::px(-1)).ok());
    h.frame();
    EXPECT_EQ(h.box(line.node()).width, h.box(wide.node()).width);
}

TEST(Separator, ClicksPassThrough) {
    test::WidgetHarness h;
    const ui::NodeId panel = make_panel(h, ui::Direction::column);
    Separator& line = h.ctx.make<Separator>(panel);
    h.frame();
    const auto [x, y] = h.center(line.node());
    h.move(x, y);
    EXPECT_FALSE(line.hovered());
    EXPECT_NE(h.ctx.input().hovered(), line.node());
}

struct SeparatorPixels : test::WidgetGlTest {};

TEST_F(SeparatorPixels, DrawsAOnePixelLine) {
    test::WidgetHarness h(220, 170);
    const ui::NodeId panel = make_panel(h, ui::Direction::column);
    h.ctx.make<Button>(panel, "Above");
    Separator& line = h.ctx.make<Separator>(panel);
    h.ctx.make<Button>(panel, "Below");
    const test::WidgetImage img = render_widgets(h, 220, 170, "separator");
    const ui::Theme& th = h.ctx.theme();
    const ui::NodeRect r = h.box(line.node());
    const int y = static_cast<int>(r.y);
    ASSERT_EQ(r.y, static_cast<float>(y));  // on the pixel grid: exact colours expected
    for (int x : {11, 100, 188}) {
        EXPECT_LE(test::color_distance(img.at(x, y), th.color(ui::ColorRole::separator)), 1);
        EXPECT_LE(test::color_distance(img.at(x, y - 1), th.color(ui::ColorRole::window)), 1);
        EXPECT_LE(test::color_distance(img.at(x, y + 1), th.color(ui::ColorRole::window)), 1);
    }
}

}  // namespace
}  // namespace lucid::widgets
