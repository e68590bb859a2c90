// GlfwAdapter: a GLFW window as a Lucid platform. It installs GLFW's input
// callbacks on the window and turns them into ui::Event for a
// widgets::Context, implements ui::Platform (clipboard, cursor shapes) over
// GLFW, and polls the first connected gamepad once per frame. Only this file
// and its .cpp include GLFW; the mapping functions below take GLFW's plain
// integer codes, so they are testable without a window.
//
// Coordinates: GLFW reports the cursor in screen coordinates; Lucid's events
// are logical units, framebuffer pixels divided by the content scale. The
// adapter converts with the framebuffer/window size ratio (2 on a Retina
// display, 1 on X11) and the window's content scale.
//
//   GlfwAdapter adapter(window);                        // before the Context
//   widgets::Context ctx({theme, fonts, &adapter});
//   adapter.install(ctx);                               // sends Resize + ContentScale
//   for (;;) { glfwWaitEvents(); adapter.poll_gamepad(); if (*ctx.frame(list, cache)) draw(); }
//
// A guest in a game's window: install() chains the callbacks the
// application set before it (glfwSet*Callback returns them). Each GLFW
// callback first feeds Lucid, then calls the application's with the same
// arguments; inside it, consumed() says whether the UI took that event (the
// game then ignores it), and ctx.wants_mouse() / wants_keyboard() answer for
// input the game polls. The window's user pointer stays the application's:
// adapters find themselves through a registry of windows (GLFW calls back on
// the main thread only, so it needs no lock). One adapter per window: a
// second one made for the same window stays inactive (active() is false)
// and installs nothing. uninstall() (or the destructor) puts the
// application's callbacks back; a callback the application replaced after
// install() is left as the application set it.
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/ui/click_counter.hpp>
#include <lucid/ui/event.hpp>
#include <lucid/ui/platform.hpp>
#include <lucid/widgets/context.hpp>

struct GLFWwindow;
struct GLFWcursor;

namespace lucid::widgets {

// ---- Pure mappings (GLFW codes in, Lucid values out) ----------------------

// A GLFW_KEY_* code as a ui::Key (Key::unknown for keys widgets do not use).
// `layout_name` is what glfwGetKeyName reports for a printable key (may be
// null): letters follow the keyboard layout, so Ctrl+Z is the key marked Z
// on an AZERTY keyboard too.
LUCID_API ui::Key key_from_glfw(int glfw_key, const char* layout_name = nullptr);
// GLFW_MOD_* bits as ui::Modifiers (Caps Lock / Num Lock are dropped).
LUCID_API ui::Modifiers modifiers_from_glfw(int glfw_mods);
// GLFW_MOUSE_BUTTON_1..3; nullopt for the extra buttons Lucid does not route.
LUCID_API std::optional<ui::PointerButton> pointer_button_from_glfw(int glfw_button);

// The size facts the coordinate conversion needs.
struct WindowMetrics {
    int window_width = 0, window_height = 0;            // screen coordinates
    int framebuffer_width = 0, framebuffer_height = 0;  // pixels
    float content_scale = 1;
};
// A cursor position (screen coordinates) in logical units.
LUCID_API std::pair<float, float> logical_position(const WindowMetrics& m, double screen_x, double screen_y);
// The logical size Context::handle(Resize) wants.
LUCID_API ui::Resize logical_size(const WindowMetrics& m);

// GLFW's gamepad buttons (GLFWgamepadstate::buttons, GLFW_GAMEPAD_BUTTON_*).
inline constexpr std::size_t gamepad_button_count = 15;
using GamepadButtons = std::array<unsigned char, gamepad_button_count>;
// GamepadEvents for the buttons Lucid uses whose state differs between two
// polls (D-pad, A = accept, B = back, shoulders = tab_prev / tab_next), in
// button order; `out` is cleared first.
LUCID_API void gamepad_edges(const GamepadButtons& before, const GamepadButtons& now, std::vector<ui::GamepadEvent>& out);

// ---- The adapter -----------------------------------------------------------

class LUCID_API GlfwAdapter final : public ui::Platform {
public:
    // GLFW must be initialized and the window must outlive the adapter.
    explicit GlfwAdapter(GLFWwindow* window);
    ~GlfwAdapter() override;  // uninstalls, destroys the cursors
    GlfwAdapter(const GlfwAdapter&) = delete;
    GlfwAdapter& operator=(const GlfwAdapter&) = delete;

    // False when another adapter already serves this window.
    bool active() const { return active_; }

    // Installs the callbacks that feed `ctx` in front of the application's,
    // and tells `ctx` the window's current logical size and content scale.
    // Again: feeds the new context, keeping the chain as it is.
    void install(Context& ctx);
    // Puts back the callbacks the application had before install().
    void uninstall();
    bool installed() const { return installed_; }
    // Whether the UI consumed the event Lucid handled last: what the
    // application's chained callback asks. Callbacks that carry no UI event
    // (an extra mouse button, a key Lucid does not know, a refresh) leave false.
    bool consumed() const { return consumed_; }

    // Reads the first connected gamepad (GLFW has no gamepad callbacks) and
    // sends one GamepadEvent per button edge. Call once per loop iteration;
    // glfwWaitEventsTimeout keeps a HUD responsive to a pad while sleeping.
    void poll_gamepad();
    bool gamepad_connected() const { return gamepad_ >= 0; }

    WindowMetrics metrics() const;
    // Events sent since install (an application that sleeps uses it to know
    // whether a frame is worth asking for; Context::frame answers that too).
    std::uint64_t events_sent() const { return events_sent_; }
    // Whether the window system asked for the window to be drawn again
    // (exposed, resized) since the last call: the UI may not have changed,
    // but the window's pixels are gone.
    bool take_redraw_request();

    // ui::Platform
    std::string clipboard_text() override;
    void set_clipboard_text(std::string_view utf8) override;
    void set_cursor(ui::Cursor cursor) override;

private:
    // The application's callbacks, called after Lucid's handling.
    struct Chained {
        void (*cursor_pos)(GLFWwindow*, double, double) = nullptr;
        void (*mouse_button)(GLFWwindow*, int, int, int) = nullptr;
        void (*scroll)(GLFWwindow*, double, double) = nullptr;
        void (*key)(GLFWwindow*, int, int, int, int) = nullptr;
        void (*character)(GLFWwindow*, unsigned int) = nullptr;
        void (*focus)(GLFWwindow*, int) = nullptr;
        void (*framebuffer_size)(GLFWwindow*, int, int) = nullptr;
        void (*content_scale)(GLFWwindow*, float, float) = nullptr;
        void (*refresh)(GLFWwindow*) = nullptr;
    };

    static GlfwAdapter* from(GLFWwindow* window);
    static void on_cursor_pos(GLFWwindow* w, double x, double y);
    static void on_mouse_button(GLFWwindow* w, int button, int action, int mods);
    static void on_scroll(GLFWwindow* w, double dx, double dy);
    static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void on_char(GLFWwindow* w, unsigned int code_point);
    static void on_focus(GLFWwindow* w, int focused);
    static void on_framebuffer_size(GLFWwindow* w, int width, int height);
    static void on_content_scale(GLFWwindow* w, float x, float y);
    static void on_refresh(GLFWwindow* w);
    void send(const ui::Event& event);
    void send_size();

    GLFWwindow* window_;
    Context* ctx_ = nullptr;
    bool active_ = false, installed_ = false, consumed_ = false;
    Chained chained_;
    std::array<GLFWcursor*, 6> cursors_{};  // by ui::Cursor; created on first use
    ui::Cursor cursor_ = ui::Cursor::arrow;
    int gamepad_ = -1;                      // GLFW joystick id of the pad being read
    GamepadButtons gamepad_buttons_{};
    std::vector<ui::GamepadEvent> gamepad_events_;
    ui::ClickCounter clicks_;               // double and triple clicks, on glfwGetTime
    std::uint64_t events_sent_ = 0;
    bool redraw_requested_ = true;          // the first frame is always drawn
};

}  // namespace lucid::widgets
