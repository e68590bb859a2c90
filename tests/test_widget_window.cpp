// Window: dragging by the title bar moves it by exactly the pointer delta,
// the grip resizes (down to the minimum), the close button hides it, presses
// raise it above its siblings, it lives on the overlay layer, bad numbers are
// refused, and its translucent background and shadow are drawn.
#include <gtest/gtest.h>

#include <cmath>

#include "support/widget_gl.hpp"
#include <lucid/ui/hit_test.hpp>
#include <lucid/widgets/window.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::Window;

namespace {

struct Scene {
    test::WidgetHarness h;
    NodeId backdrop;
    Window* win = nullptr;
    int closes = 0;

    explicit Scene(ui::Theme theme = ui::Theme::dark()) {
        h.ctx.set_theme(theme);
        NodeTree& t = h.ctx.tree();
        backdrop = t.create().value();
        (void)t.append_child(h.ctx.root(), backdrop);
        (void)t.set_width(backdrop, Size::percent(100));
        (void)t.set_height(backdrop, Size::percent(100));
        (void)t.set_fill(backdrop, {200, 40, 40, 255});
        win = &h.ctx.make<Window>(h.ctx.root(), "Inspector", 100, 80, 300, 200);
        win->on_close = [this] { ++closes; };
        h.frame();
    }
};

}  // namespace

TEST(Window, ItSitsAtItsPositionOnTheOverlayLayer) {
    Scene s;
    const NodeRect box = s.h.box(s.win->node());
    EXPECT_EQ(box.x, 100);
    EXPECT_EQ(box.y, 80);
    EXPECT_EQ(box.width, 300);
    EXPECT_EQ(box.height, 200);
    EXPECT_EQ(s.h.ctx.tree().get(s.win->node())->effective_layer, Layer::overlay);
    // Hit above the backdrop, which is drawn on the content layer.
    EXPECT_TRUE(is_in_subtree(s.h.ctx.tree(), hit_test(s.h.ctx.tree(), 200, 200), s.win->node()));
    const NodeRect title = s.h.box(s.win->title_bar());
    EXPECT_EQ(title.y, 80 + s.h.ctx.theme().border_width);
    EXPECT_EQ(s.h.box(s.win->content()).y, title.y + title.height);
}

TEST(Window, DraggingTheTitleBarMovesItByExactlyThePointerDelta) {
    Scene s;
    const auto [x, y] = s.h.center(s.win->title_bar());
    s.h.drag(x - 60, y, x - 60 + 137.25f, y - 41.5f, 7);
    EXPECT_EQ(s.win->x(), 100 + 137.25f);
    EXPECT_EQ(s.win->y(), 80 - 41.5f);
    s.h.frame();
    EXPECT_FALSE(s.h.frame());  // after the move, nothing
    EXPECT_EQ(s.h.box(s.win->node()).x, 237.25f);
    EXPECT_EQ(s.h.box(s.win->node()).y, 38.5f);
    // Captured: a drag far outside the window still follows.
    s.h.drag(x + 77.25f, y - 41.5f, 5, 590, 3);
    EXPECT_EQ(s.win->x(), 237.25f + 5 - (x + 77.25f));
    EXPECT_EQ(s.win->y(), 38.5f + 590 - (y - 41.5f));
}

TEST(Window, TheGripResizesDownToTheMinimum) {
    Scene s;
    const auto [x, y] = s.h.center(s.win->resize_grip());
    s.h.drag(x, y, x + 50, y + 30);
    EXPECT_EQ(s.win->width(), 350);
    EXPECT_EQ(s.win->height(), 230);
    s.h.frame();
    EXPECT_EQ(s.h.box(s.win->node()).width, 350);
    const NodeRect grip = s.h.box(s.win->resize_grip());
    EXPECT_EQ(grip.x + grip.width, 100 + 350 - 2);  // still in the corner
    const auto [x2, y2] = s.h.center(s.win->resize_grip());
    s.h.drag(x2, y2, x2 - 1000, y2 - 1000);
    EXPECT_EQ(s.win->width(), s.win->min_width());
    EXPECT_EQ(s.win->height(), s.win->min_height());
    EXPECT_EQ(s.win->x(), 100);  // the corner does not move
}

TEST(Window, TheGripAsksForAResizeCursor) {
    Scene s;
    const auto [x, y] = s.h.center(s.win->resize_grip());
    s.h.move(x, y);
    EXPECT_EQ(s.h.platform.cursor(), Cursor::resize_all);
    s.h.move(200, 200);
    EXPECT_EQ(s.h.platform.cursor(), Cursor::arrow);
}

TEST(Window, TheCloseButtonHidesItOnRelease) {
    Scene s;
    const auto [x, y] = s.h.center(s.win->close_button());
    s.h.press(x, y);
    s.h.release(x - 100, y);  // released elsewhere: not a click
    EXPECT_TRUE(s.win->is_open());
    s.h.click(x, y);
    EXPECT_FALSE(s.win->is_open());
    EXPECT_EQ(s.closes, 1);
    s.h.frame();
    EXPECT_EQ(hit_test(s.h.ctx.tree(), 200, 200), s.backdrop);  // nothing of it is hit
    s.win->show();
    s.h.frame();
    EXPECT_TRUE(is_in_subtree(s.h.ctx.tree(), hit_test(s.h.ctx.tree(), 200, 200), s.win->node()));
}

TEST(Window, APressRaisesItAboveItsSiblings) {
    Scene s;
    auto& second = s.h.ctx.make<Window>(s.h.ctx.root(), "Second", 250, 150, 300, 200);
    s.h.frame();
    NodeTree& t = s.h.ctx.tree();
    EXPECT_TRUE(is_in_subtree(t, hit_test(t, 300, 200), second.node()));  // the later one is above
    s.h.click(150, 200);  // the first window's body, outside the second
    s.h.frame();
    EXPECT_TRUE(is_in_subtree(t, hit_test(t, 300, 200), s.win->node()));
    EXPECT_EQ(s.h.box(s.win->node()).x, 100);  // raising moved nothing
}

TEST(Window, BadNumbersAreRefusedAndChangeNothing) {
    Scene s;
    auto bad = s.win->move_to(std::nanf(""), 0);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("finite"), std::string::npos);
    EXPECT_FALSE(s.win->resize(INFINITY, 10));
    EXPECT_EQ(s.win->x(), 100);
    EXPECT_EQ(s.win->width(), 300);
    auto& odd = s.h.ctx.make<Window>(s.h.ctx.root(), "Odd", NAN, 0, -5, INFINITY);
    EXPECT_EQ(odd.x(), 0);
    EXPECT_EQ(odd.width(), 320);
}

class WindowGl : public test::WidgetGlTest {};

TEST_F(WindowGl, TheOverlayThemeShowsTheBackdropThroughTheWindowAndAShadowBelowIt) {
    Scene s(ui::Theme::overlay());
    const test::WidgetImage img = render_widgets(s.h, 480, 340, "window");
    const Rgba8 backdrop{200, 40, 40, 255};
    const Rgba8 panel = s.h.ctx.theme().color(ColorRole::panel);
    ASSERT_LT(panel.a, 255);
    // Inside the body, far from every edge: the shadow at full strength under
    // the panel colour, both over the backdrop with straight alpha.
    const NodeRect body = s.h.box(s.win->content());
    const Rgba8 seen = img.at(static_cast<int>(body.x + 150), static_cast<int>(body.y + 80));
    const float a = panel.a / 255.0f, shade = 1 - ShadowStyle{}.color.a / 255.0f;
    EXPECT_NEAR(seen.r, panel.r * a + backdrop.r * shade * (1 - a), 2);
    EXPECT_NEAR(seen.g, panel.g * a + backdrop.g * shade * (1 - a), 2);
    EXPECT_NEAR(seen.b, panel.b * a + backdrop.b * shade * (1 - a), 2);
    // Just below the window the shadow darkens the backdrop; far away it does not.
    const Rgba8 under = img.at(250, 80 + 200 + 4);
    EXPECT_LT(under.r, backdrop.r - 10);
    EXPECT_EQ(img.at(250, 335), backdrop);
    EXPECT_EQ(img.at(20, 20), backdrop);
    // The title bar is its own colour, and its title has ink.
    const NodeRect title = s.h.box(s.win->title_bar());
    const Rgba8 bar = img.at(static_cast<int>(title.x + title.width / 2), static_cast<int>(title.y + title.height / 2));
    EXPECT_GT(test::color_distance(bar, seen), 5);
    int ink = 0;
    for (int x = static_cast<int>(title.x); x < static_cast<int>(title.x + 80); ++x) {
        for (int y = static_cast<int>(title.y); y < static_cast<int>(title.y + title.height); ++y) {
            ink += img.at(x, y).r > 150 && img.at(x, y).g > 150 ? 1 : 0;  // light text on the dark bar
        }
    }
    EXPECT_GT(ink, 40);
}
