// widgets/radio_group: one option selected; clicks and arrow keys move the
// selection (wrapping) and the focus; the group is one Tab stop; bad indices
// are refused; a change restyles the two options involved only; the pixels
// show the accent ring with its dot on the selected option.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/radio_group.hpp>

namespace lucid::widgets {
namespace {

using R = ui::ColorRole;

struct RadioTest : ::testing::Test {
    test::WidgetHarness h;
    RadioGroup& group = h.ctx.make<RadioGroup>(h.ctx.root(), std::vector<std::string>{"Low", "Medium", "High"});
    std::vector<std::size_t> changes;

    void SetUp() override {
        group.on_change = [this](std::size_t i) { changes.push_back(i); };
        h.frame();
    }
    const ui::Node& node(ui::NodeId n) { return *h.ctx.tree().get(n); }
};

TEST_F(RadioTest, TheFirstOptionStartsSelected) {
    EXPECT_EQ(group.option_count(), 3u);
    EXPECT_EQ(group.selected(), 0u);
    EXPECT_TRUE(group.option(0).selected());
    EXPECT_FALSE(group.option(1).selected());
    // A column: the options stack.
    EXPECT_LT(h.box(group.option(0).node()).y, h.box(group.option(1).node()).y);
}

TEST_F(RadioTest, ClickSelectsAndFocuses) {
    h.click(group.option(2).label_node());
    EXPECT_EQ(group.selected(), 2u);
    EXPECT_EQ(h.ctx.input().focused(), group.option(2).node());
    h.click(group.option(2).ring_node());  // already selected: no change reported
    h.click(group.option(1).ring_node());
    EXPECT_EQ(changes, (std::vector<std::size_t>{2, 1}));
}

TEST_F(RadioTest, ArrowKeysMoveTheSelectionAndWrap) {
    h.key(ui::Key::tab);
    ASSERT_EQ(h.ctx.input().focused(), group.option(0).node());
    h.key(ui::Key::down);
    EXPECT_EQ(group.selected(), 1u);
    EXPECT_EQ(h.ctx.input().focused(), group.option(1).node());
    h.key(ui::Key::right);
    h.key(ui::Key::down);  // past the last: back to the first
    EXPECT_EQ(group.selected(), 0u);
    h.key(ui::Key::up);
    EXPECT_EQ(group.selected(), 2u);
    h.key(ui::Key::left);
    EXPECT_EQ(group.selected(), 1u);
    EXPECT_EQ(changes, (std::vector<std::size_t>{1, 2, 0, 2, 1}));
    // The gamepad's left/right arrive as arrow keys.
    h.ctx.handle(ui::GamepadEvent{ui::GamepadButton::dpad_right, true});
    h.ctx.handle(ui::GamepadEvent{ui::GamepadButton::dpad_right, false});
    EXPECT_EQ(group.selected(), 2u);
}

TEST_F(RadioTest, TheGroupIsOneTabStop) {
    Button& after = h.ctx.make<Button>(h.ctx.root(), "Next");
    ASSERT_TRUE(group.set_selected(1).ok());
    h.frame();
    h.key(ui::Key::tab);
    EXPECT_EQ(h.ctx.input().focused(), group.option(1).node());
    h.key(ui::Key::tab);
    EXPECT_EQ(h.ctx.input().focused(), after.node());
    h.key(ui::Key::tab);
    EXPECT_EQ(h.ctx.input().focused(), group.option(1).node());
}

TEST_F(RadioTest, SetSelectedValidates) {
    const Status bad = group.set_selected(3);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().code, ErrorCode::invalid_argument);
    EXPECT_NE(bad.error().message.find("option 3"), std::string::npos) << bad.error().message;
    EXPECT_EQ(group.selected(), 0u);
    ASSERT_TRUE(group.set_selected(2).ok());
    EXPECT_EQ(group.selected(), 2u);
    EXPECT_TRUE(changes.empty());  // programmatic
    EXPECT_FALSE(group.set_option_text(7, "x").ok());
    EXPECT_THROW(group.option(3), std::out_of_range);
    EXPECT_TRUE(group.set_option_text(0, "Lowest").ok());
}

TEST_F(RadioTest, SelectedLook) {
    const ui::Theme& th = h.ctx.theme();
    const ui::Node& ring0 = node(group.option(0).ring_node());
    EXPECT_EQ(ring0.box.fill, th.color(R::accent));
    EXPECT_EQ(ring0.box.radii.top_left, h.box(group.option(0).ring_node()).width / 2);  // a circle
    EXPECT_EQ(node(group.option(1).ring_node()).box.fill, th.color(R::control));
}

TEST_F(RadioTest, ASelectionChangeRepaintsTheTwoOptionsOnly) {
    h.key(ui::Key::tab);
    h.frame();
    std::vector<ui::NodeId> dot2;
    ASSERT_TRUE(h.ctx.tree().children(group.option(2).ring_node(), dot2).ok());
    const std::uint64_t third = node(group.option(2).ring_node()).paint_count;
    h.key(ui::Key::down);
    ASSERT_TRUE(h.frame());
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    // Ring and dot of option 0 (now plain, unfocused) and of option 1 (now selected, focused).
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 4u);
    EXPECT_EQ(node(group.option(2).ring_node()).paint_count, third);
}

TEST_F(RadioTest, DisablingTheGroupDisablesEveryOption) {
    group.set_enabled(false);
    for (std::size_t i = 0; i < group.option_count(); ++i) EXPECT_FALSE(group.option(i).enabled());
    h.click(group.option(1).ring_node());
    h.key(ui::Key::tab);
    h.key(ui::Key::down);
    EXPECT_EQ(group.selected(), 0u);
    EXPECT_TRUE(changes.empty());
    EXPECT_EQ(h.ctx.input().focused(), ui::NodeId{});
    group.set_enabled(true);
    EXPECT_TRUE(group.option(2).enabled());
}

TEST(RadioEmpty, NoOptionsNoSelection) {
    test::WidgetHarness h;
    RadioGroup& group = h.ctx.make<RadioGroup>(h.ctx.root(), std::vector<std::string>{});
    EXPECT_EQ(group.selected(), RadioGroup::none);
    EXPECT_FALSE(group.set_selected(0).ok());
    h.frame();
    h.key(ui::Key::tab);
    EXPECT_EQ(h.ctx.input().focused(), ui::NodeId{});
}

struct RadioPixels : test::WidgetGlTest {};

TEST_F(RadioPixels, TheSelectedRingIsAccentWithADot) {
    test::WidgetHarness h(160, 100);
    ASSERT_TRUE(h.ctx.tree().set_padding(h.ctx.root(), ui::Edges::all(8)).ok());
    RadioGroup& group = h.ctx.make<RadioGroup>(h.ctx.root(), std::vector<std::string>{"Low", "Medium", "High"});
    ASSERT_TRUE(group.set_selected(1).ok());
    const test::WidgetImage img = render_widgets(h, 160, 100, "radio_group");
    const ui::Theme& th = h.ctx.theme();
    auto centre = [&](std::size_t i) {
        const auto [x, y] = h.center(group.option(i).ring_node());
        return img.at(static_cast<int>(x), static_cast<int>(y));
    };
    auto ring_inside = [&](std::size_t i) {  // between the border and the dot
        const ui::NodeRect r = h.box(group.option(i).ring_node());
        return img.at(static_cast<int>(r.x + r.width / 2), static_cast<int>(r.y + 3));
    };
    EXPECT_LE(test::color_distance(centre(1), th.color(R::text_on_accent)), 1);
    EXPECT_LE(test::color_distance(ring_inside(1), th.color(R::accent)), 1);
    EXPECT_LE(test::color_distance(centre(0), th.color(R::control)), 1);
    EXPECT_LE(test::color_distance(centre(2), th.color(R::control)), 1);
}

}  // namespace
}  // namespace lucid::widgets
