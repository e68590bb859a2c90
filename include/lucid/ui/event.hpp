// Platform-neutral input events. A platform adapter (lucid/widgets/glfw_adapter.hpp
// for GLFW, a script player for tests and headless runs) turns what the
// window system reports into these; the InputRouter (lucid/ui/input_router.hpp)
// takes them from there. Coordinates are logical units (framebuffer pixels
// divided by the content scale), y down, origin at the window's top-left.
#pragma once

#include <cstdint>
#include <variant>

namespace lucid::ui {

enum class PointerButton : std::uint8_t { left, right, middle };

// Bit flags.
enum Modifier : std::uint8_t { mod_none = 0, mod_shift = 1, mod_control = 2, mod_alt = 4, mod_super = 8 };
using Modifiers = std::uint8_t;

// The keys widgets and shortcuts act on (Ctrl+C, Ctrl+Q, F10, ...): letters
// are the layout's letters. Text arrives separately as TextInput (what a key
// types depends on the layout). f12 stays last: tests walk every key up to it.
enum class Key : std::uint8_t {
    unknown,
    tab, enter, escape, space, backspace, delete_key, insert,
    left, right, up, down, home, end, page_up, page_down,
    a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p, q, r, s, t, u, v, w, x, y, z,
    f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12,
};

// What a gamepad offers a HUD: focus navigation, two buttons, and Start
// (which no widget takes: games open their pause menu with it).
enum class GamepadButton : std::uint8_t {
    dpad_up, dpad_down, dpad_left, dpad_right, accept, back, tab_prev, tab_next, start
};

enum class Cursor : std::uint8_t { arrow, text, hand, resize_horizontal, resize_vertical, resize_all };

struct PointerMove {
    float x = 0, y = 0;
};
struct PointerButtonEvent {
    float x = 0, y = 0;
    PointerButton button = PointerButton::left;
    bool pressed = true;  // false: released
    Modifiers mods = mod_none;
    // Presses in quick succession at one place: 1, then 2 for a double
    // click, 3 for a triple. The platform adapter counts them (it knows the
    // system's double-click time); widgets never read a clock.
    std::uint8_t clicks = 1;
};
struct Scroll {
    float x = 0, y = 0;    // where the pointer is
    float dx = 0, dy = 0;  // in lines (GLFW's wheel steps); dy > 0 scrolls up (content moves down)
};
struct KeyEvent {
    Key key = Key::unknown;
    bool pressed = true;  // false: released
    bool repeat = false;
    Modifiers mods = mod_none;
};
struct TextInput {
    char32_t code_point = 0;
};
struct WindowFocus {
    bool focused = true;
};
struct Resize {
    float width = 0, height = 0;  // logical units
};
struct ContentScale {
    float scale = 1;
};
struct GamepadEvent {
    GamepadButton button = GamepadButton::accept;
    bool pressed = true;
};

using Event = std::variant<PointerMove, PointerButtonEvent, Scroll, KeyEvent, TextInput, WindowFocus, Resize,
                           ContentScale, GamepadEvent>;

}  // namespace lucid::ui
