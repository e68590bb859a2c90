// Multi-line text layout: UTF-8 in, plain data out. The result holds lines
// and positioned glyphs in pixels relative to the layout origin (x right,
// y down), in double precision, and stays valid until the text, the fonts,
// the size or the options change; nothing in it points into the text.
// Placing a layout anywhere is the consumer's job (origin + glyph.x), so its
// relative positions are the same at an origin of 0 or 1e9.
//
// The rules:
//  - Decoding: invalid UTF-8 becomes U+FFFD (lucid/text/utf8.hpp), one per
//    maximal invalid subpart; byte offsets always refer to the input.
//  - Clusters: a base code point and the code points extending it (U+0300-
//    036F, U+1AB0-1AFF, U+1DC0-1DFF, U+20D0-20FF, U+FE20-FE2F, variation
//    selectors, ZWJ, and whatever follows a ZWJ) are one cluster: lines never
//    break inside one and the caret never enters one. Each code point gets
//    one glyph from the FontFallback; a ZWJ or variation selector that no
//    font of the chain covers inside a cluster gets none (not a .notdef box).
//  - Line breaks: \n, \r\n, a lone \r, U+2028 and U+2029 end a line. Text
//    ending with one has a last, empty line (where the caret goes next).
//  - Wrapping (wrap && max_width): greedy. Break opportunities are after a
//    run of spaces/tabs and after a hyphen (U+002D, U+2010) that follows a
//    non-space cluster on the same line. A line ends at the last opportunity
//    before the first non-space cluster whose right edge (pen after its
//    advance) exceeds max_width; a line with no opportunity breaks before
//    that cluster, unless it is the line's first cluster, which stays (and
//    overflows). Kerning with a glyph on the next line is dropped.
//  - Whitespace: spaces and tabs never cause a wrap or an ellipsis. Those
//    before a soft wrap hang: they are laid out and keep their bytes
//    (TextLine::end is after them, so the caret can sit after them), but
//    they are not in TextLine::width, only in TextLine::hang, and alignment
//    ignores them. Spaces before a hard break or the end of the text count
//    in the width as far as they fit in max_width; the rest hang the same
//    way (so a space typed at the end of a full line never moves it).
//  - Tabs: the pen moves to the next multiple of the tab width (from the
//    line start, before alignment) strictly right of the pen. A tab is one
//    glyph: the space glyph, with the tab's advance.
//  - Kerning: Font::kerning_units (the advance adjustment) between
//    consecutive glyphs of the same font on the same line; none across
//    fonts, tabs or line ends.
//  - Vertical: every line is line_height tall; line i's box starts at
//    y = i * line_height; the baseline sits half the leading (line_height
//    minus the primary font's ascent + descent) below the top plus the
//    primary's ascent, as in CSS. TextLine::ascent/descent are the largest
//    of the primary's and those of fallback fonts used on the line, for ink
//    bounds only: they never move a line.
//  - Truncation: max_lines drops every line after the last allowed one. With
//    ellipsis, the last visible line then ends in "…" (U+2026 through the
//    fallback chain: .notdef if no font has it) and is cut at a cluster so
//    that text plus ellipsis fit max_width (unbounded without max_width);
//    spaces before the ellipsis are dropped. Without wrapping, ellipsis
//    also cuts every line wider than max_width (one per line, not only the
//    last). If not even the ellipsis fits, the line shows only the ellipsis.
//    Cut text belongs to no line; TextLayout::truncated says it happened.
//  - Alignment: within max_width, or within the widest line without it.
//    A line wider than that box starts at x = 0 whatever the alignment.
//  - Shaping (TextLayoutOptions::shaping, docs/TEXT.md): the rules above
//    are the simple path's, one glyph per code point. Text that needs more
//    (Arabic, Indic scripts, ligatures, marks, right-to-left runs) is
//    shaped by HarfBuzz, put in visual order by the Unicode Bidirectional
//    Algorithm and wrapped at UAX #14 opportunities, with the same rules
//    for tabs, spaces, truncation and alignment; glyphs stay in text order
//    with visual x. Shaping::automatic keeps the simple path only where its
//    output is HarfBuzz's.
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <lucid/text/font_fallback.hpp>

namespace lucid {

// start and end follow each paragraph's direction (Unicode Bidirectional
// Algorithm): start is left for a left-to-right paragraph, right for a
// right-to-left one, as CSS's text-align: start.
enum class TextAlign : std::uint8_t { left, center, right, start, end };

// How runs are shaped (docs/TEXT.md, "Two paths, one result"):
//  - automatic: HarfBuzz shapes every paragraph whose output the simple path
//    could get wrong (a script that joins, reorders or stacks marks, a
//    right-to-left run, a glyph that the font's substitutions could change);
//    the rest take the simple path, whose output is then identical.
//  - full: HarfBuzz shapes everything.
//  - simple: one glyph per code point, pair kerning, text order: the old path,
//    for comparisons only (wrong for Arabic, Devanagari, ligatures...).
enum class Shaping : std::uint8_t { automatic, full, simple };

enum class TabUnit : std::uint8_t {
    spaces,  // multiples of the space advance (U+0020 through the fallback chain)
    px,
};

struct TabWidth {
    double value = 4;  // > 0
    TabUnit unit = TabUnit::spaces;
    bool operator==(const TabWidth&) const = default;
};

struct TextLayoutOptions {
    std::optional<double> max_width;   // px >= 0: wrap width, alignment box, ellipsis width
    bool wrap = true;                  // wrap at max_width; false: lines break only at newlines
    TextAlign align = TextAlign::start;
    double line_height = 0;            // px; 0: (ascent + descent + line gap) of the primary font (when that
                                       // is not positive, its positive parts; when none is, the size)
    TabWidth tab{};
    std::uint32_t max_lines = 0;       // 0: no limit
    bool ellipsis = false;             // end truncated lines with "…" (see the rules above)
    bool kerning = true;
    Shaping shaping = Shaping::automatic;
    bool operator==(const TextLayoutOptions&) const = default;
};

struct TextGlyph {                // 40 bytes
    double x = 0;                 // glyph origin (pen position)
    double y = 0;                 // its line's baseline
    double advance = 0;           // to the next glyph's origin on the line: hmtx advance plus the
                                  // kerning with that glyph (the last glyph of a line: hmtx only)
    std::uint32_t cluster = 0;    // byte offset of the cluster it belongs to (ellipsis: TextLine::end)
    GlyphId glyph = 0;            // in the chain's font `font`
    std::uint8_t font = 0;        // index into the FontFallback
    std::uint8_t level = 0;       // bidi embedding level: odd for a right-to-left run
};

struct TextLine {
    std::size_t begin = 0;          // byte offset of the line's first cluster
    std::size_t end = 0;            // after its text, hanging spaces included, before the line break
    std::uint32_t first_glyph = 0;  // its glyphs: TextLayout::glyphs[first_glyph, + glyph_count)
    std::uint32_t glyph_count = 0;  // the ellipsis included
    bool ellipsis = false;          // its last glyph is the ellipsis, not text
    bool wrapped = false;           // a soft wrap ends it: the next line begins at `end`
    bool rtl = false;               // its paragraph's base direction is right-to-left
    bool bidi = false;              // some glyph has level > 0: x does not follow text order
    double x = 0;                   // left edge, after alignment
    double top = 0;                 // top of the line box (TextLayout::line_height tall)
    double baseline = 0;
    double width = 0;               // advance width, hanging spaces excluded, ellipsis included
    double hang = 0;                // width of the hanging spaces after `width`
    double ascent = 0;              // above the baseline: primary and fallback fonts used on the line
    double descent = 0;             // below the baseline, positive
};

struct TextLayout {
    std::vector<TextLine> lines;    // never empty: empty text has one empty line
    std::vector<TextGlyph> glyphs;  // line by line, in text order
    double width = 0;               // the widest TextLine::width
    double height = 0;              // lines.size() * line_height
    double line_height = 0;
    double break_width = 0;         // how wide a selected line break is drawn: the space advance
    std::size_t text_size = 0;      // bytes in the text it was made from
    bool truncated = false;         // max_lines or the ellipsis cut text off
};

struct TextSize {
    double width = 0;               // as TextLayout::width
    double height = 0;              // as TextLayout::height
    std::size_t lines = 0;
};

// Longest text accepted (byte offsets are stored in 32 bits).
inline constexpr std::size_t max_layout_text_bytes = 0xFFFFFFFFu;

// Largest line height (px) and tab width (px or spaces) accepted: any count
// of lines or tabs times this stays finite, so no position becomes infinite
// (a line height of DBL_MAX made every line after the first start at inf).
inline constexpr double max_layout_step = 1 << 24;

// invalid_argument with a sentence for a NaN, infinite or negative width or
// line height, or a tab width that is not a positive finite number, or a
// line height or tab width above max_layout_step.
LUCID_API Status check_text_layout_options(const TextLayoutOptions& options);

// Cluster boundaries of raw text by the rules above, for editing text that
// has no layout yet; a line break (\r\n included) is one unit. Offsets past
// the text clamp to its end. next: the first boundary after `pos`;
// previous: the last one before it; is: whether `pos` is one (0 and the
// end are; past the end is not).
LUCID_API std::size_t next_cluster_boundary(std::string_view text, std::size_t pos);
LUCID_API std::size_t previous_cluster_boundary(std::string_view text, std::size_t pos);
LUCID_API bool is_cluster_boundary(std::string_view text, std::size_t pos);
// Bytes of the line break (\n, \r\n, \r, U+2028, U+2029) at `pos`; 0 for none.
LUCID_API std::size_t line_break_at(std::string_view text, std::size_t pos);

// Lays out `text` into `out`, reusing its vectors' storage (no allocation
// once they are large enough). On error `out` is cleared (it has no lines).
LUCID_API Status layout_text(TextLayout& out, FontFallback& fonts, std::string_view text, double size_px,
                   const TextLayoutOptions& options = {});
LUCID_API Result<TextLayout> layout_text(FontFallback& fonts, std::string_view text, double size_px,
                               const TextLayoutOptions& options = {});

// The lines layout_text() would produce and its line height, without their
// glyphs (first_glyph and glyph_count still count the glyphs before and in
// each line): for indexing the lines of a long text (TextLineIndex). On
// error `lines` is empty.
LUCID_API Status layout_text_lines(std::vector<TextLine>& lines, double& line_height, FontFallback& fonts,
                                   std::string_view text, double size_px, const TextLayoutOptions& options = {});

// The size layout_text() would produce, without storing glyphs or lines:
// it allocates nothing beyond the fallback chain's cache.
LUCID_API Result<TextSize> measure_text(FontFallback& fonts, std::string_view text, double size_px,
                              const TextLayoutOptions& options = {});

}  // namespace lucid
