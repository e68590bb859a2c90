// The GLFW adapter's translations: keys, modifiers, buttons, coordinates and
// gamepad edges. They are pure functions of GLFW's codes, tested without a
// window (the callbacks themselves only call them and Context::handle).
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <lucid/widgets/event_script.hpp>
#include <lucid/widgets/glfw_adapter.hpp>

using namespace lucid;
using namespace lucid::widgets;
using ui::Key;

TEST(GlfwAdapterKeys, EveryLucidKeyHasItsGlfwKey) {
    std::vector<std::pair<int, Key>> expected = {
        {GLFW_KEY_TAB, Key::tab},         {GLFW_KEY_ENTER, Key::enter},       {GLFW_KEY_KP_ENTER, Key::enter},
        {GLFW_KEY_ESCAPE, Key::escape},   {GLFW_KEY_SPACE, Key::space},       {GLFW_KEY_BACKSPACE, Key::backspace},
        {GLFW_KEY_DELETE, Key::delete_key}, {GLFW_KEY_INSERT, Key::insert},   {GLFW_KEY_LEFT, Key::left},
        {GLFW_KEY_RIGHT, Key::right},     {GLFW_KEY_UP, Key::up},             {GLFW_KEY_DOWN, Key::down},
        {GLFW_KEY_HOME, Key::home},       {GLFW_KEY_END, Key::end},           {GLFW_KEY_PAGE_UP, Key::page_up},
        {GLFW_KEY_PAGE_DOWN, Key::page_down}, {GLFW_KEY_A, Key::a},           {GLFW_KEY_C, Key::c},
        {GLFW_KEY_Q, Key::q},             {GLFW_KEY_R, Key::r},               {GLFW_KEY_Z, Key::z},
        {GLFW_KEY_F1, Key::f1},           {GLFW_KEY_F10, Key::f10},           {GLFW_KEY_F12, Key::f12},
    };
    for (int k = GLFW_KEY_A; k <= GLFW_KEY_Z; ++k) expected.push_back({k, static_cast<Key>(int(Key::a) + k - GLFW_KEY_A)});
    for (int k = GLFW_KEY_F1; k <= GLFW_KEY_F12; ++k) expected.push_back({k, static_cast<Key>(int(Key::f1) + k - GLFW_KEY_F1)});
    std::vector<bool> covered(static_cast<std::size_t>(Key::f12) + 1, false);
    for (const auto& [glfw, key] : expected) {
        EXPECT_EQ(key_from_glfw(glfw), key) << "GLFW key " << glfw;
        covered[static_cast<std::size_t>(key)] = true;
    }
    for (std::size_t k = 1; k < covered.size(); ++k) {
        EXPECT_TRUE(covered[k]) << "ui::Key " << key_name(static_cast<Key>(k)) << " has no GLFW key";
    }
}

TEST(GlfwAdapterKeys, OtherKeysAreUnknown) {
    for (int glfw : {GLFW_KEY_UNKNOWN, GLFW_KEY_1, GLFW_KEY_F13, GLFW_KEY_F25, GLFW_KEY_LEFT_SHIFT,
                     GLFW_KEY_RIGHT_CONTROL, GLFW_KEY_CAPS_LOCK, GLFW_KEY_KP_5, GLFW_KEY_MENU, GLFW_KEY_LAST, 100000}) {
        EXPECT_EQ(key_from_glfw(glfw), Key::unknown) << "GLFW key " << glfw;
    }
}

TEST(GlfwAdapterKeys, LettersFollowTheKeyboardLayout) {
    // AZERTY: the key in QWERTY's W place is marked Z; the A place says 'q'.
    EXPECT_EQ(key_from_glfw(GLFW_KEY_W, "z"), Key::z);
    EXPECT_EQ(key_from_glfw(GLFW_KEY_A, "q"), Key::q);
    EXPECT_EQ(key_from_glfw(GLFW_KEY_Q, "a"), Key::a);
    EXPECT_EQ(key_from_glfw(GLFW_KEY_V, "V"), Key::v);
    // A non-Latin layout (Cyrillic 'м' is two bytes) keeps the US position,
    // so shortcuts still work there.
    EXPECT_EQ(key_from_glfw(GLFW_KEY_V, "\xD0\xBC"), Key::v);
    EXPECT_EQ(key_from_glfw(GLFW_KEY_C, ""), Key::c);
    EXPECT_EQ(key_from_glfw(GLFW_KEY_C, nullptr), Key::c);
    // A digit or punctuation name is not a letter: the code decides.
    EXPECT_EQ(key_from_glfw(GLFW_KEY_Z, "1"), Key::z);
}

TEST(GlfwAdapterKeys, ModifierBits) {
    EXPECT_EQ(modifiers_from_glfw(0), ui::mod_none);
    EXPECT_EQ(modifiers_from_glfw(GLFW_MOD_SHIFT), ui::mod_shift);
    EXPECT_EQ(modifiers_from_glfw(GLFW_MOD_CONTROL), ui::mod_control);
    EXPECT_EQ(modifiers_from_glfw(GLFW_MOD_ALT), ui::mod_alt);
    EXPECT_EQ(modifiers_from_glfw(GLFW_MOD_SUPER), ui::mod_super);
    EXPECT_EQ(modifiers_from_glfw(GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER),
              ui::mod_shift | ui::mod_control | ui::mod_alt | ui::mod_super);
    // Lock keys are states, not modifiers of a shortcut.
    EXPECT_EQ(modifiers_from_glfw(GLFW_MOD_CAPS_LOCK | GLFW_MOD_NUM_LOCK | GLFW_MOD_CONTROL), ui::mod_control);
}

TEST(GlfwAdapterPointer, ButtonsAndExtraButtons) {
    EXPECT_EQ(pointer_button_from_glfw(GLFW_MOUSE_BUTTON_LEFT), ui::PointerButton::left);
    EXPECT_EQ(pointer_button_from_glfw(GLFW_MOUSE_BUTTON_RIGHT), ui::PointerButton::right);
    EXPECT_EQ(pointer_button_from_glfw(GLFW_MOUSE_BUTTON_MIDDLE), ui::PointerButton::middle);
    EXPECT_FALSE(pointer_button_from_glfw(GLFW_MOUSE_BUTTON_4));
    EXPECT_FALSE(pointer_button_from_glfw(GLFW_MOUSE_BUTTON_LAST));
    EXPECT_FALSE(pointer_button_from_glfw(-1));
}

TEST(GlfwAdapterPointer, ScreenCoordinatesBecomeLogicalUnits) {
    // X11 at 150 %: the framebuffer is the window's size, the content scale 1.5.
    const WindowMetrics x11{1200, 900, 1200, 900, 1.5f};
    EXPECT_EQ(logical_position(x11, 300, 150), (std::pair{200.0f, 100.0f}));
    EXPECT_EQ(logical_size(x11).width, 800);
    EXPECT_EQ(logical_size(x11).height, 600);
    // Retina: 2 pixels per screen coordinate, content scale 2: logical = screen.
    const WindowMetrics retina{800, 600, 1600, 1200, 2.0f};
    EXPECT_EQ(logical_position(retina, 123.5, 77.25), (std::pair{123.5f, 77.25f}));
    EXPECT_EQ(logical_size(retina).width, 800);
    // Scale 1: logical units are pixels; positions outside the window stay outside.
    const WindowMetrics plain{640, 480, 640, 480, 1.0f};
    EXPECT_EQ(logical_position(plain, -4, 500), (std::pair{-4.0f, 500.0f}));
}

TEST(GlfwAdapterPointer, MinimizedOrOddMetricsStayFinite) {
    const WindowMetrics minimized{0, 0, 0, 0, 1.0f};
    EXPECT_EQ(logical_position(minimized, 10, 20), (std::pair{10.0f, 20.0f}));
    EXPECT_EQ(logical_size(minimized).width, 0);
    EXPECT_EQ(logical_size(minimized).height, 0);
    const WindowMetrics bad_scale{100, 100, 100, 100, std::numeric_limits<float>::quiet_NaN()};
    EXPECT_EQ(logical_position(bad_scale, 10, 20), (std::pair{10.0f, 20.0f}));  // treated as 1
    const WindowMetrics zero_scale{100, 100, 100, 100, 0.0f};
    EXPECT_EQ(logical_size(zero_scale).width, 100);
}

TEST(GlfwAdapterGamepad, EdgesOfTheButtonsLucidUses) {
    GamepadButtons before{}, now{};
    std::vector<ui::GamepadEvent> events;
    gamepad_edges(before, now, events);
    EXPECT_TRUE(events.empty());

    now[GLFW_GAMEPAD_BUTTON_A] = GLFW_PRESS;
    now[GLFW_GAMEPAD_BUTTON_DPAD_DOWN] = GLFW_PRESS;
    now[GLFW_GAMEPAD_BUTTON_START] = GLFW_PRESS;  // not used by Lucid
    gamepad_edges(before, now, events);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].button, ui::GamepadButton::accept);
    EXPECT_TRUE(events[0].pressed);
    EXPECT_EQ(events[1].button, ui::GamepadButton::dpad_down);

    // Held buttons are not repeated; a release is an edge too.
    before = now;
    now[GLFW_GAMEPAD_BUTTON_A] = GLFW_RELEASE;
    now[GLFW_GAMEPAD_BUTTON_LEFT_BUMPER] = GLFW_PRESS;
    now[GLFW_GAMEPAD_BUTTON_RIGHT_BUMPER] = GLFW_PRESS;
    now[GLFW_GAMEPAD_BUTTON_B] = GLFW_PRESS;
    gamepad_edges(before, now, events);
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].button, ui::GamepadButton::accept);
    EXPECT_FALSE(events[0].pressed);
    EXPECT_EQ(events[1].button, ui::GamepadButton::back);
    EXPECT_EQ(events[2].button, ui::GamepadButton::tab_prev);
    EXPECT_EQ(events[3].button, ui::GamepadButton::tab_next);

    // Every D-pad direction.
    GamepadButtons pad{};
    for (int b : {GLFW_GAMEPAD_BUTTON_DPAD_UP, GLFW_GAMEPAD_BUTTON_DPAD_RIGHT, GLFW_GAMEPAD_BUTTON_DPAD_DOWN,
                  GLFW_GAMEPAD_BUTTON_DPAD_LEFT}) {
        pad[b] = GLFW_PRESS;
    }
    gamepad_edges(GamepadButtons{}, pad, events);
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].button, ui::GamepadButton::dpad_up);
    EXPECT_EQ(events[1].button, ui::GamepadButton::dpad_right);
    EXPECT_EQ(events[2].button, ui::GamepadButton::dpad_down);
    EXPECT_EQ(events[3].button, ui::GamepadButton::dpad_left);
}
