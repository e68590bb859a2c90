// widgets/progress_bar: values outside [0, 1] (and NaN/Inf) are refused,
// the fill is value x length, the label reads "42 %", a new value relays
// out the fill and the label only, and the pixels show the fill.
#include <gtest/gtest.h>

#include <limits>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/progress_bar.hpp>

namespace lucid::widgets {
namespace {

using R = ui::ColorRole;

struct ProgressTest : ::testing::Test {
    test::WidgetHarness h;
    ProgressBar& bar = h.ctx.make<ProgressBar>(h.ctx.root());

    void SetUp() override { h.frame(); }
    const ui::Node& node(ui::NodeId n) { return *h.ctx.tree().get(n); }
};

TEST_F(ProgressTest, ValidatesTheValue) {
    ASSERT_TRUE(bar.set_value(0.5).ok());
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (double bad : {-0.01, 1.01, nan, inf, -inf}) {
        const Status s = bar.set_value(bad);
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().code, ErrorCode::invalid_argument);
        EXPECT_NE(s.error().message.find("within [0, 1]"), std::string::npos) << s.error().message;
    }
    EXPECT_EQ(bar.value(), 0.5);
    EXPECT_FALSE(bar.set_length(std::numeric_limits<float>::infinity()).ok());
    EXPECT_FALSE(bar.set_length(1).ok());
}

TEST_F(ProgressTest, TheFillIsTheValueTimesTheLength) {
    ASSERT_TRUE(bar.set_length(200).ok());
    ASSERT_TRUE(bar.set_value(0.25).ok());
    h.frame();
    EXPECT_EQ(h.box(bar.track_node()).width, 200);
    EXPECT_EQ(h.box(bar.fill_node()).width, 50);
    EXPECT_EQ(h.box(bar.fill_node()).height, h.box(bar.track_node()).height);
    ASSERT_TRUE(bar.set_value(1).ok());
    h.frame();
    EXPECT_EQ(h.box(bar.fill_node()).width, 200);
}

TEST_F(ProgressTest, TheLabelShowsWholePercents) {
    bar.set_label(true);
    ASSERT_TRUE(bar.set_value(0.424).ok());
    EXPECT_EQ(node(bar.label_node()).text, "42 %");
    ASSERT_TRUE(bar.set_value(0.425).ok());
    EXPECT_EQ(node(bar.label_node()).text, "43 %");  // to the nearest, halves up
    ASSERT_TRUE(bar.set_value(1).ok());
    EXPECT_EQ(node(bar.label_node()).text, "100 %");
}

TEST_F(ProgressTest, ANewValueRelaysOutTheFillAndLabelOnly) {
    bar.set_label(true);
    ASSERT_TRUE(bar.set_value(0.1).ok());
    h.frame();
    const ui::NodeRect before = h.box(bar.node());
    ASSERT_TRUE(bar.set_value(0.6).ok());
    ASSERT_TRUE(h.frame());
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 3u);  // the track (a boundary), its fill, the label
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 2u);   // the fill and the label
    EXPECT_EQ(h.box(bar.node()), before);
    ASSERT_TRUE(bar.set_value(0.6).ok());
    EXPECT_FALSE(h.frame());
}

TEST_F(ProgressTest, NotFocusable) {
    h.key(ui::Key::tab);
    EXPECT_EQ(h.ctx.input().focused(), ui::NodeId{});
}

struct ProgressPixels : test::WidgetGlTest {};

TEST_F(ProgressPixels, AccentUpToTheValue) {
    test::WidgetHarness h(300, 40);
    ASSERT_TRUE(h.ctx.tree().set_padding(h.ctx.root(), ui::Edges::all(8)).ok());
    ProgressBar& bar = h.ctx.make<ProgressBar>(h.ctx.root(), 0.42);
    bar.set_label(true);
    const test::WidgetImage img = render_widgets(h, 300, 40, "progress_bar");
    const ui::Theme& th = h.ctx.theme();
    const ui::NodeRect track = h.box(bar.track_node());
    const int y = static_cast<int>(track.y + track.height / 2);
    auto at_fraction = [&](float f) { return img.at(static_cast<int>(track.x + track.width * f), y); };
    EXPECT_LE(test::color_distance(at_fraction(0.40f), th.color(R::accent)), 1);
    EXPECT_LE(test::color_distance(at_fraction(0.44f), th.color(R::control_border)), 1);
}

}  // namespace
}  // namespace lucid::widgets
