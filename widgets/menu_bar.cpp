#include <lucid/widgets/menu_bar.hpp>

#include <lucid/ui/key_chord.hpp>  // shortcut labels
#include <lucid/widgets/popup.hpp>

namespace lucid::widgets {
namespace {

ui::TextOptions one_line() {
    ui::TextOptions o;
    o.wrap = false;
    o.max_lines = 1;
    return o;
}

bool inside(const ui::Node* n, float x, float y) {
    return n && x >= n->abs_x && x < n->abs_x + n->rect.width && y >= n->abs_y && y < n->abs_y + n->rect.height;
}

}  // namespace

// One menu: its title in the bar and its popup of entries.
class MenuBar::Menu final : public Popup {
public:
    struct Entry {
        bool separator = false;
        bool enabled = true;
        ui::NodeId row, text, shortcut;
        std::function<void()> action;
    };

    Menu(Context& ctx, MenuBar& bar, std::size_t index, ui::NodeId title, ui::NodeId label)
        : Popup(ctx), bar_(bar), index_(index), title_(title), label_(label) {
        apply_style();
    }

    ui::NodeId title() const { return title_; }
    ui::NodeId label() const { return label_; }
    std::vector<Entry>& entries() { return entries_; }
    std::optional<std::size_t> highlight() const { return highlight_; }

    std::size_t add_entry(bool separator, std::string_view text, std::string_view shortcut,
                          std::function<void()> action) {
        Entry e;
        e.separator = separator;
        e.row = add_node(node());
        if (!separator) {
            e.text = add_node(e.row);
            e.shortcut = add_node(e.row);
            (void)tree().set_cross_align(e.row, ui::CrossAlign::center);
            (void)tree().set_text_options(e.text, one_line());
            (void)tree().set_text_options(e.shortcut, one_line());
            (void)tree().set_grow(e.text, 1);
            (void)tree().set_text(e.text, text);
            (void)tree().set_text(e.shortcut, shortcut);
        }
        e.action = std::move(action);
        entries_.push_back(std::move(e));
        apply_style();
        return entries_.size() - 1;
    }

    bool selectable(std::size_t i) const { return i < entries_.size() && !entries_[i].separator && entries_[i].enabled; }

    void set_highlight(std::optional<std::size_t> i) {
        if (i && !selectable(*i)) i.reset();
        if (i == highlight_) return;
        highlight_ = i;
        apply_style();
    }
    // Moves the highlight to the next selectable entry down (+1) or up (-1),
    // wrapping; with no highlight, from the first or the last.
    void step(int dir) {
        const std::size_t n = entries_.size();
        if (n == 0) return;
        std::size_t at = highlight_ ? *highlight_ : (dir > 0 ? n - 1 : 0);
        for (std::size_t tries = 0; tries < n; ++tries) {
            at = dir > 0 ? (at + 1) % n : (at + n - 1) % n;
            if (selectable(at)) {
                set_highlight(at);
                return;
            }
        }
    }

    std::optional<std::size_t> entry_at(float x, float y) const {
        for (std::size_t i = 0; i < entries_.size(); ++i) {
            if (inside(tree().get(entries_[i].row), x, y)) return i;
        }
        return std::nullopt;
    }
    void hover(float x, float y) { set_highlight(entry_at(x, y)); }
    void release_at(float x, float y) {
        const auto i = entry_at(x, y);
        if (i && selectable(*i)) bar_.activate(index_, *i);
    }

    void apply_style() override {
        using R = ui::ColorRole;
        Popup::apply_style();
        ui::NodeTree& t = tree();
        const ui::Theme& th = theme();
        (void)t.set_min_size(node(), 7 * th.control_height, 0);
        for (std::size_t i = 0; i < entries_.size(); ++i) {
            const Entry& e = entries_[i];
            if (e.separator) {
                (void)t.set_height(e.row, ui::Size::px(th.border_width));
                (void)t.set_margin(e.row, {th.padding, th.padding / 2, th.padding, th.padding / 2});
                (void)t.set_fill(e.row, bar_.color(R::separator));
                continue;
            }
            (void)t.set_height(e.row, ui::Size::px(th.control_height));
            (void)t.set_padding(e.row, {th.padding * 1.5f, 0, th.padding * 1.5f, 0});
            (void)t.set_gap(e.row, th.padding * 4);
            (void)t.set_radii(e.row, CornerRadii::all(th.control_radius / 2));
            const bool lit = highlight_ == i;
            (void)t.set_fill(e.row, lit ? bar_.color(R::selection) : Rgba8{0, 0, 0, 0});
            set_font_role(e.text, ui::FontRoleName::body);
            set_font_role(e.shortcut, ui::FontRoleName::body);
            (void)t.set_text_color(e.text, bar_.color(e.enabled ? R::text : R::text_disabled));
            (void)t.set_text_color(e.shortcut, bar_.color(e.enabled ? R::text_muted : R::text_disabled));
        }
    }

    void on_pointer_move(const ui::PointerMove& e) override { hover(e.x, e.y); }
    bool on_pointer_button(const ui::PointerButtonEvent& e) override {
        if (e.button != ui::PointerButton::left) return false;
        if (!e.pressed) release_at(e.x, e.y);
        return true;
    }
    bool on_key(const ui::KeyEvent& e) override {
        if (!e.pressed) return false;
        const std::size_t menus = bar_.menus_.size();
        switch (e.key) {
            case ui::Key::down: step(+1); return true;
            case ui::Key::up: step(-1); return true;
            case ui::Key::home: highlight_.reset(); step(+1); return true;
            case ui::Key::end: highlight_.reset(); step(-1); return true;
            case ui::Key::enter:
            case ui::Key::space:
                if (highlight_) bar_.activate(index_, *highlight_);
                return true;
            case ui::Key::left:
            case ui::Key::right: {
                const std::size_t next = (index_ + (e.key == ui::Key::right ? 1 : menus - 1)) % menus;
                bar_.switch_to(next);
                bar_.menus_[next]->step(+1);
                return true;
            }
            case ui::Key::escape: bar_.close(); return true;
            default: return false;
        }
    }

protected:
    void dismissed() override {
        highlight_.reset();
        bar_.menu_closed();
    }

private:
    MenuBar& bar_;
    std::size_t index_;
    ui::NodeId title_, label_;  // a fixed-height box in the bar, its text centred in it
    std::vector<Entry> entries_;
    std::optional<std::size_t> highlight_;
};

MenuBar::MenuBar(Context& ctx, ui::NodeId parent) : Widget(ctx, parent) {
    (void)tree().set_cross_align(node(), ui::CrossAlign::center);
    if (auto id = context().input().add_shortcut(ui::Key::f10, ui::mod_none, [this] { toggle_from_keyboard(); })) {
        shortcuts_.push_back(*id);
    }
    apply_style();
}

MenuBar::~MenuBar() {
    for (const ui::InputRouter::ShortcutId id : shortcuts_) context().input().remove_shortcut(id);
}

void MenuBar::toggle_from_keyboard() {
    if (open_) {
        close();
    } else if (!menus_.empty()) {
        switch_to(0);
        menus_[0]->step(+1);
    }
}

Status MenuBar::bad_menu(const char* what) const {
    return make_error(ErrorCode::invalid_argument, std::string("MenuBar::") + what + ": no such menu");
}

std::size_t MenuBar::add_menu(std::string_view title) {
    const ui::NodeId box = add_node(node());
    const ui::NodeId label = add_node(box);
    (void)tree().set_cross_align(box, ui::CrossAlign::center);
    (void)tree().set_text_options(label, one_line());
    (void)tree().set_text(label, title);
    menus_.push_back(std::make_unique<Menu>(context(), *this, menus_.size(), box, label));
    apply_style();
    return menus_.size() - 1;
}

Result<std::size_t> MenuBar::add_item(std::size_t menu, std::string_view text, std::string_view shortcut,
                                      std::function<void()> on_activate) {
    if (menu >= menus_.size()) return bad_menu("add_item").error();
    const std::size_t item = menus_[menu]->add_entry(false, text, shortcut, std::move(on_activate));
    if (const auto chord = shortcut.empty() ? std::nullopt : ui::parse_key_chord(shortcut)) {
        auto id = context().input().add_shortcut(chord->key, chord->mods, [this, menu, item] {
            if (menus_[menu]->selectable(item)) activate(menu, item);
        });
        if (id) shortcuts_.push_back(*id);
    }
    return item;
}

Status MenuBar::add_separator(std::size_t menu) {
    if (menu >= menus_.size()) return bad_menu("add_separator");
    menus_[menu]->add_entry(true, {}, {}, {});
    return Ok{};
}

Status MenuBar::set_item_enabled(std::size_t menu, std::size_t item, bool enabled) {
    if (menu >= menus_.size()) return bad_menu("set_item_enabled");
    auto& entries = menus_[menu]->entries();
    if (item >= entries.size() || entries[item].separator) {
        return make_error(ErrorCode::invalid_argument, "MenuBar::set_item_enabled: no such item in that menu");
    }
    entries[item].enabled = enabled;
    if (!enabled && menus_[menu]->highlight() == item) menus_[menu]->set_highlight(std::nullopt);
    menus_[menu]->apply_style();
    return Ok{};
}

ui::NodeId MenuBar::title_node(std::size_t menu) const { return menu < menus_.size() ? menus_[menu]->title() : ui::NodeId{}; }
ui::NodeId MenuBar::popup_node(std::size_t menu) const { return menu < menus_.size() ? menus_[menu]->node() : ui::NodeId{}; }
ui::NodeId MenuBar::item_node(std::size_t menu, std::size_t item) const {
    if (menu >= menus_.size() || item >= menus_[menu]->entries().size()) return {};
    return menus_[menu]->entries()[item].row;
}

std::optional<std::size_t> MenuBar::open_menu() const { return open_; }
std::optional<std::size_t> MenuBar::highlighted_item() const {
    return open_ ? menus_[*open_]->highlight() : std::nullopt;
}

Status MenuBar::open(std::size_t menu) {
    if (menu >= menus_.size()) return bad_menu("open");
    switch_to(menu);
    return Ok{};
}

void MenuBar::switch_to(std::size_t menu) {
    if (open_ == menu) return;
    if (open_) menus_[*open_]->close();
    open_ = menu;
    menus_[menu]->set_highlight(std::nullopt);
    menus_[menu]->open_below(menus_[menu]->title());
    apply_style();
}

void MenuBar::close() {
    if (!open_) return;
    const std::size_t was = *open_;
    open_.reset();
    menus_[was]->set_highlight(std::nullopt);
    menus_[was]->close();
    apply_style();
}

void MenuBar::menu_closed() {
    open_.reset();
    apply_style();
}

void MenuBar::activate(std::size_t menu, std::size_t item) {
    std::function<void()> action = menus_[menu]->entries()[item].action;  // a copy: it may rebuild the menu
    close();
    if (action) action();
}

std::optional<std::size_t> MenuBar::title_at(float x, float y) const {
    for (std::size_t i = 0; i < menus_.size(); ++i) {
        if (inside(tree().get(menus_[i]->title()), x, y)) return i;
    }
    return std::nullopt;
}

void MenuBar::apply_style() {
    using R = ui::ColorRole;
    ui::NodeTree& t = tree();
    const ui::Theme& th = theme();
    (void)t.set_fill(node(), color(R::title_bar));
    (void)t.set_padding(node(), {th.padding / 2, 2, th.padding / 2, 2});
    for (std::size_t i = 0; i < menus_.size(); ++i) {
        const ui::NodeId title = menus_[i]->title(), label = menus_[i]->label();
        (void)t.set_height(title, ui::Size::px(th.control_height));  // whole pixels: crisp edges below
        (void)t.set_padding(title, {th.padding * 1.5f, 0, th.padding * 1.5f, 0});
        (void)t.set_radii(title, CornerRadii::all(th.control_radius));
        set_font_role(label, ui::FontRoleName::body);
        Rgba8 fill{0, 0, 0, 0};
        if (open_ == i) fill = color(R::control_pressed);
        else if (hovered_title_ == i && enabled()) fill = color(R::control_hover);
        (void)t.set_fill(title, fill);
        (void)t.set_text_color(label, color(enabled() ? R::text : R::text_disabled));
    }
}

bool MenuBar::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (e.button != ui::PointerButton::left || !enabled()) return false;
    if (!e.pressed) {
        // Press on a title, drag into its menu, release over an item.
        if (open_) menus_[*open_]->release_at(e.x, e.y);
        return true;
    }
    const auto title = title_at(e.x, e.y);
    if (!title) return false;
    switch_to(*title);  // a press while a menu is open is the router's: it closes the menu
    return true;
}

void MenuBar::on_pointer_move(const ui::PointerMove& e) {
    const auto title = title_at(e.x, e.y);
    if (title != hovered_title_) {
        hovered_title_ = title;
        apply_style();
    }
    if (open_ && title && *title != *open_) switch_to(*title);
    else if (open_ && !title) menus_[*open_]->hover(e.x, e.y);  // while dragging from the title
}

void MenuBar::on_hover(bool hovered) {
    if (!hovered) hovered_title_.reset();
    Widget::on_hover(hovered);
}

}  // namespace lucid::widgets
