#include <lucid/widgets/glfw_adapter.hpp>

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace lucid::widgets {

using ui::Key;

// ---- Pure mappings ----------------------------------------------------------

namespace {

// ui::Key lists a..z and f1..f12 in order, as GLFW does.
Key letter_key(char letter) {
    return static_cast<Key>(static_cast<int>(Key::a) + (letter - 'a'));
}

}  // namespace

Key key_from_glfw(int glfw_key, const char* layout_name) {
    // A one-letter ASCII name is the layout's letter; anything else (null,
    // a non-Latin letter) keeps the key's US position, as most programs do.
    if (layout_name && layout_name[0] != '\0' && layout_name[1] == '\0') {
        const char c = layout_name[0];
        if (c >= 'a' && c <= 'z') return letter_key(c);
        if (c >= 'A' && c <= 'Z') return letter_key(static_cast<char>(c - 'A' + 'a'));
    }
    switch (glfw_key) {
        case GLFW_KEY_TAB: return Key::tab;
        case GLFW_KEY_ENTER:
        case GLFW_KEY_KP_ENTER: return Key::enter;
        case GLFW_KEY_ESCAPE: return Key::escape;
        case GLFW_KEY_SPACE: return Key::space;
        case GLFW_KEY_BACKSPACE: return Key::backspace;
        case GLFW_KEY_DELETE: return Key::delete_key;
        case GLFW_KEY_INSERT: return Key::insert;
        case GLFW_KEY_LEFT: return Key::left;
        case GLFW_KEY_RIGHT: return Key::right;
        case GLFW_KEY_UP: return Key::up;
        case GLFW_KEY_DOWN: return Key::down;
        case GLFW_KEY_HOME: return Key::home;
        case GLFW_KEY_END: return Key::end;
        case GLFW_KEY_PAGE_UP: return Key::page_up;
        case GLFW_KEY_PAGE_DOWN: return Key::page_down;
        default: break;
    }
    if (glfw_key >= GLFW_KEY_A && glfw_key <= GLFW_KEY_Z) return letter_key(static_cast<char>('a' + (glfw_key - GLFW_KEY_A)));
    if (glfw_key >= GLFW_KEY_F1 && glfw_key <= GLFW_KEY_F12) {
        return static_cast<Key>(static_cast<int>(Key::f1) + (glfw_key - GLFW_KEY_F1));
    }
    return Key::unknown;
}

ui::Modifiers modifiers_from_glfw(int glfw_mods) {
    ui::Modifiers m = ui::mod_none;
    if (glfw_mods & GLFW_MOD_SHIFT) m |= ui::mod_shift;
    if (glfw_mods & GLFW_MOD_CONTROL) m |= ui::mod_control;
    if (glfw_mods & GLFW_MOD_ALT) m |= ui::mod_alt;
    if (glfw_mods & GLFW_MOD_SUPER) m |= ui::mod_super;
    return m;
}

std::optional<ui::PointerButton> pointer_button_from_glfw(int glfw_button) {
    switch (glfw_button) {
        case GLFW_MOUSE_BUTTON_LEFT: return ui::PointerButton::left;
        case GLFW_MOUSE_BUTTON_RIGHT: return ui::PointerButton::right;
        case GLFW_MOUSE_BUTTON_MIDDLE: return ui::PointerButton::middle;
        default: return std::nullopt;
    }
}

namespace {

// Framebuffer pixels per screen coordinate, per axis; 1 while the window
// is minimized (zero sizes).
double pixel_ratio(int framebuffer, int window) { return framebuffer > 0 && window > 0 ? double(framebuffer) / window : 1.0; }

float usable_scale(float scale) { return std::isfinite(scale) && scale > 0 ? scale : 1.0f; }

}  // namespace

std::pair<float, float> logical_position(const WindowMetrics& m, double screen_x, double screen_y) {
    const double s = usable_scale(m.content_scale);
    return {static_cast<float>(screen_x * pixel_ratio(m.framebuffer_width, m.window_width) / s),
            static_cast<float>(screen_y * pixel_ratio(m.framebuffer_height, m.window_height) / s)};
}

ui::Resize logical_size(const WindowMetrics& m) {
    const float s = usable_scale(m.content_scale);
    return {static_cast<float>(std::max(m.framebuffer_width, 0)) / s, static_cast<float>(std::max(m.framebuffer_height, 0)) / s};
}

void gamepad_edges(const GamepadButtons& before, const GamepadButtons& now, std::vector<ui::GamepadEvent>& out) {
    struct Binding {
        int glfw;
        ui::GamepadButton button;
    };
    static constexpr Binding bindings[] = {
        {GLFW_GAMEPAD_BUTTON_A, ui::GamepadButton::accept},
        {GLFW_GAMEPAD_BUTTON_B, ui::GamepadButton::back},
        {GLFW_GAMEPAD_BUTTON_LEFT_BUMPER, ui::GamepadButton::tab_prev},
        {GLFW_GAMEPAD_BUTTON_RIGHT_BUMPER, ui::GamepadButton::tab_next},
        {GLFW_GAMEPAD_BUTTON_DPAD_UP, ui::GamepadButton::dpad_up},
        {GLFW_GAMEPAD_BUTTON_DPAD_RIGHT, ui::GamepadButton::dpad_right},
        {GLFW_GAMEPAD_BUTTON_DPAD_DOWN, ui::GamepadButton::dpad_down},
        {GLFW_GAMEPAD_BUTTON_DPAD_LEFT, ui::GamepadButton::dpad_left},
    };
    static_assert(GLFW_GAMEPAD_BUTTON_LAST + 1 == gamepad_button_count);
    out.clear();
    for (const Binding& b : bindings) {
        const bool was = before[b.glfw] == GLFW_PRESS, is = now[b.glfw] == GLFW_PRESS;
        if (was != is) out.push_back({b.button, is});
    }
}

// ---- The adapter ------------------------------------------------------------

namespace {

// Which adapter serves which window (the user pointer is the application's).
struct Registration {
    GLFWwindow* window;
    GlfwAdapter* adapter;
};
std::vector<Registration>& registry() {
    static std::vector<Registration> r;
    return r;
}

// Puts `previous` back in place of `ours`; a callback the application set
// over ours since stays.
template <typename Fn>
void put_back_unless_replaced(GLFWwindow* w, Fn (*set)(GLFWwindow*, Fn), Fn ours, Fn previous) {
    const Fn current = set(w, previous);
    if (current != ours) set(w, current);
}

}  // namespace

GlfwAdapter::GlfwAdapter(GLFWwindow* window) : window_(window) {
    auto& r = registry();
    active_ = window_ && std::none_of(r.begin(), r.end(), [&](const Registration& e) { return e.window == window_; });
    if (active_) r.push_back({window_, this});
}

GlfwAdapter::~GlfwAdapter() {
    uninstall();
    if (active_) {
        std::erase_if(registry(), [&](const Registration& e) { return e.adapter == this; });
        glfwSetCursor(window_, nullptr);
    }
    for (GLFWcursor* c : cursors_) {
        if (c) glfwDestroyCursor(c);
    }
}

void GlfwAdapter::install(Context& ctx) {
    if (!active_) return;
    ctx_ = &ctx;
    if (!installed_) {
        // Each set returns the application's callback (or null), which ours then calls.
        chained_.cursor_pos = glfwSetCursorPosCallback(window_, on_cursor_pos);
        chained_.mouse_button = glfwSetMouseButtonCallback(window_, on_mouse_button);
        chained_.scroll = glfwSetScrollCallback(window_, on_scroll);
        chained_.key = glfwSetKeyCallback(window_, on_key);
        chained_.character = glfwSetCharCallback(window_, on_char);
        chained_.focus = glfwSetWindowFocusCallback(window_, on_focus);
        chained_.framebuffer_size = glfwSetFramebufferSizeCallback(window_, on_framebuffer_size);
        chained_.content_scale = glfwSetWindowContentScaleCallback(window_, on_content_scale);
        chained_.refresh = glfwSetWindowRefreshCallback(window_, on_refresh);
        installed_ = true;
    }
    send_size();
}

void GlfwAdapter::uninstall() {
    if (!installed_) return;
    installed_ = false;
    GLFWwindow* w = window_;
    put_back_unless_replaced(w, glfwSetCursorPosCallback, &on_cursor_pos, chained_.cursor_pos);
    put_back_unless_replaced(w, glfwSetMouseButtonCallback, &on_mouse_button, chained_.mouse_button);
    put_back_unless_replaced(w, glfwSetScrollCallback, &on_scroll, chained_.scroll);
    put_back_unless_replaced(w, glfwSetKeyCallback, &on_key, chained_.key);
    put_back_unless_replaced(w, glfwSetCharCallback, &on_char, chained_.character);
    put_back_unless_replaced(w, glfwSetWindowFocusCallback, &on_focus, chained_.focus);
    put_back_unless_replaced(w, glfwSetFramebufferSizeCallback, &on_framebuffer_size, chained_.framebuffer_size);
    put_back_unless_replaced(w, glfwSetWindowContentScaleCallback, &on_content_scale, chained_.content_scale);
    put_back_unless_replaced(w, glfwSetWindowRefreshCallback, &on_refresh, chained_.refresh);
    chained_ = {};
    ctx_ = nullptr;
}

WindowMetrics GlfwAdapter::metrics() const {
    WindowMetrics m;
    glfwGetWindowSize(window_, &m.window_width, &m.window_height);
    glfwGetFramebufferSize(window_, &m.framebuffer_width, &m.framebuffer_height);
    float sx = 1, sy = 1;
    glfwGetWindowContentScale(window_, &sx, &sy);
    m.content_scale = usable_scale(sx);
    return m;
}

GlfwAdapter* GlfwAdapter::from(GLFWwindow* window) {
    for (const Registration& e : registry()) {
        if (e.window == window) return e.adapter;
    }
    return nullptr;
}

void GlfwAdapter::send(const ui::Event& event) {
    if (!ctx_) return;
    ++events_sent_;
    consumed_ = ctx_->handle(event) || consumed_;  // consumed_ is cleared per callback
}

void GlfwAdapter::send_size() {
    const WindowMetrics m = metrics();
    send(ui::ContentScale{m.content_scale});
    send(logical_size(m));
}

// Every callback: Lucid first (consumed_ tells the application what the UI
// did), then the application's callback with the same arguments.

void GlfwAdapter::on_cursor_pos(GLFWwindow* w, double x, double y) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    const auto [lx, ly] = logical_position(a->metrics(), x, y);
    a->send(ui::PointerMove{lx, ly});
    if (auto next = a->chained_.cursor_pos) next(w, x, y);
}

void GlfwAdapter::on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    if (const auto b = pointer_button_from_glfw(button)) {
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        const auto [lx, ly] = logical_position(a->metrics(), x, y);
        const bool pressed = action == GLFW_PRESS;
        const std::uint8_t clicks = pressed ? a->clicks_.press(*b, lx, ly, glfwGetTime()) : a->clicks_.last();
        a->send(ui::PointerButtonEvent{lx, ly, *b, pressed, modifiers_from_glfw(mods), clicks});
    }
    if (auto next = a->chained_.mouse_button) next(w, button, action, mods);
}

void GlfwAdapter::on_scroll(GLFWwindow* w, double dx, double dy) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    const auto [lx, ly] = logical_position(a->metrics(), x, y);
    a->send(ui::Scroll{lx, ly, static_cast<float>(dx), static_cast<float>(dy)});
    if (auto next = a->chained_.scroll) next(w, dx, dy);
}

void GlfwAdapter::on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    // glfwGetKeyName answers for printable keys only (null otherwise).
    const char* name = key == GLFW_KEY_UNKNOWN ? nullptr : glfwGetKeyName(key, scancode);
    const Key k = key_from_glfw(key, name);
    if (k != Key::unknown) {
        a->send(ui::KeyEvent{k, action != GLFW_RELEASE, action == GLFW_REPEAT, modifiers_from_glfw(mods)});
    }
    if (auto next = a->chained_.key) next(w, key, scancode, action, mods);
}

void GlfwAdapter::on_char(GLFWwindow* w, unsigned int code_point) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    a->send(ui::TextInput{static_cast<char32_t>(code_point)});
    if (auto next = a->chained_.character) next(w, code_point);
}

void GlfwAdapter::on_focus(GLFWwindow* w, int focused) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    if (focused != GLFW_TRUE) a->clicks_.reset();  // a click that refocuses the window starts afresh
    a->send(ui::WindowFocus{focused == GLFW_TRUE});
    if (auto next = a->chained_.focus) next(w, focused);
}

void GlfwAdapter::on_framebuffer_size(GLFWwindow* w, int width, int height) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    a->send_size();
    a->redraw_requested_ = true;
    if (auto next = a->chained_.framebuffer_size) next(w, width, height);
}

void GlfwAdapter::on_refresh(GLFWwindow* w) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    a->redraw_requested_ = true;
    if (auto next = a->chained_.refresh) next(w);
}

bool GlfwAdapter::take_redraw_request() {
    const bool requested = redraw_requested_;
    redraw_requested_ = false;
    return requested;
}

void GlfwAdapter::on_content_scale(GLFWwindow* w, float x, float y) {
    GlfwAdapter* a = from(w);
    if (!a) return;
    a->consumed_ = false;
    a->send_size();
    if (auto next = a->chained_.content_scale) next(w, x, y);
}

void GlfwAdapter::poll_gamepad() {
    if (gamepad_ >= 0 && !glfwJoystickIsGamepad(gamepad_)) gamepad_ = -1;
    if (gamepad_ < 0) {
        for (int jid = GLFW_JOYSTICK_1; jid <= GLFW_JOYSTICK_LAST && gamepad_ < 0; ++jid) {
            if (glfwJoystickIsGamepad(jid)) gamepad_ = jid;
        }
    }
    GamepadButtons now{};  // no pad: everything released (a pad unplugged mid-press lets go)
    GLFWgamepadstate state;
    if (gamepad_ >= 0 && glfwGetGamepadState(gamepad_, &state)) {
        for (std::size_t i = 0; i < gamepad_button_count; ++i) now[i] = state.buttons[i];
    }
    gamepad_edges(gamepad_buttons_, now, gamepad_events_);
    gamepad_buttons_ = now;
    consumed_ = false;
    for (const ui::GamepadEvent& e : gamepad_events_) send(e);
}

std::string GlfwAdapter::clipboard_text() {
    const char* text = glfwGetClipboardString(window_);
    return text ? std::string(text) : std::string();
}

void GlfwAdapter::set_clipboard_text(std::string_view utf8) {
    const std::string copy(utf8);  // GLFW wants a terminated string
    glfwSetClipboardString(window_, copy.c_str());
}

void GlfwAdapter::set_cursor(ui::Cursor cursor) {
    if (cursor == cursor_) return;
    cursor_ = cursor;
    const auto index = static_cast<std::size_t>(cursor);
    if (index >= cursors_.size()) return;
    if (!cursors_[index]) {
        int shape = GLFW_ARROW_CURSOR;
        switch (cursor) {
            case ui::Cursor::arrow: shape = GLFW_ARROW_CURSOR; break;
            case ui::Cursor::text: shape = GLFW_IBEAM_CURSOR; break;
            case ui::Cursor::hand: shape = GLFW_HAND_CURSOR; break;
            case ui::Cursor::resize_horizontal: shape = GLFW_HRESIZE_CURSOR; break;
            case ui::Cursor::resize_vertical: shape = GLFW_VRESIZE_CURSOR; break;
            case ui::Cursor::resize_all:
#ifdef GLFW_RESIZE_ALL_CURSOR
                shape = GLFW_RESIZE_ALL_CURSOR;  // GLFW 3.4
#else
                shape = GLFW_CROSSHAIR_CURSOR;   // 3.3 has no four-way arrow: the crosshair reads as "move"
#endif
                break;
        }
        cursors_[index] = glfwCreateStandardCursor(shape);
    }
    glfwSetCursor(window_, cursors_[index]);  // null (creation failed): the default arrow
}

}  // namespace lucid::widgets
