// TextLineIndex: where every line of a long text begins and ends, kept up
// to date through edits at the cost of the lines an edit touches, not of
// the whole text. It is what a text area of megabytes needs to scroll, place
// its caret and draw only the lines in view (lucid/widgets/editable_text.hpp):
// glyphs are laid out for those lines alone (layout_lines), and the index
// holds no glyphs at all.
//
// Its lines are exactly layout_text()'s for the same text, fonts, size and
// options (lucid/text/text_layout.hpp's rules; tests/test_text_line_index.cpp
// compares them after random edits), for the options a text area uses: no
// max_lines and no ellipsis (they cut text off, and a cut text has no lines
// to index). Why that works piece by piece: a line's breaks depend only on
// the text from its start to the first cluster that no longer fits, because
// wrapping is greedy, the pen and the tab stops start again at every line,
// and kerning never crosses a line end. So
//  - the text can be laid out in slices that start at a line start: every
//    line of a slice but its last is a line of the whole text (building the
//    index lays a 10 MB text out 64 KB at a time, storing no glyph);
//  - after an edit, lines are laid out again from the line before the edit
//    (a cluster the edit extends, or a word that now fits one line up, can
//    move that line's end) until a new line starts where an old line started
//    after the edit: from there on the lines are the old ones, moved by the
//    edit's change in length.
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include <lucid/text/text_hit_test.hpp>
#include <lucid/text/text_layout.hpp>

namespace lucid {

struct IndexedLine {
    std::size_t begin = 0;  // TextLine::begin
    std::size_t end = 0;    // TextLine::end: after its hanging spaces, before the line break
    bool wrapped = false;   // TextLine::wrapped: a soft wrap ends it
    friend bool operator==(const IndexedLine&, const IndexedLine&) = default;
};

class LUCID_API TextLineIndex {
public:
    // Indexes the whole text. invalid_argument for options with max_lines or
    // an ellipsis, or those check_text_layout_options refuses; the text's
    // own errors are layout_text's (text past max_layout_text_bytes). On
    // error the index is empty (no lines).
    Status reset(FontFallback& fonts, std::string_view text, double size_px, const TextLayoutOptions& options);

    // `text` is the text after an edit that replaced the `removed` bytes at
    // `at` of the indexed text by `inserted` bytes. Lays out only the lines
    // the edit can change. invalid_argument when the edit does not fit the
    // indexed text's size or the new text's (nothing changes then).
    Status update(FontFallback& fonts, std::string_view text, std::size_t at, std::size_t removed,
                  std::size_t inserted);

    bool empty() const { return lines_.empty(); }
    std::size_t size() const { return lines_.size(); }  // at least 1 once indexed
    const IndexedLine& line(std::size_t i) const { return lines_[i]; }
    const std::vector<IndexedLine>& lines() const { return lines_; }
    double line_height() const { return line_height_; }
    double height() const { return static_cast<double>(lines_.size()) * line_height_; }  // as TextLayout's
    std::size_t text_size() const { return text_size_; }
    // The options given to reset(), with Shaping::automatic resolved for the
    // whole text: simple when no part of it needs shaping, else full. The
    // lines are those of a fresh layout with these. An edit that brings
    // shaping into a simple text makes it full (all lines again); one that
    // takes the last of it away leaves it full until the next reset().
    // Shaped paragraphs are laid out whole, on reset and on each edit.
    const TextLayoutOptions& options() const { return options_; }
    double size_px() const { return size_px_; }

    // The line a caret is on, by caret_line()'s rule: at a soft wrap an
    // upstream caret is on the wrapped line, a downstream one on the next.
    std::size_t line_of(Caret caret) const;
    // The line whose box holds y (the first above all lines, the last below
    // them; a NaN gives the first).
    std::size_t line_at_y(double y) const;

    // Bytes laid out by the last reset or update: what it cost.
    std::size_t laid_out_bytes() const { return laid_out_bytes_; }

private:
    // Lays out `text` from `begin` (a line start), a slice of about
    // `slice` bytes at a time, and appends its lines to `out` until
    // `resumes(begin)` says the old lines go on from a line that begins
    // there (*resumed is then true) or the text ends.
    Status append_lines(FontFallback& fonts, std::string_view text, std::size_t begin, std::size_t slice,
                        std::vector<IndexedLine>& out, const std::function<bool(std::size_t)>& resumes,
                        bool* resumed);

    std::vector<IndexedLine> lines_;
    std::vector<IndexedLine> fresh_;  // an update's new lines, before they are spliced in
    std::vector<TextLine> scratch_;   // each slice's lines, the storage reused
    TextLayoutOptions options_{};
    bool automatic_ = false;  // options_.shaping was resolved from Shaping::automatic
    double size_px_ = 0;
    double line_height_ = 0;
    std::size_t text_size_ = 0;
    std::size_t laid_out_bytes_ = 0;
};

// Lays out lines [first, first + count) of an indexed text as a TextLayout
// of their own: the text from line `first`'s begin to line first+count-1's
// end (its line break excluded), with the index's size and options. Its
// lines are the index's, its byte offsets relative to line `first`'s begin,
// its tops relative to that line's top. Clamped to the index's lines; an
// empty index gives an empty layout (no lines).
LUCID_API Status layout_lines(TextLayout& out, FontFallback& fonts, std::string_view text, const TextLineIndex& index,
                              std::size_t first, std::size_t count);

}  // namespace lucid
