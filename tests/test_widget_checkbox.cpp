// widgets/checkbox: clicks and Enter/Space flip it, on_change reports the
// user's changes only, the mark shows exactly when checked, a disabled one
// ignores input, a flip repaints the box and its mark only, and the pixels
// show the accent box with a light check mark.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/checkbox.hpp>

namespace lucid::widgets {
namespace {

using R = ui::ColorRole;

struct CheckboxTest : ::testing::Test {
    test::WidgetHarness h;
    Checkbox& box = h.ctx.make<Checkbox>(h.ctx.root(), "Show grid");
    std::vector<bool> changes;

    void SetUp() override {
        box.on_change = [this](bool checked) { changes.push_back(checked); };
        h.frame();
    }
    const ui::Node& node(ui::NodeId n) { return *h.ctx.tree().get(n); }
    Rgba8 theme_color(R role) { return h.ctx.theme().color(role); }
    // The mark's dots are the box's children.
    std::vector<ui::NodeId> dots() {
        std::vector<ui::NodeId> out;
        EXPECT_TRUE(h.ctx.tree().children(box.box_node(), out).ok());
        return out;
    }
};

TEST_F(CheckboxTest, ClickFlipsAndReports) {
    EXPECT_FALSE(box.checked());
    h.click(box.box_node());
    EXPECT_TRUE(box.checked());
    h.click(box.label_node());  // the label is part of it
    EXPECT_FALSE(box.checked());
    EXPECT_EQ(changes, (std::vector<bool>{true, false}));
}

TEST_F(CheckboxTest, ReleaseElsewhereCancels) {
    const auto [x, y] = h.center(box.box_node());
    h.drag(x, y, 500, 400);
    EXPECT_FALSE(box.checked());
    EXPECT_TRUE(changes.empty());
}

TEST_F(CheckboxTest, SpaceAndEnterFlipTheFocusedBox) {
    h.key(ui::Key::tab);
    ASSERT_TRUE(box.focused());
    h.key(ui::Key::space);
    EXPECT_TRUE(box.checked());
    h.key(ui::Key::enter);
    EXPECT_FALSE(box.checked());
    // Auto-repeat does not flip it back and forth.
    h.ctx.handle(ui::KeyEvent{ui::Key::space, true, false});
    h.ctx.handle(ui::KeyEvent{ui::Key::space, true, true});
    h.ctx.handle(ui::KeyEvent{ui::Key::space, false, false});
    EXPECT_TRUE(box.checked());
    EXPECT_EQ(changes, (std::vector<bool>{true, false, true}));
}

TEST_F(CheckboxTest, SetCheckedIsQuiet) {
    box.set_checked(true);
    EXPECT_TRUE(box.checked());
    EXPECT_TRUE(changes.empty());
}

TEST_F(CheckboxTest, TheMarkShowsExactlyWhenChecked) {
    const std::vector<ui::NodeId> mark = dots();
    ASSERT_EQ(mark.size(), Checkbox::mark_dots);
    for (ui::NodeId d : mark) EXPECT_EQ(node(d).box.fill.a, 0);
    EXPECT_EQ(node(box.box_node()).box.fill, theme_color(R::control));
    box.set_checked(true);
    for (ui::NodeId d : mark) EXPECT_EQ(node(d).box.fill, theme_color(R::text_on_accent));
    EXPECT_EQ(node(box.box_node()).box.fill, theme_color(R::accent));
}

TEST_F(CheckboxTest, TheMarkStaysInsideTheBox) {
    box.set_checked(true);
    h.frame();
    const ui::NodeRect outer = h.box(box.box_node());
    EXPECT_EQ(outer.width, std::round(h.ctx.theme().control_height * 2 / 3));
    EXPECT_EQ(outer.width, outer.height);
    for (ui::NodeId d : dots()) {
        const ui::NodeRect r = h.box(d);
        EXPECT_GE(r.x, outer.x + h.ctx.theme().border_width);
        EXPECT_GE(r.y, outer.y + h.ctx.theme().border_width);
        EXPECT_LE(r.x + r.width, outer.x + outer.width - h.ctx.theme().border_width);
        EXPECT_LE(r.y + r.height, outer.y + outer.height - h.ctx.theme().border_width);
    }
}

TEST_F(CheckboxTest, DisabledIgnoresInputAndLooksDisabled) {
    box.set_checked(true);
    box.set_enabled(false);
    h.click(box.box_node());
    h.key(ui::Key::tab);
    h.key(ui::Key::space);
    EXPECT_TRUE(box.checked());
    EXPECT_TRUE(changes.empty());
    EXPECT_FALSE(box.focused());
    EXPECT_EQ(node(box.label_node()).box.text_color, theme_color(R::text_disabled));
    EXPECT_EQ(node(box.box_node()).box.fill, theme_color(R::control));
    EXPECT_EQ(node(dots()[0]).box.fill, theme_color(R::text_disabled));
}

TEST_F(CheckboxTest, AFlipRepaintsTheBoxAndItsMarkOnly) {
    h.key(ui::Key::tab);  // focus by keyboard: the pointer stays away
    h.frame();
    const std::uint64_t label_paints = node(box.label_node()).paint_count;
    h.key(ui::Key::space);
    ASSERT_TRUE(h.frame());
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 1u + Checkbox::mark_dots);
    EXPECT_EQ(node(box.label_node()).paint_count, label_paints);
    EXPECT_FALSE(h.frame());
}

struct CheckboxPixels : test::WidgetGlTest {};

TEST_F(CheckboxPixels, CheckedBoxIsAccentWithALightMark) {
    test::WidgetHarness h(240, 40);
    ASSERT_TRUE(h.ctx.tree().set_padding(h.ctx.root(), ui::Edges::all(8)).ok());
    ASSERT_TRUE(h.ctx.tree().set_gap(h.ctx.root(), 16).ok());
    Checkbox& on = h.ctx.make<Checkbox>(h.ctx.root(), "Checked", true);
    Checkbox& off = h.ctx.make<Checkbox>(h.ctx.root(), "Not checked");
    const test::WidgetImage img = render_widgets(h, 240, 40, "checkboxes");
    const ui::Theme& th = h.ctx.theme();
    const ui::NodeRect a = h.box(on.box_node()), b = h.box(off.box_node());
    auto pixel = [&](const ui::NodeRect& r, float dx, float dy) {
        return img.at(static_cast<int>(r.x + dx), static_cast<int>(r.y + dy));
    };
    // Near the top-left corner, where the mark never reaches: the box's fill.
    EXPECT_LE(test::color_distance(pixel(a, 3, 3), th.color(R::accent)), 1);
    EXPECT_LE(test::color_distance(pixel(b, 3, 3), th.color(R::control)), 1);
    // The pixel holding the mark's bottom vertex (0.43, 0.68 of the box) is
    // inside the stroke: the light mark colour (the dots' anti-aliased
    // edges overlap there, so it is exact to one level), and the plain fill
    // in the unchecked box.
    const float vx = 0.43f * a.width, vy = 0.68f * a.height;
    EXPECT_LE(test::color_distance(pixel(a, vx, vy), th.color(R::text_on_accent)), 1);
    EXPECT_LE(test::color_distance(pixel(b, vx, vy), th.color(R::control)), 1);
}

// The focus ring is an accent tint, so on a checked (accent) box a border
// in its colour would not show: the focused checked box has a halo outside
// its edge instead, the ring colour over the window.
TEST_F(CheckboxPixels, AFocusedCheckedBoxShowsAHaloOutsideIt) {
    test::WidgetHarness h(240, 40);
    ASSERT_TRUE(h.ctx.tree().set_padding(h.ctx.root(), ui::Edges::all(8)).ok());
    ASSERT_TRUE(h.ctx.tree().set_gap(h.ctx.root(), 16).ok());
    Checkbox& focused = h.ctx.make<Checkbox>(h.ctx.root(), "Focused", true);
    Checkbox& other = h.ctx.make<Checkbox>(h.ctx.root(), "Not focused", true);
    h.frame();
    h.key(ui::Key::tab);
    ASSERT_TRUE(focused.focused());
    const test::WidgetImage img = render_widgets(h, 240, 40, "checkbox_focus");
    const ui::Theme& th = h.ctx.theme();
    const ui::NodeRect a = h.box(focused.box_node()), b = h.box(other.box_node());
    const auto left_of = [&](const ui::NodeRect& r) {
        return img.at(static_cast<int>(r.x) - 2, static_cast<int>(r.y + r.height / 2));
    };
    const Rgba8 window = th.color(R::window), ring = th.color(R::focus_ring);
    const auto over = [&](std::uint8_t fg, std::uint8_t bg) {
        return static_cast<std::uint8_t>(std::lround((fg * ring.a + bg * (255 - ring.a)) / 255.0));
    };
    const Rgba8 halo{over(ring.r, window.r), over(ring.g, window.g), over(ring.b, window.b), 255};
    EXPECT_LE(test::color_distance(left_of(a), halo), 2);
    EXPECT_LE(test::color_distance(left_of(b), window), 1);
    EXPECT_GE(test::color_distance(halo, window), 40);  // the halo is plainly visible
    // Inside, the box keeps its accent fill.
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(a.x + 3), static_cast<int>(a.y + 3)), th.color(R::accent)), 1);
}

}  // namespace
}  // namespace lucid::widgets
