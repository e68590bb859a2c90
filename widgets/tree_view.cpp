#include <lucid/widgets/tree_view.hpp>

#include <algorithm>

namespace lucid::widgets {

TreeView::TreeView(Context& ctx, ui::NodeId parent) : Widget(ctx, parent), list_(ctx, node()) {
    (void)tree().set_direction(node(), ui::Direction::column);
    (void)tree().set_cross_align(node(), ui::CrossAlign::stretch);
    (void)tree().set_grow(list_.node(), 1);
    list_.show_disclosure(true);
    list_.set_model({[this] { return rows_.size(); },
                     [this](std::size_t row, ListRow& out) {
                         const Item& it = items_[rows_[row]];
                         out.text = it.text;
                         out.indent = it.depth;
                         if (!it.children.empty()) out.disclosure = it.expanded ? Disclosure::expanded : Disclosure::collapsed;
                     }});
    list_.on_select = [this](std::size_t row) { user_select(rows_[row]); };
    list_.on_activate = [this](std::size_t row) {
        if (on_activate) on_activate(rows_[row]);
    };
    list_.on_toggle = [this](std::size_t row) { user_toggle(rows_[row], !items_[rows_[row]].expanded); };
    apply_style();
}

Status TreeView::bad_item(const char* what) const {
    return make_error(ErrorCode::invalid_argument, std::string("TreeView::") + what + ": no such item");
}

Result<TreeView::ItemId> TreeView::add_item(ItemId parent, std::string_view text) {
    if (parent != no_item && !valid(parent)) return bad_item("add_item").error();
    if (items_.size() >= no_item) return make_error(ErrorCode::invalid_argument, "TreeView::add_item: too many items");
    const auto id = static_cast<ItemId>(items_.size());
    Item item;
    item.text.assign(text);
    item.parent = parent;
    item.depth = parent == no_item ? 0 : items_[parent].depth + 1;
    items_.push_back(std::move(item));
    (parent == no_item ? top_ : items_[parent].children).push_back(id);
    // Only what shows changes the rows: building a large collapsed tree, or
    // appending top-level items, stays linear.
    if (parent == no_item) {
        rows_.push_back(id);
        list_.refresh();
    } else if (shown(parent) && items_[parent].expanded) {
        flatten();
    } else if (shown(parent) && items_[parent].children.size() == 1) {
        list_.refresh();  // the parent's first child gives it a triangle
    }
    return id;
}

Status TreeView::set_text(ItemId item, std::string_view text) {
    if (!valid(item)) return bad_item("set_text");
    items_[item].text.assign(text);
    list_.refresh();
    return Ok{};
}

Status TreeView::set_expanded(ItemId item, bool expanded) {
    if (!valid(item)) return bad_item("set_expanded");
    if (items_[item].expanded == expanded) return Ok{};
    items_[item].expanded = expanded;
    // A collapsed ancestor hides the selection: the ancestor takes it.
    if (!expanded && selected_ != no_item) {
        for (ItemId a = items_[selected_].parent; a != no_item; a = items_[a].parent) {
            if (a == item) {
                selected_ = item;
                break;
            }
        }
    }
    flatten();
    return Ok{};
}

void TreeView::clear() {
    items_.clear();
    top_.clear();
    selected_ = no_item;
    flatten();
}

Status TreeView::select(ItemId item) {
    if (!valid(item)) return bad_item("select");
    bool opened = false;  // an ancestor expanded: the rows change
    for (ItemId a = items_[item].parent; a != no_item; a = items_[a].parent) {
        opened |= !items_[a].expanded;
        items_[a].expanded = true;
    }
    selected_ = item;
    if (opened) flatten();  // else the rows are as they were: no re-listing (100,000 rows)
    if (auto row = row_of(item)) return list_.select(*row);
    return Ok{};
}

std::optional<TreeView::ItemId> TreeView::selected() const {
    return selected_ == no_item ? std::nullopt : std::optional<ItemId>(selected_);
}

bool TreeView::shown(ItemId item) const {
    for (ItemId a = items_[item].parent; a != no_item; a = items_[a].parent) {
        if (!items_[a].expanded) return false;
    }
    return true;
}

std::optional<std::size_t> TreeView::row_of(ItemId item) const {
    const auto it = std::find(rows_.begin(), rows_.end(), item);
    if (it == rows_.end()) return std::nullopt;
    return static_cast<std::size_t>(it - rows_.begin());
}

void TreeView::flatten() {
    rows_.clear();
    stack_.assign(top_.rbegin(), top_.rend());
    while (!stack_.empty()) {
        const ItemId id = stack_.back();
        stack_.pop_back();
        rows_.push_back(id);
        const Item& it = items_[id];
        if (it.expanded) stack_.insert(stack_.end(), it.children.rbegin(), it.children.rend());
    }
    list_.refresh();
    (void)list_.select(row_of(selected_), false);  // the selected item's new row, without scrolling
}

void TreeView::user_toggle(ItemId item, bool expanded) {
    if (items_[item].children.empty() || items_[item].expanded == expanded) return;
    (void)set_expanded(item, expanded);
    if (on_toggle) on_toggle(item, expanded);
}

void TreeView::user_select(ItemId item) {
    if (selected_ == item) return;
    selected_ = item;
    if (auto row = row_of(item)) (void)list_.select(*row);
    if (on_select) on_select(item);
}

void TreeView::apply_style() { list_.set_enabled(enabled()); }

bool TreeView::on_key(const ui::KeyEvent& e) {
    if (!e.pressed || !enabled() || selected_ == no_item) return false;
    const Item& it = items_[selected_];
    if (e.key == ui::Key::right) {
        if (it.children.empty()) return false;
        if (!it.expanded) user_toggle(selected_, true);
        else user_select(it.children.front());
        return true;
    }
    if (e.key == ui::Key::left) {
        if (!it.children.empty() && it.expanded) user_toggle(selected_, false);
        else if (it.parent != no_item) user_select(it.parent);
        else return false;
        return true;
    }
    return false;
}

}  // namespace lucid::widgets
