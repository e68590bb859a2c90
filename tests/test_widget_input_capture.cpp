// Input shared with a game: Context::handle says which events the UI
// consumed, and wants_mouse / wants_keyboard answer as Dear ImGui's
// WantCaptureMouse / WantCaptureKeyboard. A root with one window holding a
// slider and a text field; the rest of the viewport is the game's.
#include <gtest/gtest.h>

#include "support/widget_harness.hpp"
#include <lucid/widgets/combo_box.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/slider.hpp>
#include <lucid/widgets/text_field.hpp>
#include <lucid/widgets/window.hpp>

namespace lucid::widgets {
namespace {

using ui::Key;

struct InputCapture : ::testing::Test {
    test::WidgetHarness h;
    Window& window = h.ctx.make<Window>(h.ctx.root(), "Tools", 100, 100, 300, 200);
    Slider& slider = h.ctx.make<Slider>(window.content());
    TextField& field = h.ctx.make<TextField>(window.content(), "", "name");
    Label& hud = h.ctx.make<Label>(h.ctx.root(), "Score 100");  // bare text over the game

    void SetUp() override { h.frame(); }

    bool move(float x, float y) { return h.ctx.handle(ui::PointerMove{x, y}); }
    bool press(float x, float y, ui::PointerButton b = ui::PointerButton::left) {
        return h.ctx.handle(ui::PointerButtonEvent{x, y, b, true});
    }
    bool release(float x, float y, ui::PointerButton b = ui::PointerButton::left) {
        return h.ctx.handle(ui::PointerButtonEvent{x, y, b, false});
    }
    bool key(Key k, bool pressed = true, bool repeat = false) {
        return h.ctx.handle(ui::KeyEvent{k, pressed, repeat, ui::mod_none});
    }
    bool text(char32_t c) { return h.ctx.handle(ui::TextInput{c}); }
    std::pair<float, float> slider_at(double f) {
        const ui::NodeRect track = h.box(slider.track_node());
        return {track.x + static_cast<float>(f) * track.width, track.y + track.height / 2};
    }
    // Far from the window: the game's space.
    static constexpr float game_x = 600, game_y = 450;
};

TEST_F(InputCapture, APressOnEmptySpaceIsTheGames) {
    EXPECT_FALSE(move(game_x, game_y));
    EXPECT_FALSE(h.ctx.wants_mouse());
    EXPECT_FALSE(press(game_x, game_y));
    EXPECT_FALSE(h.ctx.wants_mouse());
    EXPECT_FALSE(release(game_x, game_y));
    EXPECT_FALSE(h.ctx.handle(ui::Scroll{game_x, game_y, 0, 1}));
}

TEST_F(InputCapture, BareTextOverTheGameIsNotUi) {
    const auto [x, y] = h.center(hud.node());
    EXPECT_FALSE(move(x, y));
    EXPECT_FALSE(h.ctx.wants_mouse());
    EXPECT_FALSE(press(x, y));
    EXPECT_FALSE(release(x, y));
}

TEST_F(InputCapture, HoveringTheWindowBodyWantsTheMouse) {
    // The window's padding: no widget there, but the panel is opaque.
    const ui::NodeRect body = h.box(window.content());
    EXPECT_TRUE(move(body.x + 2, body.y + body.height - 2));
    EXPECT_TRUE(h.ctx.wants_mouse());
    EXPECT_TRUE(press(body.x + 2, body.y + body.height - 2));
    EXPECT_TRUE(move(game_x, game_y));  // a press on the panel keeps the drag the UI's
    EXPECT_TRUE(h.ctx.wants_mouse());
    EXPECT_TRUE(release(game_x, game_y));
    EXPECT_FALSE(h.ctx.wants_mouse());
    EXPECT_TRUE(h.ctx.handle(ui::Scroll{body.x + 2, body.y + 2, 0, 1}));  // not the game's zoom
}

TEST_F(InputCapture, ASliderDragKeepsTheMouseOutsideItUntilRelease) {
    const auto [x0, y0] = slider_at(0.5);
    EXPECT_TRUE(move(x0, y0));
    EXPECT_TRUE(press(x0, y0));
    EXPECT_TRUE(h.ctx.wants_mouse());
    const double before = slider.value();
    for (float x = x0; x < game_x; x += 50) {
        EXPECT_TRUE(move(x, game_y)) << "at x " << x;  // far below the window
        EXPECT_TRUE(h.ctx.wants_mouse()) << "at x " << x;
    }
    EXPECT_GT(slider.value(), before);  // the slider followed the pointer out of the window
    EXPECT_TRUE(release(game_x, game_y));
    EXPECT_FALSE(h.ctx.wants_mouse());  // released over the game
    EXPECT_FALSE(move(game_x + 1, game_y));
}

TEST_F(InputCapture, ADragFromTheGamesSpaceStaysTheGamesOverTheSlider) {
    // A camera orbit: pressed on empty space, passing over the slider.
    const auto [sx, sy] = slider_at(0.3);
    const double before = slider.value();
    EXPECT_FALSE(press(20, sy));
    for (float x = 20; x < game_x; x += 10) {
        EXPECT_FALSE(move(x, sy)) << "at x " << x;
        EXPECT_FALSE(h.ctx.wants_mouse()) << "at x " << x;
    }
    EXPECT_FALSE(move(sx, sy));
    EXPECT_EQ(h.ctx.input().hovered(), ui::NodeId{});  // the slider was not even hovered
    EXPECT_FALSE(press(sx, sy, ui::PointerButton::right));  // another button during the orbit
    EXPECT_FALSE(release(sx, sy, ui::PointerButton::right));
    EXPECT_FALSE(h.ctx.handle(ui::Scroll{sx, sy, 0, 1}));
    EXPECT_FALSE(release(sx, sy));  // released over the slider: still the game's
    EXPECT_EQ(slider.value(), before);
    // Afterwards the slider is UI again.
    EXPECT_TRUE(h.ctx.wants_mouse());
    EXPECT_TRUE(move(sx, sy + 0.5f));
}

TEST_F(InputCapture, AFocusedTextFieldTakesTheKeyboardUntilEscape) {
    EXPECT_FALSE(h.ctx.wants_keyboard());
    EXPECT_FALSE(key(Key::w));  // the game walks
    EXPECT_FALSE(key(Key::w, false));
    const auto [fx, fy] = h.center(field.node());
    EXPECT_TRUE(press(fx, fy));
    EXPECT_TRUE(release(fx, fy));
    EXPECT_TRUE(h.ctx.wants_keyboard());
    EXPECT_TRUE(key(Key::w));
    EXPECT_TRUE(text(U'w'));
    EXPECT_TRUE(key(Key::w, false));
    EXPECT_TRUE(key(Key::f5));  // a key the field ignores is still not the game's while typing
    EXPECT_TRUE(key(Key::f5, false));
    h.frame();
    EXPECT_EQ(field.text(), "w");
    EXPECT_TRUE(key(Key::escape));  // leaves the field
    EXPECT_TRUE(key(Key::escape, false));
    EXPECT_FALSE(h.ctx.wants_keyboard());
    EXPECT_FALSE(key(Key::escape));  // the next Escape is the game's (its pause menu)
    EXPECT_FALSE(key(Key::escape, false));
    EXPECT_FALSE(text(U'x'));
}

TEST_F(InputCapture, ClickingAwayFromTheTextFieldGivesTheKeyboardBack) {
    const auto [fx, fy] = h.center(field.node());
    press(fx, fy);
    release(fx, fy);
    ASSERT_TRUE(h.ctx.wants_keyboard());
    EXPECT_FALSE(press(game_x, game_y));  // the click into the game is the game's...
    EXPECT_FALSE(release(game_x, game_y));
    EXPECT_FALSE(h.ctx.wants_keyboard());  // ...and unfocuses the field
    EXPECT_FALSE(key(Key::a));
}

TEST_F(InputCapture, AKeyHeldForTheGameIsReleasedToTheGame) {
    EXPECT_FALSE(key(Key::w));  // the game starts walking
    const auto [fx, fy] = h.center(field.node());
    press(fx, fy);
    release(fx, fy);
    ASSERT_TRUE(h.ctx.wants_keyboard());
    EXPECT_TRUE(key(Key::w, true, true));  // repeats now go to the field...
    EXPECT_FALSE(key(Key::w, false));      // ...but the game sees the release of its press
}

TEST_F(InputCapture, FocusOnANonTextWidgetLeavesTheKeyboardToTheGame) {
    const auto [x, y] = slider_at(0.5);
    press(x, y);
    release(x, y);
    ASSERT_EQ(h.ctx.input().focused(), slider.node());
    EXPECT_FALSE(h.ctx.wants_keyboard());
    EXPECT_TRUE(key(Key::right));  // the slider steps: consumed
    EXPECT_TRUE(key(Key::right, false));
    EXPECT_FALSE(key(Key::w));  // the slider ignores it: the game's
    EXPECT_FALSE(key(Key::w, false));
    EXPECT_FALSE(key(Key::escape));  // not a text field: Escape stays the game's
}

TEST_F(InputCapture, AnOpenPopupWantsMouseAndKeyboardAndItsDismissalIsConsumed) {
    ComboBox& combo = h.ctx.make<ComboBox>(window.content(), std::vector<std::string>{"one", "two", "three"});
    h.frame();
    combo.open();
    h.frame();
    ASSERT_TRUE(combo.is_open());
    EXPECT_TRUE(h.ctx.wants_keyboard());
    EXPECT_TRUE(move(game_x, game_y));  // the next press would close the popup
    EXPECT_TRUE(h.ctx.wants_mouse());
    EXPECT_TRUE(press(game_x, game_y));  // closes it: not a shot fired in the game
    EXPECT_FALSE(combo.is_open());
    EXPECT_TRUE(release(game_x, game_y));
    EXPECT_FALSE(h.ctx.wants_mouse());
    EXPECT_FALSE(h.ctx.wants_keyboard());
    combo.open();
    h.frame();
    EXPECT_TRUE(key(Key::escape));
    EXPECT_FALSE(combo.is_open());
    EXPECT_TRUE(key(Key::escape, false));
}

TEST_F(InputCapture, LosingWindowFocusForgetsHeldButtonsAndKeys) {
    const auto [x, y] = slider_at(0.5);
    EXPECT_TRUE(press(x, y));
    ASSERT_NE(h.ctx.input().pressed(), ui::NodeId{});
    EXPECT_FALSE(h.ctx.handle(ui::WindowFocus{false}));
    EXPECT_EQ(h.ctx.input().pressed(), ui::NodeId{});
    EXPECT_FALSE(move(game_x, game_y));  // the drag ended with the focus
    EXPECT_FALSE(h.ctx.wants_mouse());
    EXPECT_FALSE(release(game_x, game_y));  // a release whose press was forgotten
}

TEST_F(InputCapture, ResizeAndContentScaleAreNeverConsumed) {
    EXPECT_FALSE(h.ctx.handle(ui::Resize{800, 600}));
    EXPECT_FALSE(h.ctx.handle(ui::ContentScale{1}));
    EXPECT_FALSE(h.ctx.handle(ui::WindowFocus{true}));
}

}  // namespace
}  // namespace lucid::widgets
