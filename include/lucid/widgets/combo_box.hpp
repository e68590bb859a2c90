// ComboBox: a button showing the selected item; pressing it (or Enter, Space
// or Alt+Down while focused) opens a popup list of the items below it. In the
// list the pointer highlights; a click or Enter picks, Escape or a press
// outside closes without picking. While closed, Up/Down/Home/End change the
// selection directly. Lists longer than max_visible_items scroll (wheel,
// scrollbar), and keyboard highlighting keeps the highlight in view. The
// list is a ListView, virtualized like any other.
#pragma once

#include <lucid/export.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class ListView;

class LUCID_API ComboBox : public Widget {
public:
    static constexpr std::size_t max_visible_items = 8;

    ComboBox(Context& ctx, ui::NodeId parent, std::vector<std::string> items = {});
    ~ComboBox() override;

    // Replaces the items (closing the list); the selection is kept when still
    // in range, else the first item (none when empty).
    void set_items(std::vector<std::string> items);
    std::size_t item_count() const { return items_.size(); }
    const std::string& item(std::size_t index) const { return items_[index]; }

    std::optional<std::size_t> selected() const { return selected_; }
    Status select(std::size_t index);  // < item_count(); does not call on_change

    void open();
    void close();
    bool is_open() const;
    std::optional<std::size_t> highlighted() const { return highlight_; }  // in the open list

    ui::NodeId popup_node() const;
    ListView& list();  // the list in the popup
    ui::NodeId text_node() const { return text_; }

    std::function<void(std::size_t index)> on_change;  // the user picked another item

    void apply_style() override;
    bool focusable() const override { return enabled(); }
    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    bool on_key(const ui::KeyEvent& e) override;

private:
    class List;
    friend class List;
    void pick(std::size_t index);          // the user's choice: select, close, on_change
    void set_highlight(std::optional<std::size_t> index, bool reveal);
    bool list_key(const ui::KeyEvent& e);  // keys while the list is open

    std::vector<std::string> items_;
    std::optional<std::size_t> selected_;
    std::optional<std::size_t> highlight_;
    ui::NodeId text_, arrow_;
    std::unique_ptr<List> list_;
};

}  // namespace lucid::widgets
