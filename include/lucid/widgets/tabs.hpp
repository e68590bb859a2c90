// Tabs: a strip of tab titles over a stack of pages; only the selected
// page is visible (the others are hidden: no layout, paint or hits). A press
// on a title selects its tab; while the strip has focus, Left/Right (wrapping)
// and Home/End switch tabs. The strip takes focus on its own, so presses in
// a page never focus it. add_tab() returns the page node to fill.
#pragma once

#include <lucid/export.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API Tabs : public Widget {
public:
    Tabs(Context& ctx, ui::NodeId parent);
    ~Tabs() override;

    // A new tab at the end; its page (a padded column). The first tab added is selected.
    ui::NodeId add_tab(std::string_view title);
    Status set_title(std::size_t index, std::string_view title);
    Status select(std::size_t index);  // does not call on_change

    std::size_t tab_count() const { return tabs_.size(); }
    std::optional<std::size_t> selected() const { return selected_; }
    ui::NodeId page(std::size_t index) const;  // null for a bad index
    ui::NodeId tab_node(std::size_t index) const;
    ui::NodeId strip() const;

    std::function<void(std::size_t index)> on_change;  // the user switched tabs

    void apply_style() override;

private:
    class Strip;
    friend class Strip;
    struct Tab {
        ui::NodeId box, label, text, underline, page;
    };
    void style_tabs();
    void user_select(std::size_t index);
    std::optional<std::size_t> tab_at(float x, float y) const;

    std::unique_ptr<Strip> strip_;
    ui::NodeId rule_, pages_;
    std::vector<Tab> tabs_;
    std::optional<std::size_t> selected_;
    std::optional<std::size_t> hovered_;
};

}  // namespace lucid::widgets
