// ListView: a virtualized list of one-line rows over a model. Rows have one
// fixed height, so row i sits at i * height and the model is asked only for
// the rows on screen: only the visible rows (+1) exist as nodes, and
// scrolling rebinds them (new texts) instead of creating any. 100,000 rows
// cost what 100 do, per frame and per scroll step.
//
// Selection: a click, or Up/Down/Home/End/PageUp/PageDown while focused
// (on_select); Enter calls on_activate. The wheel scrolls three rows a step;
// a vertical Scrollbar appears when the rows overflow. Rows may carry an
// indentation and a disclosure triangle (TreeView builds on this); a click on
// the triangle calls on_toggle instead of selecting.
//
// The model is read when the list is bound: call refresh() after it changed.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <lucid/widgets/scrollbar.hpp>
#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

enum class Disclosure : std::uint8_t { none, collapsed, expanded };

// What one row shows; the model's row function fills it (it arrives reset).
struct ListRow {
    std::string text;
    std::uint32_t indent = 0;                  // levels of indentation
    Disclosure disclosure = Disclosure::none;  // drawn only with show_disclosure(true)
};

struct ListModel {
    std::function<std::size_t()> count;                      // rows in the model
    std::function<void(std::size_t row, ListRow& out)> row;  // fills one row
};

class LUCID_API ListView : public Widget {
public:
    ListView(Context& ctx, ui::NodeId parent, ListModel model = {});

    void set_model(ListModel model);  // then refresh()
    void refresh();                   // re-reads the count and the visible rows
    std::size_t row_count() const { return count_; }

    // Row height in px, finite and > 0 (default: the theme's control height).
    Status set_row_height(float px);
    float row_height() const;
    void show_disclosure(bool show);  // reserve the triangle's column (tree views)
    void set_select_on_hover(bool on) { select_on_hover_ = on; }  // popup lists: the pointer selects

    std::optional<std::size_t> selected() const { return selected_; }
    // Selects a row (< row_count()) and scrolls it into view (unless
    // `reveal` is false); nullopt clears. Does not call on_select.
    Status select(std::optional<std::size_t> row, bool reveal = true);
    Status scroll_to_row(std::size_t row);  // into view, as little as needed

    // The offset of the view in px, clamped to [0, max_scroll()] once laid out.
    Status set_scroll(double px);
    double scroll() const { return scroll_; }
    double max_scroll() const;
    std::size_t first_visible_row() const;

    // The row nodes that exist (visible rows + 1 once laid out), for tests
    // and for styling: slot k shows row first_visible_row() + k.
    std::size_t slot_count() const { return slots_.size(); }
    ui::NodeId slot_node(std::size_t k) const { return slots_[k].row; }
    ui::NodeId slot_text(std::size_t k) const { return slots_[k].text; }
    ui::NodeId viewport() const { return viewport_; }
    Scrollbar& scrollbar() { return bar_; }

    std::function<void(std::size_t row)> on_select;    // the user selected a row
    std::function<void(std::size_t row)> on_activate;  // Enter on the selected row
    std::function<void(std::size_t row)> on_click;     // a press on a row (after on_select)
    std::function<void(std::size_t row)> on_toggle;    // its disclosure triangle was clicked

    void apply_style() override;
    void after_layout() override;
    bool focusable() const override { return enabled(); }
    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    void on_pointer_move(const ui::PointerMove& e) override;
    void on_hover(bool hovered) override;
    bool on_scroll(const ui::Scroll& e) override;
    bool on_key(const ui::KeyEvent& e) override;

private:
    struct Slot {
        ui::NodeId row, disclosure, text;
    };
    float viewport_height() const;
    std::size_t page_rows() const;                 // rows that fit on a screen, at least 1
    std::optional<std::size_t> row_at(float y) const;  // in absolute coordinates
    void ensure_slots(std::size_t count, float width);
    void bind();                                   // slots <- model rows at the offset
    void style_slot(std::size_t k);
    void apply_scroll(double px);                  // clamps, binds, syncs the bar
    void user_select(std::size_t row, bool reveal = true);
    void hover_row(std::optional<std::size_t> row);  // restyles the slots when it changes

    ListModel model_;
    std::size_t count_ = 0;
    ui::NodeId viewport_;
    Scrollbar bar_;
    std::vector<Slot> slots_;
    std::vector<std::size_t> bound_;               // model row per slot (npos: empty)
    ListRow scratch_;                              // reused for every model call
    std::optional<std::size_t> selected_;
    std::optional<std::size_t> hovered_row_;
    double scroll_ = 0;
    float row_height_ = 0;                         // 0: the theme's control height
    bool disclosure_ = false;
    bool select_on_hover_ = false;
    bool laid_out_ = false;
};

}  // namespace lucid::widgets
