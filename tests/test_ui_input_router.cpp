// The InputRouter over a real tree and frame: hover, press and capture,
// focus by press and by Tab, bubbling, popups, gamepad and window focus.
// The handlers here record what reaches them; widgets are handlers too.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/input_router.hpp>
#include <lucid/ui/ui.hpp>

using namespace lucid;
using namespace lucid::ui;

namespace {

struct Recorder : EventHandler {
    std::string name;
    std::vector<std::string>* log;
    bool takes_buttons = true, takes_keys = false, takes_scroll = false, can_focus = false;
    Recorder(std::string n, std::vector<std::string>* l) : name(std::move(n)), log(l) {}
    void note(const std::string& what) { log->push_back(name + ":" + what); }
    bool on_pointer_button(const PointerButtonEvent& e) override {
        note(e.pressed ? "down" : "up");
        return takes_buttons;
    }
    void on_pointer_move(const PointerMove&) override { note("move"); }
    bool on_scroll(const Scroll&) override {
        note("scroll");
        return takes_scroll;
    }
    bool on_key(const KeyEvent& e) override {
        if (e.pressed) note("key" + std::to_string(static_cast<int>(e.key)));
        return takes_keys;
    }
    bool on_text(const TextInput& t) override {
        note("text" + std::to_string(static_cast<int>(t.code_point)));
        return true;
    }
    void on_hover(bool h) override { note(h ? "hover" : "unhover"); }
    void on_press(bool p) override { note(p ? "press" : "unpress"); }
    void on_focus(bool f) override { note(f ? "focus" : "blur"); }
    void on_dismiss() override { note("dismiss"); }
    bool focusable() const override { return can_focus; }
    Cursor cursor() const override { return Cursor::hand; }
};

struct UiInputRouter : ::testing::Test {
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    Ui ui;
    InputRouter input{ui.tree()};
    MemoryPlatform platform;
    std::vector<std::string> log;

    void SetUp() override {
        ASSERT_TRUE(ui.set_viewport(400, 300).ok());
        input.set_platform(&platform);
    }
    NodeId box(NodeId parent, float x, float y, float w, float h) {
        NodeTree& t = ui.tree();
        NodeId n = t.create().value();
        EXPECT_TRUE(t.append_child(parent, n).ok());
        EXPECT_TRUE(t.set_width(n, Size::px(w)).ok());
        EXPECT_TRUE(t.set_height(n, Size::px(h)).ok());
        EXPECT_TRUE(t.set_anchor(n, Anchor::top_left, x, y).ok());
        return n;
    }
    void frame() { ASSERT_TRUE(ui.frame(list, cache).ok()); }
    void press(float x, float y) { input.handle(PointerButtonEvent{x, y, PointerButton::left, true}); }
    void release(float x, float y) { input.handle(PointerButtonEvent{x, y, PointerButton::left, false}); }
    void key(Key k, Modifiers m = mod_none) {
        input.handle(KeyEvent{k, true, false, m});
        input.handle(KeyEvent{k, false, false, m});
    }
};

}  // namespace

TEST_F(UiInputRouter, HoverFollowsThePointerAndSetsTheCursor) {
    Recorder a("a", &log);
    const NodeId na = box(ui.tree().root(), 10, 10, 50, 50);
    ASSERT_TRUE(input.attach(na, &a).ok());
    frame();
    input.handle(PointerMove{20, 20});
    input.handle(PointerMove{25, 25});
    input.handle(PointerMove{200, 200});
    EXPECT_EQ(log, (std::vector<std::string>{"a:hover", "a:move", "a:move", "a:unhover"}));
    EXPECT_EQ(platform.cursor(), Cursor::arrow);
    input.handle(PointerMove{20, 20});
    EXPECT_EQ(platform.cursor(), Cursor::hand);
    EXPECT_EQ(input.hovered(), na);
}

TEST_F(UiInputRouter, ThePressingHandlerCapturesThePointerUntilRelease) {
    Recorder a("a", &log), b("b", &log);
    const NodeId na = box(ui.tree().root(), 0, 0, 50, 50), nb = box(ui.tree().root(), 100, 0, 50, 50);
    ASSERT_TRUE(input.attach(na, &a).ok());
    ASSERT_TRUE(input.attach(nb, &b).ok());
    frame();
    input.handle(PointerMove{10, 10});
    press(10, 10);
    input.handle(PointerMove{120, 10});  // over b, but a holds the capture
    EXPECT_EQ(input.pressed(), na);
    release(120, 10);
    EXPECT_EQ(log, (std::vector<std::string>{"a:hover", "a:move", "a:down", "a:press", "a:move", "a:up", "a:unpress",
                                             "a:unhover", "b:hover"}));
    EXPECT_EQ(input.pressed(), NodeId{});
}

TEST_F(UiInputRouter, EventsBubbleToTheFirstHandlerThatTakesThem) {
    Recorder outer("outer", &log), inner("inner", &log);
    inner.takes_buttons = false;
    outer.takes_scroll = true;
    const NodeId no = box(ui.tree().root(), 0, 0, 100, 100);
    const NodeId ni = box(no, 10, 10, 20, 20);
    const NodeId bare = box(ni, 0, 0, 5, 5);  // no handler: its events go to inner first
    ASSERT_TRUE(input.attach(no, &outer).ok());
    ASSERT_TRUE(input.attach(ni, &inner).ok());
    frame();
    log.clear();
    press(12, 12);
    EXPECT_EQ(log, (std::vector<std::string>{"inner:down", "outer:down", "outer:press"}));
    log.clear();
    release(12, 12);
    input.handle(Scroll{12, 12, 0, 1});
    EXPECT_EQ(log, (std::vector<std::string>{"outer:up", "outer:unpress", "inner:hover", "inner:scroll", "outer:scroll"}));
    (void)bare;
}

TEST_F(UiInputRouter, PressAndTabMoveFocusInTreeOrderSkippingHiddenAndUnfocusable) {
    Recorder a("a", &log), b("b", &log), c("c", &log), d("d", &log);
    a.can_focus = b.can_focus = d.can_focus = true;  // c cannot take focus
    NodeId n[4];
    Recorder* r[4] = {&a, &b, &c, &d};
    for (int i = 0; i < 4; ++i) {
        n[i] = box(ui.tree().root(), 60.0f * i, 0, 50, 50);
        ASSERT_TRUE(input.attach(n[i], r[i]).ok());
    }
    frame();
    press(70, 10);  // b
    release(70, 10);
    EXPECT_EQ(input.focused(), n[1]);
    key(Key::tab);
    EXPECT_EQ(input.focused(), n[3]);  // c skipped
    key(Key::tab);
    EXPECT_EQ(input.focused(), n[0]);  // wraps
    key(Key::tab, mod_shift);
    EXPECT_EQ(input.focused(), n[3]);
    ASSERT_TRUE(ui.tree().set_visible(n[0], false).ok());
    key(Key::tab);
    EXPECT_EQ(input.focused(), n[1]);
    press(130, 10);  // c: not focusable, focus is cleared
    EXPECT_EQ(input.focused(), NodeId{});
    EXPECT_FALSE(input.focus(n[2]).ok());
}

TEST_F(UiInputRouter, KeysAndTextGoToTheFocusedHandlerAndBubble) {
    Recorder parent("p", &log), child("c", &log);
    child.can_focus = true;
    parent.takes_keys = true;
    const NodeId np = box(ui.tree().root(), 0, 0, 100, 100);
    const NodeId nc = box(np, 0, 0, 10, 10);
    ASSERT_TRUE(input.attach(np, &parent).ok());
    ASSERT_TRUE(input.attach(nc, &child).ok());
    frame();
    ASSERT_TRUE(input.focus(nc).ok());
    log.clear();
    input.handle(KeyEvent{Key::enter, true});
    input.handle(TextInput{U'x'});
    EXPECT_EQ(log, (std::vector<std::string>{"c:key2", "p:key2", "c:text120"}));
}

// Shortcuts run for presses the focused handlers leave, with exactly their
// modifiers, never on key repeat; binding a chord again replaces it.
TEST_F(UiInputRouter, ShortcutsTakeTheKeysFocusedHandlersLeave) {
    Recorder field("f", &log);
    field.can_focus = true;
    const NodeId nf = box(ui.tree().root(), 0, 0, 100, 20);
    ASSERT_TRUE(input.attach(nf, &field).ok());
    frame();
    int quits = 0, saves = 0, tabs = 0;
    const auto quit = input.add_shortcut(Key::q, mod_control, [&] { ++quits; });
    ASSERT_TRUE(quit);
    ASSERT_TRUE(input.add_shortcut(Key::s, mod_control, [&] { saves += 1; }));
    ASSERT_TRUE(input.add_shortcut(Key::s, mod_control, [&] { saves += 10; }));  // replaces
    key(Key::q, mod_control);
    key(Key::q, mod_control | mod_shift);  // other modifiers: not the chord
    key(Key::q);
    input.handle(KeyEvent{Key::q, true, true, mod_control});  // a repeat
    key(Key::s, mod_control);
    EXPECT_EQ(quits, 1);
    EXPECT_EQ(saves, 10);
    // A focused handler that takes the key comes first.
    ASSERT_TRUE(input.focus(nf).ok());
    field.takes_keys = true;
    key(Key::q, mod_control);
    EXPECT_EQ(quits, 1);
    field.takes_keys = false;
    key(Key::q, mod_control);
    EXPECT_EQ(quits, 2);
    input.remove_shortcut(*quit);
    EXPECT_FALSE(input.has_shortcut(Key::q, mod_control));
    key(Key::q, mod_control);
    EXPECT_EQ(quits, 2);
    // A bound Tab replaces focus traversal; an action may remove itself.
    InputRouter::ShortcutId tab_id = 0;
    tab_id = input.add_shortcut(Key::tab, mod_none, [&] {
                      ++tabs;
                      input.remove_shortcut(tab_id);
                  }).value();
    key(Key::tab);
    key(Key::tab);
    EXPECT_EQ(tabs, 1);
}

TEST_F(UiInputRouter, ShortcutsRefuseWhatCannotBeAChord) {
    EXPECT_EQ(input.add_shortcut(Key::unknown, mod_none, [] {}).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(input.add_shortcut(Key::q, mod_control, {}).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(input.add_shortcut(Key::q, 0x80, [] {}).error().code, ErrorCode::invalid_argument);
    EXPECT_FALSE(input.has_shortcut(Key::q, mod_control));
}

TEST_F(UiInputRouter, APopupIsDismissedByAnOutsidePressWhichItConsumesOrByEscape) {
    Recorder owner("owner", &log), item("item", &log), under("under", &log);
    const NodeId nu = box(ui.tree().root(), 200, 200, 50, 50);
    const NodeId popup = box(ui.tree().root(), 0, 0, 100, 100);
    ASSERT_TRUE(ui.tree().set_layer(popup, Layer::popup).ok());
    const NodeId ni = box(popup, 0, 0, 100, 20);
    ASSERT_TRUE(input.attach(nu, &under).ok());
    ASSERT_TRUE(input.attach(ni, &item).ok());
    frame();
    input.open_popup(popup, &owner);
    press(10, 10);
    release(10, 10);
    EXPECT_TRUE(input.popup_open());
    log.clear();
    press(210, 210);  // outside: dismisses, and "under" never sees it
    EXPECT_EQ(log, (std::vector<std::string>{"owner:dismiss"}));
    EXPECT_FALSE(input.popup_open());
    input.open_popup(popup, &owner);
    log.clear();
    key(Key::escape);
    EXPECT_EQ(log, (std::vector<std::string>{"owner:dismiss"}));
    EXPECT_FALSE(input.popup_open());
}

TEST_F(UiInputRouter, GamepadNavigatesFocusAndActivates) {
    Recorder a("a", &log), b("b", &log);
    a.can_focus = b.can_focus = true;
    const NodeId na = box(ui.tree().root(), 0, 0, 10, 10), nb = box(ui.tree().root(), 0, 20, 10, 10);
    ASSERT_TRUE(input.attach(na, &a).ok());
    ASSERT_TRUE(input.attach(nb, &b).ok());
    frame();
    input.handle(GamepadEvent{GamepadButton::dpad_down, true});
    EXPECT_EQ(input.focused(), na);
    input.handle(GamepadEvent{GamepadButton::dpad_down, true});
    EXPECT_EQ(input.focused(), nb);
    log.clear();
    input.handle(GamepadEvent{GamepadButton::accept, true});
    input.handle(GamepadEvent{GamepadButton::dpad_right, true});
    EXPECT_EQ(log, (std::vector<std::string>{"b:key2", "b:key9"}));  // enter, right
    input.handle(GamepadEvent{GamepadButton::dpad_up, true});
    EXPECT_EQ(input.focused(), na);
}

TEST_F(UiInputRouter, LosingWindowFocusReleasesTheCaptureAndDetachForgetsState) {
    Recorder a("a", &log);
    a.can_focus = true;
    const NodeId na = box(ui.tree().root(), 0, 0, 50, 50);
    ASSERT_TRUE(input.attach(na, &a).ok());
    frame();
    input.handle(PointerMove{5, 5});
    press(5, 5);
    input.handle(WindowFocus{false});
    EXPECT_EQ(input.pressed(), NodeId{});
    EXPECT_EQ(input.hovered(), NodeId{});
    EXPECT_EQ(input.focused(), na);
    input.detach(na);
    EXPECT_EQ(input.focused(), NodeId{});
    log.clear();
    press(5, 5);
    EXPECT_TRUE(log.empty());
    EXPECT_FALSE(input.attach(NodeId{}, &a).ok());
    EXPECT_FALSE(input.attach(na, nullptr).ok());
}
