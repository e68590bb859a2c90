// InputRouter: platform-neutral events (lucid/ui/event.hpp) in, calls on the
// EventHandlers attached to nodes out. It owns the interaction state:
//  - hover: the handler nearest above the node under the pointer;
//  - press and capture: the handler that takes a button press receives every
//    move and the release, wherever the pointer goes, until the release;
//  - focus: one focusable handler; a press focuses the nearest focusable
//    handler above the pressed node (or clears focus); Tab / Shift+Tab move
//    through focusable handlers in tree order (within the top popup while
//    one is open), when the focused handler does not take the key;
//  - popups: the topmost open popup is dismissed (EventHandler::on_dismiss)
//    by a press outside it, which it consumes, or by an unhandled Escape;
//  - gamepad: up/down and the shoulder buttons move focus, left/right reach
//    the focused handler as arrow keys, accept as Enter, back as Escape.
// Pointer, scroll and key events bubble from the target up the tree to the
// first handler that returns true. Events are delivered in absolute logical
// coordinates, as they arrive; positions come from the last painted frame.
//
// Sharing input with a game (Dear ImGui's WantCaptureMouse/Keyboard):
//  - the pointer is over the UI where hit testing finds a node that, or an
//    ancestor of which below the root, carries a handler or paints an opaque
//    box (a fill or border with alpha, an image): a window, panel, button.
//    Bare text or a transparent layout box over the game is not UI;
//  - the first button pressed decides who owns the pointer until every
//    button is up again: the UI when the press is over the UI or closes a
//    popup, the game otherwise. While the game owns it (its camera orbit),
//    the UI sees no pointer event at all, not even hover over a widget the
//    drag passes; while the UI owns it, every pointer event is the UI's,
//    wherever the pointer goes (a slider dragged off itself);
//  - wants_mouse(): the UI owns the pointer, or no button is down and the
//    pointer is over the UI or a popup is open (the next press closes it);
//  - wants_keyboard(): a popup is open, or the focused handler takes the
//    keyboard (EventHandler::takes_keyboard: the text widgets);
//  - handle() returns whether the UI consumed the event, which the game must
//    then ignore: pointer buttons and moves when the UI owns the pointer (or,
//    for a move with no button down, when wants_mouse() is true after it);
//    scrolls a handler took or that are over the UI; key presses a handler or
//    shortcut took, that moved focus (Tab), closed a popup or left a text
//    field (Escape), or that came while wants_keyboard() was true; a key
//    release exactly when its press was consumed (the game sees the release
//    of every key whose press it saw); text while wants_keyboard() or taken;
//    gamepad buttons that moved focus or acted. WindowFocus is never
//    consumed; losing it ends any capture and forgets held buttons and keys.
#pragma once

#include <lucid/export.hpp>

#include <bitset>
#include <cstdint>
#include <functional>
#include <vector>

#include <lucid/ui/event.hpp>
#include <lucid/ui/node_tree.hpp>
#include <lucid/ui/platform.hpp>

namespace lucid::ui {

class LUCID_API EventHandler {
public:
    virtual ~EventHandler() = default;
    virtual bool on_pointer_button(const PointerButtonEvent&) { return false; }
    virtual void on_pointer_move(const PointerMove&) {}  // hovered, or captured while a button is held
    virtual bool on_scroll(const Scroll&) { return false; }
    virtual bool on_key(const KeyEvent&) { return false; }
    virtual bool on_text(const TextInput&) { return false; }
    virtual void on_hover(bool /*hovered*/) {}
    virtual void on_press(bool /*pressed*/) {}
    virtual void on_focus(bool /*focused*/) {}
    virtual void on_dismiss() {}  // an open popup of this handler was closed from outside
    virtual bool focusable() const { return false; }
    virtual Cursor cursor() const { return Cursor::arrow; }
    // While focused, this handler takes the keyboard from the application
    // (InputRouter::wants_keyboard). By default the handlers that show the
    // text cursor, which are the ones that edit or select text.
    virtual bool takes_keyboard() const { return cursor() == Cursor::text; }
};

class LUCID_API InputRouter {
public:
    explicit InputRouter(NodeTree& tree) : tree_(tree) {}
    InputRouter(const InputRouter&) = delete;
    InputRouter& operator=(const InputRouter&) = delete;

    void set_platform(Platform* platform) { platform_ = platform; }  // for cursor shapes; may be null

    // One handler per node; attaching replaces. A handler must be detached
    // before it is destroyed (widgets do it in their destructors).
    Status attach(NodeId node, EventHandler* handler);
    void detach(NodeId node);
    EventHandler* handler(NodeId node) const;

    // Returns whether the UI consumed the event (see the top of this file).
    // Resize and ContentScale are the application's (widgets::Context).
    bool handle(const Event& event);

    bool wants_mouse() const;
    bool wants_keyboard() const;
    // Whether (x, y) is over the UI in the last frame (see the top).
    bool ui_at(float x, float y) const;

    NodeId hovered() const { return hovered_; }
    NodeId pressed() const { return captured_; }  // the capturing handler's node while a button is held
    NodeId focused() const { return focused_; }
    Status focus(NodeId node);  // node must carry a focusable handler
    void clear_focus();
    void focus_next(bool backwards);

    // Popups: while one is open, a press outside its subtree dismisses it.
    void open_popup(NodeId root, EventHandler* owner);
    void close_popup(NodeId root);  // no call to on_dismiss
    bool popup_open() const { return !popups_.empty(); }

    float pointer_x() const { return pointer_x_; }
    float pointer_y() const { return pointer_y_; }

    // Keyboard shortcuts: a press of `key` with exactly `mods` that the
    // focused handlers leave unhandled runs `action` (not on key repeat).
    // Tab and Escape keep their own meaning unless bound. Binding a chord
    // again replaces its action; the id removes it.
    using ShortcutId = std::uint32_t;
    Result<ShortcutId> add_shortcut(Key key, Modifiers mods, std::function<void()> action);
    void remove_shortcut(ShortcutId id);
    bool has_shortcut(Key key, Modifiers mods) const;

private:
    struct Slot {
        std::uint32_t generation = 0;
        EventHandler* handler = nullptr;
    };
    struct Popup {
        NodeId root;
        EventHandler* owner;
    };
    struct Shortcut {
        ShortcutId id;
        Key key;
        Modifiers mods;
        std::function<void()> action;
    };
    NodeId handler_node_at_or_above(NodeId node) const;
    NodeId parent_handler_node(NodeId node) const;
    NodeId target_at(float x, float y) const;
    void set_hovered(NodeId node);
    void set_focused(NodeId node);
    enum class Owner : std::uint8_t { none, ui, game };  // of the pointer while a button is down

    bool on_button(const PointerButtonEvent& e);
    void deliver_press(const PointerButtonEvent& e, NodeId hit);
    bool on_move(const PointerMove& e);
    bool on_scroll(const Scroll& e);
    bool on_key(const KeyEvent& e);
    bool act_on_key_press(const KeyEvent& e);
    bool on_text(const TextInput& e);
    bool on_gamepad(const GamepadEvent& e);
    bool deliver_key(const KeyEvent& e);
    bool opaque(NodeId node) const;
    void release_capture();
    void collect_focusable(std::uint32_t i, std::vector<NodeId>& out) const;

    NodeTree& tree_;
    Platform* platform_ = nullptr;
    std::vector<Slot> slots_;  // by node index
    std::vector<Popup> popups_;
    std::vector<Shortcut> shortcuts_;
    ShortcutId next_shortcut_ = 1;
    NodeId hovered_{}, captured_{}, focused_{};
    float pointer_x_ = -1, pointer_y_ = -1;
    Owner owner_ = Owner::none;
    std::uint8_t buttons_down_ = 0;            // bit per PointerButton
    std::bitset<256> ui_keys_;                 // keys whose press the UI consumed, by Key value
    Cursor cursor_ = Cursor::arrow;
    mutable std::vector<NodeId> scratch_;
};

}  // namespace lucid::ui
