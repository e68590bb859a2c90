// The text editing model's fuzz entry point (lucid/widgets/text_edit.hpp, what
// TextField and TextArea edit through): the bytes are a sequence of editing
// operations, each an opcode byte and its arguments: typing, inserting
// (invalid UTF-8 included), Backspace and Delete by cluster and word, moves,
// selections, the clipboard, undo and redo, set_text. The first byte picks a
// single- or multi-line model and whether a validator refuses some edits.
//
// Checked after every operation: the text is valid UTF-8 (a single-line
// model's has no line break), caret and anchor are cluster boundaries in
// range, the selected text is what lies between them, an edit reporting an
// error or no change changed nothing, the validator's rule holds for every
// text an edit produced, and undo followed by redo gives the same text.
// At the end: undoing everything gives the text of the last set_text (when
// fewer edits than the history keeps were made), and redoing everything the
// text before that.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <lucid/text/text_layout.hpp>
#include <lucid/text/utf8.hpp>
#include <lucid/ui/platform.hpp>
#include <lucid/widgets/text_edit.hpp>

#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace lucid;
using widgets::TextEdit;

constexpr std::size_t max_input_bytes = 4096;
// Pastes stop growing the text past this. Every check after an operation
// (and each move) walks the text: is_cluster_boundary scans back to the last
// space, so a pasted-and-doubled text without spaces costs its whole length
// per check. With 16 KB, the first 1,000,000-run attempt slowed from 1,300
// to under 300 inputs a second as its corpus grew (its profile: 64% in
// those checks' cluster scans, most of the rest in word and cluster moves).
constexpr std::size_t max_text_bytes = 1 << 11;
constexpr char refused = '#';  // what the validator, when on, refuses

bool has_line_break(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i)
        if (line_break_at(text, i) != 0) return true;
    return false;
}

void check_model(const TextEdit& e, bool validating) {
    const std::string& t = e.text();
    LUCID_REQUIRE(!find_invalid_utf8(t));
    LUCID_REQUIRE(e.caret() <= t.size() && e.anchor() <= t.size());
    LUCID_REQUIRE(is_cluster_boundary(t, e.caret()) && is_cluster_boundary(t, e.anchor()));
    LUCID_REQUIRE(e.selected_text() == std::string_view(t).substr(e.selection_start(), e.selection_end() - e.selection_start()));
    LUCID_REQUIRE(e.has_selection() == (e.caret() != e.anchor()));
    if (!e.multiline()) LUCID_REQUIRE(!has_line_break(t));
    if (validating) LUCID_REQUIRE(t.find(refused) == std::string::npos);
}

struct Snapshot {
    std::string text;
    std::size_t caret, anchor;
    std::uint64_t revision;
    bool can_undo, can_redo;
    explicit Snapshot(const TextEdit& e)
        : text(e.text()), caret(e.caret()), anchor(e.anchor()), revision(e.revision()), can_undo(e.can_undo()),
          can_redo(e.can_redo()) {}
    bool same_as(const TextEdit& e) const {
        return text == e.text() && caret == e.caret() && anchor == e.anchor() && revision == e.revision() &&
               can_undo == e.can_undo() && can_redo == e.can_redo();
    }
};

// An edit's outcome against the model before it: refused or "nothing to
// do" means nothing changed at all.
void check_edit(const Result<bool>& r, const Snapshot& before, const TextEdit& e, std::size_t& edits) {
    if (!r.ok()) {
        LUCID_REQUIRE(!r.error().message.empty());
        LUCID_REQUIRE(before.same_as(e));
    } else if (!*r) {
        LUCID_REQUIRE(before.text == e.text() && before.revision == e.revision());
    } else {
        LUCID_REQUIRE(e.revision() > before.revision && e.can_undo() && !e.can_redo());
        ++edits;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > max_input_bytes) return 0;
    fuzz::Bytes in(data, size);
    const std::uint8_t setup = in.u8();
    TextEdit e(setup & 1);
    const bool validating = setup & 2;
    if (validating) {
        e.validate = [](std::string_view proposed) -> Status {
            if (proposed.find(refused) != std::string_view::npos) return make_error(ErrorCode::invalid_argument, "no '#'");
            return Ok{};
        };
    }
    ui::MemoryPlatform platform;
    std::string base;       // the text of the last set_text: where undoing everything returns
    std::size_t edits = 0;  // accepted edits since then

    while (!in.empty()) {
        const Snapshot before(e);
        const std::uint8_t op = in.u8();
        const bool word = op & 0x20, extend = op & 0x40;
        switch (op % 20) {
            case 0: {  // type: any 21-bit value, control characters and surrogates included
                const char32_t cp = static_cast<char32_t>(in.u16() | ((in.u8() & 0x1F) << 16));
                const auto r = e.type(cp);
                if (!TextEdit::is_typeable(cp)) LUCID_REQUIRE(!r.ok() && r.error().code == ErrorCode::invalid_argument);
                check_edit(r, before, e, edits);
                break;
            }
            case 1: {  // insert bytes, valid or not
                const std::string_view s = in.take(in.u8() % 24);
                const auto r = e.insert(s);
                if (find_invalid_utf8(s)) LUCID_REQUIRE(!r.ok() && r.error().code == ErrorCode::invalid_utf8);
                check_edit(r, before, e, edits);
                break;
            }
            case 2: case 3: check_edit(e.backspace(word), before, e, edits); break;
            case 4: case 5: check_edit(e.delete_forward(word), before, e, edits); break;
            case 6: e.move_left(word, extend); break;
            case 7: e.move_right(word, extend); break;
            case 8: e.move_to(in.u16() % (e.text().size() + 3), extend); break;
            case 9: {
                const std::size_t a = in.u16() % (e.text().size() + 2), c = in.u16() % (e.text().size() + 2);
                const bool valid = a <= e.text().size() && c <= e.text().size() &&
                                   is_cluster_boundary(e.text(), a) && is_cluster_boundary(e.text(), c);
                const Status s = e.select(a, c);
                LUCID_REQUIRE(s.ok() == valid);
                if (valid) LUCID_REQUIRE(e.anchor() == a && e.caret() == c);
                else LUCID_REQUIRE(before.same_as(e));
                break;
            }
            case 10: e.select_all(); LUCID_REQUIRE(e.selection_start() == 0 && e.selection_end() == e.text().size()); break;
            case 11: e.select_word_at(in.u16() % (e.text().size() + 2)); break;
            case 12:
                e.copy(platform);
                LUCID_REQUIRE(before.same_as(e));
                if (e.has_selection()) LUCID_REQUIRE(platform.clipboard_text() == e.selected_text());
                break;
            case 13: {
                const std::string selected(e.selected_text()), clip = platform.clipboard_text();
                const auto r = e.cut(platform);
                check_edit(r, before, e, edits);
                LUCID_REQUIRE(platform.clipboard_text() == (r.ok() && *r ? selected : clip));
                break;
            }
            case 14:
                if (e.text().size() + platform.clipboard_text().size() > max_text_bytes) break;
                check_edit(e.paste(platform), before, e, edits);
                break;
            case 15: platform.set_clipboard_text(in.take(in.u8() % 24)); break;
            case 16: LUCID_REQUIRE(e.undo() == before.can_undo); LUCID_REQUIRE(before.can_undo || before.same_as(e)); break;
            case 17: LUCID_REQUIRE(e.redo() == before.can_redo); LUCID_REQUIRE(before.can_redo || before.same_as(e)); break;
            case 18:  // undo then redo: the same text again
                if (e.undo()) {
                    LUCID_REQUIRE(e.redo());
                    LUCID_REQUIRE(e.text() == before.text);
                }
                break;
            default: {  // set_text: not an edit, clears the history
                const std::string_view s = in.take(in.u8() % 32);
                const Status st = e.set_text(s);
                LUCID_REQUIRE(st.ok() == !find_invalid_utf8(s));
                if (!st.ok()) {
                    LUCID_REQUIRE(before.same_as(e));
                    break;
                }
                LUCID_REQUIRE(!e.can_undo() && !e.can_redo() && e.caret() == e.text().size() && !e.has_selection());
                if (validating && e.text().find(refused) != std::string::npos) {
                    (void)e.set_text("");  // the validator's rule only holds for texts without '#'
                }
                base = e.text();
                edits = 0;
                break;
            }
        }
        check_model(e, validating);
    }

    // Redo what can be, then undo everything, then redo everything.
    while (e.redo()) check_model(e, validating);
    const std::string last = e.text();
    std::size_t undone = 0;
    while (e.undo()) {
        LUCID_REQUIRE(++undone <= TextEdit::history_limit);
        check_model(e, validating);
    }
    if (edits < TextEdit::history_limit) LUCID_REQUIRE(e.text() == base);
    while (e.redo()) check_model(e, validating);
    LUCID_REQUIRE(e.text() == last);
    return 0;
}
