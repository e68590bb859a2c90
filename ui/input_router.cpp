#include <lucid/ui/input_router.hpp>

#include <algorithm>

#include <lucid/ui/hit_test.hpp>

namespace lucid::ui {
namespace {
constexpr std::uint32_t none = Node::no_node;
}

Status InputRouter::attach(NodeId node, EventHandler* handler) {
    if (!tree_.valid(node)) return make_error(ErrorCode::invalid_argument, "attach: the node handle is stale or invalid");
    if (!handler) return make_error(ErrorCode::invalid_argument, "attach: the handler is null");
    if (slots_.size() <= node.index) slots_.resize(node.index + 1);
    slots_[node.index] = {node.generation, handler};
    return Ok{};
}

void InputRouter::detach(NodeId node) {
    if (node.index < slots_.size() && slots_[node.index].generation == node.generation) slots_[node.index] = {};
    // Forget the node without calling a handler that may be half destroyed.
    if (hovered_ == node) hovered_ = {};
    if (captured_ == node) captured_ = {};
    if (focused_ == node) focused_ = {};
    std::erase_if(popups_, [&](const Popup& p) { return p.root == node; });
}

EventHandler* InputRouter::handler(NodeId node) const {
    if (!tree_.valid(node) || node.index >= slots_.size()) return nullptr;
    const Slot& s = slots_[node.index];
    return s.generation == node.generation ? s.handler : nullptr;
}

NodeId InputRouter::handler_node_at_or_above(NodeId node) const {
    while (tree_.valid(node)) {
        if (handler(node)) return node;
        auto parent = tree_.parent(node);
        if (!parent) return {};
        node = *parent;
    }
    return {};
}

NodeId InputRouter::parent_handler_node(NodeId node) const {
    auto parent = tree_.parent(node);
    return parent ? handler_node_at_or_above(*parent) : NodeId{};
}

NodeId InputRouter::target_at(float x, float y) const { return hit_test(tree_, x, y); }

void InputRouter::set_hovered(NodeId node) {
    if (node == hovered_) return;
    if (EventHandler* h = handler(hovered_)) h->on_hover(false);
    hovered_ = node;
    EventHandler* h = handler(node);
    if (h) h->on_hover(true);
    const Cursor cursor = h ? h->cursor() : Cursor::arrow;
    if (platform_ && cursor != cursor_) platform_->set_cursor(cursor);
    cursor_ = cursor;
}

void InputRouter::set_focused(NodeId node) {
    if (node == focused_) return;
    if (EventHandler* h = handler(focused_)) h->on_focus(false);
    focused_ = node;
    if (EventHandler* h = handler(node)) h->on_focus(true);
}

Status InputRouter::focus(NodeId node) {
    EventHandler* h = handler(node);
    if (!h || !h->focusable()) return make_error(ErrorCode::invalid_argument, "focus: the node has no focusable handler");
    set_focused(node);
    return Ok{};
}

void InputRouter::clear_focus() { set_focused({}); }

void InputRouter::collect_focusable(std::uint32_t i, std::vector<NodeId>& out) const {
    const Node& n = tree_.nodes()[i];
    if (!n.layout.visible) return;
    const NodeId id{i, n.generation};
    if (EventHandler* h = handler(id); h && h->focusable()) out.push_back(id);
    for (std::uint32_t c = n.first_child; c != none; c = tree_.nodes()[c].next) collect_focusable(c, out);
}

void InputRouter::focus_next(bool backwards) {
    scratch_.clear();
    collect_focusable(popups_.empty() ? 0 : popups_.back().root.index, scratch_);
    if (scratch_.empty()) return;
    const auto it = std::find(scratch_.begin(), scratch_.end(), focused_);
    const std::size_t count = scratch_.size();
    std::size_t next;
    if (it == scratch_.end()) next = backwards ? count - 1 : 0;
    else {
        const std::size_t at = static_cast<std::size_t>(it - scratch_.begin());
        next = backwards ? (at + count - 1) % count : (at + 1) % count;
    }
    set_focused(scratch_[next]);
}

void InputRouter::open_popup(NodeId root, EventHandler* owner) {
    close_popup(root);
    popups_.push_back({root, owner});
}

void InputRouter::close_popup(NodeId root) {
    std::erase_if(popups_, [&](const Popup& p) { return p.root == root; });
    if (tree_.valid(focused_) && tree_.valid(root) && is_in_subtree(tree_, focused_, root)) clear_focus();
}

void InputRouter::release_capture() {
    const NodeId was = captured_;
    captured_ = {};
    if (EventHandler* h = handler(was)) h->on_press(false);
}

void InputRouter::on_button(const PointerButtonEvent& e) {
    pointer_x_ = e.x;
    pointer_y_ = e.y;
    if (!e.pressed) {
        if (EventHandler* h = handler(captured_)) {
            h->on_pointer_button(e);
            release_capture();
        }
        captured_ = {};
        set_hovered(handler_node_at_or_above(target_at(e.x, e.y)));
        return;
    }
    const NodeId hit = target_at(e.x, e.y);
    if (!popups_.empty() && !is_in_subtree(tree_, hit, popups_.back().root)) {
        const Popup top = popups_.back();
        popups_.pop_back();
        if (tree_.valid(focused_) && is_in_subtree(tree_, focused_, top.root)) clear_focus();
        if (top.owner) top.owner->on_dismiss();
        return;  // the press only closed the popup
    }
    // Focus goes to the nearest focusable handler above the pressed node.
    NodeId focus_target{};
    for (NodeId n = handler_node_at_or_above(hit); tree_.valid(n); n = parent_handler_node(n)) {
        if (handler(n)->focusable()) {
            focus_target = n;
            break;
        }
    }
    set_focused(focus_target);
    for (NodeId n = handler_node_at_or_above(hit); tree_.valid(n); n = parent_handler_node(n)) {
        EventHandler* h = handler(n);
        if (h->on_pointer_button(e)) {
            if (e.button == PointerButton::left) {
                captured_ = n;
                h->on_press(true);
            }
            return;
        }
    }
}

void InputRouter::on_move(const PointerMove& e) {
    pointer_x_ = e.x;
    pointer_y_ = e.y;
    if (EventHandler* h = handler(captured_)) {
        h->on_pointer_move(e);
        return;
    }
    set_hovered(handler_node_at_or_above(target_at(e.x, e.y)));
    if (EventHandler* h = handler(hovered_)) h->on_pointer_move(e);
}

void InputRouter::on_scroll(const Scroll& e) {
    for (NodeId n = handler_node_at_or_above(target_at(e.x, e.y)); tree_.valid(n); n = parent_handler_node(n)) {
        if (handler(n)->on_scroll(e)) return;
    }
}

bool InputRouter::deliver_key(const KeyEvent& e) {
    for (NodeId n = focused_; tree_.valid(n); n = parent_handler_node(n)) {
        if (EventHandler* h = handler(n); h && h->on_key(e)) return true;
    }
    return false;
}

Result<InputRouter::ShortcutId> InputRouter::add_shortcut(Key key, Modifiers mods, std::function<void()> action) {
    if (key == Key::unknown) return make_error(ErrorCode::invalid_argument, "a shortcut needs a key");
    if (!action) return make_error(ErrorCode::invalid_argument, "a shortcut needs an action");
    if (mods & ~(mod_shift | mod_control | mod_alt | mod_super)) {
        return make_error(ErrorCode::invalid_argument, "a shortcut's modifiers must be shift, control, alt, super");
    }
    std::erase_if(shortcuts_, [&](const Shortcut& s) { return s.key == key && s.mods == mods; });
    const ShortcutId id = next_shortcut_++;
    shortcuts_.push_back({id, key, mods, std::move(action)});
    return id;
}

void InputRouter::remove_shortcut(ShortcutId id) {
    std::erase_if(shortcuts_, [&](const Shortcut& s) { return s.id == id; });
}

bool InputRouter::has_shortcut(Key key, Modifiers mods) const {
    return std::any_of(shortcuts_.begin(), shortcuts_.end(),
                       [&](const Shortcut& s) { return s.key == key && s.mods == mods; });
}

void InputRouter::on_key(const KeyEvent& e) {
    if (deliver_key(e) || !e.pressed) return;
    for (const Shortcut& s : shortcuts_) {
        if (s.key != e.key || s.mods != e.mods) continue;
        if (e.repeat) return;
        const std::function<void()> action = s.action;  // it may add or remove shortcuts
        action();
        return;
    }
    if (e.key == Key::tab && !(e.mods & (mod_control | mod_alt | mod_super))) {
        focus_next((e.mods & mod_shift) != 0);
    } else if (e.key == Key::escape && !popups_.empty()) {
        const Popup top = popups_.back();
        close_popup(top.root);
        if (top.owner) top.owner->on_dismiss();
    }
}

void InputRouter::on_gamepad(const GamepadEvent& e) {
    auto key = [&](Key k) { on_key(KeyEvent{k, e.pressed, false, mod_none}); };
    switch (e.button) {
        case GamepadButton::dpad_up:
        case GamepadButton::tab_prev:
            if (e.pressed) focus_next(true);
            break;
        case GamepadButton::dpad_down:
        case GamepadButton::tab_next:
            if (e.pressed) focus_next(false);
            break;
        case GamepadButton::dpad_left: key(Key::left); break;
        case GamepadButton::dpad_right: key(Key::right); break;
        case GamepadButton::accept: key(Key::enter); break;
        case GamepadButton::back: key(Key::escape); break;
    }
}

void InputRouter::handle(const Event& event) {
    if (auto* e = std::get_if<PointerMove>(&event)) on_move(*e);
    else if (auto* b = std::get_if<PointerButtonEvent>(&event)) on_button(*b);
    else if (auto* s = std::get_if<Scroll>(&event)) on_scroll(*s);
    else if (auto* k = std::get_if<KeyEvent>(&event)) on_key(*k);
    else if (auto* t = std::get_if<TextInput>(&event)) {
        if (EventHandler* h = handler(focused_)) h->on_text(*t);
    } else if (auto* f = std::get_if<WindowFocus>(&event); f && !f->focused) {
        release_capture();
        set_hovered({});
    } else if (auto* g = std::get_if<GamepadEvent>(&event)) on_gamepad(*g);
}

}  // namespace lucid::ui
