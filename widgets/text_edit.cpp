// Clusters and words come from text/ (next/previous_cluster_boundary,
// is_word_code_point), the same rules the layout and the caret navigation
// over a layout follow, so the model and what is drawn never disagree on
// where a caret may stand.
#include <lucid/widgets/text_edit.hpp>

#include <algorithm>
#include <cstdio>

#include <lucid/text/text_hit_test.hpp>
#include <lucid/text/text_layout.hpp>
#include <lucid/text/utf8.hpp>

namespace lucid::widgets {
namespace {

Error invalid_text(const char* what, std::size_t byte) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "%s: the text is not valid UTF-8 (byte %zu)", what, byte);
    return make_error(ErrorCode::invalid_utf8, buf);
}

bool is_scalar_value(char32_t cp) { return !(cp >= 0xD800 && cp <= 0xDFFF) && cp <= 0x10FFFF; }

Status check_typed(char32_t cp) {
    if (TextEdit::is_typeable(cp)) return Ok{};
    char buf[120];
    std::snprintf(buf, sizeof buf, is_scalar_value(cp) ? "type: U+%04X is a control character, not text"
                                          : "type: U+%04X is not a Unicode scalar value",
                  static_cast<unsigned>(cp));
    return make_error(ErrorCode::invalid_argument, buf);
}

bool is_blank(std::string_view text, std::size_t i) { return text[i] == ' ' || text[i] == '\t'; }

}  // namespace

bool TextEdit::is_typeable(char32_t cp) {
    const bool control = cp < 0x20 || (cp >= 0x7F && cp <= 0x9F);
    return is_scalar_value(cp) && !control;
}

std::string_view TextEdit::selected_text() const {
    return std::string_view(text_).substr(selection_start(), selection_end() - selection_start());
}

std::string TextEdit::single_line(std::string_view utf8) const {
    std::string out;
    out.reserve(utf8.size());
    for (std::size_t i = 0; i < utf8.size();) {
        if (const std::size_t length = line_break_at(utf8, i); length != 0) {
            out += ' ';
            i += length;
        } else {
            out += utf8[i++];
        }
    }
    return out;
}

Status TextEdit::set_text(std::string_view utf8) {
    if (const auto bad = find_invalid_utf8(utf8)) return invalid_text("set_text", *bad);
    last_change_ = {0, text_.size(), 0};
    text_ = multiline_ ? std::string(utf8) : single_line(utf8);
    last_change_.inserted = text_.size();
    history_.clear();
    undo_size_ = 0;
    ++revision_;
    set_selection(text_.size(), text_.size());
    return Ok{};
}

void TextEdit::set_selection(std::size_t anchor, std::size_t caret) {
    anchor_ = anchor;
    caret_ = caret;
    run_open_ = false;
}

// ---- selection and movement --------------------------------------------------

Status TextEdit::select(std::size_t anchor, std::size_t caret) {
    for (const std::size_t at : {anchor, caret}) {
        char buf[120];
        if (at > text_.size()) {
            std::snprintf(buf, sizeof buf, "select: byte offset %zu is past the text (%zu bytes)", at, text_.size());
            return make_error(ErrorCode::invalid_argument, buf);
        }
        if (!is_cluster_boundary(text_, at)) {
            std::snprintf(buf, sizeof buf, "select: byte offset %zu is inside a character or cluster", at);
            return make_error(ErrorCode::invalid_argument, buf);
        }
    }
    set_selection(anchor, caret);
    return Ok{};
}

void TextEdit::select_all() { set_selection(0, text_.size()); }

bool TextEdit::word_at(std::size_t index) const {
    if (index >= text_.size() || line_break_at(text_, index) != 0) return false;
    return is_word_code_point(decode_utf8_step(text_, index).code_point);
}

// As caret_word_left/right over a layout: separators first, then the word.
std::size_t TextEdit::word_left(std::size_t index) const {
    for (const bool word : {false, true}) {
        while (index > 0) {
            const std::size_t previous = previous_cluster_boundary(text_, index);
            if (word_at(previous) != word) break;
            index = previous;
        }
    }
    return index;
}

std::size_t TextEdit::word_right(std::size_t index) const {
    for (const bool word : {false, true}) {
        while (index < text_.size() && word_at(index) == word) index = next_cluster_boundary(text_, index);
    }
    return index;
}

void TextEdit::select_word_at(std::size_t index) {
    index = std::min(index, text_.size());
    if (!is_cluster_boundary(text_, index)) index = previous_cluster_boundary(text_, index);
    if (index == text_.size() || line_break_at(text_, index) != 0) {
        const std::size_t previous = previous_cluster_boundary(text_, index);
        if (index == 0 || line_break_at(text_, previous) != 0) {
            set_selection(index, index);
            return;
        }
        index = previous;
    }
    // The run of clusters of the same class as the one at `index`.
    auto same = [&](std::size_t i) -> bool {
        if (word_at(index)) return word_at(i);
        if (is_blank(text_, index)) return i < text_.size() && is_blank(text_, i);
        return i == index;
    };
    std::size_t start = index, end = next_cluster_boundary(text_, index);
    while (start > 0 && same(previous_cluster_boundary(text_, start))) start = previous_cluster_boundary(text_, start);
    while (end < text_.size() && same(end)) end = next_cluster_boundary(text_, end);
    set_selection(start, end);
}

void TextEdit::move_left(bool by_word, bool extend) {
    if (has_selection() && !extend) {
        set_selection(selection_start(), selection_start());
        return;
    }
    const std::size_t to = by_word ? word_left(caret_) : previous_cluster_boundary(text_, caret_);
    set_selection(extend ? anchor_ : to, to);
}

void TextEdit::move_right(bool by_word, bool extend) {
    if (has_selection() && !extend) {
        set_selection(selection_end(), selection_end());
        return;
    }
    const std::size_t to = by_word ? word_right(caret_) : next_cluster_boundary(text_, caret_);
    set_selection(extend ? anchor_ : to, to);
}

void TextEdit::move_to(std::size_t index, bool extend) {
    index = std::min(index, text_.size());
    if (!is_cluster_boundary(text_, index)) index = previous_cluster_boundary(text_, index);
    set_selection(extend ? anchor_ : index, index);
}

// ---- edits -------------------------------------------------------------------

Result<bool> TextEdit::replace(std::size_t from, std::size_t to, std::string_view with, Kind kind) {
    if (from == to && with.empty()) return false;
    if (validate) {  // only then the whole text is copied: the validator sees the proposal
        std::string proposed = text_;
        proposed.replace(from, to - from, with);
        if (auto ok = validate(proposed); !ok) return ok.error();
    }
    std::string removed = text_.substr(from, to - from);
    text_.replace(from, to - from, with);
    ++revision_;
    last_change_ = {from, to - from, with.size()};
    record(from, to, with, std::move(removed), kind);
    return true;
}

void TextEdit::record(std::size_t from, std::size_t to, std::string_view with, std::string removed, Kind kind) {
    // A mark or a ZWJ typed before a cluster joins it: the caret goes to the
    // end of the cluster it made, never inside it.
    std::size_t caret = from + with.size();
    if (!is_cluster_boundary(text_, caret)) caret = next_cluster_boundary(text_, caret);

    history_.resize(undo_size_);  // a new edit drops what could be redone
    Step* last = history_.empty() ? nullptr : &history_.back();
    const bool grows = run_open_ && last && last->kind == kind && kind != Kind::other;
    if (grows && kind == Kind::typing && removed.empty() && from == last->at + last->inserted.size()) {
        last->inserted.append(with);
    } else if (grows && kind == Kind::backspace && to == last->at) {
        last->removed.insert(0, removed);
        last->at = from;
    } else if (grows && kind == Kind::delete_forward && from == last->at) {
        last->removed.append(removed);
    } else {
        if (history_.size() == history_limit) history_.erase(history_.begin());
        history_.push_back({from, std::move(removed), std::string(with), anchor_, caret_, 0, 0, kind});
        last = &history_.back();
    }
    last->anchor_after = last->caret_after = caret;
    undo_size_ = history_.size();
    anchor_ = caret_ = caret;
    run_open_ = kind != Kind::other;
}

Result<bool> TextEdit::type(char32_t code_point) {
    if (auto ok = check_typed(code_point); !ok) return ok.error();
    std::string utf8;
    append_utf8(utf8, code_point);
    // U+2028 and U+2029 are typeable line breaks: a single line gets a space.
    if (!multiline_) utf8 = single_line(utf8);
    return replace(selection_start(), selection_end(), utf8, Kind::typing);
}

Result<bool> TextEdit::insert(std::string_view utf8) {
    if (const auto bad = find_invalid_utf8(utf8)) return invalid_text("insert", *bad);
    if (multiline_) return replace(selection_start(), selection_end(), utf8, Kind::other);
    return replace(selection_start(), selection_end(), single_line(utf8), Kind::other);
}

Result<bool> TextEdit::backspace(bool by_word) {
    if (has_selection()) return replace(selection_start(), selection_end(), {}, Kind::other);
    if (caret_ == 0) return false;
    const std::size_t from = by_word ? word_left(caret_) : previous_cluster_boundary(text_, caret_);
    return replace(from, caret_, {}, Kind::backspace);
}

Result<bool> TextEdit::delete_forward(bool by_word) {
    if (has_selection()) return replace(selection_start(), selection_end(), {}, Kind::other);
    if (caret_ == text_.size()) return false;
    const std::size_t to = by_word ? word_right(caret_) : next_cluster_boundary(text_, caret_);
    return replace(caret_, to, {}, Kind::delete_forward);
}

// ---- clipboard ---------------------------------------------------------------

void TextEdit::copy(ui::Platform& platform) const {
    if (has_selection()) platform.set_clipboard_text(selected_text());
}

Result<bool> TextEdit::cut(ui::Platform& platform) {
    if (!has_selection()) return false;
    const std::string cut_text(selected_text());
    auto changed = replace(selection_start(), selection_end(), {}, Kind::other);
    if (changed) platform.set_clipboard_text(cut_text);  // a refused cut leaves the clipboard alone too
    return changed;
}

Result<bool> TextEdit::paste(ui::Platform& platform) {
    const std::string repaired = repair_utf8(platform.clipboard_text());
    if (repaired.empty()) return false;
    if (multiline_) return replace(selection_start(), selection_end(), repaired, Kind::other);
    return replace(selection_start(), selection_end(), single_line(repaired), Kind::other);
}

// ---- history -----------------------------------------------------------------

bool TextEdit::undo() {
    if (undo_size_ == 0) return false;
    const Step& c = history_[--undo_size_];
    text_.replace(c.at, c.inserted.size(), c.removed);
    ++revision_;
    last_change_ = {c.at, c.inserted.size(), c.removed.size()};
    set_selection(c.anchor_before, c.caret_before);
    return true;
}

bool TextEdit::redo() {
    if (undo_size_ == history_.size()) return false;
    const Step& c = history_[undo_size_++];
    text_.replace(c.at, c.removed.size(), c.inserted);
    ++revision_;
    last_change_ = {c.at, c.removed.size(), c.inserted.size()};
    set_selection(c.anchor_after, c.caret_after);
    return true;
}

}  // namespace lucid::widgets
