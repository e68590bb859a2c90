// Label: text in a font role and a colour role. It wraps at the width its
// parent gives it (or not), can stop after max_lines with an ellipsis, and
// can be selectable: a drag selects (pointer capture), a double click
// selects a word, Ctrl+A everything, Ctrl+C copies through the Platform.
// The selection is drawn as rect nodes behind the text (SelectionHighlight)
// and lives while the label has focus; a selectable label takes focus when
// pressed, and is in the Tab order, so that its keys reach it.
//
// Nodes: node() is a column holding the highlight rects, then text_node().
// Changing the text re-lays out and repaints the text node (and node(),
// when its size changes); nothing else of the label is touched.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/widgets/selection_highlight.hpp>
#include <lucid/widgets/text_edit.hpp>
#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API Label : public Widget {
public:
    Label(Context& ctx, ui::NodeId parent, std::string_view text,
          ui::FontRoleName font = ui::FontRoleName::body, ui::ColorRole color = ui::ColorRole::text);

    // Invalid UTF-8 is shown, and copied, as U+FFFD (one per maximal
    // invalid subpart, as text layout reads it). A new text clears the
    // selection; the same text changes nothing.
    void set_text(std::string_view utf8);
    const std::string& text() const { return selection_.text(); }

    void set_font(ui::FontRoleName font);
    void set_color(ui::ColorRole color);
    void set_wrap(bool wrap);               // default on: at the width the parent gives
    void set_max_lines(std::uint32_t lines);  // 0: no limit
    void set_ellipsis(bool ellipsis);       // "…" where max_lines or the width cut the text
    void set_align(TextAlign align);

    void set_selectable(bool selectable);   // turning it off clears the selection
    bool selectable() const { return selectable_; }
    // Byte offsets into text(); see TextEdit::select for the rules.
    Status select(std::size_t anchor, std::size_t caret);
    void select_all();
    void clear_selection();
    std::size_t selection_anchor() const { return selection_.anchor(); }
    std::size_t selection_caret() const { return selection_.caret(); }
    std::string_view selected_text() const { return selection_.selected_text(); }

    ui::NodeId text_node() const { return text_node_; }
    const SelectionHighlight& highlight() const { return highlight_; }

    void apply_style() override;
    void after_layout() override;
    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    void on_pointer_move(const ui::PointerMove& e) override;
    bool on_key(const ui::KeyEvent& e) override;
    void on_focus(bool focused) override;
    bool focusable() const override { return selectable_ && enabled(); }
    ui::Cursor cursor() const override { return focusable() ? ui::Cursor::text : ui::Cursor::arrow; }

private:
    ui::TextOptions options() const;
    void set_options(const ui::TextOptions& options);
    // The caret stop nearest an absolute point (cluster: the cluster under
    // it), from the last frame's layout; nullopt for a non-finite point.
    std::optional<std::size_t> offset_at(float x, float y, bool cluster) const;
    void show_selection();  // rebuilds the highlight from the node's layout

    ui::NodeId text_node_;
    ui::FontRoleName font_;
    ui::ColorRole color_;
    bool selectable_ = false;
    bool dragging_ = false;
    TextEdit selection_{true};  // holds the text, for its cluster and word rules; never edited
    SelectionHighlight highlight_;
    std::uint64_t highlighted_layout_ = 0;  // the text node's layout_count the highlight was made from
    std::vector<TextRect> rects_;
};

}  // namespace lucid::widgets
