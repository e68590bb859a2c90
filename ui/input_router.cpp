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

bool InputRouter::opaque(NodeId node) const {
    const Node* n = tree_.get(node);
    if (!n) return false;
    const BoxStyle& b = n->box;
    return b.fill.a > 0 || (b.border_width > 0 && b.border.a > 0) || b.has_image;
}

bool InputRouter::ui_at(float x, float y) const {
    NodeId n = target_at(x, y);
    while (tree_.valid(n) && n != tree_.root()) {
        if (handler(n) || opaque(n)) return true;
        const auto parent = tree_.parent(n);
        if (!parent) break;
        n = *parent;
    }
    return false;
}

bool InputRouter::wants_mouse() const {
    if (owner_ != Owner::none) return owner_ == Owner::ui;
    return !popups_.empty() || ui_at(pointer_x_, pointer_y_);
}

bool InputRouter::wants_keyboard() const {
    if (!popups_.empty()) return true;
    const EventHandler* h = handler(focused_);
    return h && h->takes_keyboard();
}

bool InputRouter::on_button(const PointerButtonEvent& e) {
    pointer_x_ = e.x;
    pointer_y_ = e.y;
    const auto bit = static_cast<std::uint8_t>(1u << static_cast<unsigned>(e.button));
    if (!e.pressed) {
        // A release whose press was never seen (it came before a focus
        // loss) belongs to nobody: the UI still ends its capture.
        const Owner owner = (buttons_down_ & bit) ? owner_ : Owner::none;
        buttons_down_ = static_cast<std::uint8_t>(buttons_down_ & ~bit);
        if (buttons_down_ == 0) owner_ = Owner::none;
        if (owner == Owner::game) return false;
        if (e.button == PointerButton::left) {
            if (EventHandler* h = handler(captured_)) {
                h->on_pointer_button(e);
                release_capture();
            }
            captured_ = {};
        }
        if (owner_ != Owner::game) set_hovered(handler_node_at_or_above(target_at(e.x, e.y)));
        return owner == Owner::ui;
    }
    const bool first = buttons_down_ == 0;
    buttons_down_ = static_cast<std::uint8_t>(buttons_down_ | bit);
    if (!first && owner_ == Owner::game) return false;  // the game's drag: the UI sees none of it
    const NodeId hit = target_at(e.x, e.y);
    if (!popups_.empty() && !is_in_subtree(tree_, hit, popups_.back().root)) {
        const Popup top = popups_.back();
        popups_.pop_back();
        if (tree_.valid(focused_) && is_in_subtree(tree_, focused_, top.root)) clear_focus();
        if (top.owner) top.owner->on_dismiss();
        if (first) owner_ = Owner::ui;
        return true;  // the press only closed the popup
    }
    if (first) owner_ = ui_at(e.x, e.y) ? Owner::ui : Owner::game;
    deliver_press(e, hit);  // a press on the game's space still clears focus ("click away")
    return owner_ == Owner::ui;
}

void InputRouter::deliver_press(const PointerButtonEvent& e, NodeId hit) {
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

bool InputRouter::on_move(const PointerMove& e) {
    pointer_x_ = e.x;
    pointer_y_ = e.y;
    if (owner_ == Owner::game) return false;
    if (EventHandler* h = handler(captured_)) {
        h->on_pointer_move(e);
        return true;
    }
    set_hovered(handler_node_at_or_above(target_at(e.x, e.y)));
    if (EventHandler* h = handler(hovered_)) h->on_pointer_move(e);
    return wants_mouse();
}

bool InputRouter::on_scroll(const Scroll& e) {
    if (owner_ == Owner::game) return false;
    for (NodeId n = handler_node_at_or_above(target_at(e.x, e.y)); tree_.valid(n); n = parent_handler_node(n)) {
        if (handler(n)->on_scroll(e)) return true;
    }
    return ui_at(e.x, e.y);  // a scroll over a panel is not the game's zoom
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

bool InputRouter::on_key(const KeyEvent& e) {
    const auto k = static_cast<std::size_t>(e.key);
    if (!e.pressed) {
        (void)deliver_key(e);
        const bool consumed = ui_keys_[k];
        ui_keys_[k] = false;
        return consumed;
    }
    const bool wanted = wants_keyboard();
    const bool consumed = act_on_key_press(e) || wanted;
    // Only a first press decides who gets the release: repeats of a key
    // the game holds stay the game's release even if a text field took focus.
    if (!e.repeat) ui_keys_[k] = consumed;
    return consumed;
}

bool InputRouter::act_on_key_press(const KeyEvent& e) {
    if (deliver_key(e)) return true;
    for (const Shortcut& s : shortcuts_) {
        if (s.key != e.key || s.mods != e.mods) continue;
        if (e.repeat) return true;
        const std::function<void()> action = s.action;  // it may add or remove shortcuts
        action();
        return true;
    }
    if (e.key == Key::tab && !(e.mods & (mod_control | mod_alt | mod_super))) {
        const NodeId before = focused_;
        focus_next((e.mods & mod_shift) != 0);
        return focused_ != before;
    }
    if (e.key == Key::escape && !popups_.empty()) {
        const Popup top = popups_.back();
        close_popup(top.root);
        if (top.owner) top.owner->on_dismiss();
        return true;
    }
    // Escape leaves a text field, giving the keyboard back to the game.
    if (e.key == Key::escape && wants_keyboard()) {
        clear_focus();
        return true;
    }
    return false;
}

bool InputRouter::on_text(const TextInput& e) {
    const bool wanted = wants_keyboard();
    EventHandler* h = handler(focused_);
    return (h && h->on_text(e)) || wanted;
}

bool InputRouter::on_gamepad(const GamepadEvent& e) {
    const NodeId before = focused_;
    bool acted = false;
    auto key = [&](Key k) { acted = on_key(KeyEvent{k, e.pressed, false, mod_none}); };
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
        case GamepadButton::start: break;  // no widget's: the application's pause menu
    }
    return acted || focused_ != before;
}

bool InputRouter::handle(const Event& event) {
    if (auto* e = std::get_if<PointerMove>(&event)) return on_move(*e);
    if (auto* b = std::get_if<PointerButtonEvent>(&event)) return on_button(*b);
    if (auto* s = std::get_if<Scroll>(&event)) return on_scroll(*s);
    if (auto* k = std::get_if<KeyEvent>(&event)) return on_key(*k);
    if (auto* t = std::get_if<TextInput>(&event)) return on_text(*t);
    if (auto* g = std::get_if<GamepadEvent>(&event)) return on_gamepad(*g);
    if (auto* f = std::get_if<WindowFocus>(&event); f && !f->focused) {
        // Releases may never arrive: nothing stays held or captured.
        release_capture();
        set_hovered({});
        owner_ = Owner::none;
        buttons_down_ = 0;
        ui_keys_.reset();
    }
    return false;
}

}  // namespace lucid::ui
