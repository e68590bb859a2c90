// Scrollbar on its own: thumb length and place from the range, paging on
// the track, dragging with capture, on_scroll only for the user's moves,
// moving the thumb without layout, and bad ranges.
#include <gtest/gtest.h>

#include <cmath>

#include "support/widget_gl.hpp"
#include <lucid/widgets/scrollbar.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::Axis;
using lucid::widgets::Scrollbar;

namespace {

struct Scene {
    test::WidgetHarness h;
    Scrollbar* bar = nullptr;
    std::vector<double> scrolls;

    explicit Scene(Axis axis = Axis::vertical) {
        NodeTree& t = h.ctx.tree();
        (void)t.set_padding(h.ctx.root(), {10, 10, 0, 0});
        bar = &h.ctx.make<Scrollbar>(h.ctx.root(), axis);
        (void)t.set_width(bar->node(), Size::px(axis == Axis::vertical ? 10 : 200));
        (void)t.set_height(bar->node(), Size::px(axis == Axis::vertical ? 200 : 10));
        EXPECT_TRUE(bar->set_range(1000, 200));
        bar->on_scroll = [this](double p) { scrolls.push_back(p); };
        h.frame();
    }
    // How far the thumb sits inside the track, from its thickness.
    float inset() {
        const NodeRect t = h.box(bar->thumb());
        const float thickness = bar->axis() == Axis::vertical ? t.width : t.height;
        return (h.ctx.theme().scrollbar_width - thickness) / 2;
    }
};

}  // namespace

TEST(Scrollbar, TheThumbIsTheVisibleShareOfTheTrack) {
    Scene s;
    const NodeRect thumb = s.h.box(s.bar->thumb());
    EXPECT_EQ(thumb.height, 200 * 200 / 1000 - 2 * s.inset());
    EXPECT_EQ(thumb.y, 10 + s.inset());
    ASSERT_TRUE(s.bar->set_position(400));  // half way: (200 - 40) / 2 down
    s.h.frame();
    EXPECT_EQ(s.h.ctx.ui().stats().layout_calls, 0u);  // the track's offset moves it
    EXPECT_EQ(s.h.box(s.bar->thumb()).y, 10 + 80 + s.inset());
    EXPECT_TRUE(s.scrolls.empty());  // the program moved it, not the user
    ASSERT_TRUE(s.bar->set_range(100000, 200));  // a short thumb stays grabbable
    s.h.frame();
    EXPECT_EQ(s.h.box(s.bar->thumb()).height, 2 * s.h.ctx.theme().scrollbar_width - 2 * s.inset());
    ASSERT_TRUE(s.bar->set_range(100, 200));  // all visible: the thumb fills the track
    s.h.frame();
    EXPECT_EQ(s.bar->position(), 0);
    EXPECT_EQ(s.h.box(s.bar->thumb()).height, 200 - 2 * s.inset());
}

TEST(Scrollbar, PressingTheTrackPagesAndDraggingTheThumbFollows) {
    Scene s;
    s.h.click(15, 10 + 150);  // below the thumb
    EXPECT_EQ(s.bar->position(), 200);
    s.h.click(15, 10 + 150);
    s.h.frame();
    s.h.click(15, 10 + 5);  // above it
    EXPECT_EQ(s.scrolls, (std::vector<double>{200, 400, 200}));
    s.h.frame();
    const auto [x, y] = s.h.center(s.bar->thumb());
    s.h.drag(x, y, x + 100, y + 16);  // 160 px of travel for 800: 16 px is 80
    EXPECT_EQ(s.bar->position(), 280);
    EXPECT_FALSE(s.bar->dragging());
}

TEST(Scrollbar, AHorizontalBarWorksAlongX) {
    Scene s(Axis::horizontal);
    const NodeRect thumb = s.h.box(s.bar->thumb());
    EXPECT_EQ(thumb.width, 40 - 2 * s.inset());
    s.h.click(10 + 190, 15);
    EXPECT_EQ(s.bar->position(), 200);
}

TEST(Scrollbar, BadRangesAreRefusedAndChangeNothing) {
    Scene s;
    ASSERT_TRUE(s.bar->set_position(300));
    EXPECT_FALSE(s.bar->set_range(std::nan(""), 10));
    EXPECT_FALSE(s.bar->set_range(10, -1));
    EXPECT_FALSE(s.bar->set_position(INFINITY));
    EXPECT_EQ(s.bar->content(), 1000);
    EXPECT_EQ(s.bar->position(), 300);
    ASSERT_TRUE(s.bar->set_position(5000));  // clamped
    EXPECT_EQ(s.bar->position(), 800);
}

class ScrollbarGl : public test::WidgetGlTest {};

TEST_F(ScrollbarGl, HoverBrightensTheThumb) {
    Scene s;
    const auto [x, y] = s.h.center(s.bar->thumb());
    const Rgba8 before = render_widgets(s.h, 40, 230, "scrollbar").at(static_cast<int>(x), static_cast<int>(y));
    s.h.move(x, y);
    const Rgba8 after = render_widgets(s.h, 40, 230, "scrollbar_hover").at(static_cast<int>(x), static_cast<int>(y));
    EXPECT_GT(after.r, before.r + 10);
    // Below the bar: the window colour only.
    const test::WidgetImage img = render_widgets(s.h, 40, 230, "scrollbar_hover");
    EXPECT_EQ(img.at(15, 220), s.h.ctx.theme().color(ColorRole::window));
}
