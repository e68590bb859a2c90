#include <lucid/text/text_hit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

#include <lucid/text/utf8.hpp>

namespace lucid {

namespace {

// A line's glyphs that came from the text (the ellipsis left out); their
// clusters never decrease and their x never decreases.
std::span<const TextGlyph> text_glyphs(const TextLayout& layout, const TextLine& line) {
    return {layout.glyphs.data() + line.first_glyph, line.glyph_count - (line.ellipsis ? 1u : 0u)};
}

// The ellipsis of a line that has one (TextLine::ellipsis): its last glyph.
const TextGlyph& ellipsis_glyph(const TextLayout& layout, const TextLine& line) {
    return layout.glyphs[line.first_glyph + line.glyph_count - 1];
}

// The right edge of a left-to-right paragraph's line, hanging spaces included.
double right_end(const TextLine& line) { return line.x + line.width + line.hang; }

// Whether a line's carets follow the bidi rules (the header's): some of it
// runs right to left, or its paragraph does (an empty line of one too).
bool is_visual(const TextLine& line) { return line.bidi || line.rtl; }

// The visual left edge of a right-to-left paragraph's line, where its
// hanging spaces (at the paragraph level, so on the left) and the ellipsis
// go: the leftmost glyph, wherever the layout put them.
double left_end(const TextLayout& layout, const TextLine& line) {
    if (line.glyph_count == 0) return line.x;
    const auto glyphs = std::span(layout.glyphs).subspan(line.first_glyph, line.glyph_count);
    return std::ranges::min(glyphs, {}, &TextGlyph::x).x;
}

// Where the caret at TextLine::end is drawn: after the hanging spaces, or
// before the ellipsis; on the left for a right-to-left paragraph.
double end_x(const TextLayout& layout, const TextLine& line) {
    if (line.ellipsis) {
        const TextGlyph& dots = ellipsis_glyph(layout, line);
        return line.rtl ? dots.x + dots.advance : dots.x;
    }
    return line.rtl ? left_end(layout, line) : right_end(line);
}

Caret at_end(const TextLine& line) {
    return {line.end, line.wrapped ? CaretAffinity::upstream : CaretAffinity::downstream};
}

// The line holding `index` (already at most the last line's end).
std::size_t line_of(const TextLayout& layout, std::size_t index, CaretAffinity affinity) {
    const auto& lines = layout.lines;
    const auto after = std::upper_bound(lines.begin(), lines.end(), index,
                                        [](std::size_t i, const TextLine& line) { return i < line.begin; });
    std::size_t n = after == lines.begin() ? 0 : static_cast<std::size_t>(after - lines.begin()) - 1;
    if (affinity == CaretAffinity::upstream && n > 0 && lines[n].begin == index && lines[n - 1].wrapped) --n;
    return n;
}

// The caret stop at or before `index` on `line`.
std::size_t snap_in_line(const TextLayout& layout, const TextLine& line, std::size_t index) {
    if (index >= line.end) return line.end;
    const auto glyphs = text_glyphs(layout, line);
    const auto after = std::upper_bound(glyphs.begin(), glyphs.end(), index,
                                        [](std::size_t i, const TextGlyph& g) { return i < g.cluster; });
    return after == glyphs.begin() ? line.begin : std::max<std::size_t>(line.begin, (after - 1)->cluster);
}

struct Located {
    std::size_t line;
    std::size_t index;  // a caret stop of that line
};

Located locate(const TextLayout& layout, Caret caret) {
    const std::size_t index = std::min(caret.index, layout.lines.back().end);
    const std::size_t n = line_of(layout, index, caret.affinity);
    return {n, snap_in_line(layout, layout.lines[n], index)};
}

// A cluster of a visual line: its caret stops and what it covers.
struct ClusterSpan {
    std::size_t index = 0;        // its first byte: the stop before it
    std::size_t next = 0;         // the stop after it: the next cluster's, or the line's end
    double left = 0, right = 0;   // its glyphs' visual extent
    bool rtl = false;             // an odd level: the caret before it is at its right
    double caret_x() const { return rtl ? right : left; }
};

// The cluster whose first glyph is glyphs[k]; k moves on to the next one's.
ClusterSpan next_cluster(const TextLine& line, std::span<const TextGlyph> glyphs, std::size_t& k) {
    const TextGlyph& first = glyphs[k];
    ClusterSpan c{first.cluster, line.end, first.x, first.x + first.advance, (first.level & 1) != 0};
    for (++k; k < glyphs.size() && glyphs[k].cluster == first.cluster; ++k) {
        c.left = std::min(c.left, glyphs[k].x);
        c.right = std::max(c.right, glyphs[k].x + glyphs[k].advance);
    }
    if (k < glyphs.size()) c.next = glyphs[k].cluster;
    return c;
}

// The first of a line's text glyphs whose cluster is at or after `index`.
std::size_t first_glyph_at(std::span<const TextGlyph> glyphs, std::size_t index) {
    const auto at = std::lower_bound(glyphs.begin(), glyphs.end(), index,
                                     [](const TextGlyph& g, std::size_t i) { return g.cluster < i; });
    return static_cast<std::size_t>(at - glyphs.begin());
}

// x of a caret stop on its line.
double stop_x(const TextLayout& layout, const TextLine& line, std::size_t index) {
    if (index >= line.end) return end_x(layout, line);
    const auto glyphs = text_glyphs(layout, line);
    std::size_t k = first_glyph_at(glyphs, index);
    if (k == glyphs.size()) return end_x(layout, line);
    return is_visual(line) ? next_cluster(line, glyphs, k).caret_x() : glyphs[k].x;
}

// The first stop after `index` within `line`.
std::size_t next_in_line(const TextLayout& layout, const TextLine& line, std::size_t index) {
    const auto glyphs = text_glyphs(layout, line);
    const auto after = std::upper_bound(glyphs.begin(), glyphs.end(), index,
                                        [](std::size_t i, const TextGlyph& g) { return i < g.cluster; });
    return after == glyphs.end() ? line.end : after->cluster;
}

// The last stop before `index` within `line`.
std::size_t previous_in_line(const TextLayout& layout, const TextLine& line, std::size_t index) {
    const auto glyphs = text_glyphs(layout, line);
    const auto at = std::lower_bound(glyphs.begin(), glyphs.end(), index,
                                     [](const TextGlyph& g, std::size_t i) { return g.cluster < i; });
    return at == glyphs.begin() ? line.begin : std::max<std::size_t>(line.begin, (at - 1)->cluster);
}

// Stop-to-stop steps by index; at a soft wrap the index is one stop.
std::size_t next_stop(const TextLayout& layout, std::size_t index) {
    const std::size_t n = line_of(layout, index, CaretAffinity::downstream);
    const TextLine& line = layout.lines[n];
    if (index < line.end) return next_in_line(layout, line, index);
    return n + 1 < layout.lines.size() ? layout.lines[n + 1].begin : index;
}

std::size_t previous_stop(const TextLayout& layout, std::size_t index) {
    const std::size_t n = line_of(layout, index, CaretAffinity::downstream);
    const TextLine& line = layout.lines[n];
    if (index > line.begin) return previous_in_line(layout, line, index);
    if (n == 0) return index;
    const TextLine& above = layout.lines[n - 1];
    return above.wrapped ? previous_in_line(layout, above, index) : above.end;
}

// The caret for `x` on cluster `c`, by the half it is in: the left half of
// a left-to-right cluster, or the right half of a right-to-left one, is
// before it.
Caret hit_cluster(const TextLine& line, const ClusterSpan& c, double x) {
    if ((x < (c.left + c.right) / 2) != c.rtl) return {c.index};
    return c.next >= line.end ? at_end(line) : Caret{c.next};
}

// hit_line() on a visual line: a scan, as x does not follow the clusters.
Caret hit_visual_line(const TextLayout& layout, const TextLine& line, double x) {
    double leftmost = std::numeric_limits<double>::infinity();
    double rightmost = -leftmost;
    if (line.ellipsis) {
        const TextGlyph& dots = ellipsis_glyph(layout, line);
        if (x >= dots.x && x < dots.x + dots.advance) return at_end(line);
        leftmost = dots.x;
        rightmost = dots.x + dots.advance;
    }
    const auto glyphs = text_glyphs(layout, line);
    // A point where a caret is drawn gives that caret: at a direction
    // boundary the cluster under x can be the other run's, whose nearer
    // half names a stop drawn elsewhere (found by fuzz_text_layout).
    const double tolerance = 1e-9 * (1 + std::fabs(x));
    if (std::fabs(end_x(layout, line) - x) <= tolerance) return at_end(line);
    for (std::size_t k = 0; k < glyphs.size();) {
        const ClusterSpan c = next_cluster(line, glyphs, k);
        if (std::fabs(c.caret_x() - x) <= tolerance) return {c.index};
    }
    double nearest_distance = std::numeric_limits<double>::infinity();
    ClusterSpan nearest;
    for (std::size_t k = 0; k < glyphs.size();) {
        const ClusterSpan c = next_cluster(line, glyphs, k);
        if (x >= c.left && x < c.right) return hit_cluster(line, c, x);
        leftmost = std::min(leftmost, c.left);
        rightmost = std::max(rightmost, c.right);
        const double distance = x < c.left ? c.left - x : x - c.right;
        if (distance < nearest_distance) {
            nearest_distance = distance;
            nearest = c;
        }
    }
    // Past either end: the paragraph's start on its start side, its end on
    // the other; in a gap between clusters (none in a layout's own lines),
    // the nearer cluster.
    if (x < leftmost) return line.rtl ? at_end(line) : Caret{line.begin};
    if (x >= rightmost) return line.rtl ? Caret{line.begin} : at_end(line);
    return hit_cluster(line, nearest, x);
}

// The caret nearest `x` on line `n`.
Caret hit_line(const TextLayout& layout, std::size_t n, double x) {
    const TextLine& line = layout.lines[n];
    if (is_visual(line)) return hit_visual_line(layout, line, x);
    const double line_end = end_x(layout, line);
    if (x >= line_end) return at_end(line);
    const auto glyphs = text_glyphs(layout, line);
    const auto after = std::upper_bound(glyphs.begin(), glyphs.end(), x,
                                        [](double px, const TextGlyph& g) { return px < g.x; });
    if (after == glyphs.begin()) return {line.begin};
    // The cluster under x spans its first glyph's origin to the next cluster's.
    auto first = after - 1;
    const std::uint32_t cluster = first->cluster;
    while (first != glyphs.begin() && (first - 1)->cluster == cluster) --first;
    auto next = after;
    while (next != glyphs.end() && next->cluster == cluster) ++next;
    const double right = next == glyphs.end() ? line_end : next->x;
    if (x < (first->x + right) / 2) return {cluster};
    if (next == glyphs.end()) return at_end(line);
    return {next->cluster};
}

// Gaps this small between two selected pieces are rounding (positions summed
// in a different order), not unselected text: the pieces are one rectangle.
constexpr double touching_px = 1e-6;

// selection_rects() for visual line `n`: the selected clusters [from, to)
// (caret stops), plus what the selection covers past the line's end; one
// rectangle per maximal visual run, left to right.
void visual_selection(const TextLayout& layout, std::size_t n, std::size_t from, std::size_t to, bool past_end,
                      std::vector<TextRect>& out) {
    const TextLine& line = layout.lines[n];
    const std::size_t first_rect = out.size();
    const auto add = [&](double left, double right) {
        if (right > left) out.push_back({left, line.top, right - left, layout.line_height});
    };
    const auto glyphs = text_glyphs(layout, line);
    for (std::size_t k = first_glyph_at(glyphs, from); k < glyphs.size();) {
        const ClusterSpan c = next_cluster(line, glyphs, k);
        if (c.index >= to) break;
        add(c.left, c.right);
    }
    if (past_end) {
        if (line.ellipsis) {
            const TextGlyph& dots = ellipsis_glyph(layout, line);
            add(dots.x, dots.x + dots.advance);
        }
        if (n + 1 < layout.lines.size() && !line.wrapped) {  // the hard break, on the paragraph's end side
            if (line.rtl) {
                const double left = left_end(layout, line);
                add(left - layout.break_width, left);
            } else {
                add(right_end(line), right_end(line) + layout.break_width);
            }
        }
    }
    if (out.size() - first_rect < 2) return;
    const auto pieces = out.begin() + static_cast<std::ptrdiff_t>(first_rect);
    std::sort(pieces, out.end(), [](const TextRect& p, const TextRect& q) { return p.x < q.x; });
    auto merged = pieces;
    for (auto p = pieces + 1; p != out.end(); ++p) {
        if (p->x <= merged->x + merged->width + touching_px) {
            merged->width = std::max(merged->width, p->x + p->width - merged->x);
        } else {
            *++merged = *p;
        }
    }
    out.erase(merged + 1, out.end());
}

// The stop of visual `line` nearest to the caret at stop `from` strictly on
// its left (or right), if any; of stops drawn at the same x, the one
// nearest `from` in the text.
std::optional<Caret> visual_neighbour(const TextLayout& layout, const TextLine& line, std::size_t from, bool left) {
    const double x = stop_x(layout, line, from);
    std::optional<std::size_t> best;
    double best_x = 0;
    const auto distance = [from](std::size_t stop) { return stop > from ? stop - from : from - stop; };
    const auto consider = [&](std::size_t stop, double stop_at) {
        if (left ? stop_at >= x : stop_at <= x) return;
        if (!best || (left ? stop_at > best_x : stop_at < best_x) ||
            (stop_at == best_x && distance(stop) < distance(*best))) {
            best = stop;
            best_x = stop_at;
        }
    };
    const auto glyphs = text_glyphs(layout, line);
    for (std::size_t k = 0; k < glyphs.size();) {
        const ClusterSpan c = next_cluster(line, glyphs, k);
        consider(c.index, c.caret_x());
    }
    consider(line.end, end_x(layout, line));
    if (!best) return std::nullopt;
    return *best >= line.end ? at_end(line) : Caret{*best};
}

// caret_visual_left/right: to the adjacent stop on a visual line; past the
// line's visual end, by its paragraph's direction, on to the next line's
// start or back to the previous line's end; elsewhere as caret_left/right.
Caret visual_step(const TextLayout& layout, Caret caret, bool left) {
    const Located at = locate(layout, caret);
    const TextLine& line = layout.lines[at.line];
    if (!is_visual(line)) return {left ? previous_stop(layout, at.index) : next_stop(layout, at.index)};
    if (const auto to = visual_neighbour(layout, line, at.index, left)) return *to;
    const bool forward = left == line.rtl;
    if (forward && at.line + 1 < layout.lines.size()) return {layout.lines[at.line + 1].begin};
    if (!forward && at.line > 0) return at_end(layout.lines[at.line - 1]);
    return at.index >= line.end ? at_end(line) : Caret{at.index};  // at an end of the text: it stays
}

bool is_separator(char32_t c) {
    if (c < 0x80) {
        const bool alnum = (c >= U'0' && c <= U'9') || (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z');
        return !alnum && c != U'_';
    }
    return (c >= 0xA0 && c <= 0xBF) || c == 0xD7 || c == 0xF7 || (c >= 0x2000 && c <= 0x206F) ||
           (c >= 0x3000 && c <= 0x303F) || c == replacement_character;
}

// Whether the cluster starting at stop `index` belongs to a word. A line's
// end is a line break or the end of the text (or of what truncation left).
bool word_at(const TextLayout& layout, std::string_view text, std::size_t index) {
    const TextLine& line = layout.lines[line_of(layout, index, CaretAffinity::downstream)];
    if (index >= line.end || index >= text.size()) return false;
    return !is_separator(decode_utf8_step(text, index).code_point);
}

}  // namespace

bool is_word_code_point(char32_t c) { return !is_separator(c); }

Result<Caret> hit_test(const TextLayout& layout, double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) {
        return make_error(ErrorCode::invalid_argument, "a hit-test point must have finite coordinates");
    }
    if (layout.lines.empty()) return Caret{};
    std::size_t n = 0;
    if (y > 0 && layout.line_height > 0) {
        const double row = std::floor(y / layout.line_height);
        n = row >= static_cast<double>(layout.lines.size()) ? layout.lines.size() - 1 : static_cast<std::size_t>(row);
    }
    return hit_line(layout, n, x);
}

std::size_t caret_line(const TextLayout& layout, Caret caret) {
    if (layout.lines.empty()) return 0;
    return locate(layout, caret).line;
}

CaretRect caret_rect(const TextLayout& layout, Caret caret) {
    if (layout.lines.empty()) return {};
    const Located at = locate(layout, caret);
    const TextLine& line = layout.lines[at.line];
    return {stop_x(layout, line, at.index), line.top, layout.line_height, at.line};
}

void selection_rects(const TextLayout& layout, std::size_t a, std::size_t b, std::vector<TextRect>& out) {
    out.clear();
    if (layout.lines.empty()) return;
    const std::size_t lo = std::min({a, b, layout.text_size});
    const std::size_t hi = std::min(std::max(a, b), layout.text_size);
    if (lo >= hi) return;
    const auto& lines = layout.lines;
    for (std::size_t n = line_of(layout, std::min(lo, lines.back().end), CaretAffinity::downstream);
         n < lines.size() && lines[n].begin < hi; ++n) {
        const TextLine& line = lines[n];
        const std::size_t start = std::max(lo, line.begin);
        if (is_visual(line)) {
            const std::size_t to = hi > line.end ? line.end : snap_in_line(layout, line, hi);
            visual_selection(layout, n, snap_in_line(layout, line, start), to, hi > line.end, out);
            continue;
        }
        const double x0 = start >= line.end ? end_x(layout, line) : stop_x(layout, line, snap_in_line(layout, line, start));
        double x1 = 0;
        if (hi > line.end) {
            const bool hard_break = n + 1 < lines.size() && !line.wrapped;
            x1 = right_end(line) + (hard_break ? layout.break_width : 0.0);
        } else {
            x1 = stop_x(layout, line, snap_in_line(layout, line, hi));
        }
        if (x1 > x0) out.push_back({x0, line.top, x1 - x0, layout.line_height});
    }
}

Caret caret_left(const TextLayout& layout, Caret caret) {
    if (layout.lines.empty()) return {};
    return {previous_stop(layout, locate(layout, caret).index)};
}

Caret caret_right(const TextLayout& layout, Caret caret) {
    if (layout.lines.empty()) return {};
    return {next_stop(layout, locate(layout, caret).index)};
}

Caret caret_visual_left(const TextLayout& layout, Caret caret) {
    if (layout.lines.empty()) return {};
    return visual_step(layout, caret, true);
}

Caret caret_visual_right(const TextLayout& layout, Caret caret) {
    if (layout.lines.empty()) return {};
    return visual_step(layout, caret, false);
}

Caret caret_word_left(const TextLayout& layout, std::string_view text, Caret caret) {
    if (layout.lines.empty()) return {};
    std::size_t index = locate(layout, caret).index;
    for (const bool word : {false, true}) {  // separators first, then the word
        while (index > 0) {
            const std::size_t previous = previous_stop(layout, index);
            if (previous == index || word_at(layout, text, previous) != word) break;
            index = previous;
        }
    }
    return {index};
}

Caret caret_word_right(const TextLayout& layout, std::string_view text, Caret caret) {
    if (layout.lines.empty()) return {};
    std::size_t index = locate(layout, caret).index;
    for (const bool word : {false, true}) {
        while (word_at(layout, text, index) == word) {
            const std::size_t next = next_stop(layout, index);
            if (next == index) break;
            index = next;
        }
    }
    return {index};
}

Result<Caret> caret_move_lines(const TextLayout& layout, Caret caret, std::ptrdiff_t lines, double goal_x) {
    if (!std::isfinite(goal_x)) {
        return make_error(ErrorCode::invalid_argument, "the goal x of a vertical caret move must be finite");
    }
    if (layout.lines.empty()) return Caret{};
    const auto from = static_cast<std::ptrdiff_t>(caret_line(layout, caret));
    const auto last = static_cast<std::ptrdiff_t>(layout.lines.size()) - 1;
    // Clamp before adding, so no count of lines can overflow.
    if (lines < -from) return Caret{layout.lines.front().begin};
    if (lines > last - from) return at_end(layout.lines.back());
    return hit_line(layout, static_cast<std::size_t>(from + lines), goal_x);
}

Caret caret_home(const TextLayout& layout, Caret caret) {
    if (layout.lines.empty()) return {};
    return {layout.lines[caret_line(layout, caret)].begin};
}

Caret caret_end(const TextLayout& layout, Caret caret) {
    if (layout.lines.empty()) return {};
    return at_end(layout.lines[caret_line(layout, caret)]);
}

}  // namespace lucid
