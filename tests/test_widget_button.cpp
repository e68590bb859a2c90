// widgets/button (and the Clickable behaviour it shares with checkboxes and
// toggles): click on release inside, cancel by dragging off, Enter/Space,
// the pressed, hovered, accent and disabled looks, Tab order through the
// basic controls, and that hovering repaints the hovered button only.
#include <gtest/gtest.h>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/checkbox.hpp>
#include <lucid/widgets/progress_bar.hpp>
#include <lucid/widgets/radio_group.hpp>
#include <lucid/widgets/separator.hpp>
#include <lucid/widgets/slider.hpp>
#include <lucid/widgets/toggle.hpp>

namespace lucid::widgets {
namespace {

using R = ui::ColorRole;

struct ButtonTest : ::testing::Test {
    test::WidgetHarness h;
    Button& ok = h.ctx.make<Button>(h.ctx.root(), "OK");
    int clicks = 0;

    void SetUp() override {
        ok.on_click = [this] { ++clicks; };
        h.frame();
    }
    const ui::Node& root_of(const Widget& w) { return *h.ctx.tree().get(w.node()); }
    Rgba8 theme_color(R role) { return h.ctx.theme().color(role); }
};

TEST_F(ButtonTest, SizesFromTheTheme) {
    const ui::NodeRect box = h.box(ok.node());
    const ui::Theme& th = h.ctx.theme();
    EXPECT_EQ(box.height, th.control_height);
    const ui::Node* label = h.ctx.tree().get(ok.label_node());
    // Padding on both sides of the text.
    EXPECT_FLOAT_EQ(box.width, label->rect.width + 4 * th.padding);
    EXPECT_EQ(root_of(ok).box.radii.top_left, th.control_radius);
}

TEST_F(ButtonTest, ClickFiresOnReleaseInside) {
    h.click(ok.node());
    EXPECT_EQ(clicks, 1);
    h.click(ok.label_node());  // the text is part of the button
    EXPECT_EQ(clicks, 2);
}

TEST_F(ButtonTest, PressAloneDoesNotFire) {
    const auto [x, y] = h.center(ok.node());
    h.press(x, y);
    EXPECT_EQ(clicks, 0);
    EXPECT_TRUE(ok.pressed());
    h.release(x, y);
    EXPECT_EQ(clicks, 1);
    EXPECT_FALSE(ok.pressed());
}

TEST_F(ButtonTest, DraggingOffBeforeTheReleaseCancels) {
    const auto [x, y] = h.center(ok.node());
    h.drag(x, y, 400, 300);
    EXPECT_EQ(clicks, 0);
    EXPECT_FALSE(ok.pressed());
    // Off and back on again before the release: it fires.
    h.press(x, y);
    h.move(400, 300);
    h.move(x, y);
    h.release(x, y);
    EXPECT_EQ(clicks, 1);
}

TEST_F(ButtonTest, RightButtonDoesNotClick) {
    const auto [x, y] = h.center(ok.node());
    h.ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::right, true});
    h.ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::right, false});
    EXPECT_EQ(clicks, 0);
}

TEST_F(ButtonTest, PressedLookWhileHeld) {
    const auto [x, y] = h.center(ok.node());
    h.move(x, y);
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::control_hover));
    h.press(x, y);
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::control_pressed));
    h.move(400, 300);  // held: still pressed, wherever the pointer goes
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::control_pressed));
    h.release(400, 300);
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::control));
}

TEST_F(ButtonTest, EnterAndSpaceActivateTheFocusedButton) {
    h.key(ui::Key::enter);  // not focused yet
    EXPECT_EQ(clicks, 0);
    h.key(ui::Key::tab);
    ASSERT_EQ(h.ctx.input().focused(), ok.node());
    EXPECT_TRUE(ok.focused());
    EXPECT_EQ(root_of(ok).box.border, theme_color(R::focus_ring));
    EXPECT_EQ(root_of(ok).box.border_width, h.ctx.theme().focus_ring_width);
    h.key(ui::Key::enter);
    h.key(ui::Key::space);
    EXPECT_EQ(clicks, 2);
    // A held key repeats; the button fires once.
    h.ctx.handle(ui::KeyEvent{ui::Key::space, true, false});
    h.ctx.handle(ui::KeyEvent{ui::Key::space, true, true});
    h.ctx.handle(ui::KeyEvent{ui::Key::space, true, true});
    h.ctx.handle(ui::KeyEvent{ui::Key::space, false, false});
    EXPECT_EQ(clicks, 3);
}

TEST_F(ButtonTest, ClickingFocusesIt) {
    h.click(ok.node());
    EXPECT_EQ(h.ctx.input().focused(), ok.node());
}

TEST_F(ButtonTest, AccentStyle) {
    ok.set_accent(true);
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::accent));
    EXPECT_EQ(h.ctx.tree().get(ok.label_node())->box.text_color, theme_color(R::text_on_accent));
    h.frame();
    h.move(h.center(ok.node()).first, h.center(ok.node()).second);
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::accent_hover));
}

TEST_F(ButtonTest, ColourOverridesWin) {
    const Rgba8 red{200, 0, 0, 255};
    ok.override_color(R::control, red);
    EXPECT_EQ(root_of(ok).box.fill, red);
    ok.clear_overrides();
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::control));
}

TEST_F(ButtonTest, DisabledIgnoresInputAndLooksDisabled) {
    ok.set_accent(true);
    ok.set_enabled(false);
    EXPECT_EQ(h.ctx.tree().get(ok.label_node())->box.text_color, theme_color(R::text_disabled));
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::control));  // no accent, no hover
    h.move(h.center(ok.node()).first, h.center(ok.node()).second);
    EXPECT_EQ(root_of(ok).box.fill, theme_color(R::control));
    h.click(ok.node());
    EXPECT_FALSE(ok.pressed());
    h.key(ui::Key::tab);  // nothing focusable
    h.key(ui::Key::enter);
    EXPECT_EQ(clicks, 0);
    EXPECT_EQ(h.ctx.input().focused(), ui::NodeId{});
}

TEST_F(ButtonTest, DisablingTheFocusedButtonDropsFocus) {
    h.key(ui::Key::tab);
    ASSERT_TRUE(ok.focused());
    ok.set_enabled(false);
    EXPECT_EQ(h.ctx.input().focused(), ui::NodeId{});
    h.key(ui::Key::space);
    EXPECT_EQ(clicks, 0);
}

TEST_F(ButtonTest, AThemeSwitchRestylesWithoutRelayout) {
    h.ctx.set_theme(ui::Theme::light());
    EXPECT_EQ(root_of(ok).box.fill, ui::Theme::light().color(R::control));
    EXPECT_EQ(h.ctx.tree().get(ok.label_node())->box.text_color, ui::Theme::light().color(R::text));
    ASSERT_TRUE(h.frame());
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);  // same sizes in both themes
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 2u);   // box and label
}

TEST_F(ButtonTest, NewTextResizesTheButton) {
    const float before = h.box(ok.node()).width;
    ok.set_text("Apply changes");
    h.frame();
    EXPECT_GT(h.box(ok.node()).width, before);
}

TEST_F(ButtonTest, NothingChangedMeansNoWork) {
    EXPECT_FALSE(h.frame());
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 0u);
    // Setting what it already has marks nothing either.
    ok.set_text("OK");
    ok.set_accent(false);
    ok.set_enabled(true);
    EXPECT_FALSE(h.frame());
}

TEST(ButtonDirtyTracking, HoveringRepaintsThatButtonsNodesOnly) {
    test::WidgetHarness h;
    Button& a = h.ctx.make<Button>(h.ctx.root(), "One");
    Button& b = h.ctx.make<Button>(h.ctx.root(), "Two");
    Button& c = h.ctx.make<Button>(h.ctx.root(), "Three");
    h.frame();
    auto paints = [&](ui::NodeId n) { return h.ctx.tree().get(n)->paint_count; };
    const std::uint64_t before[] = {paints(a.node()), paints(a.label_node()), paints(b.node()),
                                    paints(b.label_node()), paints(c.node()), paints(c.label_node())};
    const auto [x, y] = h.center(b.node());
    h.move(x, y);
    ASSERT_TRUE(b.hovered());
    ASSERT_TRUE(h.frame());
    // One node repainted: b's box (its label's colour did not change), in place.
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 1u);
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    EXPECT_FALSE(h.ctx.ui().stats().rebuilt);
    EXPECT_EQ(paints(b.node()), before[2] + 1);
    EXPECT_EQ(paints(a.node()), before[0]);
    EXPECT_EQ(paints(a.label_node()), before[1]);
    EXPECT_EQ(paints(b.label_node()), before[3]);
    EXPECT_EQ(paints(c.node()), before[4]);
    EXPECT_EQ(paints(c.label_node()), before[5]);
    // Moving within the button changes nothing; leaving repaints it again.
    h.move(x + 2, y);
    EXPECT_FALSE(h.frame());
    h.move(700, 500);
    ASSERT_TRUE(h.frame());
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 1u);
    EXPECT_EQ(paints(b.node()), before[2] + 2);
}

TEST(BasicControlsFocus, TabAndShiftTabVisitTheControlsInTreeOrder) {
    test::WidgetHarness h;
    Button& button = h.ctx.make<Button>(h.ctx.root(), "Button");
    Checkbox& check = h.ctx.make<Checkbox>(h.ctx.root(), "Check");
    Toggle& toggle = h.ctx.make<Toggle>(h.ctx.root(), "Toggle");
    RadioGroup& radio = h.ctx.make<RadioGroup>(h.ctx.root(), std::vector<std::string>{"A", "B", "C"});
    Slider& slider = h.ctx.make<Slider>(h.ctx.root());
    Button& disabled = h.ctx.make<Button>(h.ctx.root(), "Off");
    disabled.set_enabled(false);
    ASSERT_TRUE(radio.set_selected(1).ok());
    h.frame();
    // The radio group is one stop: its selected option.
    const ui::NodeId order[] = {button.node(), check.node(), toggle.node(), radio.option(1).node(), slider.node()};
    for (int round = 0; round < 2; ++round) {
        for (ui::NodeId expected : order) {
            h.key(ui::Key::tab);
            EXPECT_EQ(h.ctx.input().focused(), expected);
        }
    }
    for (int i = 3; i >= 0; --i) {
        h.key(ui::Key::tab, ui::mod_shift);
        EXPECT_EQ(h.ctx.input().focused(), order[i]);
    }
    // The gamepad moves focus the same way.
    h.ctx.handle(ui::GamepadEvent{ui::GamepadButton::dpad_down, true});
    EXPECT_EQ(h.ctx.input().focused(), order[1]);
}

struct ButtonPixels : test::WidgetGlTest {};

TEST_F(ButtonPixels, ButtonsDrawTheirFillsAndText) {
    test::WidgetHarness h(360, 48);
    Button& plain = h.ctx.make<Button>(h.ctx.root(), "Cancel");
    Button& accent = h.ctx.make<Button>(h.ctx.root(), "Save", true);
    Button& hovered = h.ctx.make<Button>(h.ctx.root(), "Hover");
    Button& off = h.ctx.make<Button>(h.ctx.root(), "Disabled");
    off.set_enabled(false);
    ASSERT_TRUE(h.ctx.tree().set_padding(h.ctx.root(), ui::Edges::all(12)).ok());
    ASSERT_TRUE(h.ctx.tree().set_gap(h.ctx.root(), 8).ok());
    h.frame();
    h.move(h.center(hovered.node()).first, h.center(hovered.node()).second);
    const test::WidgetImage img = render_widgets(h, 360, 48, "buttons");
    const ui::Theme& th = h.ctx.theme();
    // Inside each box, left of the text (in the padding), away from the border.
    auto fill_at = [&](const Button& b) {
        const ui::NodeRect r = h.box(b.node());
        return img.at(static_cast<int>(r.x + th.padding), static_cast<int>(r.y + r.height / 2));
    };
    EXPECT_LE(test::color_distance(fill_at(plain), th.color(R::control)), 1);
    EXPECT_LE(test::color_distance(fill_at(accent), th.color(R::accent)), 1);
    EXPECT_LE(test::color_distance(fill_at(hovered), th.color(R::control_hover)), 1);
    EXPECT_LE(test::color_distance(fill_at(off), th.color(R::control)), 1);
    // The text is there: the accent button's label box holds near-white pixels.
    const ui::NodeRect label = h.box(accent.label_node());
    int bright = 0;
    for (int y = static_cast<int>(label.y); y < static_cast<int>(label.y + label.height); ++y) {
        for (int x = static_cast<int>(label.x); x < static_cast<int>(label.x + label.width); ++x) {
            const Rgba8 p = img.at(x, y);
            if (p.r > 200 && p.g > 200 && p.b > 200) ++bright;
        }
    }
    EXPECT_GT(bright, 20);
    // Outside every button: the window colour.
    EXPECT_LE(test::color_distance(img.at(4, 4), th.color(R::window)), 1);
}

// Every basic control in one column, to look at side by side (PNG) in each
// theme and at a content scale of 2; the pixels checked are the window and
// the accent of the checked box, which must follow the theme and the scale.
struct GalleryPixels : test::WidgetGlTest {
    void gallery(const ui::Theme& theme, float scale, const char* name) {
        test::WidgetHarness h(300, 330);
        h.ctx.set_theme(theme);
        h.ctx.handle(ui::ContentScale{scale});
        ui::NodeTree& t = h.ctx.tree();
        ASSERT_TRUE(t.set_direction(h.ctx.root(), ui::Direction::column).ok());
        ASSERT_TRUE(t.set_padding(h.ctx.root(), ui::Edges::all(12)).ok());
        ASSERT_TRUE(t.set_gap(h.ctx.root(), theme.gap).ok());
        const ui::NodeId row = t.create().value();
        ASSERT_TRUE(t.append_child(h.ctx.root(), row).ok());
        ASSERT_TRUE(t.set_gap(row, theme.gap).ok());
        h.ctx.make<Button>(row, "Cancel");
        h.ctx.make<Button>(row, "Save", true);
        h.ctx.make<Button>(row, "Disabled").set_enabled(false);
        Checkbox& check = h.ctx.make<Checkbox>(h.ctx.root(), "Show grid", true);
        h.ctx.make<Checkbox>(h.ctx.root(), "Snap to grid");
        h.ctx.make<Toggle>(h.ctx.root(), "Wireframe", true);
        h.ctx.make<RadioGroup>(h.ctx.root(), std::vector<std::string>{"Low", "Medium", "High"});
        Separator& line = h.ctx.make<Separator>(h.ctx.root());
        ASSERT_TRUE(line.set_length(ui::Size::px(276)).ok());
        Slider& slider = h.ctx.make<Slider>(h.ctx.root());
        ASSERT_TRUE(slider.set_value(0.35).ok());
        ASSERT_TRUE(slider.set_value_label(true).ok());
        h.ctx.make<ProgressBar>(h.ctx.root(), 0.42).set_label(true);
        h.frame();
        const int w = static_cast<int>(300 * scale), hgt = static_cast<int>(330 * scale);
        const test::WidgetImage img = render_widgets(h, w, hgt, name);
        EXPECT_LE(test::color_distance(img.at(2, 2), theme.color(R::window)), 1);
        const ui::NodeRect box = h.box(check.box_node());
        const Rgba8 inside = img.at(static_cast<int>((box.x + 3) * scale), static_cast<int>((box.y + 3) * scale));
        EXPECT_LE(test::color_distance(inside, theme.color(R::accent)), 1);
    }
};

TEST_F(GalleryPixels, Dark) { gallery(ui::Theme::dark(), 1, "gallery_dark"); }
TEST_F(GalleryPixels, Light) { gallery(ui::Theme::light(), 1, "gallery_light"); }
TEST_F(GalleryPixels, DarkAtScale2) { gallery(ui::Theme::dark(), 2, "gallery_dark_2x"); }

}  // namespace
}  // namespace lucid::widgets
