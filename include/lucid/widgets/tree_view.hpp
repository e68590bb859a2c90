// TreeView: expandable items with indentation and disclosure triangles, over
// a ListView of the flattened visible items (so it is virtualized the same
// way: a tree of 100,000 open items keeps only the visible rows as nodes).
// A click on a triangle expands or collapses; while the list has focus,
// Up/Down/Home/End/PageUp/PageDown move the selection (ListView), Right
// expands (or steps into the first child), Left collapses (or steps out to
// the parent). Collapsing an ancestor of the selection selects the ancestor.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/widgets/list_view.hpp>
#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API TreeView : public Widget {
public:
    using ItemId = std::uint32_t;
    static constexpr ItemId no_item = 0xFFFFFFFFu;

    TreeView(Context& ctx, ui::NodeId parent);

    // A new last child of `parent` (no_item: a top-level item), collapsed.
    Result<ItemId> add_item(ItemId parent, std::string_view text);
    Status set_text(ItemId item, std::string_view text);
    Status set_expanded(ItemId item, bool expanded);  // calls no callback
    void clear();                                     // removes every item

    bool expanded(ItemId item) const { return valid(item) && items_[item].expanded; }
    ItemId parent_of(ItemId item) const { return valid(item) ? items_[item].parent : no_item; }
    std::size_t item_count() const { return items_.size(); }

    // Selects an item, expanding its ancestors, and scrolls it into view.
    // Does not call on_select.
    Status select(ItemId item);
    std::optional<ItemId> selected() const;

    std::size_t row_count() const { return rows_.size(); }  // the visible items
    ItemId item_at_row(std::size_t row) const { return row < rows_.size() ? rows_[row] : no_item; }
    std::optional<std::size_t> row_of(ItemId item) const;   // nullopt while a parent is collapsed

    ListView& list() { return list_; }

    std::function<void(ItemId)> on_select;                 // the user selected an item
    std::function<void(ItemId)> on_activate;               // Enter on the selected item
    std::function<void(ItemId, bool expanded)> on_toggle;  // the user expanded or collapsed one

    void apply_style() override;                  // passes enabled() on to the list
    bool on_key(const ui::KeyEvent& e) override;  // Left/Right (the list leaves them to us)

private:
    struct Item {
        std::string text;
        ItemId parent = no_item;
        std::vector<ItemId> children;
        std::uint32_t depth = 0;
        bool expanded = false;
    };
    bool valid(ItemId item) const { return item < items_.size(); }
    Status bad_item(const char* what) const;
    bool shown(ItemId item) const;         // every ancestor is expanded
    void flatten();                        // rows_ <- the visible items, then the list
    void user_toggle(ItemId item, bool expanded);
    void user_select(ItemId item);

    ListView list_;
    std::vector<Item> items_;              // ItemId = index
    std::vector<ItemId> top_;              // top-level items in order
    std::vector<ItemId> rows_;             // visible items in display order
    std::vector<ItemId> stack_;            // scratch for flatten()
    ItemId selected_ = no_item;
};

}  // namespace lucid::widgets
