// TextEdit: the editing model TextField and TextArea share. Pure logic: no
// nodes, no fonts, no GL. It holds
//  - the text, always valid UTF-8;
//  - a caret and an anchor (the selection is between them), byte offsets
//    that always sit on cluster boundaries (lucid/text/text_layout.hpp's rules:
//    a base and its marks, a ZWJ sequence, a \r\n are one step);
//  - edits by cluster and by word (Ctrl), the clipboard through ui::Platform,
//    undo/redo, and a validation hook that can refuse an edit.
//
// Every edit returns Result<bool>: true when the text changed, false when
// there was nothing to do (Backspace at the start), an error when it was
// refused: then nothing changed, caret and history included.
//
// Input rules: set_text() and insert() refuse invalid UTF-8 (invalid_utf8,
// naming the byte); paste() repairs it (each maximal invalid subpart becomes
// U+FFFD), because the clipboard holds whatever another program put there.
// A single-line model turns each line break it is given into one space
// (typed ones too: U+2028 and U+2029 are not control characters).
// type() refuses control characters, which no key types as text.
//
// Undo: one step per edit, except that a run of typed characters is one
// step, and so is a run of Backspaces or of Deletes; any caret move,
// selection, other edit, undo or redo ends the run. Undo and redo restore
// the selection as it was and never ask the validator (they only return to
// texts it accepted). The history keeps the last history_limit steps.
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/text/error.hpp>
#include <lucid/ui/platform.hpp>

namespace lucid::widgets {

class LUCID_API TextEdit {
public:
    static constexpr std::size_t history_limit = 1000;

    explicit TextEdit(bool multiline = false) : multiline_(multiline) {}

    const std::string& text() const { return text_; }
    bool multiline() const { return multiline_; }
    std::size_t caret() const { return caret_; }
    std::size_t anchor() const { return anchor_; }
    bool has_selection() const { return caret_ != anchor_; }
    std::size_t selection_start() const { return caret_ < anchor_ ? caret_ : anchor_; }
    std::size_t selection_end() const { return caret_ < anchor_ ? anchor_ : caret_; }
    std::string_view selected_text() const;
    // Bumped by every change of the text (edits, undo, redo, set_text), so
    // views know when to lay it out again.
    std::uint64_t revision() const { return revision_; }
    // What the last revision changed: the `removed` bytes at `at` of the
    // text before it became `inserted` bytes (set_text: the whole text), so
    // a view one revision behind can redo only what the change touches.
    struct Change {
        std::size_t at = 0, removed = 0, inserted = 0;
    };
    const Change& last_change() const { return last_change_; }

    // Replaces the text wholesale: not an edit (no validation), and it clears
    // the history. The caret goes to the end, with no selection.
    Status set_text(std::string_view utf8);

    // Selection. invalid_argument for an offset past the text or inside a
    // cluster; nothing changes then.
    Status select(std::size_t anchor, std::size_t caret);
    void select_all();
    // The word around the cluster starting at `index` (a run of spaces, a
    // single other separator; at a line break or the end of the text, the
    // cluster before it). `index` snaps to the boundary at or before it.
    void select_word_at(std::size_t index);

    // Caret movement in text order ("left" is back): the model has no
    // layout; EditableText moves visually on bidi lines with move_to.
    // `extend` keeps the anchor (Shift); without it a selection collapses to
    // the side moved towards, before anything moves.
    void move_left(bool by_word, bool extend);
    void move_right(bool by_word, bool extend);
    // To `index`, snapped to the cluster boundary at or before it.
    void move_to(std::size_t index, bool extend);

    // Edits; each replaces the selection when there is one.
    Result<bool> type(char32_t code_point);  // invalid_argument unless is_typeable
    // A Unicode scalar value that is not a control character (C0, DEL, C1).
    static bool is_typeable(char32_t code_point);
    Result<bool> insert(std::string_view utf8);
    Result<bool> backspace(bool by_word);       // the selection, or the cluster/word before the caret
    Result<bool> delete_forward(bool by_word);  // the selection, or the cluster/word after it

    // Clipboard. copy() and cut() do nothing without a selection.
    void copy(ui::Platform& platform) const;
    Result<bool> cut(ui::Platform& platform);
    Result<bool> paste(ui::Platform& platform);

    bool can_undo() const { return undo_size_ > 0; }
    bool can_redo() const { return undo_size_ < history_.size(); }
    bool undo();  // false: nothing to undo
    bool redo();

    // Asked with the text an edit would produce; an error refuses the edit
    // and is what the edit returns. Null: every edit is accepted.
    std::function<Status(std::string_view proposed)> validate;

private:
    enum class Kind : std::uint8_t { typing, backspace, delete_forward, other };
    struct Step {
        std::size_t at = 0;        // where `removed` was and `inserted` is
        std::string removed, inserted;
        std::size_t anchor_before = 0, caret_before = 0;
        std::size_t anchor_after = 0, caret_after = 0;
        Kind kind = Kind::other;
    };

    // Replaces [from, to) by `with` (already valid and sanitized), asking
    // the validator first; the caret lands after `with`.
    Result<bool> replace(std::size_t from, std::size_t to, std::string_view with, Kind kind);
    void record(std::size_t from, std::size_t to, std::string_view with, std::string removed, Kind kind);
    std::string single_line(std::string_view utf8) const;
    std::size_t word_left(std::size_t index) const;
    std::size_t word_right(std::size_t index) const;
    bool word_at(std::size_t index) const;
    void set_selection(std::size_t anchor, std::size_t caret);

    std::string text_;
    std::size_t caret_ = 0, anchor_ = 0;
    bool multiline_ = false;
    bool run_open_ = false;              // the last change may still grow (typing, Backspace, Delete)
    std::vector<Step> history_;
    std::size_t undo_size_ = 0;          // history_[0, undo_size_) can be undone; the rest redone
    std::uint64_t revision_ = 0;
    Change last_change_{};
};

}  // namespace lucid::widgets
