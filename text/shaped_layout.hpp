// The shaped layout path: what layout_text() does for text that needs
// HarfBuzz (Shaping::full, or Shaping::automatic on text the simple path
// could lay out wrong). Private to text/; the rules are text_layout.hpp's,
// and docs/TEXT.md ("Two paths, one result") says where this path differs:
//  - Paragraphs (text between hard line breaks) get bidi levels by the
//    Unicode Bidirectional Algorithm; the base direction is the first strong
//    character's. TextLine::rtl and TextGlyph::level carry them.
//  - Runs of one level, script and font are shaped by HarfBuzz with the
//    paragraph as context: ligatures, contextual forms, marks placed by
//    their x and y offsets, reordering, mirrored brackets in right-to-left
//    runs. A code point goes to the first font of the chain that has it;
//    marks and joiners the run's font has (or composes) stay in it.
//  - Wrapping breaks at UAX #14 opportunities (Thai and CJK included); a
//    line with none breaks between clusters. A run cut by a line end is
//    shaped again on its own line.
//  - A glyph covering several clusters (a ligature) is followed by an
//    invisible glyph (the font's space, zero advance) per further cluster,
//    at an even share of its advance: every cluster keeps a caret stop.
//  - Each line is reordered visually (L1: trailing spaces take the
//    paragraph's level; L2: runs reversed by level). Glyphs stay in text
//    order in TextLayout::glyphs; x is visual. A right-to-left line's
//    hanging spaces are left of TextLine::x.
//  - A tab reaches the next tab stop: from the line's start in text order
//    while wrapping, from its visual left when placed (the same on a
//    left-to-right line).
#pragma once

#include <string_view>

#include <lucid/text/text_layout.hpp>

namespace lucid {

// Inputs already checked. Fills `out` but for alignment, which is the caller's.
void layout_shaped(TextLayout& out, FontFallback& fonts, std::string_view text, double size_px,
                   const TextLayoutOptions& options);

// Whether Shaping::automatic leaves `text` on the simple path (defined with
// that path, in text_layout.cpp), for tests and benchmarks. Inputs checked.
bool takes_simple_path(FontFallback& fonts, std::string_view text, double size_px, const TextLayoutOptions& options);

}  // namespace lucid
