// layout_text, layout_text_lines and measure_text share one engine,
// templated on where its output goes (LayoutSink keeps glyphs and lines,
// LineSink only lines, MeasureSink only counts), so neither can drift from
// layout.
//
// [SECTION] Characters: clusters, spaces, hyphens, line breaks
// [SECTION] Sinks
// [SECTION] Engine: lines, then clusters within a line
// [SECTION] Public API: validation, alignment
#include <lucid/text/text_layout.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

#include <lucid/text/utf8.hpp>

#include "text/layout_chars.hpp"
#include "text/layout_metrics.hpp"
#include "text/shaped_layout.hpp"
#include "text/shaping_face.hpp"

namespace lucid {

static_assert(sizeof(TextGlyph) == 40, "the header promises 40 bytes a glyph");

namespace {

// [SECTION] Characters: clusters, spaces, hyphens, line breaks

using namespace layout_chars;

// Whether a code point starts at text[i], as decode_utf8_step reads the
// text (an invalid sequence is one U+FFFD, a stray byte one on its own).
// Only a continuation byte can lie inside a sequence, and a sequence's lead
// is at most 3 bytes before it: a few steps decide, however long the run of
// continuation bytes (a long one scanned back to the text's start, which
// made every boundary query on it cost the whole run).
bool starts_code_point(std::string_view text, std::size_t i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80 || c >= 0xC0) return true;
    for (std::size_t back = 1; back <= 3 && back <= i; ++back) {
        const auto b = static_cast<unsigned char>(text[i - back]);
        if (b >= 0x80 && b < 0xC0) continue;
        std::size_t at = i - back;  // a code point starts here: step to i
        while (at < i) at += step_at(text, at).length;
        return at == i;
    }
    return true;  // no lead reaches it: a U+FFFD of its own
}

// A cluster start at or before `pos`, found by scanning back only as far as
// the nearest one. An ASCII byte and a UTF-8 lead byte (C2-F4) always start
// what the decoder reads (a code point, or U+FFFD for an invalid sequence:
// neither is ever read as part of the sequence before it), and such a unit
// starts a cluster unless it extends the one before it (is_extending) or
// follows a ZWJ, whose bytes are always E2 80 8D. Spaces, tabs and line
// breaks never join a cluster. So the scan stops at the first such byte,
// nearly always the one at `pos` itself; only marks, ZWJ sequences and
// bytes inside a sequence (starts_code_point) are stepped over (an
// O(length) scan back to the last space made every boundary query on a
// long word cost the word).
std::size_t cluster_restart(std::string_view text, std::size_t pos) {
    for (std::size_t i = std::min(pos, text.size() - 1) + 1; i-- > 0;) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == ' ' || c == '\t' || c == '\r') return i;
        if (c == '\n') return i > 0 && text[i - 1] == '\r' ? i - 1 : i;
        if (!starts_code_point(text, i)) continue;
        const bool after_zwj = i >= 3 && text[i - 3] == '\xE2' && text[i - 2] == '\x80' && text[i - 1] == '\x8D';
        if (!after_zwj && !is_extending(step_at(text, i).code_point)) return i;
    }
    return 0;
}

Error bad_number(const char* what, double value, const char* rule) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s must be %s (got %g)", what, rule, value);
    return make_error(ErrorCode::invalid_argument, buf);
}

// [SECTION] Sinks

// Where layout output goes: the layout itself, or only its size.
struct LayoutSink {
    TextLayout& out;
    std::size_t size() const { return out.glyphs.size(); }
    void push(const TextGlyph& g) { out.glyphs.push_back(g); }
    void set_advance(std::size_t index, double advance) { out.glyphs[index].advance = advance; }
    void truncate(std::size_t count) { out.glyphs.resize(count); }
    std::size_t line_count() const { return out.lines.size(); }
    void add_line(const TextLine& line) {
        out.lines.push_back(line);
        out.width = std::max(out.width, line.width);
    }
};

struct MeasureSink {
    std::size_t glyphs = 0, lines = 0;
    double width = 0;
    std::size_t size() const { return glyphs; }
    void push(const TextGlyph&) { ++glyphs; }
    void set_advance(std::size_t, double) {}
    void truncate(std::size_t count) { glyphs = count; }
    std::size_t line_count() const { return lines; }
    void add_line(const TextLine& line) {
        ++lines;
        width = std::max(width, line.width);
    }
};

// Lines without their glyphs (layout_text_lines): counts glyphs as
// MeasureSink does, keeps the lines.
struct LineSink {
    std::vector<TextLine>& lines;
    std::size_t glyphs = 0;
    std::size_t size() const { return glyphs; }
    void push(const TextGlyph&) { ++glyphs; }
    void set_advance(std::size_t, double) {}
    void truncate(std::size_t count) { glyphs = count; }
    std::size_t line_count() const { return lines.size(); }
    void add_line(const TextLine& line) { lines.push_back(line); }
};

// [SECTION] Engine: lines, then clusters within a line

// One layout pass. A line is laid out by run_line(); when it must end
// earlier (a wrap, an ellipsis) the glyphs past the new end are dropped and
// the next line lays those bytes out again, so each glyph is placed at most
// twice and positions never need shifting.
template <typename Sink>
class Engine {
public:
    Engine(FontFallback& fonts, std::string_view text, double size_px, const TextLayoutOptions& options,
           Sink& sink)
        : fonts_(fonts), text_(text), options_(options), sink_(sink) {
        const Font& primary = fonts.primary();
        primary_upem_ = primary.metrics().units_per_em;
        primary_scale_ = primary.scale_for_size(size_px);
        size_px_ = size_px;
        const LayoutMetrics m = layout_metrics(fonts, size_px, options);
        line_height_ = m.line_height;
        baseline_offset_ = m.baseline_offset;
        space_ = m.space;
        space_advance_ = m.space_advance;
        tab_width_ = m.tab_width;
        ellipsis_ = m.ellipsis;
        ellipsis_width_ = m.ellipsis_width;
        check_shaping_ = options.shaping == Shaping::automatic;
        add_faces();
    }

    double line_height() const { return line_height_; }
    double space_advance() const { return space_advance_; }
    bool truncated() const { return truncated_; }
    // Shaping::automatic only: the text holds a code point or a glyph that
    // HarfBuzz may lay out differently; the output is then incomplete and
    // the shaped path lays the text out instead.
    bool needs_shaping() const {
        return needs_shaping_ || ((seen_flags_ & ShapingFace::changes_in_context) &&
                                  (seen_flags_ & ShapingFace::context_glyph));
    }

    void run() {
        const bool bounded = options_.max_width.has_value();
        const double max_width = bounded ? *options_.max_width : unbounded;
        const bool wrap = options_.wrap && bounded;
        const bool cut_wide_lines = !wrap && bounded && options_.ellipsis;
        std::size_t pos = 0;
        for (;;) {
            const std::size_t index = sink_.line_count();
            const double top = static_cast<double>(index) * line_height_;
            const double baseline = top + baseline_offset_;
            const std::size_t first = sink_.size();
            const Fit fit = wrap ? Fit::wrap : cut_wide_lines ? Fit::truncate : Fit::none;
            fonts_used_ = 1;  // the primary's metrics always count
            LineEnd r = run_line(pos, text_.size(), fit, max_width, baseline);
            std::size_t next = r.next;
            bool more = r.stop != Stop::text_end;
            if (r.stop == Stop::overflowed) {  // too wide, not wrapping: cut to the next line break
                next = skip_line(r.end, more);
            }
            const bool last_allowed = options_.max_lines != 0 && index + 1 == options_.max_lines;
            const bool dropping = last_allowed && more;

            TextLine line;
            line.begin = pos;
            line.first_glyph = static_cast<std::uint32_t>(first);
            line.top = top;
            line.baseline = baseline;
            if (options_.ellipsis && (r.stop == Stop::overflowed || dropping)) {
                // Lay the line out again leaving room for the ellipsis.
                sink_.truncate(first);
                fonts_used_ = 1;
                const double room = bounded ? max_width - ellipsis_width_ : unbounded;
                const std::size_t stop_at = r.stop == Stop::overflowed ? text_.size() : r.end;
                const LineEnd t = run_line(pos, stop_at, Fit::truncate, room, baseline);
                drop_after(t.content, first);
                sink_.push({t.content.x, baseline, ellipsis_width_, static_cast<std::uint32_t>(t.content.byte),
                            ellipsis_.glyph, ellipsis_.font});
                fonts_used_ |= std::uint64_t{1} << ellipsis_.font;
                line.end = t.content.byte;
                line.ellipsis = true;
                line.width = t.content.x + ellipsis_width_;
                truncated_ = true;
            } else {
                line.end = r.end;
                line.wrapped = r.stop == Stop::wrapped;
                // Trailing spaces hang at a wrap; before a line break only
                // past the box, so typing a space never pushes a line out.
                line.width = line.wrapped ? r.content.x : std::max(r.content.x, std::min(r.end_x, max_width));
                line.hang = r.end_x - line.width;
            }
            line.glyph_count = static_cast<std::uint32_t>(sink_.size() - first);
            for (std::size_t f = 0; f < fonts_.size(); ++f) {
                if (!(fonts_used_ >> f & 1)) continue;
                line.ascent = std::max(line.ascent, faces_[f].ascent);
                line.descent = std::max(line.descent, faces_[f].descent);
            }
            sink_.add_line(line);
            if (!more || needs_shaping()) break;
            if (dropping) {
                truncated_ = true;
                break;
            }
            pos = next;
        }
    }

private:
    enum class Fit : std::uint8_t {
        none,       // never ends a line early
        wrap,       // ends it at a break opportunity (or between clusters)
        truncate,   // stops before the first cluster past the limit
    };
    enum class Stop : std::uint8_t {
        text_end,
        stop_byte,   // reached the `stop_at` it was given
        hard_break,
        wrapped,
        overflowed,  // Fit::truncate only: the next cluster passes the limit
    };

    // Faces for the chain's fonts not seen yet (it can grow during layout).
    void add_faces() {
        for (; face_count_ < fonts_.size(); ++face_count_) {
            const Font& f = fonts_.font(face_count_);
            const double scale = f.scale_for_size(size_px_);
            const ShapingFace* shaping = check_shaping_ ? &f.shaping_face() : nullptr;
            const std::span<const std::uint8_t> flags = shaping ? shaping->flag_table() : std::span<const std::uint8_t>{};
            faces_[face_count_] = {&f, shaping, flags.data(), static_cast<std::uint32_t>(flags.size()), scale,
                                   f.metrics().units_per_em == primary_upem_, f.metrics().ascent * scale,
                                   -f.metrics().descent * scale};
        }
    }

    struct Face {
        const Font* font;
        const ShapingFace* shaping;  // Shaping::automatic only
        const std::uint8_t* shaping_flags;  // its flag table, at hand: read for every glyph
        std::uint32_t shaping_flag_count;
        double scale;
        bool primary_units;  // same units per em as the primary: the pen stays an integer
        double ascent, descent;
    };

    // The pen: integer primary-font units (exact, like layout_line) plus
    // pixels for tab stops and fonts with another units-per-em.
    struct Pen {
        long long units = 0;
        double px = 0;
    };

    struct Mark {
        std::size_t byte = 0;
        std::size_t glyphs = 0;    // sink size there
        double x = 0;              // pen there
        double last_advance = 0;   // unkerned advance of the glyph before it
    };

    struct LineEnd {
        Stop stop = Stop::text_end;
        std::size_t end = 0;   // end of the line's bytes (overflowed: where it overflowed)
        std::size_t next = 0;  // start of the next line
        double end_x = 0;      // pen at `end`
        Mark content;          // after the last non-space cluster
    };

    struct Previous {  // the glyph kerning pairs with
        bool valid = false;
        std::uint8_t font = 0;
        GlyphId glyph = 0;
        int advance_units = 0;
        std::size_t index = 0;
        std::uint8_t shaping_flags = 0;  // ShapingFace::flags (Shaping::automatic only)
    };

    // Shaping::automatic: whether HarfBuzz could lay this glyph out
    // differently (ShapingFace's flags say when).
    // Returns the glyph's flags, for the next glyph's test.
    std::uint8_t note_shaping(char32_t cp, const Face& face, const FallbackGlyph& g, const Previous& prev) {
        if ((cp >= 0x0300 || cp == 0x00AD) && layout_chars::needs_shaping(cp)) needs_shaping_ = true;
        // As ShapingFace::flags, from the face's copy of the table (.notdef changes alone).
        const std::uint8_t flags = g.glyph < face.shaping_flag_count ? face.shaping_flags[g.glyph]
                                                                     : std::uint8_t{ShapingFace::changes_alone};
        if (flags == 0) return 0;  // nearly every glyph: nothing more to ask
        seen_flags_ |= flags;
        if ((flags & ShapingFace::changes_alone) ||
            ((flags & ShapingFace::changes_in_sequence) && prev.valid && prev.font == g.font &&
             (prev.shaping_flags & ShapingFace::changes_in_sequence) &&
             face.shaping->sequence_may_change(prev.glyph, g.glyph))) {
            needs_shaping_ = true;
        }
        return flags;
    }

    double pen_x(const Pen& pen) const { return static_cast<double>(pen.units) * primary_scale_ + pen.px; }

    void move_pen(Pen& pen, const Face& face, int units) const {
        if (face.primary_units) {
            pen.units += units;
        } else {
            pen.px += units * face.scale;
        }
    }

    // Drops the glyphs after `mark`; the glyph before it loses its kerning
    // with a glyph that is no longer its neighbour.
    void drop_after(const Mark& mark, std::size_t line_first) {
        sink_.truncate(mark.glyphs);
        if (mark.glyphs > line_first) sink_.set_advance(mark.glyphs - 1, mark.last_advance);
    }

    void place(char32_t cp, bool in_cluster, std::uint32_t cluster, Pen& pen, Previous& prev,
               double& last_advance, double baseline) {
        if (cp == U'\t') {
            const double x = pen_x(pen);
            const double stop = tab_width_ > 0 ? (std::floor(x / tab_width_) + 1) * tab_width_ : x;
            last_advance = stop - x;
            sink_.push({x, baseline, last_advance, cluster, space_.glyph, space_.font});
            fonts_used_ |= std::uint64_t{1} << space_.font;
            pen = {0, stop};
            prev.valid = false;
            return;
        }
        const FallbackGlyph g = fonts_.resolve(cp);
        if (g.font >= face_count_) add_faces();  // a FallbackSource appended a font
        const Face& face = faces_[g.font];
        const std::uint8_t shaping_flags = check_shaping_ ? note_shaping(cp, face, g, prev) : std::uint8_t{0};
        if (g.glyph == 0 && in_cluster && (cp == zero_width_joiner || is_variation_selector(cp))) return;
        if (options_.kerning && prev.valid && prev.font == g.font) {
            if (const int k = face.font->kerning_units(prev.glyph, g.glyph); k != 0) {
                move_pen(pen, face, k);
                sink_.set_advance(prev.index, (prev.advance_units + k) * face.scale);
            }
        }
        last_advance = g.advance_units * face.scale;
        sink_.push({pen_x(pen), baseline, last_advance, cluster, g.glyph, g.font});
        move_pen(pen, face, g.advance_units);
        prev = {true, g.font, g.glyph, g.advance_units, sink_.size() - 1, shaping_flags};
        fonts_used_ |= std::uint64_t{1} << g.font;
    }

    // Lays out one line from `begin` until a line break, `stop_at` or, per
    // `fit`, the limit. Returns where and how it ended.
    LineEnd run_line(std::size_t begin, std::size_t stop_at, Fit fit, double limit, double baseline) {
        const std::size_t first = sink_.size();
        Pen pen;
        Previous prev;
        double last_advance = 0;
        Mark content{begin, first, 0.0, 0.0};
        Mark brk, brk_content;  // the last break opportunity, and `content` as it was there
        bool have_brk = false, after_space = false, after_hyphen = false;
        // For breaks_may_differ: wrapping is where the two paths' rules meet.
        const bool check_breaks = check_shaping_ && fit == Fit::wrap;
        char32_t previous = 0, before_spaces = 0;
        std::size_t pos = begin;
        while (pos < stop_at) {
            Utf8Step step = step_at(text_, pos);
            if (const std::size_t length = line_break_length(text_, pos, step); length != 0) {
                return {Stop::hard_break, pos, pos + length, pen_x(pen), content};
            }
            const char32_t base = step.code_point;
            const bool space = is_space(base);
            // Letters and digits after anything but a hyphen never differ: one test for most text.
            if (check_breaks && (base >= 0x80 || !is_ascii_alphanumeric(base) || is_hyphen(previous)) &&
                breaks_may_differ(base, previous, before_spaces, after_space, after_hyphen)) {
                needs_shaping_ = true;
            }
            if (!space && (after_space || after_hyphen)) {
                brk = {pos, sink_.size(), pen_x(pen), last_advance};
                brk_content = content;
                have_brk = true;
            }
            const std::size_t cluster = pos;
            const std::size_t cluster_glyphs = sink_.size();
            const auto cluster32 = static_cast<std::uint32_t>(cluster);
            place(base, false, cluster32, pen, prev, last_advance, baseline);
            pos += step.length;
            bool joined = base == zero_width_joiner;
            while (pos < stop_at) {
                step = step_at(text_, pos);
                if (!joins_cluster(text_, pos, step, joined)) break;
                place(step.code_point, true, cluster32, pen, prev, last_advance, baseline);
                joined = step.code_point == zero_width_joiner;
                pos += step.length;
            }
            const double right = pen_x(pen);
            if (!space) {
                const bool past = right > limit;
                if (past && fit == Fit::truncate) {
                    drop_after(content, first);
                    return {Stop::overflowed, cluster, cluster, content.x, content};
                }
                if (past && fit == Fit::wrap && cluster_glyphs > first) {
                    if (have_brk) {
                        drop_after(brk, first);
                        return {Stop::wrapped, brk.byte, brk.byte, brk.x, brk_content};
                    }
                    // No opportunity: the previous cluster was not a space
                    // (that would have made one), so `content` ends right here.
                    drop_after(content, first);
                    return {Stop::wrapped, cluster, cluster, content.x, content};
                }
                // Field by field: as one aggregate, GCC stored two doubles and
                // reloaded them as one vector, a store-forwarding stall that was
                // 58 % of run_line's own time (perf annotate, full_build).
                content.byte = pos;
                content.glyphs = sink_.size();
                content.x = right;
                content.last_advance = last_advance;
            }
            after_hyphen = !space && !after_space && cluster_glyphs > first && is_hyphen(base);
            if (!space) before_spaces = base;
            previous = base;
            after_space = space;
        }
        return {pos == text_.size() ? Stop::text_end : Stop::stop_byte, pos, pos, pen_x(pen), content};
    }

    // From `pos` to just after the next line break; `more` says one was found.
    std::size_t skip_line(std::size_t pos, bool& more) const {
        while (pos < text_.size()) {
            const Utf8Step step = step_at(text_, pos);
            if (const std::size_t length = line_break_length(text_, pos, step); length != 0) {
                more = true;
                return pos + length;
            }
            pos += step.length;
        }
        more = false;
        return pos;
    }

    FontFallback& fonts_;
    std::string_view text_;
    const TextLayoutOptions& options_;
    Sink& sink_;
    std::array<Face, max_fallback_fonts> faces_{};  // per font of the chain
    std::size_t face_count_ = 0;
    double size_px_ = 0;
    bool check_shaping_ = false;
    bool needs_shaping_ = false;
    std::uint8_t seen_flags_ = 0;  // ShapingFace::flags of every glyph placed, or'ed
    int primary_upem_ = 0;
    double primary_scale_ = 0;
    double line_height_ = 0;
    double baseline_offset_ = 0;
    FallbackGlyph space_;
    double space_advance_ = 0;
    double tab_width_ = 0;
    FallbackGlyph ellipsis_;
    double ellipsis_width_ = 0;
    std::uint64_t fonts_used_ = 0;  // bit per font index on the current line
    bool truncated_ = false;
};

// The part of a line's free room that goes before it.
double align_share(TextAlign align, bool rtl) {
    switch (align) {
        case TextAlign::left: return 0;
        case TextAlign::center: return 0.5;
        case TextAlign::right: return 1;
        case TextAlign::start: return rtl ? 1 : 0;
        case TextAlign::end: return rtl ? 0 : 1;
    }
    return 0;
}

Status check_inputs(std::string_view text, double size_px, const TextLayoutOptions& options) {
    if (auto ok = check_font_size(size_px); !ok) return ok;
    if (text.size() > max_layout_text_bytes) {
        return make_error(ErrorCode::invalid_argument, "text longer than 4 GiB cannot be laid out");
    }
    return check_text_layout_options(options);
}

void clear_layout(TextLayout& out) {
    out.lines.clear();
    out.glyphs.clear();
    out.width = out.height = out.line_height = out.break_width = 0;
    out.text_size = 0;
    out.truncated = false;
}

// The simple path into `out`; false (and `out` cleared) when the text needs
// the shaped path instead.
bool run_simple(TextLayout& out, FontFallback& fonts, std::string_view text, double size_px,
                const TextLayoutOptions& options) {
    if (options.shaping == Shaping::full) return false;
    LayoutSink sink{out};
    Engine<LayoutSink> engine(fonts, text, size_px, options, sink);
    engine.run();
    if (engine.needs_shaping()) {
        clear_layout(out);
        return false;
    }
    out.line_height = engine.line_height();
    out.height = static_cast<double>(out.lines.size()) * out.line_height;
    out.break_width = engine.space_advance();
    out.text_size = text.size();
    out.truncated = engine.truncated();
    return true;
}

// Moves each line (and its glyphs) into place within the alignment box.
void align_lines(TextLayout& out, const TextLayoutOptions& options) {
    const double box = options.max_width ? *options.max_width : out.width;
    for (TextLine& line : out.lines) {
        const double offset = std::max(0.0, (box - line.width) * align_share(options.align, line.rtl));
        if (offset == 0) continue;
        line.x = offset;
        for (std::uint32_t i = 0; i < line.glyph_count; ++i) out.glyphs[line.first_glyph + i].x += offset;
    }
}

// A shaped layout of `text` in a scratch layout of this thread's, for the
// calls that keep only lines or sizes.
const TextLayout& shaped_scratch(FontFallback& fonts, std::string_view text, double size_px,
                                 const TextLayoutOptions& options) {
    thread_local TextLayout scratch;
    clear_layout(scratch);
    layout_shaped(scratch, fonts, text, size_px, options);
    align_lines(scratch, options);
    return scratch;
}

}  // namespace

// [SECTION] Public API: validation, alignment

Status check_text_layout_options(const TextLayoutOptions& options) {
    if (options.max_width && (!std::isfinite(*options.max_width) || *options.max_width < 0)) {
        return bad_number("max width", *options.max_width, "a finite number of pixels >= 0");
    }
    // Upper bounds too: lines * line_height and tabs * tab width must stay finite.
    if (!std::isfinite(options.line_height) || options.line_height < 0 || options.line_height > max_layout_step) {
        return bad_number("line height", options.line_height,
                          "a number of pixels in [0, 2^24] (0 takes it from the font)");
    }
    if (!std::isfinite(options.tab.value) || options.tab.value <= 0 || options.tab.value > max_layout_step) {
        return bad_number("tab width", options.tab.value, "a number in (0, 2^24]");
    }
    return Ok{};
}

Status layout_text(TextLayout& out, FontFallback& fonts, std::string_view text, double size_px,
                   const TextLayoutOptions& options) {
    clear_layout(out);
    if (auto ok = check_inputs(text, size_px, options); !ok) return ok;

    // A hint: one glyph per code point; each has one byte that is not a
    // continuation byte (invalid input can make more, and then it grows).
    out.glyphs.reserve(static_cast<std::size_t>(std::count_if(
        text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; })));
    if (!run_simple(out, fonts, text, size_px, options)) layout_shaped(out, fonts, text, size_px, options);
    align_lines(out, options);
    return Ok{};
}

bool takes_simple_path(FontFallback& fonts, std::string_view text, double size_px, const TextLayoutOptions& options) {
    if (options.shaping != Shaping::automatic) return options.shaping == Shaping::simple;
    MeasureSink sink;
    Engine<MeasureSink> engine(fonts, text, size_px, options, sink);
    engine.run();
    return !engine.needs_shaping();
}

std::size_t line_break_at(std::string_view text, std::size_t pos) {
    if (pos >= text.size()) return 0;
    return line_break_length(text, pos, step_at(text, pos));
}

std::size_t next_cluster_boundary(std::string_view text, std::size_t pos) {
    if (pos >= text.size()) return text.size();
    std::size_t at = cluster_restart(text, pos);
    while (at <= pos) at = cluster_end(text, at);
    return at;
}

std::size_t previous_cluster_boundary(std::string_view text, std::size_t pos) {
    pos = std::min(pos, text.size());
    if (pos == 0) return 0;
    std::size_t at = cluster_restart(text, pos - 1);
    for (std::size_t next = cluster_end(text, at); next < pos; next = cluster_end(text, at)) at = next;
    return at;
}

bool is_cluster_boundary(std::string_view text, std::size_t pos) {
    if (pos == 0 || pos >= text.size()) return pos <= text.size();
    return previous_cluster_boundary(text, pos + 1) == pos;
}

Result<TextLayout> layout_text(FontFallback& fonts, std::string_view text, double size_px,
                               const TextLayoutOptions& options) {
    TextLayout out;
    if (auto ok = layout_text(out, fonts, text, size_px, options); !ok) return ok.error();
    return out;
}

Status layout_text_lines(std::vector<TextLine>& lines, double& line_height, FontFallback& fonts,
                         std::string_view text, double size_px, const TextLayoutOptions& options) {
    lines.clear();
    line_height = 0;
    if (auto ok = check_inputs(text, size_px, options); !ok) return ok;
    if (options.shaping != Shaping::full) {
        LineSink sink{lines};
        Engine<LineSink> engine(fonts, text, size_px, options, sink);
        engine.run();
        if (!engine.needs_shaping()) {
            line_height = engine.line_height();
            // As layout_text() moves them.
            double box = 0;
            if (options.max_width) box = *options.max_width;
            else for (const TextLine& line : lines) box = std::max(box, line.width);
            for (TextLine& line : lines) line.x = std::max(0.0, (box - line.width) * align_share(options.align, line.rtl));
            return Ok{};
        }
        lines.clear();
    }
    const TextLayout& shaped = shaped_scratch(fonts, text, size_px, options);
    lines = shaped.lines;
    line_height = shaped.line_height;
    return Ok{};
}

Result<TextSize> measure_text(FontFallback& fonts, std::string_view text, double size_px,
                              const TextLayoutOptions& options) {
    if (auto ok = check_inputs(text, size_px, options); !ok) return ok.error();
    if (options.shaping != Shaping::full) {
        MeasureSink sink;
        Engine<MeasureSink> engine(fonts, text, size_px, options, sink);
        engine.run();
        if (!engine.needs_shaping()) {
            return TextSize{sink.width, static_cast<double>(sink.lines) * engine.line_height(), sink.lines};
        }
    }
    const TextLayout& shaped = shaped_scratch(fonts, text, size_px, options);
    return TextSize{shaped.width, shaped.height, shaped.lines.size()};
}

}  // namespace lucid
