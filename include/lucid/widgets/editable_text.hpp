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
// so the widget keeps its own layout of the model's text, made with exactly
// the font, size and options the text node uses; both are the same pure
// function of the same inputs. The wrap width comes from layout
// (after_layout), so the two agree before anything is painted.
//
// How a text of megabytes stays responsive: the widget's layout is a
// TextLineIndex (lucid/text/text_line_index.hpp): every line's bytes, no
// glyphs, and an edit re-lays out only the lines it touches. Glyphs are
// laid out for a window of lines alone: the lines in view and
// view_margin_lines above and below them, which is also all the text node
// holds and draws (moved down to the window's first line), so a keystroke
// or a scroll costs the lines in view, not the text (docs/RELIABILITY.md
// has the figures). A caret out of view gets a window of its own lines.
// Window and node lay out the same bytes at the same width, so they agree
// glyph for glyph.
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
#include <lucid/text/text_line_index.hpp>
#include <lucid/widgets/selection_highlight.hpp>
#include <lucid/widgets/text_edit.hpp>
#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API EditableText : public Widget {
public:
    // Lines laid out above and below the view, for scrolling (place_view).
    static constexpr std::size_t view_margin_lines = 8;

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
    // The viewport's size in the last layout (0 before the first).
    float view_width() const { return view_w_; }
    float view_height() const { return view_h_; }
    float line_height() const { return line_height_; }

    // The text's lines, as a layout of the whole text at the viewport's
    // width has them (a TextArea has none before its first layout).
    const TextLineIndex& lines() const { return lines_; }
    double content_height() const { return lines_.height(); }  // all lines; the scroll range
    // Where a caret is drawn and which line it is on, in the coordinates of
    // a layout of the whole text (caret_rect() of lucid/text/text_hit_test.hpp).
    CaretRect caret_rect_of(Caret caret) const;
    // The lines the text node holds and draws: view_layout() lays out lines
    // [view_first_line(), + view_layout().lines.size()) of the text, its
    // byte offsets from view_begin(), its tops from the first one's.
    const TextLayout& view_layout() const { return view_.layout; }
    std::size_t view_first_line() const { return view_.first; }
    std::size_t view_begin() const { return view_.begin; }

    ui::NodeId viewport() const { return viewport_; }
    ui::NodeId text_node() const { return text_node_; }
    ui::NodeId caret_node() const { return caret_; }
    ui::NodeId placeholder_node() const { return placeholder_; }
    const SelectionHighlight& highlight() const { return highlight_; }

    std::function<void(std::string_view text)> on_change;  // after every accepted edit, undo and redo
    std::function<void(const Error& why)> on_reject;       // an edit the validator refused

    void apply_style() override;
    void after_layout() override;
    // Keys (with Ctrl, or Cmd as Super): Left/Right by cluster (Ctrl: word;
    // on a bidi line by what is on screen, words still in text order),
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

private:
    // Lines [first, first + count) laid out on their own (layout_lines).
    struct LineWindow {
        std::size_t first = 0, count = 0;
        std::size_t begin = 0;  // the first line's first byte
        TextLayout layout;
        bool valid = false;
    };

    void index_text_now();          // lines_ from the model's text: the lines an edit touched, or all
    void place_view();              // view_ and the text node: the lines in view and a page around them
    void refresh(bool reveal);      // index, caret, scroll, view, selection from the model
    // A window that lays out lines [lo, hi] and the line on each side (so
    // its own first and last lines, which its text cuts, are not asked):
    // view_ when it does, else probe_ laid out for them.
    const LineWindow& window_around(std::size_t lo, std::size_t hi) const;
    // Whether `w` lays out lines [lo, hi] with a line on each side (or the
    // text's end there).
    bool covers(const LineWindow& w, std::size_t lo, std::size_t hi) const;
    // The middle of `line`'s row in `w`: hit tests land on that line.
    static double row_middle(const LineWindow& w, std::size_t line);
    bool build_window(LineWindow& w, std::size_t first, std::size_t count) const;
    std::optional<Caret> hit(double x, double y) const;  // text coordinates, as hit_test()
    void apply_scroll(float x, float y);  // clamps, moves the viewport
    std::pair<float, float> revealing(const CaretRect& caret) const;  // the scroll that shows it
    float caret_width() const;
    // An absolute point in text layout coordinates: the viewport's place in
    // the last frame, and the scroll as it is now.
    std::pair<double, double> local(float x, float y) const;
    void move_vertically(std::ptrdiff_t lines, bool extend);
    // Left/Right on a line that is not all left to right (TextLine::bidi or
    // rtl): caret_visual_left/right, a selection collapsing to the side
    // moved towards in the paragraph's direction. nullopt on other lines
    // (and without a layout): TextEdit's steps in text order apply.
    std::optional<Caret> visual_step(bool left, bool extend) const;
    void finish_move();
    bool on_shortcut(ui::Key key, bool shift);

    TextEdit edit_;
    TextLineIndex lines_;
    LineWindow view_;
    mutable LineWindow probe_;
    FontFallback* fonts_ = nullptr;    // the chain lines_ was made with
    std::uint64_t indexed_revision_ = 0;
    bool index_stale_ = true;          // a new font, size or width: index the whole text again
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
