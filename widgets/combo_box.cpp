#include <lucid/widgets/combo_box.hpp>

#include <algorithm>
#include <cmath>

#include <lucid/widgets/popup.hpp>
#include <lucid/widgets/list_view.hpp>

namespace lucid::widgets {

// The popup list: a ListView over the items, in the popup's colours. The
// pointer highlights (selects in the list); a press or Enter picks.
class ComboBox::List final : public Popup {
public:
    List(Context& ctx, ComboBox& owner) : Popup(ctx), owner_(owner), list_(ctx, node()) {
        list_.set_model({[this] { return owner_.items_.size(); },
                         [this](std::size_t i, ListRow& out) { out.text = owner_.items_[i]; }});
        list_.set_select_on_hover(true);
        list_.on_select = [this](std::size_t i) { owner_.set_highlight(i, false); };
        list_.on_click = [this](std::size_t i) { owner_.pick(i); };
        list_.on_activate = [this](std::size_t i) { owner_.pick(i); };
        apply_style();
    }

    void refresh() { list_.refresh(); }

    // As wide as the combo box, at most max_visible_items tall.
    void size_to(float width) {
        const float rows = static_cast<float>(std::min(owner_.items_.size(), max_visible_items));
        (void)tree().set_width(node(), ui::Size::px(width));
        (void)tree().set_height(list_.node(), ui::Size::px(rows * list_.row_height() + 2 * theme().border_width));
    }

    void highlight(std::optional<std::size_t> index, bool reveal) { (void)list_.select(index, reveal); }
    ListView& list() { return list_; }

    void apply_style() override {
        Popup::apply_style();
        // The popup draws the box; the list inside it is only rows.
        list_.override_color(ui::ColorRole::field, {0, 0, 0, 0});
        list_.override_color(ui::ColorRole::control_border, {0, 0, 0, 0});
    }

    // Keys reach the list when it has focus (after a press in it), else the popup.
    bool on_key(const ui::KeyEvent& e) override { return owner_.list_key(e); }

protected:
    void dismissed() override {
        owner_.highlight_.reset();
        owner_.apply_style();
    }

private:
    ComboBox& owner_;
    ListView list_;
};

ComboBox::ComboBox(Context& ctx, ui::NodeId parent, std::vector<std::string> items) : Widget(ctx, parent) {
    text_ = add_node(node());
    arrow_ = add_node(node());
    ui::NodeTree& t = tree();
    (void)t.set_cross_align(node(), ui::CrossAlign::center);
    ui::TextOptions one_line;
    one_line.wrap = false;
    one_line.max_lines = 1;
    one_line.ellipsis = true;
    (void)t.set_text_options(text_, one_line);
    (void)t.set_grow(text_, 1);
    (void)t.set_text(arrow_, "\u25BE");  // ▾
    list_ = std::make_unique<List>(ctx, *this);
    set_items(std::move(items));
    apply_style();
}

ComboBox::~ComboBox() = default;

void ComboBox::set_items(std::vector<std::string> items) {
    close();
    items_ = std::move(items);
    if (items_.empty()) selected_.reset();
    else if (!selected_ || *selected_ >= items_.size()) selected_ = 0;
    highlight_.reset();
    list_->refresh();
    (void)tree().set_text(text_, selected_ ? std::string_view(items_[*selected_]) : std::string_view());
}

Status ComboBox::select(std::size_t index) {
    if (index >= items_.size()) {
        return make_error(ErrorCode::invalid_argument, "ComboBox::select: index " + std::to_string(index) +
                                                           " is past the last item (" +
                                                           std::to_string(items_.size()) + " items)");
    }
    selected_ = index;
    (void)tree().set_text(text_, items_[index]);
    if (is_open()) set_highlight(index, true);
    return Ok{};
}

bool ComboBox::is_open() const { return list_->is_open(); }
ui::NodeId ComboBox::popup_node() const { return list_->node(); }
ListView& ComboBox::list() { return list_->list(); }

void ComboBox::open() {
    if (is_open() || items_.empty() || !enabled()) return;
    const ui::Node* n = tree().get(node());
    list_->size_to(n ? n->rect.width : 0);
    highlight_ = selected_;
    list_->open_below(node());
    list_->highlight(highlight_, true);
    apply_style();
}

void ComboBox::close() {
    if (!list_ || !is_open()) return;
    list_->close();
    highlight_.reset();
    apply_style();
}

void ComboBox::pick(std::size_t index) {
    const bool changed = selected_ != index;
    (void)select(index);
    close();
    if (changed && on_change) on_change(index);
}

void ComboBox::set_highlight(std::optional<std::size_t> index, bool reveal) {
    if (index == highlight_) return;
    highlight_ = index;
    list_->highlight(index, reveal);
}

void ComboBox::apply_style() {
    using R = ui::ColorRole;
    ui::NodeTree& t = tree();
    const ui::Theme& th = theme();
    style_control_box(node());
    (void)t.set_height(node(), ui::Size::px(th.control_height));
    (void)t.set_min_size(node(), 5 * th.control_height, 0);
    (void)t.set_padding(node(), {th.padding * 1.5f, 0, th.padding, 0});
    (void)t.set_gap(node(), th.gap);
    set_font_role(text_, ui::FontRoleName::body);
    set_font_role(arrow_, ui::FontRoleName::body);
    (void)t.set_text_color(text_, color(enabled() ? R::text : R::text_disabled));
    (void)t.set_text_color(arrow_, color(enabled() ? R::text_muted : R::text_disabled));
}

bool ComboBox::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (e.button != ui::PointerButton::left || !enabled()) return false;
    if (e.pressed) open();  // a press while open is the router's: it closes the list
    return true;
}

bool ComboBox::list_key(const ui::KeyEvent& e) {
    if (!e.pressed) return false;
    const std::size_t last = items_.size() - 1;
    const std::size_t at = highlight_.value_or(selected_.value_or(0));
    switch (e.key) {
        case ui::Key::up: set_highlight(highlight_ ? (at > 0 ? at - 1 : 0) : at, true); return true;
        case ui::Key::down: set_highlight(highlight_ ? std::min(at + 1, last) : at, true); return true;
        case ui::Key::home: set_highlight(0, true); return true;
        case ui::Key::end: set_highlight(last, true); return true;
        case ui::Key::enter:
        case ui::Key::space:
            if (highlight_) pick(*highlight_);
            else close();
            return true;
        case ui::Key::escape: close(); return true;
        case ui::Key::tab: close(); return false;  // and let focus move on
        default: return false;
    }
}

bool ComboBox::on_key(const ui::KeyEvent& e) {
    if (!e.pressed || !enabled() || items_.empty()) return false;
    if (is_open()) return list_key(e);
    const std::size_t last = items_.size() - 1, at = selected_.value_or(0);
    std::size_t target = at;
    switch (e.key) {
        case ui::Key::enter:
        case ui::Key::space: open(); return true;
        case ui::Key::down:
            if (e.mods & ui::mod_alt) {
                open();
                return true;
            }
            target = std::min(at + 1, last);
            break;
        case ui::Key::up: target = at > 0 ? at - 1 : 0; break;
        case ui::Key::home: target = 0; break;
        case ui::Key::end: target = last; break;
        default: return false;
    }
    if (selected_ != target) {
        (void)select(target);
        if (on_change) on_change(target);
    }
    return true;
}

}  // namespace lucid::widgets
