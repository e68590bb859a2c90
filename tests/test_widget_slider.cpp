// widgets/slider: validation of range, value, step, length and label; a
// press on the track jumps, a drag follows with the pointer captured, a press
// on the thumb does not jump; keys step, page and go to the ends; integer
// mode snaps; on_change fires once per change, for the user only; moving the
// thumb relays out the track alone; the pixels show fill and thumb.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/slider.hpp>

namespace lucid::widgets {
namespace {

using R = ui::ColorRole;

struct SliderTest : ::testing::Test {
    test::WidgetHarness h;
    Slider& slider = h.ctx.make<Slider>(h.ctx.root());
    std::vector<double> changes;

    void SetUp() override {
        slider.on_change = [this](double v) { changes.push_back(v); };
        h.frame();
    }
    // The pointer x that puts the thumb's centre at fraction f of its travel.
    float x_at(double f) {
        const ui::NodeRect track = h.box(slider.track_node());
        const float side = h.box(slider.thumb_node()).width;
        return track.x + side / 2 + static_cast<float>(f) * (track.width - side);
    }
    float track_y() { return h.center(slider.track_node()).second; }
    float thumb_centre_x() { return h.center(slider.thumb_node()).first; }
};

TEST_F(SliderTest, Defaults) {
    EXPECT_EQ(slider.min(), 0);
    EXPECT_EQ(slider.max(), 1);
    EXPECT_EQ(slider.value(), 0);
    EXPECT_EQ(slider.step(), 0);
    const ui::Theme& th = h.ctx.theme();
    EXPECT_EQ(h.box(slider.track_node()).width, 6 * th.control_height);
    EXPECT_EQ(h.box(slider.track_node()).height, th.control_height);
    EXPECT_FALSE(h.ctx.tree().get(slider.label_node())->layout.visible);
}

TEST_F(SliderTest, SettersValidateAndChangeNothingOnError) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    ASSERT_TRUE(slider.set_value(0.25).ok());
    for (const Status& s : {slider.set_value(nan), slider.set_value(inf), slider.set_value(1.5), slider.set_value(-0.1),
                            slider.set_range(nan, 1), slider.set_range(0, inf), slider.set_range(2, 2),
                            slider.set_range(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max()),
                            slider.set_range(3, 1), slider.set_step(-1), slider.set_step(nan), slider.set_step(2),
                            slider.set_length(std::numeric_limits<float>::quiet_NaN()), slider.set_length(3),
                            slider.set_value_label(true, -1), slider.set_value_label(true, 10)}) {
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().code, ErrorCode::invalid_argument);
        EXPECT_EQ(s.error().message.rfind("Slider: ", 0), 0u) << s.error().message;
    }
    EXPECT_EQ(slider.value(), 0.25);
    EXPECT_EQ(slider.min(), 0);
    EXPECT_EQ(slider.max(), 1);
    EXPECT_EQ(slider.step(), 0);
    EXPECT_FALSE(h.ctx.tree().get(slider.label_node())->layout.visible);
    const Status outside = slider.set_value(1.5);
    EXPECT_NE(outside.error().message.find("outside [0.000000, 1.000000]"), std::string::npos)
        << outside.error().message;
    EXPECT_TRUE(changes.empty());  // programmatic changes are quiet
}

TEST_F(SliderTest, ANewRangeClampsTheValue) {
    ASSERT_TRUE(slider.set_value(0.8).ok());
    ASSERT_TRUE(slider.set_range(-2, 0.5).ok());
    EXPECT_EQ(slider.value(), 0.5);
}

TEST_F(SliderTest, PressOnTheTrackJumpsThere) {
    h.press(x_at(0.75), track_y());
    EXPECT_NEAR(slider.value(), 0.75, 1e-6);
    EXPECT_TRUE(slider.pressed());
    h.release(x_at(0.75), track_y());
    ASSERT_EQ(changes.size(), 1u);
    EXPECT_NEAR(changes[0], 0.75, 1e-6);
    h.frame();
    EXPECT_NEAR(thumb_centre_x(), x_at(0.75), 1e-3);
}

TEST_F(SliderTest, DragFollowsThePointerWhileCaptured) {
    h.press(x_at(0.2), track_y());
    h.move(x_at(0.5), track_y() + 200);  // far below the track: still captured
    EXPECT_NEAR(slider.value(), 0.5, 1e-6);
    h.move(x_at(0.5) + 10000, track_y());  // past the end: clamped
    EXPECT_EQ(slider.value(), 1);
    h.move(-10000, track_y());
    EXPECT_EQ(slider.value(), 0);
    h.release(-10000, track_y());
    EXPECT_FALSE(slider.pressed());
    h.move(x_at(0.9), track_y());  // hovering alone does not move it
    EXPECT_EQ(slider.value(), 0);
    EXPECT_EQ(changes.size(), 4u);  // 0.2, 0.5, 1, 0
}

TEST_F(SliderTest, PressOnTheThumbDoesNotJump) {
    ASSERT_TRUE(slider.set_value(0.5).ok());
    h.frame();
    const float grab = thumb_centre_x() + 5;  // right of the thumb's centre, on the thumb
    h.press(grab, track_y());
    EXPECT_EQ(slider.value(), 0.5);
    EXPECT_TRUE(changes.empty());
    // Dragging keeps the grab offset: the value follows the pointer's motion.
    h.move(grab + (x_at(0.6) - x_at(0.5)), track_y());
    EXPECT_NEAR(slider.value(), 0.6, 1e-6);
    h.release(grab, track_y());
}

TEST_F(SliderTest, KeysStepPageAndGoToTheEnds) {
    h.key(ui::Key::tab);
    ASSERT_TRUE(slider.focused());
    h.key(ui::Key::right);
    EXPECT_NEAR(slider.value(), 0.01, 1e-12);  // continuous: 1/100 of the range
    h.key(ui::Key::up);
    EXPECT_NEAR(slider.value(), 0.02, 1e-12);
    h.key(ui::Key::page_up);
    EXPECT_NEAR(slider.value(), 0.12, 1e-12);
    h.key(ui::Key::left);
    h.key(ui::Key::down);
    EXPECT_NEAR(slider.value(), 0.10, 1e-12);
    h.key(ui::Key::page_down);
    EXPECT_NEAR(slider.value(), 0.0, 1e-12);
    h.key(ui::Key::end);
    EXPECT_EQ(slider.value(), 1);
    h.key(ui::Key::right);  // at the end: no change, no callback
    h.key(ui::Key::home);
    EXPECT_EQ(slider.value(), 0);
    EXPECT_EQ(changes.size(), 8u);
    // The gamepad's right arrives as the Right key.
    h.ctx.handle(ui::GamepadEvent{ui::GamepadButton::dpad_right, true});
    h.ctx.handle(ui::GamepadEvent{ui::GamepadButton::dpad_right, false});
    EXPECT_NEAR(slider.value(), 0.01, 1e-12);
}

TEST_F(SliderTest, IntegerModeSnaps) {
    ASSERT_TRUE(slider.set_range(0, 10).ok());
    ASSERT_TRUE(slider.set_step(1).ok());
    ASSERT_TRUE(slider.set_value(3.4).ok());
    EXPECT_EQ(slider.value(), 3);
    h.frame();
    h.press(x_at(0.66), track_y());
    EXPECT_EQ(slider.value(), 7);
    h.release(x_at(0.66), track_y());
    h.key(ui::Key::right);
    EXPECT_EQ(slider.value(), 8);
    h.key(ui::Key::page_down);
    EXPECT_EQ(slider.value(), 0);
    EXPECT_EQ(changes, (std::vector<double>{7, 8, 0}));
}

TEST_F(SliderTest, MaxStaysReachableOffTheStepGrid) {
    ASSERT_TRUE(slider.set_range(0, 10).ok());
    ASSERT_TRUE(slider.set_step(3).ok());
    ASSERT_TRUE(slider.set_value(9.4).ok());
    EXPECT_EQ(slider.value(), 9);
    ASSERT_TRUE(slider.set_value(9.6).ok());
    EXPECT_EQ(slider.value(), 10);
    h.key(ui::Key::tab);
    h.key(ui::Key::left);
    EXPECT_EQ(slider.value(), 6);  // 7 snaps to the grid
}

TEST_F(SliderTest, TheValueLabelShowsTheValue) {
    ASSERT_TRUE(slider.set_range(0, 100).ok());
    ASSERT_TRUE(slider.set_value(42.5).ok());
    ASSERT_TRUE(slider.set_value_label(true, 1).ok());
    EXPECT_EQ(h.ctx.tree().get(slider.label_node())->text, "42.5");
    ASSERT_TRUE(slider.set_value_label(true, 0).ok());
    EXPECT_EQ(h.ctx.tree().get(slider.label_node())->text, "42");  // printf rounds half to even
    ASSERT_TRUE(slider.set_range(-1, 0).ok());
    EXPECT_EQ(h.ctx.tree().get(slider.label_node())->text, "0");  // never "-0"
}

TEST_F(SliderTest, MovingRelaysOutTheTrackOnly) {
    ASSERT_TRUE(slider.set_value_label(true, 2).ok());
    h.key(ui::Key::tab);
    h.frame();
    const std::uint64_t root_layouts = h.ctx.tree().get(h.ctx.root())->layout_count;
    const ui::NodeRect before = h.box(slider.node());
    h.key(ui::Key::right);
    ASSERT_TRUE(h.frame());
    // The track (fixed size: a boundary) with the fill and thumb (the rail
    // is clean), and the label (fixed to its widest value: a boundary too).
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 4u);
    EXPECT_EQ(h.ctx.tree().get(h.ctx.root())->layout_count, root_layouts);
    EXPECT_EQ(h.box(slider.node()), before);
    // Fill (new width) and label (new text) repaint; the thumb only moved,
    // so its instances are translated.
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 2u);
    EXPECT_EQ(h.ctx.ui().stats().translated, 1u);
}

TEST_F(SliderTest, DisabledIgnoresInput) {
    slider.set_enabled(false);
    h.press(x_at(0.5), track_y());
    h.release(x_at(0.5), track_y());
    h.key(ui::Key::tab);
    h.key(ui::Key::end);
    EXPECT_EQ(slider.value(), 0);
    EXPECT_TRUE(changes.empty());
    EXPECT_EQ(h.ctx.tree().get(slider.fill_node())->box.fill, h.ctx.theme().color(R::text_disabled));
}

struct SliderPixels : test::WidgetGlTest {};

TEST_F(SliderPixels, FillUpToTheThumbThenTheRail) {
    test::WidgetHarness h(240, 40);
    ASSERT_TRUE(h.ctx.tree().set_padding(h.ctx.root(), ui::Edges::all(8)).ok());
    Slider& slider = h.ctx.make<Slider>(h.ctx.root());
    ASSERT_TRUE(slider.set_range(0, 100).ok());
    ASSERT_TRUE(slider.set_step(1).ok());
    ASSERT_TRUE(slider.set_value(30).ok());
    ASSERT_TRUE(slider.set_value_label(true, 0).ok());
    const test::WidgetImage img = render_widgets(h, 240, 40, "slider");
    const ui::Theme& th = h.ctx.theme();
    const ui::NodeRect track = h.box(slider.track_node()), thumb = h.box(slider.thumb_node());
    const int y = static_cast<int>(track.y + track.height / 2);
    auto pixel = [&](float x, int dy = 0) { return img.at(static_cast<int>(x), y + dy); };
    EXPECT_LE(test::color_distance(pixel(track.x + 10), th.color(R::accent)), 1);
    EXPECT_LE(test::color_distance(pixel(thumb.x + thumb.width + 20), th.color(R::control_border)), 1);
    EXPECT_LE(test::color_distance(pixel(thumb.x + thumb.width / 2), th.color(R::accent)), 1);
    // Above the rail, beside the thumb: the window.
    EXPECT_LE(test::color_distance(pixel(track.x + 10, -5), th.color(R::window)), 1);
}

}  // namespace
}  // namespace lucid::widgets
