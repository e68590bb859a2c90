#include <lucid/text/text_hit_test.hpp>

#include <algorithm>
#include <cmath>
#include <span>

#include <lucid/text/utf8.hpp>

namespace lucid {

namespace {

// A line's glyphs that came from the text (the ellipsis left out); their
// clusters never decrease and their x never decreases.
std::span<const TextGlyph> text_glyphs(const TextLayout& layout, const TextLine& line) {
    return {layout.glyphs.data() + line.first_glyph, line.glyph_count - (line.ellipsis ? 1u : 0u)};
}

// Where the caret at TextLine::end is drawn: after the hanging spaces, or
// before the ellipsis.
double end_x(const TextLayout& layout, const TextLine& line) {
    if (line.ellipsis) return layout.glyphs[line.first_glyph + line.glyph_count - 1].x;
    return line.x + line.width + line.hang;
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

// x of a caret stop on its line.
double stop_x(const TextLayout& layout, const TextLine& line, std::size_t index) {
    if (index >= line.end) return end_x(layout, line);
    const auto glyphs = text_glyphs(layout, line);
    const auto at = std::lower_bound(glyphs.begin(), glyphs.end(), index,
                                     [](const TextGlyph& g, std::size_t i) { return g.cluster < i; });
    return at == glyphs.end() ? end_x(layout, line) : at->x;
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

// The caret nearest `x` on line `n`.
Caret hit_line(const TextLayout& layout, std::size_t n, double x) {
    const TextLine& line = layout.lines[n];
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
        const double x0 = start >= line.end ? end_x(layout, line) : stop_x(layout, line, snap_in_line(layout, line, start));
        double x1 = 0;
        if (hi > line.end) {
            const bool hard_break = n + 1 < lines.size() && !line.wrapped;
            x1 = line.x + line.width + line.hang + (hard_break ? layout.break_width : 0.0);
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
