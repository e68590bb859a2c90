// MenuBar: a bar of menu titles; pressing one opens its menu, a popup of
// items (text, an optional shortcut label, separators, on_activate) below it.
// While a menu is open, moving the pointer over another title switches to
// that menu; the pointer highlights items and releasing the button over one
// activates it. F10 opens the first menu with its first item highlighted
// (and closes an open one). Keys while a menu is open: Up/Down move the
// highlight (over separators and disabled items), Enter/Space activate,
// Left/Right switch menus, Escape (or a press outside) closes. An item's
// shortcut label that reads as a key chord ("Ctrl+Q", "Shift+F5", "F2") is
// bound as a shortcut (InputRouter::add_shortcut) that activates the item
// while it is enabled; any other label is text only.
#pragma once

#include <lucid/export.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API MenuBar : public Widget {
public:
    MenuBar(Context& ctx, ui::NodeId parent);
    ~MenuBar() override;

    std::size_t add_menu(std::string_view title);  // its index
    // Appends an item to `menu`; its index within the menu (separators count).
    Result<std::size_t> add_item(std::size_t menu, std::string_view text, std::string_view shortcut = {},
                                 std::function<void()> on_activate = {});
    Status add_separator(std::size_t menu);
    Status set_item_enabled(std::size_t menu, std::size_t item, bool enabled);

    Status open(std::size_t menu);  // highlights nothing until the pointer or a key moves
    void close();
    std::optional<std::size_t> open_menu() const;
    std::optional<std::size_t> highlighted_item() const;  // in the open menu

    std::size_t menu_count() const { return menus_.size(); }
    ui::NodeId title_node(std::size_t menu) const;
    ui::NodeId popup_node(std::size_t menu) const;
    ui::NodeId item_node(std::size_t menu, std::size_t item) const;  // null for a bad index

    void apply_style() override;
    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    void on_pointer_move(const ui::PointerMove& e) override;
    void on_hover(bool hovered) override;

private:
    class Menu;
    friend class Menu;
    std::optional<std::size_t> title_at(float x, float y) const;
    void switch_to(std::size_t menu);
    void activate(std::size_t menu, std::size_t item);
    void menu_closed();
    Status bad_menu(const char* what) const;

    void toggle_from_keyboard();

    std::vector<std::unique_ptr<Menu>> menus_;
    std::vector<ui::InputRouter::ShortcutId> shortcuts_;  // F10 and the items' chords, removed with the bar
    std::optional<std::size_t> open_;
    std::optional<std::size_t> hovered_title_;
};

}  // namespace lucid::widgets
