#include "examples/common/random_input.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <type_traits>

namespace lucid::examples {

namespace {

using ui::Key;

struct Chord {
    Key key;
    ui::Modifiers mods;
};

// The shortcuts programs bind (undo, redo, select all, clipboard, the
// inspector's Open, Save As, Quit and Frame selected, menus).
constexpr std::array<Chord, 13> shortcuts{{
    {Key::z, ui::mod_control}, {Key::z, ui::mod_control | ui::mod_shift}, {Key::y, ui::mod_control},
    {Key::a, ui::mod_control}, {Key::c, ui::mod_control},                 {Key::v, ui::mod_control},
    {Key::x, ui::mod_control}, {Key::o, ui::mod_control},                 {Key::s, ui::mod_control | ui::mod_shift},
    {Key::q, ui::mod_control}, {Key::f, ui::mod_none},                    {Key::f10, ui::mod_none},
    {Key::tab, ui::mod_shift},
}};

// Keys that move focus, carets and selections, or confirm and cancel.
constexpr std::array<Key, 17> navigation{{
    Key::tab, Key::enter, Key::escape, Key::space, Key::backspace, Key::delete_key, Key::insert, Key::left, Key::right,
    Key::up, Key::down, Key::home, Key::end, Key::page_up, Key::page_down, Key::enter, Key::escape,
}};

// Code points beside the letters: zero-width space and joiner, BOM, the
// replacement character, soft hyphen, line separator, a bidi override and a
// private-use code point of the last plane.
constexpr std::array<char32_t, 8> special_text{{0x200B, 0x200D, 0xFEFF, 0xFFFD, 0x00AD, 0x2028, 0x202E, 0x10FFFD}};

constexpr std::array<float, 5> scales{{1.0f, 1.0f, 1.0f, 1.5f, 2.0f}};
constexpr std::array<ui::GamepadButton, 9> pad_buttons{{
    ui::GamepadButton::dpad_up, ui::GamepadButton::dpad_down, ui::GamepadButton::dpad_left,
    ui::GamepadButton::dpad_right, ui::GamepadButton::accept, ui::GamepadButton::back, ui::GamepadButton::tab_prev,
    ui::GamepadButton::tab_next, ui::GamepadButton::start,
}};

std::string mods_text(ui::Modifiers m) {
    std::string s;
    if (m & ui::mod_control) s += "ctrl+";
    if (m & ui::mod_shift) s += "shift+";
    if (m & ui::mod_alt) s += "alt+";
    if (m & ui::mod_super) s += "super+";
    return s;
}

}  // namespace

std::string describe(const ui::Event& e) {
    char buf[160];
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, ui::PointerMove>) {
                std::snprintf(buf, sizeof buf, "move %.2f %.2f", v.x, v.y);
            } else if constexpr (std::is_same_v<T, ui::PointerButtonEvent>) {
                std::snprintf(buf, sizeof buf, "button %d %s %.2f %.2f %sclicks=%d", static_cast<int>(v.button),
                              v.pressed ? "down" : "up", v.x, v.y, mods_text(v.mods).c_str(), v.clicks);
            } else if constexpr (std::is_same_v<T, ui::Scroll>) {
                std::snprintf(buf, sizeof buf, "scroll %.2f %.2f by %.2f %.2f", v.x, v.y, v.dx, v.dy);
            } else if constexpr (std::is_same_v<T, ui::KeyEvent>) {
                std::snprintf(buf, sizeof buf, "key %s%d %s%s", mods_text(v.mods).c_str(), static_cast<int>(v.key),
                              v.pressed ? "down" : "up", v.repeat ? " repeat" : "");
            } else if constexpr (std::is_same_v<T, ui::TextInput>) {
                std::snprintf(buf, sizeof buf, "text U+%04X", static_cast<unsigned>(v.code_point));
            } else if constexpr (std::is_same_v<T, ui::WindowFocus>) {
                std::snprintf(buf, sizeof buf, "focus %d", v.focused ? 1 : 0);
            } else if constexpr (std::is_same_v<T, ui::Resize>) {
                std::snprintf(buf, sizeof buf, "resize %.0fx%.0f", v.width, v.height);
            } else if constexpr (std::is_same_v<T, ui::ContentScale>) {
                std::snprintf(buf, sizeof buf, "scale %.2f", v.scale);
            } else {
                static_assert(std::is_same_v<T, ui::GamepadEvent>);
                std::snprintf(buf, sizeof buf, "pad %d %s", static_cast<int>(v.button), v.pressed ? "down" : "up");
            }
        },
        e);
    return buf;
}

RandomInput::RandomInput(std::uint64_t seed, const RandomInputDesc& desc)
    : desc_(desc), state_(seed), width_(desc.width), height_(desc.height), x_(desc.width / 2), y_(desc.height / 2) {}

std::uint64_t RandomInput::bits() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

std::uint32_t RandomInput::below(std::uint32_t n) {
    // The top 32 bits times n, in 64 bits: uniform to within 2^-32.
    return static_cast<std::uint32_t>(((bits() >> 32) * n) >> 32);
}

bool RandomInput::chance(std::uint32_t per_10000) { return below(10000) < per_10000; }

float RandomInput::between(float lo, float hi) {
    return lo + (hi - lo) * static_cast<float>(bits() >> 40) / static_cast<float>(1u << 24);
}

void RandomInput::push(RandomFrame& out, const ui::Event& e) {
    out.events.push_back(e);
    for (char c : describe(e)) digest_ = (digest_ ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
    digest_ = (digest_ ^ '\n') * 0x100000001b3ull;
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, ui::PointerMove>) ++counts_.moves;
            else if constexpr (std::is_same_v<T, ui::PointerButtonEvent>) ++(v.pressed ? counts_.presses : counts_.releases);
            else if constexpr (std::is_same_v<T, ui::Scroll>) ++counts_.scrolls;
            else if constexpr (std::is_same_v<T, ui::KeyEvent>) ++counts_.keys;
            else if constexpr (std::is_same_v<T, ui::TextInput>) ++counts_.text;
            else if constexpr (std::is_same_v<T, ui::WindowFocus>) ++counts_.focus;
            else if constexpr (std::is_same_v<T, ui::Resize>) ++counts_.resizes;
            else if constexpr (std::is_same_v<T, ui::ContentScale>) ++counts_.scales;
            else ++counts_.gamepad;
        },
        e);
}

void RandomInput::pointer(RandomFrame& out) {
    const bool press = !down_ && chance(2500);
    const bool release = down_ && chance(1500);
    if (press) {
        const std::uint32_t b = below(20);
        held_ = b < 16 ? ui::PointerButton::left : b < 19 ? ui::PointerButton::right : ui::PointerButton::middle;
        held_mods_ = chance(8500) ? ui::Modifiers{ui::mod_none} : static_cast<ui::Modifiers>(1 + below(7));  // shift, ctrl, alt mixes
        // A quarter of presses land again where the last one did: double and triple clicks.
        clicks_ = clicks_ > 0 && clicks_ < 3 && chance(2500) ? clicks_ + 1 : 1;
        down_ = true;
        push(out, ui::PointerButtonEvent{x_, y_, held_, true, held_mods_, clicks_});
        return;
    }
    if (release) {
        down_ = false;
        push(out, ui::PointerButtonEvent{x_, y_, held_, false, held_mods_, clicks_});
        return;
    }
    // A move: mostly a short step (a drag while a button is held), now and
    // then a jump anywhere, a few outside the window.
    const std::uint32_t how = below(100);
    if (how < 80) {
        x_ += between(-24, 24);
        y_ += between(-24, 24);
    } else if (how < 96) {
        x_ = between(0, width_);
        y_ = between(0, height_);
    } else {
        x_ = between(-0.5f * width_, 1.5f * width_);
        y_ = between(-0.5f * height_, 1.5f * height_);
    }
    // A walk drifts back in: the window's box and a margin of 64 around it.
    x_ = std::clamp(x_, -64.0f, width_ + 64);
    y_ = std::clamp(y_, -64.0f, height_ + 64);
    if (!down_) clicks_ = chance(5000) ? clicks_ : 0;  // a move away ends a run of clicks, mostly
    push(out, ui::PointerMove{x_, y_});
}

void RandomInput::key(RandomFrame& out) {
    Chord c{};
    bool shortcut = false;
    if (chance(3000)) {
        c = shortcuts[below(shortcuts.size())];
        shortcut = true;
    } else {
        const std::uint32_t what = below(100);
        if (what < 70) {
            c.key = navigation[below(navigation.size())];
        } else if (what < 92) {
            c.key = static_cast<Key>(static_cast<int>(Key::a) + static_cast<int>(below(26)));
        } else {
            c.key = static_cast<Key>(static_cast<int>(Key::f1) + static_cast<int>(below(12)));
        }
        // Shift selects, Ctrl moves by words, now and then both.
        const std::uint32_t m = below(100);
        c.mods = m < 70 ? ui::mod_none : m < 85 ? ui::mod_shift : m < 95 ? ui::mod_control : ui::mod_control | ui::mod_shift;
    }
    if (shortcut) ++counts_.shortcuts;
    push(out, ui::KeyEvent{c.key, true, false, c.mods});
    for (std::uint32_t r = chance(1000) ? 1 + below(4) : 0; r > 0; --r) push(out, ui::KeyEvent{c.key, true, true, c.mods});
    // A letter typed without Ctrl or Alt types its text too, as a platform sends it.
    if (c.key >= Key::a && c.key <= Key::z && !(c.mods & (ui::mod_control | ui::mod_alt))) {
        const char32_t base = (c.mods & ui::mod_shift) ? U'A' : U'a';
        push(out, ui::TextInput{base + static_cast<char32_t>(static_cast<int>(c.key) - static_cast<int>(Key::a))});
    }
    push(out, ui::KeyEvent{c.key, false, false, c.mods});
}

void RandomInput::text(RandomFrame& out) {
    for (std::uint32_t n = 1 + below(8); n > 0; --n) {
        const std::uint32_t pool = below(100);
        char32_t cp;
        if (pool < 50) cp = 0x20 + below(0x7F - 0x20);             // ASCII
        else if (pool < 65) cp = 0xA0 + below(0x180 - 0xA0);       // Latin-1 and Latin Extended-A: 2 bytes
        else if (pool < 75) cp = below(2) ? 0x391 + below(0x39) : 0x410 + below(0x40);  // Greek, Cyrillic
        else if (pool < 83) cp = 0x4E00 + below(0x5200);           // CJK (no glyph in DejaVu: the box): 3 bytes
        else if (pool < 90) cp = 0x1F300 + below(0x350);           // emoji and pictographs: 4 bytes
        else if (pool < 95) cp = 0x300 + below(0x70);              // combining marks
        else cp = special_text[below(special_text.size())];
        push(out, ui::TextInput{cp});
    }
}

void RandomInput::next(RandomFrame& out) {
    out.events.clear();
    out.theme = -1;
    if (desc_.themes > 0 && chance(10)) {
        out.theme = static_cast<int>(below(static_cast<std::uint32_t>(desc_.themes)));
        ++counts_.themes;
        digest_ = (digest_ ^ static_cast<std::uint64_t>(out.theme + 1)) * 0x100000001b3ull;
    }
    if (restore_in_ > 0 && --restore_in_ == 0) {
        width_ = restore_w_;
        height_ = restore_h_;
        push(out, ui::Resize{width_, height_});
    }
    // A third of frames bring nothing (the program idles); the rest one to four events.
    if (chance(3300)) return;
    for (std::uint32_t n = 1 + below(4); n > 0; --n) {
        const std::uint32_t kind = below(10000);
        if (kind < 5600) {
            pointer(out);
        } else if (kind < 7200) {
            key(out);
        } else if (kind < 8300) {
            text(out);
        } else if (kind < 9200) {
            // Wheel steps, mostly vertical, a few of a touchpad's fractions.
            const float dy = chance(8000) ? static_cast<float>(static_cast<int>(below(7)) - 3) : between(-1.5f, 1.5f);
            const float dx = chance(1500) ? between(-2, 2) : 0.0f;
            push(out, ui::Scroll{x_, y_, dx, dy});
        } else if (kind < 9800) {
            const ui::GamepadButton b = pad_buttons[below(pad_buttons.size())];
            push(out, ui::GamepadEvent{b, true});
            push(out, ui::GamepadEvent{b, false});
        } else if (kind < 9870) {
            // A resize: mostly within the small range, a few tiny, a few
            // large for a few frames (four and a half to six times the
            // opening size: the inspector's 3D viewport has room from about
            // 700 wide).
            const std::uint32_t range = below(100);
            if (range < 5) {
                width_ = static_cast<float>(1 + below(16));
                height_ = static_cast<float>(1 + below(16));
            } else if (range < 15) {
                // Maximized for a moment, then restored (a large frame costs
                // many small ones).
                if (restore_in_ == 0) restore_w_ = width_, restore_h_ = height_;
                restore_in_ = 1 + below(10);
                width_ = std::floor(between(desc_.width * 4.5f, desc_.width * 6));
                height_ = std::floor(between(desc_.height * 4.5f, desc_.height * 6));
            } else {
                width_ = std::max(1.0f, std::floor(between(desc_.width / 2, desc_.width * 2)));
                height_ = std::max(1.0f, std::floor(between(desc_.height / 2, desc_.height * 2)));
            }
            push(out, ui::Resize{width_, height_});
        } else if (kind < 9900) {
            push(out, ui::WindowFocus{false});
            push(out, ui::WindowFocus{true});
        } else if (kind < 9920 && desc_.content_scale) {
            scale_ = scales[below(scales.size())];
            push(out, ui::ContentScale{scale_});
        } else {
            pointer(out);
        }
    }
}

}  // namespace lucid::examples
