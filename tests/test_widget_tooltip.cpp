// widgets/tooltip: shown on hover (no timer), below the target at the
// pointer, kept in the viewport, on the tooltip layer above everything;
// hidden on leave and on a press until the pointer comes back; the target
// keeps working through the hook; attach/detach validate and restore.
#include <gtest/gtest.h>

#include <cmath>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/tooltip.hpp>

namespace lucid::widgets {
namespace {

struct TooltipTest : ::testing::Test {
    test::WidgetHarness h;
    Button& button = h.ctx.make<Button>(h.ctx.root(), "Save");
    Tooltip& tip = h.ctx.make<Tooltip>("Writes the scene to disk");
    int clicks = 0;

    void SetUp() override {
        button.on_click = [this] { ++clicks; };
        ASSERT_TRUE(tip.attach(button.node()).ok());
        h.frame();
    }
    void hover_button() {
        const auto [x, y] = h.center(button.node());
        h.move(x, y);
    }
};

TEST_F(TooltipTest, HiddenUntilHovered) {
    EXPECT_FALSE(tip.shown());
    EXPECT_TRUE(h.list.layer_instances(Layer::tooltip).empty());
}

TEST_F(TooltipTest, ShowsOnHoverBelowTheTargetAtThePointer) {
    hover_button();
    EXPECT_TRUE(tip.shown());  // at once: no timer
    EXPECT_TRUE(button.hovered());  // the button keeps its hover
    h.frame();
    EXPECT_FALSE(h.list.layer_instances(Layer::tooltip).empty());
    const ui::NodeRect b = h.box(button.node()), t = h.box(tip.node());
    EXPECT_EQ(t.x, h.center(button.node()).first);
    EXPECT_EQ(t.y, b.y + b.height + h.ctx.theme().gap / 2);
    EXPECT_EQ(h.ctx.tree().get(tip.label_node())->text, "Writes the scene to disk");
    // The text sits in its padding.
    const ui::Theme& th = h.ctx.theme();
    EXPECT_FLOAT_EQ(t.width, h.box(tip.label_node()).width + 2 * th.padding);
}

TEST_F(TooltipTest, HidesWhenThePointerLeaves) {
    hover_button();
    h.move(700, 500);
    EXPECT_FALSE(tip.shown());
    EXPECT_FALSE(button.hovered());
    h.frame();
    EXPECT_TRUE(h.list.layer_instances(Layer::tooltip).empty());
}

TEST_F(TooltipTest, APressHidesItUntilThePointerComesBack) {
    hover_button();
    h.click(button.node());
    EXPECT_EQ(clicks, 1);  // the click reached the button through the hook
    EXPECT_FALSE(tip.shown());
    hover_button();  // still over it
    EXPECT_FALSE(tip.shown());
    h.move(700, 500);
    hover_button();
    EXPECT_TRUE(tip.shown());
}

TEST_F(TooltipTest, TheTargetKeepsItsKeysAndFocus) {
    h.key(ui::Key::tab);
    EXPECT_EQ(h.ctx.input().focused(), button.node());
    EXPECT_TRUE(button.focused());
    h.key(ui::Key::enter);
    EXPECT_EQ(clicks, 1);
}

TEST_F(TooltipTest, KeptInsideTheViewport) {
    test::WidgetHarness small(200, 90);
    ui::NodeTree& t = small.ctx.tree();
    ASSERT_TRUE(t.set_main_align(small.ctx.root(), ui::MainAlign::end).ok());
    ASSERT_TRUE(t.set_cross_align(small.ctx.root(), ui::CrossAlign::end).ok());
    Button& corner = small.ctx.make<Button>(small.ctx.root(), "Corner");
    Tooltip& long_tip = small.ctx.make<Tooltip>("Far too long to fit right of the pointer");
    ASSERT_TRUE(long_tip.attach(corner.node()).ok());
    small.frame();
    const auto [x, y] = small.center(corner.node());
    small.move(x, y);
    small.frame();
    const ui::NodeRect b = small.box(corner.node()), r = small.box(long_tip.node());
    EXPECT_LE(r.x + r.width, 200);
    EXPECT_GE(r.x, 0);
    // No room below the bottom-right button: above it.
    EXPECT_EQ(r.y + r.height, b.y - small.ctx.theme().gap / 2);
    EXPECT_GE(r.y, 0);
}

TEST_F(TooltipTest, AWindowTooSmallForEitherSideKeepsItVisible) {
    test::WidgetHarness tiny(200, 40);
    Button& b = tiny.ctx.make<Button>(tiny.ctx.root(), "Tiny");
    Tooltip& t = tiny.ctx.make<Tooltip>("Two lines of tooltip text in a window this small");
    ASSERT_TRUE(t.attach(b.node()).ok());
    tiny.frame();
    tiny.move(10, 10);
    tiny.frame();
    const ui::NodeRect r = tiny.box(t.node());
    EXPECT_GE(r.y, 0);
    EXPECT_LE(r.y + r.height, 40);
}

TEST_F(TooltipTest, LongTextWraps) {
    tip.set_text("A tooltip long enough that it has to wrap onto a second line, and a third one too, to fit");
    hover_button();
    h.frame();
    const ui::Node* label = h.ctx.tree().get(tip.label_node());
    EXPECT_GE(label->text_layout.lines.size(), 2u);
    EXPECT_LE(h.box(tip.node()).width, 12 * h.ctx.theme().control_height);
}

TEST_F(TooltipTest, AttachValidates) {
    const Status stale = tip.attach(ui::NodeId{});
    ASSERT_FALSE(stale.ok());
    EXPECT_EQ(stale.error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(tip.target(), button.node());  // unchanged
    Tooltip& second = h.ctx.make<Tooltip>("Another");
    const Status twice = second.attach(button.node());
    ASSERT_FALSE(twice.ok());
    EXPECT_NE(twice.error().message.find("already has a tooltip"), std::string::npos);
    EXPECT_TRUE(tip.attach(button.node()).ok());  // again to the same: nothing to do
}

TEST_F(TooltipTest, DetachAndDestroyGiveTheTargetItsHandlerBack) {
    EXPECT_NE(h.ctx.input().handler(button.node()), &button);
    tip.detach();
    EXPECT_EQ(h.ctx.input().handler(button.node()), &button);
    hover_button();
    EXPECT_FALSE(tip.shown());
    ASSERT_TRUE(tip.attach(button.node()).ok());
    h.ctx.destroy(tip);
    EXPECT_EQ(h.ctx.input().handler(button.node()), &button);
    h.move(700, 500);
    h.click(button.node());
    EXPECT_EQ(clicks, 1);
}

TEST(TooltipOnANode, APlainNodeWorksToo) {
    test::WidgetHarness h;
    ui::NodeTree& t = h.ctx.tree();
    const ui::NodeId box = t.create().value();
    ASSERT_TRUE(t.append_child(h.ctx.root(), box).ok());
    ASSERT_TRUE(t.set_width(box, ui::Size::px(40)).ok());
    ASSERT_TRUE(t.set_height(box, ui::Size::px(40)).ok());
    Tooltip& tip = h.ctx.make<Tooltip>("A box");
    ASSERT_TRUE(tip.attach(box).ok());
    h.frame();
    h.move(20, 20);
    EXPECT_TRUE(tip.shown());
    h.move(300, 300);
    EXPECT_FALSE(tip.shown());
    tip.detach();
    EXPECT_EQ(h.ctx.input().handler(box), nullptr);
}

TEST(TooltipTargetGone, DestroyingTheTargetFirstIsSafe) {
    test::WidgetHarness h;
    Button& button = h.ctx.make<Button>(h.ctx.root(), "Gone");
    Tooltip& tip = h.ctx.make<Tooltip>("Soon gone");
    ASSERT_TRUE(tip.attach(button.node()).ok());
    h.frame();
    h.ctx.destroy(button);
    tip.detach();  // the target is stale: nothing to restore
    EXPECT_EQ(tip.target(), ui::NodeId{});
    h.frame();
}

struct TooltipPixels : test::WidgetGlTest {};

TEST_F(TooltipPixels, DrawnAboveTheWidgetsUnderIt) {
    test::WidgetHarness h(240, 90);
    ui::NodeTree& t = h.ctx.tree();
    ASSERT_TRUE(t.set_direction(h.ctx.root(), ui::Direction::column).ok());
    ASSERT_TRUE(t.set_padding(h.ctx.root(), ui::Edges::all(8)).ok());
    Button& top = h.ctx.make<Button>(h.ctx.root(), "Hover me");
    Button& under = h.ctx.make<Button>(h.ctx.root(), "A wide button under the tooltip");
    Tooltip& tip = h.ctx.make<Tooltip>("Tooltip text");
    ASSERT_TRUE(tip.attach(top.node()).ok());
    h.frame();
    h.move(h.box(top.node()).x + 10, h.center(top.node()).second);
    const test::WidgetImage img = render_widgets(h, 240, 90, "tooltip");
    const ui::Theme& th = h.ctx.theme();
    const ui::NodeRect r = h.box(tip.node()), u = h.box(under.node());
    // A point of the tooltip's padding that lies over the lower button.
    const int x = static_cast<int>(r.x + 2), y = static_cast<int>(std::max(r.y + 2, u.y + 3));
    ASSERT_LT(y, r.y + th.padding / 2);
    const Rgba8 tc = th.color(ui::ColorRole::tooltip), bc = th.color(ui::ColorRole::control);
    auto over = [&](std::uint8_t a, std::uint8_t b) {
        return static_cast<std::uint8_t>(std::lround((a * tc.a + b * (255 - tc.a)) / 255.0));
    };
    EXPECT_LE(test::color_distance(img.at(x, y), Rgba8{over(tc.r, bc.r), over(tc.g, bc.g), over(tc.b, bc.b), 255}), 1);
}

}  // namespace
}  // namespace lucid::widgets
