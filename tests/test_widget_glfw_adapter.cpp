// The GLFW adapter's translations: keys, modifiers, buttons, coordinates and
// gamepad edges. They are pure functions of GLFW's codes, tested without a
// window; then the adapter on a real window (Xvfb): callbacks chained to the
// application's, consumption reported, user pointer untouched, uninstall.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <lucid/widgets/event_script.hpp>
#include <lucid/widgets/glfw_adapter.hpp>
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/text_field.hpp>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support/widget_harness.hpp"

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

// ---- The adapter on a real window -------------------------------------------
// Needs an X server: the one in DISPLAY, or an Xvfb the suite starts itself
// (tools/dev.sh installs xvfb). The tests call the callbacks GLFW holds for
// the window as GLFW's event loop would, with the window's real metrics and
// (warped) cursor position.

namespace {

// An Xvfb on a display number it picks itself (-displayfd), for this process.
class Xvfb {
public:
    bool start(std::string& error) {
        int fds[2];
        if (pipe(fds) != 0) return fail(error, "pipe failed");
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        const std::string fd = std::to_string(fds[1]);
        std::vector<std::string> args = {"Xvfb", "-displayfd", fd, "-nolisten", "tcp", "-screen", "0", "800x600x24"};
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        const int spawned = posix_spawnp(&pid_, "Xvfb", &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        close(fds[1]);
        if (spawned != 0) {
            close(fds[0]);
            pid_ = -1;
            return fail(error, "Xvfb could not be started (is the xvfb package installed?)");
        }
        std::string display;
        char c = 0;
        while (read(fds[0], &c, 1) == 1 && c != '\n') display += c;
        close(fds[0]);
        if (display.empty()) return fail(error, "Xvfb reported no display number");
        setenv("DISPLAY", (":" + display).c_str(), 1);
        return true;
    }
    ~Xvfb() {
        if (pid_ > 0) {
            kill(pid_, SIGTERM);
            waitpid(pid_, nullptr, 0);
        }
    }

private:
    static bool fail(std::string& error, const char* why) {
        error = why;
        return false;
    }
    pid_t pid_ = -1;
};

// What the application's own callbacks saw, found through the window's user
// pointer (which must stay the application's).
struct AppState {
    GlfwAdapter* adapter = nullptr;
    std::vector<std::string> calls;  // "name args consumed"
    void log(const std::string& what) {
        calls.push_back(what + (adapter && adapter->consumed() ? " consumed" : " passed"));
    }
};
AppState& app(GLFWwindow* w) { return *static_cast<AppState*>(glfwGetWindowUserPointer(w)); }

void app_cursor_pos(GLFWwindow* w, double x, double y) {
    app(w).log("move " + std::to_string(int(x)) + "," + std::to_string(int(y)));
}
void app_mouse_button(GLFWwindow* w, int b, int action, int) {
    app(w).log(std::string(action == GLFW_PRESS ? "press " : "release ") + std::to_string(b));
}
void app_scroll(GLFWwindow* w, double, double dy) { app(w).log("scroll " + std::to_string(int(dy))); }
void app_key(GLFWwindow* w, int key, int, int action, int) {
    app(w).log(std::string(action == GLFW_RELEASE ? "key up " : "key down ") + std::to_string(key));
}
void app_char(GLFWwindow* w, unsigned int c) { app(w).log("char " + std::to_string(c)); }
void app_focus(GLFWwindow* w, int focused) { app(w).log("focus " + std::to_string(focused)); }
void app_framebuffer_size(GLFWwindow* w, int width, int) { app(w).log("framebuffer " + std::to_string(width)); }
void app_content_scale(GLFWwindow* w, float, float) { app(w).log("scale"); }
void app_refresh(GLFWwindow* w) { app(w).log("refresh"); }
void app_key_replacement(GLFWwindow* w, int, int, int, int) { app(w).log("replacement key"); }

void install_app_callbacks(GLFWwindow* w) {
    glfwSetCursorPosCallback(w, app_cursor_pos);
    glfwSetMouseButtonCallback(w, app_mouse_button);
    glfwSetScrollCallback(w, app_scroll);
    glfwSetKeyCallback(w, app_key);
    glfwSetCharCallback(w, app_char);
    glfwSetWindowFocusCallback(w, app_focus);
    glfwSetFramebufferSizeCallback(w, app_framebuffer_size);
    glfwSetWindowContentScaleCallback(w, app_content_scale);
    glfwSetWindowRefreshCallback(w, app_refresh);
}

// The callback GLFW holds now, of each kind (read by swapping it out and back).
template <typename Fn>
Fn current(GLFWwindow* w, Fn (*set)(GLFWwindow*, Fn)) {
    const Fn fn = set(w, nullptr);
    set(w, fn);
    return fn;
}

class GlfwAdapterWindow : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        glfwSetErrorCallback(nullptr);
        if (glfwInit()) return;
        xvfb_ = new Xvfb;
        std::string error;
        if (!xvfb_->start(error)) {
            init_error_ = new std::string("no X display and " + error);
            return;
        }
        if (!glfwInit()) init_error_ = new std::string("glfwInit failed on the Xvfb display");
    }
    static void TearDownTestSuite() {
        glfwTerminate();
        delete xvfb_;
        delete init_error_;
        xvfb_ = nullptr;
        init_error_ = nullptr;
    }
    void SetUp() override {
        ASSERT_EQ(init_error_, nullptr) << *init_error_;
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);  // mapped, so that the cursor can be placed in it
        window = glfwCreateWindow(400, 300, "lucid adapter test", nullptr, nullptr);
        ASSERT_NE(window, nullptr);
        glfwSetWindowUserPointer(window, &state);
        // Wait until the server has mapped the window: cursor positions are relative to it.
        for (int i = 0; i < 100 && !glfwGetWindowAttrib(window, GLFW_VISIBLE); ++i) glfwPollEvents();
        glfwPollEvents();
    }
    void TearDown() override {
        if (window) glfwDestroyWindow(window);
    }
    // Places the cursor (the adapter reads it for button and scroll events)
    // and sends the move GLFW would report.
    void pointer_to(double x, double y) {
        glfwSetCursorPos(window, x, y);
        current(window, glfwSetCursorPosCallback)(window, x, y);
    }

    static inline Xvfb* xvfb_ = nullptr;
    static inline std::string* init_error_ = nullptr;
    GLFWwindow* window = nullptr;
    AppState state;
};

}  // namespace

TEST_F(GlfwAdapterWindow, CallbacksChainToTheApplicationsWithWhatTheUiConsumed) {
    install_app_callbacks(window);
    test::WidgetHarness h(400, 300);
    Button& button = h.ctx.make<Button>(h.ctx.root(), "Fire");
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "", "name");
    {
        GlfwAdapter adapter(window);
        ASSERT_TRUE(adapter.active());
        state.adapter = &adapter;
        adapter.install(h.ctx);
        ASSERT_TRUE(adapter.installed());
        EXPECT_EQ(glfwGetWindowUserPointer(window), &state);  // still the application's
        h.frame();
        // Over the button: the UI's. The application's callback runs after
        // Lucid's, with GLFW's own arguments.
        const auto [bx, by] = h.center(button.node());
        state.calls.clear();
        pointer_to(bx, by);
        current(window, glfwSetMouseButtonCallback)(window, GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
        current(window, glfwSetMouseButtonCallback)(window, GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
        current(window, glfwSetScrollCallback)(window, 0, 1);
        const std::string over_button = "move " + std::to_string(int(bx)) + "," + std::to_string(int(by));
        EXPECT_EQ(state.calls, (std::vector<std::string>{over_button + " consumed", "press 0 consumed",
                                                         "release 0 consumed", "scroll 1 consumed"}));
        // Empty space: the game's.
        state.calls.clear();
        pointer_to(350, 250);
        current(window, glfwSetMouseButtonCallback)(window, GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
        current(window, glfwSetMouseButtonCallback)(window, GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
        current(window, glfwSetMouseButtonCallback)(window, GLFW_MOUSE_BUTTON_5, GLFW_PRESS, 0);  // not Lucid's
        current(window, glfwSetKeyCallback)(window, GLFW_KEY_W, glfwGetKeyScancode(GLFW_KEY_W), GLFW_PRESS, 0);
        current(window, glfwSetKeyCallback)(window, GLFW_KEY_W, glfwGetKeyScancode(GLFW_KEY_W), GLFW_RELEASE, 0);
        current(window, glfwSetKeyCallback)(window, GLFW_KEY_LEFT_SHIFT, glfwGetKeyScancode(GLFW_KEY_LEFT_SHIFT),
                                            GLFW_PRESS, 0);  // a key Lucid does not know
        current(window, glfwSetCharCallback)(window, 'w');
        EXPECT_EQ(state.calls, (std::vector<std::string>{
                                   "move 350,250 passed", "press 0 passed", "release 0 passed", "press 4 passed",
                                   "key down 87 passed", "key up 87 passed", "key down 340 passed", "char 119 passed"}));
        EXPECT_FALSE(h.ctx.wants_mouse());
        // Typing into the text field: the UI's.
        const auto [fx, fy] = h.center(field.node());
        pointer_to(fx, fy);
        current(window, glfwSetMouseButtonCallback)(window, GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
        current(window, glfwSetMouseButtonCallback)(window, GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
        ASSERT_TRUE(h.ctx.wants_keyboard());
        state.calls.clear();
        current(window, glfwSetKeyCallback)(window, GLFW_KEY_W, glfwGetKeyScancode(GLFW_KEY_W), GLFW_PRESS, 0);
        current(window, glfwSetCharCallback)(window, 'w');
        current(window, glfwSetKeyCallback)(window, GLFW_KEY_W, glfwGetKeyScancode(GLFW_KEY_W), GLFW_RELEASE, 0);
        EXPECT_EQ(state.calls, (std::vector<std::string>{"key down 87 consumed", "char 119 consumed", "key up 87 consumed"}));
        h.frame();
        EXPECT_EQ(field.text(), "w");
        // Window events reach both and are never consumed.
        state.calls.clear();
        current(window, glfwSetWindowFocusCallback)(window, GLFW_FALSE);
        current(window, glfwSetFramebufferSizeCallback)(window, 400, 300);
        current(window, glfwSetWindowContentScaleCallback)(window, 1, 1);
        current(window, glfwSetWindowRefreshCallback)(window);
        EXPECT_EQ(state.calls, (std::vector<std::string>{"focus 0 passed", "framebuffer 400 passed", "scale passed",
                                                         "refresh passed"}));
        EXPECT_TRUE(adapter.take_redraw_request());
        state.adapter = nullptr;
    }
    EXPECT_EQ(glfwGetWindowUserPointer(window), &state);
}

TEST_F(GlfwAdapterWindow, UninstallAndDestructionPutTheApplicationsCallbacksBack) {
    install_app_callbacks(window);
    test::WidgetHarness h(400, 300);
    auto expect_app_callbacks = [&](const char* when) {
        EXPECT_EQ(current(window, glfwSetCursorPosCallback), &app_cursor_pos) << when;
        EXPECT_EQ(current(window, glfwSetMouseButtonCallback), &app_mouse_button) << when;
        EXPECT_EQ(current(window, glfwSetScrollCallback), &app_scroll) << when;
        EXPECT_EQ(current(window, glfwSetKeyCallback), &app_key) << when;
        EXPECT_EQ(current(window, glfwSetCharCallback), &app_char) << when;
        EXPECT_EQ(current(window, glfwSetWindowFocusCallback), &app_focus) << when;
        EXPECT_EQ(current(window, glfwSetFramebufferSizeCallback), &app_framebuffer_size) << when;
        EXPECT_EQ(current(window, glfwSetWindowContentScaleCallback), &app_content_scale) << when;
        EXPECT_EQ(current(window, glfwSetWindowRefreshCallback), &app_refresh) << when;
    };
    {
        GlfwAdapter adapter(window);
        adapter.install(h.ctx);
        EXPECT_NE(current(window, glfwSetCursorPosCallback), &app_cursor_pos);  // Lucid's is in front
        EXPECT_NE(current(window, glfwSetKeyCallback), &app_key);
        adapter.install(h.ctx);  // again: the chain does not loop onto itself
        state.adapter = &adapter;
        current(window, glfwSetCharCallback)(window, 'q');
        EXPECT_EQ(state.calls, (std::vector<std::string>{"char 113 passed"}));
        adapter.uninstall();
        EXPECT_FALSE(adapter.installed());
        expect_app_callbacks("after uninstall");
        adapter.install(h.ctx);
        state.adapter = nullptr;
    }
    expect_app_callbacks("after the adapter is destroyed");
}

TEST_F(GlfwAdapterWindow, ACallbackTheApplicationReplacedAfterInstallStays) {
    install_app_callbacks(window);
    test::WidgetHarness h(400, 300);
    {
        GlfwAdapter adapter(window);
        adapter.install(h.ctx);
        glfwSetKeyCallback(window, app_key_replacement);
    }
    EXPECT_EQ(current(window, glfwSetKeyCallback), &app_key_replacement);
    EXPECT_EQ(current(window, glfwSetCharCallback), &app_char);
}

TEST_F(GlfwAdapterWindow, WithoutApplicationCallbacksNothingIsChainedOrLeftBehind) {
    test::WidgetHarness h(400, 300);
    {
        GlfwAdapter adapter(window);
        adapter.install(h.ctx);
        const std::uint64_t before = adapter.events_sent();
        current(window, glfwSetCursorPosCallback)(window, 10, 10);
        current(window, glfwSetCharCallback)(window, 'a');
        EXPECT_EQ(adapter.events_sent(), before + 2);
    }
    EXPECT_EQ(current(window, glfwSetCursorPosCallback), nullptr);
    EXPECT_EQ(current(window, glfwSetKeyCallback), nullptr);
    EXPECT_EQ(current(window, glfwSetWindowRefreshCallback), nullptr);
}

TEST_F(GlfwAdapterWindow, ASecondAdapterForTheSameWindowStaysInactive) {
    install_app_callbacks(window);
    test::WidgetHarness h(400, 300), other(400, 300);
    GlfwAdapter first(window);
    first.install(h.ctx);
    const auto lucid_key = current(window, glfwSetKeyCallback);
    {
        GlfwAdapter second(window);
        EXPECT_FALSE(second.active());
        second.install(other.ctx);
        EXPECT_FALSE(second.installed());
        EXPECT_EQ(current(window, glfwSetKeyCallback), lucid_key);
    }
    // The first still routes (the second's destruction took nothing away).
    const std::uint64_t before = first.events_sent();
    current(window, glfwSetCharCallback)(window, 'z');
    EXPECT_EQ(first.events_sent(), before + 1);
    EXPECT_EQ(state.calls, (std::vector<std::string>{"char 122 passed"}));
}
