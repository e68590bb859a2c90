// Hit testing and caret navigation over a TextLayout (lucid/text/text_layout.hpp),
// in the layout's own coordinates (subtract its origin first).
//
// Caret stops: the start of every cluster on a line, and every line's end
// (TextLine::end). Any other byte index snaps to the stop at or before it:
// inside a cluster to its start, inside a line break (or text cut off by
// truncation) to the line's end, past the text to the last line's end. So
// no caret ever splits a UTF-8 sequence or a base from its marks.
//
// Affinity: at a soft wrap, one index is two places: after the hanging
// spaces of line i (upstream) and before the first cluster of line i+1
// (downstream). Everything else is downstream. Hit tests past a wrapped
// line's end and caret_end() return upstream; movement by clusters, words or
// lines returns downstream, except onto a wrapped line's end by a vertical
// move (it keeps the line the goal x landed on) or a visual one (the end of
// the line it moves along, or back onto).
//
// Bidirectional lines. A line with TextLine::bidi or ::rtl is "visual": x
// does not follow the text there, so the rules below replace the plain
// ones (which hold, and cost, exactly as before on every other line; a
// visual line costs a scan of its glyphs per call). A cluster spans its
// glyphs' extent (min x to max x + advance); odd levels run right to left.
//  - Stops keep their indices; where one is drawn follows the cluster it
//    precedes (downstream): the left edge of a left-to-right cluster, the
//    right edge of a right-to-left one. The line's end is drawn at the
//    paragraph's end: the right end of a left-to-right paragraph (as on
//    plain lines), the left end of a right-to-left one (left of its hanging
//    spaces; right of the ellipsis, which is on the left). So at a
//    direction boundary one x may show two stops, and an edge may show none.
//  - Hit tests take the cluster whose span holds x; its nearer half picks
//    before or after it in text order (the right half of a right-to-left
//    cluster is before it). Past the line's left or right end: the
//    paragraph's start on its start side (left for left-to-right), its end
//    on the other.
//  - Selections: one rectangle per maximal visual run of selected clusters,
//    left to right, so a range may show as several rectangles on a line.
//    Past the line's end the break is drawn on the paragraph's end side
//    (left of a right-to-left line).
//  - Movement: caret_left/right and the word moves stay in text order;
//    caret_visual_left/right go to the nearest stop strictly left or right.
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include <lucid/text/text_layout.hpp>

namespace lucid {

enum class CaretAffinity : std::uint8_t { downstream, upstream };

struct Caret {
    std::size_t index = 0;  // byte offset in the text
    CaretAffinity affinity = CaretAffinity::downstream;
    bool operator==(const Caret&) const = default;
};

struct CaretRect {
    double x = 0;         // where the caret is drawn
    double top = 0;       // its line's top
    double height = 0;    // the layout's line height
    std::size_t line = 0;
};

struct TextRect {
    double x = 0, y = 0, width = 0, height = 0;
};

// The caret nearest to (x, y): the line whose box holds y (the first line
// above all lines, the last below them), then the nearer edge of the cluster
// under x (left half: before it, right half: after it), the line's start left
// of it and its end right of it (on an ellipsis: the end); visual lines as
// above. invalid_argument for a NaN or infinite point.
LUCID_API Result<Caret> hit_test(const TextLayout& layout, double x, double y);

// The line a caret is on, and where it is drawn.
LUCID_API std::size_t caret_line(const TextLayout& layout, Caret caret);
LUCID_API CaretRect caret_rect(const TextLayout& layout, Caret caret);

// One rectangle per line the byte range [a, b) (or [b, a)) touches, top to
// bottom (a visual line: one per visual run, left to right), appended to
// `out` (cleared first). A line the selection goes past is covered to its
// right edge, hanging spaces included, plus TextLayout::break_width for a
// selected hard line break (so selected empty lines show). Rectangles of
// zero width are left out.
LUCID_API void selection_rects(const TextLayout& layout, std::size_t a, std::size_t b, std::vector<TextRect>& out);

// One cluster back or forward in text order ("left" and "right" as in a
// left-to-right text, whatever the line's direction); over a line break in
// one step. At the ends of the text the caret stays.
LUCID_API Caret caret_left(const TextLayout& layout, Caret caret);
LUCID_API Caret caret_right(const TextLayout& layout, Caret caret);

// What the arrow keys do: to the nearest caret stop strictly left or right
// of the caret on screen. On a visual line (see above): of several stops
// drawn at that x, the one nearest the caret in the text; with none on that
// side, past the line's visual end, by the paragraph's direction: on to the
// next line's start (Left in a right-to-left paragraph, Right in a
// left-to-right one) or back to the previous line's end (at a soft wrap,
// the same index upstream). On any other line caret_left/right. At the ends
// of the text the caret stays.
LUCID_API Caret caret_visual_left(const TextLayout& layout, Caret caret);
LUCID_API Caret caret_visual_right(const TextLayout& layout, Caret caret);

// To the start of the word before the caret, or the end of the word after
// it (separators first are skipped). A word is a run of clusters whose first
// code point is a letter, digit or '_' in ASCII, or any other code point
// except U+00A0-00BF, U+00D7, U+00F7, U+2000-206F, U+3000-303F and U+FFFD;
// a line break is never part of one. `text` must be the text of the layout
// (a different one gives wrong stops, never an out-of-bounds read).
LUCID_API Caret caret_word_left(const TextLayout& layout, std::string_view text, Caret caret);
LUCID_API Caret caret_word_right(const TextLayout& layout, std::string_view text, Caret caret);
// Whether a cluster whose first code point is `c` belongs to a word, by the
// rule above (for editing text that has no layout yet).
LUCID_API bool is_word_code_point(char32_t c);

// `lines` lines down (> 0) or up (< 0), to the caret nearest `goal_x` there.
// Keep goal_x from caret_rect() when a vertical move starts and pass it
// again on every further one, so the column survives short lines. Past the
// first line it goes to the start of the text, past the last to its end.
// invalid_argument for a NaN or infinite goal_x.
LUCID_API Result<Caret> caret_move_lines(const TextLayout& layout, Caret caret, std::ptrdiff_t lines, double goal_x);

// Start and end of the caret's line (the end of a wrapped line: after its
// hanging spaces, upstream).
LUCID_API Caret caret_home(const TextLayout& layout, Caret caret);
LUCID_API Caret caret_end(const TextLayout& layout, Caret caret);

}  // namespace lucid
