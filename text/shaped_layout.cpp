// [SECTION] Runs: itemizing a paragraph by level, script and font
// [SECTION] Shaping a run with HarfBuzz
// [SECTION] Lines: breaking, truncating, visual order, placement
#include "text/shaped_layout.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <hb.h>

#include "text/bidi_levels.hpp"
#include "text/layout_chars.hpp"
#include "text/layout_metrics.hpp"
#include "text/line_breaks.hpp"
#include "text/shaping_face.hpp"

namespace lucid {

namespace {

using namespace layout_chars;

struct BufferDestroyer {
    void operator()(hb_buffer_t* buffer) const { hb_buffer_destroy(buffer); }
};

// One HarfBuzz buffer per thread, reused: a layout allocates nothing for it.
hb_buffer_t* thread_buffer() {
    thread_local std::unique_ptr<hb_buffer_t, BufferDestroyer> buffer{hb_buffer_create()};
    return buffer.get();
}

bool is_weak_script(hb_script_t script) {
    return script == HB_SCRIPT_COMMON || script == HB_SCRIPT_INHERITED || script == HB_SCRIPT_UNKNOWN;
}

bool is_mark(hb_unicode_funcs_t* unicode, char32_t c) {
    switch (hb_unicode_general_category(unicode, c)) {
        case HB_UNICODE_GENERAL_CATEGORY_NON_SPACING_MARK:
        case HB_UNICODE_GENERAL_CATEGORY_SPACING_MARK:
        case HB_UNICODE_GENERAL_CATEGORY_ENCLOSING_MARK: return true;
        default: return c == zero_width_joiner || c == 0x200C || is_variation_selector(c);
    }
}

struct Glyph {  // shaped, in text order
    std::uint32_t cluster = 0;
    GlyphId glyph = 0;
    double advance = 0, dx = 0, dy = 0;  // px
    std::uint8_t font = 0;
    std::uint8_t level = 0;
    bool tab = false;  // advance set when placed
};

struct Run {  // one level, script and font; a tab is a run of its own
    std::uint32_t begin = 0, end = 0;  // bytes
    std::uint32_t first_glyph = 0, glyph_end = 0;  // in the paragraph's glyphs
    hb_script_t script = HB_SCRIPT_COMMON;
    std::uint8_t level = 0;
    std::uint8_t font = 0;
    bool tab = false;
};

class ShapedEngine {
public:
    ShapedEngine(FontFallback& fonts, std::string_view text, double size_px, const TextLayoutOptions& options,
                 TextLayout& out)
        : fonts_(fonts), text_(text), size_px_(size_px), options_(options), out_(out),
          metrics_(layout_metrics(fonts, size_px, options)), unicode_(hb_unicode_funcs_get_default()),
          buffer_(thread_buffer()) {}

    void run() {
        const bool bounded = options_.max_width.has_value();
        max_width_ = bounded ? *options_.max_width : unbounded;
        wrap_ = options_.wrap && bounded;
        cut_wide_lines_ = !wrap_ && bounded && options_.ellipsis;
        std::size_t pos = 0;
        for (;;) {
            std::size_t end = pos, break_length = 0;
            while (end < text_.size()) {
                break_length = line_break_length(text_, end, step_at(text_, end));
                if (break_length != 0) break;
                end += step_at(text_, end).length;
            }
            const bool more = end < text_.size();
            if (!paragraph(pos, end, more)) break;  // max_lines reached
            if (!more) break;
            pos = end + break_length;
        }
        out_.line_height = metrics_.line_height;
        out_.height = static_cast<double>(out_.lines.size()) * metrics_.line_height;
        out_.break_width = metrics_.space_advance;
        out_.text_size = text_.size();
    }

private:
    double scale(std::uint8_t font) const { return fonts_.font(font).scale_for_size(size_px_); }

    // Lays out the paragraph [begin, end); `more`: a line break follows.
    // False when max_lines ended the layout.
    bool paragraph(std::size_t begin, std::size_t end, bool more) {
        p0_ = begin;
        p1_ = end;
        base_level_ = bidi_levels(text_.substr(begin, end - begin), levels_);
        decode_paragraph();
        itemize();
        glyphs_.clear();
        for (Run& run : runs_) {
            run.first_glyph = static_cast<std::uint32_t>(glyphs_.size());
            shape(run, run.begin, run.end, p0_, p1_, glyphs_);
            run.glyph_end = static_cast<std::uint32_t>(glyphs_.size());
        }
        if (wrap_) {
            line_break_opportunities(text_.substr(begin, end - begin), breaks_);
            // Only between clusters: ICU's graphemes and invalid UTF-8 are not quite ours.
            std::erase_if(breaks_, [&](std::uint32_t b) { return b < p1_ - p0_ && cluster_of_[b] != b + p0_; });
            for (std::uint32_t& b : breaks_) b += static_cast<std::uint32_t>(begin);
        }
        std::size_t line_start = begin;
        do {
            std::size_t line_end = wrap_ ? wrap_end(line_start) : end;
            const std::size_t index = out_.lines.size();
            const bool last_allowed = options_.max_lines != 0 && index + 1 == options_.max_lines;
            const bool dropping = last_allowed && (line_end < end || more);
            const bool too_wide = cut_wide_lines_ && content_width(line_start, content_end(line_start, line_end)) > max_width_;
            const double widest_before = out_.width;
            if (options_.ellipsis && (dropping || too_wide)) {
                emit_truncated(line_start, line_end);
            } else {
                emit_line(line_start, line_end, line_end < end);
                // A run cut by the line end, shaped on its own, can be wider
                // than the paragraph's shaping measured (an Arabic letter
                // takes its final form): end the line earlier until it fits.
                while (wrap_ && out_.lines.back().width > max_width_) {
                    const std::size_t earlier = earlier_end(line_start, line_end);
                    if (earlier == line_end) break;  // one cluster: it stays, and overflows
                    out_.glyphs.resize(out_.lines.back().first_glyph);
                    out_.lines.pop_back();
                    out_.width = widest_before;
                    line_end = earlier;
                    emit_line(line_start, line_end, line_end < end);
                }
            }
            // A last allowed line made shorter leaves text after it: dropped,
            // after an ellipsis when there is one.
            if (last_allowed && !dropping && line_end < end) {
                if (options_.ellipsis) {
                    out_.glyphs.resize(out_.lines.back().first_glyph);
                    out_.lines.pop_back();
                    out_.width = widest_before;
                    emit_truncated(line_start, line_end);
                }
                out_.truncated = true;
                return false;
            }
            if (dropping) {
                out_.truncated = true;
                return false;
            }
            line_start = line_end;
        } while (line_start < end);
        return true;
    }

    // The paragraph's code points as layout decodes them (HarfBuzz is given
    // these, so invalid UTF-8 reads the same on both paths), and the start
    // of the cluster (layout's rule) each byte belongs to.
    void decode_paragraph() {
        code_points_.clear();
        code_point_bytes_.clear();
        cluster_of_.assign(p1_ - p0_, 0);
        for (std::size_t pos = p0_; pos < p1_;) {
            const std::size_t end = std::min(cluster_end(text_, pos), p1_);
            std::fill(cluster_of_.begin() + static_cast<std::ptrdiff_t>(pos - p0_),
                      cluster_of_.begin() + static_cast<std::ptrdiff_t>(end - p0_), static_cast<std::uint32_t>(pos));
            for (std::size_t at = pos; at < end;) {
                const Utf8Step step = step_at(text_, at);
                code_points_.push_back(step.code_point);
                code_point_bytes_.push_back(static_cast<std::uint32_t>(at));
                at += step.length;
            }
            pos = end;
        }
        code_point_bytes_.push_back(static_cast<std::uint32_t>(p1_));
    }

    // Index of the code point starting at byte `at` (or the end).
    std::size_t code_point_at(std::size_t at) const {
        return static_cast<std::size_t>(
            std::lower_bound(code_point_bytes_.begin(), code_point_bytes_.end(), static_cast<std::uint32_t>(at)) -
            code_point_bytes_.begin());
    }

    // [SECTION] Runs: itemizing a paragraph by level, script and font

    void itemize() {
        runs_.clear();
        for (std::size_t pos = p0_; pos < p1_;) {
            const Utf8Step step = step_at(text_, pos);
            const char32_t c = step.code_point;
            const std::uint8_t level = levels_[pos - p0_];
            const bool tab = c == U'\t';
            hb_script_t script = hb_unicode_script(unicode_, c);
            const bool weak = is_weak_script(script);
            Run* current = runs_.empty() ? nullptr : &runs_.back();
            std::uint8_t font = 0;
            if (current != nullptr && !current->tab && !tab && stays_in_run_font(c, pos, *current)) {
                font = current->font;
            } else {
                const FallbackGlyph g = fonts_.resolve(c);
                font = g.glyph != 0 || current == nullptr ? g.font : current->font;
            }
            const bool same = current != nullptr && !tab && !current->tab && level == current->level &&
                              font == current->font &&
                              (weak || is_weak_script(current->script) || script == current->script);
            const auto at = static_cast<std::uint32_t>(pos);
            const auto next = static_cast<std::uint32_t>(pos + step.length);
            if (same) {
                current->end = next;
                if (!weak && is_weak_script(current->script)) current->script = script;
            } else {
                runs_.push_back({at, next, 0, 0, weak && current != nullptr && !current->tab ? current->script : script,
                                 level, font, tab});
            }
            pos = next;
        }
    }

    // Marks the run's font has or composes with their base (HarfBuzz
    // composes e + U+0301 into é) stay in it: a mark in another font than
    // its base could not be placed on it. Everything else takes the chain's
    // first font that has it, as on the simple path (spaces and punctuation
    // included: a monospaced primary keeps its spaces).
    bool stays_in_run_font(char32_t c, std::size_t pos, const Run& run) const {
        if (!is_mark(unicode_, c)) return false;
        const Font& font = fonts_.font(run.font);
        if (font.glyph_for(c) != 0) return true;
        if (pos == run.begin) return false;
        const std::size_t base = code_point_at(pos) - 1;
        hb_codepoint_t composed = 0;
        return hb_unicode_compose(unicode_, code_points_[base], c, &composed) && font.glyph_for(composed) != 0;
    }

    // [SECTION] Shaping a run with HarfBuzz

    // Shapes [begin, end) of `run`, with [context_begin, context_end) around
    // it as HarfBuzz's context, and appends its glyphs in text order.
    void shape(const Run& run, std::size_t begin, std::size_t end, std::size_t context_begin, std::size_t context_end,
               std::vector<Glyph>& into) {
        const Font& font = fonts_.font(run.font);
        const double s = scale(run.font);
        if (run.tab) {
            const GlyphId space = font.glyph_for(U' ');
            into.push_back({static_cast<std::uint32_t>(begin), space, 0, 0, 0, run.font, run.level, true});
            fonts_used_ |= std::uint64_t{1} << run.font;
            return;
        }
        hb_buffer_clear_contents(buffer_);
        const std::size_t context_first = code_point_at(context_begin), first_cp = code_point_at(begin);
        hb_buffer_add_codepoints(buffer_, code_points_.data() + context_first,
                                 static_cast<int>(code_point_at(context_end) - context_first),
                                 static_cast<unsigned>(first_cp - context_first),
                                 static_cast<int>(code_point_at(end) - first_cp));
        hb_buffer_set_direction(buffer_, run.level & 1 ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
        if (!is_weak_script(run.script)) hb_buffer_set_script(buffer_, run.script);
        // Joiners and variation selectors the font has no glyph for draw nothing.
        int flags = HB_BUFFER_FLAG_REMOVE_DEFAULT_IGNORABLES;
        if (begin == p0_) flags |= HB_BUFFER_FLAG_BOT;
        if (end == p1_) flags |= HB_BUFFER_FLAG_EOT;
        hb_buffer_set_flags(buffer_, static_cast<hb_buffer_flags_t>(flags));
        hb_buffer_guess_segment_properties(buffer_);
        const hb_feature_t no_kerning{HB_TAG('k', 'e', 'r', 'n'), 0, HB_FEATURE_GLOBAL_START, HB_FEATURE_GLOBAL_END};
        hb_shape(font.shaping_face().font(), buffer_, options_.kerning ? nullptr : &no_kerning,
                 options_.kerning ? 0 : 1);
        unsigned count = 0;
        const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer_, &count);
        const hb_glyph_position_t* position = hb_buffer_get_glyph_positions(buffer_, &count);
        const std::size_t first = into.size();
        for (unsigned i = 0; i < count; ++i) {
            const std::uint32_t byte = code_point_bytes_[context_first + info[i].cluster];
            // An id past the font's glyphs (a hostile cmap) is .notdef, as Font::glyph_for says.
            const GlyphId glyph = info[i].codepoint < font.glyph_count() ? info[i].codepoint : 0;
            into.push_back({cluster_of_[byte - p0_], glyph,
                            position[i].x_advance * s, position[i].x_offset * s, position[i].y_offset * s, run.font,
                            run.level, false});
        }
        // HarfBuzz gives a right-to-left run in visual order; text order is the reverse.
        if (run.level & 1) std::reverse(into.begin() + static_cast<std::ptrdiff_t>(first), into.end());
        fonts_used_ |= std::uint64_t{1} << run.font;
    }

    // [SECTION] Lines: breaking, truncating, visual order, placement

    // The first of the paragraph's glyphs whose cluster is at or after `byte`.
    std::size_t glyph_at(std::size_t byte) const {
        return static_cast<std::size_t>(
            std::lower_bound(glyphs_.begin(), glyphs_.end(), byte,
                             [](const Glyph& g, std::size_t b) { return g.cluster < b; }) -
            glyphs_.begin());
    }

    // What shaping added to a glyph's own advance for the glyph after it
    // (kerning): the simple path leaves it out of a line's width when the
    // line ends there, so this path does too. Right-to-left glyphs, tabs and
    // marks (zero advance) keep theirs.
    double pair_adjustment(const Glyph& g) const {
        if ((g.level & 1) || g.tab || g.advance == 0) return 0;
        return g.advance - fonts_.font(g.font).advance_units(g.glyph) * scale(g.font);
    }

    double next_tab_stop(double pen) const {
        return metrics_.tab_width > 0 ? (std::floor(pen / metrics_.tab_width) + 1) * metrics_.tab_width : pen;
    }

    // Widths along a line in text order from its start, as the paragraph
    // was shaped, tabs at their stops; the ends asked for never decrease.
    class LineWalk {
    public:
        LineWalk(const ShapedEngine& engine, std::size_t begin) : e_(engine), next_(engine.glyph_at(begin)) {}
        // The width of the line's text before `end`.
        double width_to(std::size_t end) {
            while (next_ < e_.glyphs_.size() && e_.glyphs_[next_].cluster < end) {
                const Glyph& g = e_.glyphs_[next_++];
                pen_ = g.tab ? e_.next_tab_stop(pen_) : pen_ + g.advance;
                last_adjustment_ = e_.pair_adjustment(g);
            }
            return pen_ - last_adjustment_;
        }

    private:
        const ShapedEngine& e_;
        std::size_t next_;
        double pen_ = 0, last_adjustment_ = 0;
    };

    double content_width(std::size_t begin, std::size_t end) const { return LineWalk(*this, begin).width_to(end); }

    // `end` less the spaces and tabs before it (not before `begin`).
    std::size_t content_end(std::size_t begin, std::size_t end) const {
        while (end > begin && (text_[end - 1] == ' ' || text_[end - 1] == '\t')) --end;
        return end;
    }

    // Where the line starting at `begin` ends when wrapping: the last break
    // opportunity whose text before it (less trailing spaces) fits; with
    // none, the last cluster boundary that fits (at least one cluster).
    std::size_t wrap_end(std::size_t begin) const {
        std::size_t fits = 0;
        LineWalk walk(*this, begin);
        auto it = std::upper_bound(breaks_.begin(), breaks_.end(), static_cast<std::uint32_t>(begin));
        for (; it != breaks_.end(); ++it) {
            if (walk.width_to(content_end(begin, *it)) > max_width_) break;
            fits = *it;
        }
        if (fits != 0) return fits;
        if (it == breaks_.end()) return p1_;
        // No opportunity fits: between clusters, keeping at least the first.
        return std::max(fitting_cluster_end(begin, *it, max_width_), cluster_end(text_, begin));
    }

    // The line [begin, end) ended one step earlier: at the last break
    // opportunity before `end`, else at the cluster boundary before it; never
    // before the first cluster's end (then `end` itself).
    std::size_t earlier_end(std::size_t begin, std::size_t end) const {
        const std::size_t first = cluster_end(text_, begin);
        if (end <= first) return end;
        const auto it = std::lower_bound(breaks_.begin(), breaks_.end(), static_cast<std::uint32_t>(end));
        if (it != breaks_.begin() && *(it - 1) > begin && *(it - 1) >= first) return *(it - 1);
        return std::max(previous_cluster_boundary(text_, end), first);
    }

    // The last cluster boundary in (begin, limit] whose text from `begin`
    // fits `room`; `begin` when none does.
    std::size_t fitting_cluster_end(std::size_t begin, std::size_t limit, double room) const {
        LineWalk walk(*this, begin);
        std::size_t end = begin;
        for (std::size_t next = begin; next < limit;) {
            next = std::min(cluster_end(text_, next), limit);
            if (walk.width_to(next) > room) break;
            end = next;
        }
        return end;
    }

    // The line [begin, end) cut so that its text and the ellipsis fit.
    void emit_truncated(std::size_t begin, std::size_t end) {
        const std::size_t content = content_end(begin, end);
        std::size_t cut = fitting_cluster_end(begin, content, max_width_ - metrics_.ellipsis_width);
        out_.truncated = true;
        const double widest_before = out_.width;
        emit_line(begin, content_end(begin, cut), false, true);
        // Shaped on its own, the cut run can be wider than measured: cut earlier until it fits.
        while (out_.lines.back().width > max_width_ && cut > begin) {
            cut = previous_cluster_boundary(text_, cut);
            if (cut < begin) cut = begin;
            out_.glyphs.resize(out_.lines.back().first_glyph);
            out_.lines.pop_back();
            out_.width = widest_before;
            emit_line(begin, content_end(begin, cut), false, true);
        }
    }

    // Appends the line [begin, end): its glyphs (runs cut by the line shaped
    // again on their own), reordered and placed.
    void emit_line(std::size_t begin, std::size_t end, bool wrapped, bool ellipsis = false) {
        fonts_used_ = 1;  // the primary's metrics always count
        line_glyphs_.clear();
        for (const Run& run : runs_) {
            if (run.end <= begin || run.begin >= end) continue;
            if (run.begin >= begin && run.end <= end) {
                line_glyphs_.insert(line_glyphs_.end(), glyphs_.begin() + run.first_glyph,
                                    glyphs_.begin() + run.glyph_end);
                fonts_used_ |= std::uint64_t{1} << run.font;
            } else {
                shape(run, std::max<std::size_t>(run.begin, begin), std::min<std::size_t>(run.end, end), begin, end,
                      line_glyphs_);
            }
        }
        const std::size_t content = content_end(begin, end);
        for (Glyph& g : line_glyphs_) {
            if (g.cluster >= content) g.level = base_level_;  // L1: trailing spaces take the paragraph's level
        }
        if (ellipsis) {
            line_glyphs_.push_back({static_cast<std::uint32_t>(end), metrics_.ellipsis.glyph, metrics_.ellipsis_width, 0,
                                    0, metrics_.ellipsis.font, base_level_, false});
            fonts_used_ |= std::uint64_t{1} << metrics_.ellipsis.font;
        }

        line_levels_.clear();
        bool bidi = false;
        for (const Glyph& g : line_glyphs_) {
            line_levels_.push_back(g.level);
            bidi |= g.level != 0;
        }
        visual_order(line_levels_, order_);
        positions_.resize(line_glyphs_.size());
        double pen = 0, content_x = 0, trailing = 0;
        for (const std::uint32_t i : order_) {
            Glyph& g = line_glyphs_[i];
            if (g.tab) g.advance = next_tab_stop(pen) - pen;
            positions_[i] = pen + g.dx;
            pen += g.advance;
            if (g.cluster >= content && !(ellipsis && i + 1 == line_glyphs_.size())) {
                trailing += g.advance;
            } else {
                content_x += g.advance;
            }
        }
        // The last glyph before trailing spaces keeps its kerning with them
        // out of the width, as the simple path does.
        if (trailing > 0) {
            for (std::size_t i = line_glyphs_.size(); i-- > 0;) {
                if (line_glyphs_[i].cluster >= content) continue;
                const double adjustment = pair_adjustment(line_glyphs_[i]);
                content_x -= adjustment;
                trailing += adjustment;
                break;
            }
        }
        TextLine line;
        line.begin = begin;
        line.end = end;
        line.first_glyph = static_cast<std::uint32_t>(out_.glyphs.size());
        line.glyph_count = static_cast<std::uint32_t>(line_glyphs_.size());
        line.ellipsis = ellipsis;
        line.wrapped = wrapped;
        line.rtl = (base_level_ & 1) != 0;
        line.bidi = bidi;
        line.top = static_cast<double>(out_.lines.size()) * metrics_.line_height;
        line.baseline = line.top + metrics_.baseline_offset;
        // Trailing spaces hang at a wrap; before a line break only past the box.
        line.width = wrapped ? content_x : std::max(content_x, std::min(content_x + trailing, max_width_));
        line.hang = content_x + trailing - line.width;
        // A right-to-left line's trailing spaces are on its left: they hang there.
        const double shift = line.rtl ? -line.hang : 0.0;
        for (std::size_t i = 0; i < line_glyphs_.size(); ++i) {
            const Glyph& g = line_glyphs_[i];
            out_.glyphs.push_back({positions_[i] + shift, line.baseline - g.dy, g.advance, g.cluster, g.glyph, g.font,
                                   g.level});
            const bool last_of_cluster = i + 1 == line_glyphs_.size() || line_glyphs_[i + 1].cluster != g.cluster;
            if (last_of_cluster && !(ellipsis && i + 1 == line_glyphs_.size())) {
                const std::size_t next = i + 1 < line_glyphs_.size() ? line_glyphs_[i + 1].cluster : end;
                add_caret_stops(g, positions_[i] + shift - g.dx, line.baseline, std::min(next, content));
            }
        }
        line.glyph_count = static_cast<std::uint32_t>(out_.glyphs.size() - line.first_glyph);
        for (std::size_t f = 0; f < fonts_.size() && f < 64; ++f) {
            if (!(fonts_used_ >> f & 1)) continue;
            const FontMetrics& m = fonts_.font(f).metrics();
            line.ascent = std::max(line.ascent, m.ascent * scale(static_cast<std::uint8_t>(f)));
            line.descent = std::max(line.descent, -m.descent * scale(static_cast<std::uint8_t>(f)));
        }
        out_.width = std::max(out_.width, line.width);
        out_.lines.push_back(line);
    }

    // A glyph that covers several clusters (a ligature: "ffi" is one glyph
    // for three) gets an invisible glyph per cluster after its first: the
    // font's space with no advance, at an even share of the ligature's
    // advance (from its right in a right-to-left run), so that each cluster
    // keeps its caret stop (the hit tests find stops by glyph).
    void add_caret_stops(const Glyph& g, double pen, double baseline, std::size_t next) {
        if (g.advance <= 0 || g.tab || next <= g.cluster) return;
        caret_stops_.clear();
        for (std::size_t c = cluster_end(text_, g.cluster); c < next; c = cluster_end(text_, c)) caret_stops_.push_back(c);
        const GlyphId space = fonts_.font(g.font).glyph_for(U' ');
        if (caret_stops_.empty() || space == 0) return;
        const double share = g.advance / static_cast<double>(caret_stops_.size() + 1);
        for (std::size_t k = 0; k < caret_stops_.size(); ++k) {
            const double along = share * static_cast<double>(k + 1);
            out_.glyphs.push_back({(g.level & 1) ? pen + g.advance - along : pen + along, baseline, 0,
                                   static_cast<std::uint32_t>(caret_stops_[k]), space, g.font, g.level});
        }
    }

    FontFallback& fonts_;
    std::string_view text_;
    double size_px_;
    const TextLayoutOptions& options_;
    TextLayout& out_;
    LayoutMetrics metrics_;
    hb_unicode_funcs_t* unicode_;
    hb_buffer_t* buffer_;
    double max_width_ = unbounded;
    bool wrap_ = false, cut_wide_lines_ = false;

    // The paragraph being laid out.
    std::size_t p0_ = 0, p1_ = 0;
    std::uint8_t base_level_ = 0;
    std::vector<std::uint8_t> levels_;  // per byte from p0_
    std::vector<hb_codepoint_t> code_points_;
    std::vector<std::uint32_t> code_point_bytes_;  // where each code point starts, then p1_
    std::vector<std::uint32_t> cluster_of_;        // per byte from p0_: its cluster's start
    std::vector<Run> runs_;
    std::vector<Glyph> glyphs_;
    std::vector<std::uint32_t> breaks_;
    // The line being placed.
    std::vector<Glyph> line_glyphs_;
    std::vector<std::uint8_t> line_levels_;
    std::vector<std::uint32_t> order_;
    std::vector<double> positions_;
    std::vector<std::size_t> caret_stops_;
    std::uint64_t fonts_used_ = 0;
};

}  // namespace

void layout_shaped(TextLayout& out, FontFallback& fonts, std::string_view text, double size_px,
                   const TextLayoutOptions& options) {
    ShapedEngine engine(fonts, text, size_px, options, out);
    engine.run();
}

}  // namespace lucid
