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
#pragma once

#include <lucid/export.hpp>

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

    void handle(const Event& event);  // Resize and ContentScale are the application's (widgets::Context)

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
    void on_button(const PointerButtonEvent& e);
    void on_move(const PointerMove& e);
    void on_scroll(const Scroll& e);
    void on_key(const KeyEvent& e);
    void on_gamepad(const GamepadEvent& e);
    bool deliver_key(const KeyEvent& e);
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
    Cursor cursor_ = Cursor::arrow;
    mutable std::vector<NodeId> scratch_;
};

}  // namespace lucid::ui
