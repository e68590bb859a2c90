// The character rules both layout paths share (text_layout.cpp's simple
// engine and shaped_layout.cpp): clusters, spaces, hyphens, line breaks.
// Private to text/.
#pragma once

#include <cstddef>
#include <limits>
#include <string_view>

#include <lucid/text/utf8.hpp>

namespace lucid::layout_chars {

inline constexpr char32_t zero_width_joiner = 0x200D;
inline constexpr char32_t horizontal_ellipsis = 0x2026;
inline constexpr double unbounded = std::numeric_limits<double>::infinity();

inline bool is_variation_selector(char32_t c) {
    return (c >= 0xFE00 && c <= 0xFE0F) || (c >= 0xE0100 && c <= 0xE01EF);
}

inline bool is_extending(char32_t c) {
    if (c < 0x0300) return false;  // all of ASCII and Latin-1, most text: one test
    return (c >= 0x0300 && c <= 0x036F) || (c >= 0x1AB0 && c <= 0x1AFF) ||
           (c >= 0x1DC0 && c <= 0x1DFF) || (c >= 0x20D0 && c <= 0x20FF) ||
           (c >= 0xFE20 && c <= 0xFE2F) || c == zero_width_joiner || is_variation_selector(c);
}

inline bool is_space(char32_t c) { return c == U' ' || c == U'\t'; }
inline bool is_ascii_alphanumeric(char32_t c) {
    return (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z') || (c >= U'0' && c <= U'9');
}
inline bool is_hyphen(char32_t c) { return c == U'-' || c == 0x2010; }

// Most text is ASCII: skip the call for it.
inline Utf8Step step_at(std::string_view text, std::size_t pos) {
    const auto byte = static_cast<unsigned char>(text[pos]);
    if (byte < 0x80) return {byte, 1, true};
    return decode_utf8_step(text, pos);
}

// Bytes of the line break starting with `step` at `pos`, 0 for none.
inline std::size_t line_break_length(std::string_view text, std::size_t pos, const Utf8Step& step) {
    switch (step.code_point) {
        case U'\n': case 0x2028: case 0x2029: return step.length;
        case U'\r': return pos + 1 < text.size() && text[pos + 1] == '\n' ? 2 : 1;
        default: return 0;
    }
}

// Whether the code point `step` at `pos` belongs to the cluster before it
// (`after_zwj`: the previous code point was a ZWJ). Layout and the public
// cluster-boundary functions share this one rule.
inline bool joins_cluster(std::string_view text, std::size_t pos, const Utf8Step& step, bool after_zwj) {
    return is_extending(step.code_point) ||
           (after_zwj && !is_space(step.code_point) && line_break_length(text, pos, step) == 0);
}

// End of the cluster (or line break) starting at `pos` < text.size().
inline std::size_t cluster_end(std::string_view text, std::size_t pos) {
    Utf8Step step = step_at(text, pos);
    if (const std::size_t length = line_break_length(text, pos, step); length != 0) return pos + length;
    bool joined = step.code_point == zero_width_joiner;
    pos += step.length;
    while (pos < text.size()) {
        step = step_at(text, pos);
        if (!joins_cluster(text, pos, step, joined)) break;
        joined = step.code_point == zero_width_joiner;
        pos += step.length;
    }
    return pos;
}

}  // namespace lucid::layout_chars

namespace lucid::layout_chars {

// Whether the simple path (one glyph per code point, pair kerning, text
// order) may lay `c` out differently from HarfBuzz: anything outside Latin,
// Greek, Cyrillic, punctuation and symbols, and inside them the marks, the
// soft hyphen, the joiners and the bidi controls. Text of only the other
// code points takes the simple path unless its font substitutes
// (ShapingFace::shaping_may_change).
inline bool needs_shaping(char32_t c) {
    if (c < 0x0300) return c == 0x00AD;
    if (c < 0x0370) return true;                          // combining diacritics
    if (c < 0x0530) return c >= 0x0483 && c <= 0x0489;    // Greek, Cyrillic: their combining marks
    if (c < 0x1E00) return true;                          // Armenian, Hebrew, Arabic, Indic, Thai...
    if (c < 0x2000) return false;                         // Latin and Greek extended
    if (c < 0x2070) return (c >= 0x200B && c <= 0x200F) || (c >= 0x2028 && c <= 0x202E) || c >= 0x2060;
    if (c < 0x20D0) return false;                         // super/subscripts, currency
    if (c < 0x2100) return true;                          // combining marks for symbols
    return c >= 0x2C00;                                   // letterlike to misc symbols and arrows: simple
}

}  // namespace lucid::layout_chars

namespace lucid::layout_chars {

// Whether UAX #14 (the shaped path's line breaking) may break differently
// from the simple path's rule (after spaces, after a hyphen that follows a
// non-space) before the cluster whose first code point is `c`. The
// contexts, by the UAX #14 rules that make them differ: punctuation and
// symbols outside ASCII (quotation marks, dashes, NBSP...: their own
// classes); no break before ) ] } ! ? , . ; : / even after spaces (LB13);
// none after an opening bracket and spaces (LB14), or between a quote,
// spaces and a bracket (LB15); a break after | (BA, LB21); none after a
// hyphen before a digit or punctuation (LB25, LB21), but one after a
// hyphen where the simple rule has none (after a space, at a line's
// start); controls (CM). `previous`: the code point before (0 at a line's
// start), `before_spaces`: the last one before the spaces the cluster
// follows (`after_space`), `after_hyphen`: the simple rule breaks here
// after a hyphen.
inline bool breaks_may_differ(char32_t c, char32_t previous, char32_t before_spaces, bool after_space,
                              bool after_hyphen) {
    if (c >= 0x80) {
        return c <= 0xBF || c == 0xD7 || c == 0xF7 || (c >= 0x2B0 && c <= 0x2FF) || c == 0x37E || c == 0x387 ||
               c == 0x482 || (c >= 0x2000 && c <= 0x2BFF);
    }
    if ((c < 0x20 && c != U'\t') || c == 0x7F || c == U'|') return true;
    const bool space = is_space(c);
    if (space) return previous == U'(' || previous == U'[' || previous == U'{';
    if (after_space) {
        for (const char32_t closing : U")]}!?,.;:/") {
            if (c == closing) return true;
        }
        if ((c == U'(' || c == U'[' || c == U'{') && (before_spaces == U'"' || before_spaces == U'\'')) return true;
    }
    const bool letter = (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z');
    return is_hyphen(previous) && (!after_hyphen || !letter);
}

}  // namespace lucid::layout_chars
