// EditableText: what TextField and TextArea share. A TextEdit model
// (lucid/widgets/text_edit.hpp) shown in a clipped viewport: the text node, a caret
// node, selection rects behind the text (SelectionHighlight) and a
// placeholder in the muted colour while the text is empty; the pointer
// places the caret (click), selects (drag, with pointer capture; double
// click: a word; triple click: everything, or the line in a TextArea) and
// Shift+click extends; the keys move, select, edit, copy, cut, paste, undo
// and redo (see on_key; Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y with nothing to
// undo or redo in the text are left to the application's shortcuts). The
// viewport scrolls so the caret stays visible.
//
// The caret is a rect node and does not blink: a blinking caret would need
// a timer and make idle frames non-empty, and an idle UI must cost nothing.
//
// Why the widget lays the text out too: caret and selection rects must
// follow an edit at once (several keys may arrive before the next frame),
// so the widget keeps its own TextLayout of the model's text, made with
// exactly the font, size and options the text node uses; both are the same
// pure function of the same inputs. The wrap width comes from layout
// (after_layout), so the two agree before anything is painted.
//
// Nodes, under node() (styled as a field: fill, border, focus ring, the
// error colour after a refused edit):
//   viewport()          clips; its scroll offset moves everything below
//     selection rects   (first, so they draw under the text)
//     placeholder_node  anchored top-left, shown while the text is empty
//     text_node
//     caret_node        anchored at the caret, shown while focused
// A caret move relays out the caret node (and the viewport, a relayout
// boundary when the widget has a fixed size) and repaints the caret alone.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <lucid/text/text_hit_test.hpp>
#include <lucid/text/text_layout.hpp>
#include <lucid/widgets/selection_highlight.hpp>
#include <lucid/widgets/text_edit.hpp>
#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API EditableText : public Widget {
public:
    const std::string& text() const { return edit_.text(); }
    // Not an edit: no validation, no on_change, and the undo history is
    // cleared (the same text again changes nothing, history included).
    // invalid_utf8 for invalid text (nothing changes then).
    Status set_text(std::string_view utf8);
    // Shown in the muted colour while the text is empty. Invalid UTF-8
    // shows as U+FFFD.
    void set_placeholder(std::string_view utf8);
    // The font role of the text (body by default; code for code).
    void set_font(ui::FontRoleName font);

    // Asked with the text an edit would produce; an error refuses the edit
    // (TextEdit::validate). The last refusal is kept, and the field drawn
    // with an error border, until the next accepted edit or set_text.
    void set_validator(std::function<Status(std::string_view proposed)> validate);
    const std::optional<Error>& rejection() const { return rejection_; }

    const TextEdit& edit() const { return edit_; }
    std::size_t caret() const { return edit_.caret(); }
    std::size_t anchor() const { return edit_.anchor(); }
    std::string_view selected_text() const { return edit_.selected_text(); }
    Status select(std::size_t anchor, std::size_t caret);  // TextEdit::select's rules
    void select_all();

    // The viewport's scroll offset: how far the text is moved up/left.
    float scroll_x() const { return scroll_x_; }
    float scroll_y() const { return scroll_y_; }
    float line_height() const { return line_height_; }
    const TextLayout& layout() const { return layout_; }  // of text(), as drawn

    ui::NodeId viewport() const { return viewport_; }
    ui::NodeId text_node() const { return text_node_; }
    ui::NodeId caret_node() const { return caret_; }
    ui::NodeId placeholder_node() const { return placeholder_; }
    const SelectionHighlight& highlight() const { return highlight_; }

    std::function<void(std::string_view text)> on_change;  // after every accepted edit, undo and redo
    std::function<void(const Error& why)> on_reject;       // an edit the validator refused

    void apply_style() override;
    void after_layout() override;
    // Keys (with Ctrl, or Cmd as Super): Left/Right by cluster (Ctrl: word),
    // Home/End (the line; Ctrl in a TextArea: the text), Up/Down and
    // PageUp/PageDown in a TextArea, Shift extends the selection with any of
    // them; Backspace/Delete (Ctrl: a word), Enter (on_enter), Ctrl+A, C, X,
    // V, Z (Shift: redo), Y; Ctrl+Insert copies, Shift+Insert pastes,
    // Shift+Delete cuts. Tab and Escape are left to the router.
    bool on_key(const ui::KeyEvent& e) override;
    bool on_text(const ui::TextInput& e) override;
    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    void on_pointer_move(const ui::PointerMove& e) override;
    void on_focus(bool focused) override;
    bool focusable() const override { return enabled(); }
    ui::Cursor cursor() const override { return enabled() ? ui::Cursor::text : ui::Cursor::arrow; }

protected:
    EditableText(Context& ctx, ui::NodeId parent, bool multiline);

    // Enter: TextField submits, TextArea inserts a line break. false: not
    // taken (a field nobody listens to lets a dialog see the key).
    virtual bool on_enter() = 0;
    virtual void on_scrolled() {}  // the offset changed (TextArea moves its scrollbar)

    // Applies an edit's outcome: a refusal is recorded and reported, an
    // accepted change is shown and reported through on_change.
    void finish_edit(const Result<bool>& outcome);
    Result<bool> insert(std::string_view utf8) { return edit_.insert(utf8); }
    // Scrolls to (x, y), clamped to the text's extent; the caret may leave
    // the view (wheel, scrollbar).
    void scroll_to(float x, float y);
    float view_width() const { return view_w_; }
    float view_height() const { return view_h_; }

private:
    void layout_text_now();         // layout_ from the model's text
    void refresh(bool reveal);      // text node, caret, selection, scroll from the model
    void apply_scroll(float x, float y);  // clamps, moves the viewport
    std::pair<float, float> revealing(const CaretRect& caret) const;  // the scroll that shows it
    float caret_width() const;
    // An absolute point in text layout coordinates: the viewport's place in
    // the last frame, and the scroll as it is now.
    std::pair<double, double> local(float x, float y) const;
    void move_vertically(std::ptrdiff_t lines, bool extend);
    void finish_move();
    bool on_shortcut(ui::Key key, bool shift);

    TextEdit edit_;
    TextLayout layout_;
    std::uint64_t laid_out_revision_ = ~std::uint64_t{0};  // ~0: lay out again
    ui::FontRoleName font_ = ui::FontRoleName::body;
    std::uint8_t chain_ = 0xFF;    // the font role's chain and size layout_ was made with
    float size_px_ = 0;
    float line_height_ = 0;
    float view_w_ = 0, view_h_ = 0;
    bool laid_out_ = false;        // view_w_/view_h_ come from a layout
    float scroll_x_ = 0, scroll_y_ = 0;
    CaretAffinity affinity_ = CaretAffinity::downstream;
    std::optional<double> goal_x_;  // kept across Up/Down so the column survives short lines
    bool dragging_ = false;
    std::optional<Error> rejection_;
    std::vector<TextRect> rects_;
    ui::NodeId viewport_, placeholder_, text_node_, caret_;
    SelectionHighlight highlight_;
};

}  // namespace lucid::widgets
