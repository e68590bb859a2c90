// Text layout and hit testing's fuzz entry point, over DejaVu Sans (Debian's
// fonts-dejavu-core). The first four bytes are options (width, wrapping,
// ellipsis, alignment, tabs, line limit, size), the rest is the text: any
// bytes, invalid UTF-8 included.
//
// Checked: UTF-8 repair and cluster boundaries agree with decoding; lines
// cover the text in order on code point boundaries; a wrapped line fits its
// width unless it holds a single unbreakable cluster (or only the
// ellipsis); every invalid sequence is drawn as U+FFFD; measure_text agrees
// with layout_text; hit tests give caret stops on boundaries, and a caret
// hit at its own drawn position comes back to that position; cluster and
// word movement walk the text in order and stay on boundaries.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/text/font.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/text_hit_test.hpp>
#include <lucid/text/text_layout.hpp>
#include <lucid/text/utf8.hpp>

#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace lucid;

constexpr std::size_t max_text_bytes = 2048;
constexpr double eps = 1e-6;
constexpr double sizes_px[] = {13, 9.5, 16, 24};

FontFallback& chain() {
    static FontFallback* c = [] {
        auto font = Font::load_file(std::string(LUCID_DEJAVU_DIR) + "/DejaVuSans.ttf");
        if (!font) {
            std::fprintf(stderr, "fuzz_text_layout: %s\n", font.error().message.c_str());
            std::abort();
        }
        auto chain = FontFallback::create({new Font(std::move(font).value())});
        LUCID_REQUIRE(chain.ok());
        return new FontFallback(std::move(chain).value());
    }();
    return *c;
}

// Code point starts as decoding walks the text (invalid subparts included),
// and how many of them decode to U+FFFD.
struct Steps {
    std::vector<bool> start;  // text.size() + 1 entries; the end is a start
    std::size_t replacements = 0;
};

Steps decode_steps(std::string_view text) {
    Steps s;
    s.start.assign(text.size() + 1, false);
    for (std::size_t i = 0; i < text.size();) {
        s.start[i] = true;
        const Utf8Step step = decode_utf8_step(text, i);
        LUCID_REQUIRE(step.length >= 1 && i + step.length <= text.size());
        LUCID_REQUIRE(step.valid || step.code_point == replacement_character);
        s.replacements += step.code_point == replacement_character;
        i += step.length;
    }
    s.start[text.size()] = true;
    return s;
}

void check_utf8(std::string_view text, const Steps& steps) {
    const std::string repaired = repair_utf8(text);
    LUCID_REQUIRE(!find_invalid_utf8(repaired));
    LUCID_REQUIRE(decode_utf8(repaired) == decode_utf8(text));
    if (!find_invalid_utf8(text)) LUCID_REQUIRE(repaired == text);
    std::string encoded;
    for (char32_t c : decode_utf8(text)) append_utf8(encoded, c);
    LUCID_REQUIRE(encoded == repaired);
    // Cluster boundaries, forwards and backwards, are code point starts.
    std::size_t forward = 0, steps_taken = 0;
    for (std::size_t p = 0; p < text.size(); ++steps_taken) {
        const std::size_t next = next_cluster_boundary(text, p);
        LUCID_REQUIRE(next > p && next <= text.size() && steps.start[next]);
        LUCID_REQUIRE(is_cluster_boundary(text, next));
        LUCID_REQUIRE(previous_cluster_boundary(text, next) == p);
        p = next;
        forward = p;
    }
    LUCID_REQUIRE(forward == text.size() && steps_taken <= text.size());
    LUCID_REQUIRE(next_cluster_boundary(text, text.size() + 5) == text.size());
}

// A caret stop: a boundary of the text the layout may put a caret on.
bool caret_stop(const Steps& steps, const TextLayout& layout, std::size_t index) {
    return index <= layout.text_size && steps.start[index];
}

void check_layout(std::string_view text, const Steps& steps, const TextLayout& layout, const TextLayoutOptions& o) {
    LUCID_REQUIRE(!layout.lines.empty());
    LUCID_REQUIRE(layout.text_size == text.size());
    LUCID_REQUIRE(std::isfinite(layout.width) && std::isfinite(layout.height) && layout.line_height > 0);
    LUCID_REQUIRE(std::fabs(layout.height - layout.lines.size() * layout.line_height) <= eps * (1 + layout.height));
    if (o.max_lines) LUCID_REQUIRE(layout.lines.size() <= o.max_lines);
    const GlyphId replacement = chain().resolve(replacement_character).glyph;
    double widest = 0;
    std::size_t glyph_at = 0, previous_end = 0, replacements = 0;
    for (std::size_t i = 0; i < layout.lines.size(); ++i) {
        const TextLine& line = layout.lines[i];
        LUCID_REQUIRE(line.begin <= line.end && line.end <= text.size());
        LUCID_REQUIRE(steps.start[line.begin] && steps.start[line.end]);
        LUCID_REQUIRE(i == 0 ? line.begin == 0 : line.begin >= previous_end);
        if (i > 0 && layout.lines[i - 1].wrapped) LUCID_REQUIRE(line.begin == previous_end);
        previous_end = line.end;
        LUCID_REQUIRE(line.first_glyph == glyph_at);
        glyph_at += line.glyph_count;
        LUCID_REQUIRE(glyph_at <= layout.glyphs.size());
        LUCID_REQUIRE(std::isfinite(line.x) && std::isfinite(line.width) && std::isfinite(line.hang));
        LUCID_REQUIRE(line.width >= -eps && line.hang >= -eps);
        LUCID_REQUIRE(std::fabs(line.top - i * layout.line_height) <= eps * (1 + line.top));
        LUCID_REQUIRE(std::isfinite(line.baseline) && std::isfinite(line.ascent) && std::isfinite(line.descent));
        widest = std::max(widest, line.width);
        if (line.ellipsis) LUCID_REQUIRE(line.glyph_count >= 1);
        // Clusters of the line that are not spaces or tabs.
        std::set<std::uint32_t> clusters;
        for (std::uint32_t g = line.first_glyph; g < line.first_glyph + line.glyph_count; ++g) {
            const TextGlyph& tg = layout.glyphs[g];
            LUCID_REQUIRE(std::isfinite(tg.x) && std::isfinite(tg.y) && std::isfinite(tg.advance));
            LUCID_REQUIRE(tg.font == 0);
            const bool is_ellipsis = line.ellipsis && g + 1 == line.first_glyph + line.glyph_count;
            if (is_ellipsis) {
                LUCID_REQUIRE(tg.cluster == line.end);
                continue;
            }
            LUCID_REQUIRE(tg.cluster >= line.begin && tg.cluster < std::max(line.end, line.begin + 1));
            LUCID_REQUIRE(tg.cluster < text.size() && steps.start[tg.cluster]);
            if (text[tg.cluster] != ' ' && text[tg.cluster] != '\t') clusters.insert(tg.cluster);
            replacements += tg.glyph == replacement;
        }
        if (o.max_width) {
            const bool only_one = clusters.size() <= 1;
            const bool fits = line.width <= *o.max_width + eps;
            if (o.wrap) LUCID_REQUIRE(fits || only_one || (line.ellipsis && line.glyph_count == 1));
            if (!o.wrap && o.ellipsis) LUCID_REQUIRE(fits || (line.ellipsis && line.glyph_count == 1));
        }
    }
    LUCID_REQUIRE(glyph_at == layout.glyphs.size());
    LUCID_REQUIRE(std::fabs(widest - layout.width) <= eps * (1 + widest));
    // Nothing cut off: every code point that decodes to U+FFFD is drawn as
    // DejaVu's replacement glyph (no other code point maps to it).
    if (!layout.truncated) LUCID_REQUIRE(replacements == steps.replacements);
    if (!o.max_lines && !(o.ellipsis && o.max_width && !o.wrap)) LUCID_REQUIRE(!layout.truncated);
}

void check_carets(std::string_view text, const Steps& steps, const TextLayout& layout, fuzz::Bytes& bytes) {
    const double w = std::max(layout.width, 1.0), h = std::max(layout.height, 1.0);
    for (int i = 0; i < 6; ++i) {
        const double x = (bytes.u8() / 200.0 - 0.1) * w, y = (bytes.u8() / 200.0 - 0.1) * h;
        auto caret = hit_test(layout, x, y);
        LUCID_REQUIRE(caret.ok());
        LUCID_REQUIRE(caret_stop(steps, layout, caret->index));
        const CaretRect r = caret_rect(layout, *caret);
        LUCID_REQUIRE(std::isfinite(r.x) && std::isfinite(r.top) && r.line < layout.lines.size());
        LUCID_REQUIRE(r.line == caret_line(layout, *caret));
        // Hitting the caret where it is drawn finds a caret drawn there.
        auto again = hit_test(layout, r.x, r.top + r.height / 2);
        LUCID_REQUIRE(again.ok());
        const CaretRect r2 = caret_rect(layout, *again);
        LUCID_REQUIRE(r2.line == r.line && std::fabs(r2.x - r.x) <= 1e-6 * (1 + std::fabs(r.x)));
        for (int lines : {-1, 1, 3}) {
            auto moved = caret_move_lines(layout, *caret, lines, r.x);
            LUCID_REQUIRE(moved.ok() && caret_stop(steps, layout, moved->index));
        }
        LUCID_REQUIRE(caret_stop(steps, layout, caret_home(layout, *caret).index));
        LUCID_REQUIRE(caret_stop(steps, layout, caret_end(layout, *caret).index));
        LUCID_REQUIRE(caret_home(layout, *caret).index <= caret->index);
        LUCID_REQUIRE(caret_end(layout, *caret).index >= caret->index);
    }
    LUCID_REQUIRE(!hit_test(layout, std::nan(""), 0).ok());
    // Cluster and word moves walk the text to its end and back.
    const std::size_t limit = text.size() + layout.lines.size() + 2;
    Caret c{};
    std::size_t moves = 0;
    for (;; ++moves) {
        LUCID_REQUIRE(moves <= limit);
        const Caret next = caret_right(layout, c);
        LUCID_REQUIRE(caret_stop(steps, layout, next.index));
        if (next.index == c.index) break;
        LUCID_REQUIRE(next.index > c.index);
        c = next;
    }
    for (moves = 0;; ++moves) {
        LUCID_REQUIRE(moves <= limit);
        const Caret prev = caret_left(layout, c);
        LUCID_REQUIRE(caret_stop(steps, layout, prev.index) && prev.index <= c.index);
        if (prev.index == c.index) break;
        c = prev;
    }
    LUCID_REQUIRE(c.index == 0);
    for (moves = 0;; ++moves) {
        LUCID_REQUIRE(moves <= limit);
        const Caret next = caret_word_right(layout, text, c);
        LUCID_REQUIRE(caret_stop(steps, layout, next.index) && next.index >= c.index);
        if (next.index == c.index) break;
        c = next;
    }
    for (moves = 0;; ++moves) {
        LUCID_REQUIRE(moves <= limit);
        const Caret prev = caret_word_left(layout, text, c);
        LUCID_REQUIRE(caret_stop(steps, layout, prev.index) && prev.index <= c.index);
        if (prev.index == c.index) break;
        c = prev;
    }
    std::vector<TextRect> rects;
    selection_rects(layout, 0, text.size(), rects);
    for (const TextRect& r : rects)
        LUCID_REQUIRE(std::isfinite(r.x) && std::isfinite(r.y) && r.width > 0 && r.height > 0 && std::isfinite(r.width));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > max_text_bytes) return 0;
    fuzz::Bytes bytes(data, size);
    const std::uint8_t width = bytes.u8(), flags = bytes.u8(), tab = bytes.u8(), pick = bytes.u8();
    const std::string_view text = bytes.rest();

    TextLayoutOptions o;
    if (width != 0xFF) o.max_width = width * 1.5;
    o.wrap = flags & 1;
    o.ellipsis = flags & 2;
    o.align = static_cast<TextAlign>((flags >> 2) % 3);
    o.kerning = flags & 16;
    o.tab = {1.0 + (tab & 15) * (flags & 32 ? 7.5 : 0.5), flags & 32 ? TabUnit::px : TabUnit::spaces};
    constexpr std::uint32_t line_limits[] = {0, 1, 2, 5};
    o.max_lines = line_limits[flags >> 6];
    o.line_height = (tab >> 4) == 0 ? 0 : (tab >> 4) * 2.0;
    const double size_px = sizes_px[pick % std::size(sizes_px)];
    LUCID_REQUIRE(check_text_layout_options(o).ok());

    const Steps steps = decode_steps(text);
    check_utf8(text, steps);
    auto layout = layout_text(chain(), text, size_px, o);
    LUCID_REQUIRE(layout.ok());
    check_layout(text, steps, *layout, o);
    auto measured = measure_text(chain(), text, size_px, o);
    LUCID_REQUIRE(measured.ok());
    LUCID_REQUIRE(measured->lines == layout->lines.size());
    LUCID_REQUIRE(std::fabs(measured->width - layout->width) <= eps * (1 + layout->width));
    LUCID_REQUIRE(std::fabs(measured->height - layout->height) <= eps * (1 + layout->height));
    fuzz::Bytes points(data, size);  // the text's own bytes pick the hit points
    check_carets(text, steps, *layout, points);
    return 0;
}
