// widgets/toggle: clicks and Enter/Space flip it, the knob moves to the
// right end when on (relaying out the track only), disabled ignores input,
// and the pixels show an accent track with the knob on the right.
#include <gtest/gtest.h>

#include <vector>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/toggle.hpp>

namespace lucid::widgets {
namespace {

using R = ui::ColorRole;

struct ToggleTest : ::testing::Test {
    test::WidgetHarness h;
    Toggle& toggle = h.ctx.make<Toggle>(h.ctx.root(), "Wireframe");
    std::vector<bool> changes;

    void SetUp() override {
        toggle.on_change = [this](bool on) { changes.push_back(on); };
        h.frame();
    }
    const ui::Node& node(ui::NodeId n) { return *h.ctx.tree().get(n); }
};

TEST_F(ToggleTest, ClickFlipsAndMovesTheKnob) {
    const ui::NodeRect track = h.box(toggle.track_node());
    const float inset = 2 * h.ctx.theme().border_width;
    EXPECT_EQ(track.width, 2 * track.height);
    EXPECT_EQ(h.box(toggle.knob_node()).x, track.x + inset);
    h.click(toggle.track_node());
    EXPECT_TRUE(toggle.on());
    h.frame();
    const ui::NodeRect knob = h.box(toggle.knob_node());
    EXPECT_EQ(knob.x + knob.width, track.x + track.width - inset);
    EXPECT_EQ(knob.y, track.y + inset);
    h.click(toggle.label_node());
    EXPECT_FALSE(toggle.on());
    EXPECT_EQ(changes, (std::vector<bool>{true, false}));
}

TEST_F(ToggleTest, KeysFlipTheFocusedToggle) {
    h.key(ui::Key::tab);
    h.key(ui::Key::space);
    EXPECT_TRUE(toggle.on());
    h.key(ui::Key::enter);
    EXPECT_FALSE(toggle.on());
    EXPECT_EQ(changes.size(), 2u);
}

TEST_F(ToggleTest, SetOnIsQuietAndStyled) {
    toggle.set_on(true);
    EXPECT_TRUE(changes.empty());
    EXPECT_EQ(node(toggle.track_node()).box.fill, h.ctx.theme().color(R::accent));
    EXPECT_EQ(node(toggle.knob_node()).box.fill, h.ctx.theme().color(R::text_on_accent));
    // A pill: the radius is half the height.
    EXPECT_EQ(node(toggle.track_node()).box.radii.top_left, h.box(toggle.track_node()).height / 2);
}

TEST_F(ToggleTest, FlippingRelaysOutTheTrackOnly) {
    h.key(ui::Key::tab);
    h.frame();
    h.key(ui::Key::space);
    ASSERT_TRUE(h.frame());
    // The track (a fixed-size relayout boundary) and its knob; the knob and
    // the recoloured track repaint, nothing else does.
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 2u);
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 2u);
}

TEST_F(ToggleTest, DisabledIgnoresInput) {
    toggle.set_enabled(false);
    h.click(toggle.track_node());
    h.key(ui::Key::tab);
    h.key(ui::Key::space);
    EXPECT_FALSE(toggle.on());
    EXPECT_TRUE(changes.empty());
    EXPECT_EQ(node(toggle.knob_node()).box.fill, h.ctx.theme().color(R::text_disabled));
    EXPECT_EQ(node(toggle.label_node()).box.text_color, h.ctx.theme().color(R::text_disabled));
}

struct TogglePixels : test::WidgetGlTest {};

TEST_F(TogglePixels, OnTrackIsAccentWithTheKnobRight) {
    test::WidgetHarness h(260, 40);
    ASSERT_TRUE(h.ctx.tree().set_padding(h.ctx.root(), ui::Edges::all(8)).ok());
    ASSERT_TRUE(h.ctx.tree().set_gap(h.ctx.root(), 16).ok());
    Toggle& on = h.ctx.make<Toggle>(h.ctx.root(), "On", true);
    Toggle& off = h.ctx.make<Toggle>(h.ctx.root(), "Off");
    const test::WidgetImage img = render_widgets(h, 260, 40, "toggles");
    const ui::Theme& th = h.ctx.theme();
    const ui::NodeRect a = h.box(on.track_node()), b = h.box(off.track_node());
    const int mid_a = static_cast<int>(a.y + a.height / 2), mid_b = static_cast<int>(b.y + b.height / 2);
    // On: accent at the left quarter, the light knob at the right quarter.
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(a.x + a.width / 4), mid_a), th.color(R::accent)), 1);
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(a.x + a.width * 3 / 4), mid_a),
                                   th.color(R::text_on_accent)), 1);
    // Off: the knob on the left, the control fill on the right.
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(b.x + b.width / 4), mid_b), th.color(R::text_muted)), 1);
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(b.x + b.width * 3 / 4), mid_b), th.color(R::control)), 1);
}

}  // namespace
}  // namespace lucid::widgets
