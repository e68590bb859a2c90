#include <lucid/text/text_line_index.hpp>

#include "text/shaped_layout.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace lucid {

namespace {

// Slices of a reset: large enough that a slice's overhead is nothing, small
// enough that its glyphs (40 bytes each) stay a few MB.
constexpr std::size_t reset_slice_bytes = 64 * 1024;
// An update lays out the edited paragraph first, in slices that start this
// small and double: an edit usually changes a line or two.
constexpr std::size_t update_slice_bytes = 1024;
// A slice runs to the first line break after its size, unless that is more
// than this many times the size away (a paragraph of megabytes): then it is
// cut at a cluster boundary.
constexpr std::size_t slice_cap_factor = 4;

// The byte after the first line break (\n, \r\n, \r, U+2028, U+2029) at or
// after `from`; npos when there is none. A \n after `from`'s \r is part of
// that break; a U+2028 or U+2029 is always E2 80 A8/A9, which no other
// sequence ends in, so starting in the middle of one finds the next break.
std::size_t after_next_break(std::string_view text, std::size_t from) {
    for (std::size_t i = from; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') return i + 1;
        if (c == '\r') return i + 1 < text.size() && text[i + 1] == '\n' ? i + 2 : i + 1;
        if (c == 0xE2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80) {
            const auto d = static_cast<unsigned char>(text[i + 2]);
            if (d == 0xA8 || d == 0xA9) return i + 3;
        }
    }
    return std::string_view::npos;
}

Status invalid(const std::string& why) { return make_error(ErrorCode::invalid_argument, "TextLineIndex: " + why); }

}  // namespace

Status TextLineIndex::reset(FontFallback& fonts, std::string_view text, double size_px,
                            const TextLayoutOptions& options) {
    lines_.clear();
    text_size_ = 0;
    laid_out_bytes_ = 0;
    if (auto ok = check_text_layout_options(options); !ok) return ok;
    if (options.max_lines != 0 || options.ellipsis) {
        return invalid("max_lines and ellipsis cut text off, and a cut text cannot be indexed");
    }
    if (auto ok = check_font_size(size_px); !ok) return ok;
    options_ = options;
    size_px_ = size_px;
    // One shaping decision for the whole text: slices decided alone would
    // take other paths than a fresh layout of all of it.
    automatic_ = options.shaping == Shaping::automatic;
    if (automatic_) options_.shaping = takes_simple_path(fonts, text, size_px, options) ? Shaping::simple : Shaping::full;
    bool resumed = false;
    if (auto ok = append_lines(fonts, text, 0, reset_slice_bytes, lines_, nullptr, &resumed); !ok) {
        lines_.clear();
        return ok;
    }
    text_size_ = text.size();
    return Ok{};
}

Status TextLineIndex::update(FontFallback& fonts, std::string_view text, std::size_t at, std::size_t removed,
                             std::size_t inserted) {
    if (lines_.empty()) return reset(fonts, text, size_px_, options_);
    if (at > text_size_ || removed > text_size_ - at || text.size() != text_size_ - removed + inserted) {
        return invalid("an edit of " + std::to_string(removed) + " bytes at " + std::to_string(at) + " for " +
                       std::to_string(inserted) + " does not turn " + std::to_string(text_size_) +
                       " indexed bytes into the " + std::to_string(text.size()) + " given");
    }
    laid_out_bytes_ = 0;
    // From the line before the one holding the cluster the edit begins in
    // (text before `at` is the same in both): the line above can take a word
    // the edit shortened, and a mark typed after a line's only cluster
    // changes that cluster, which the line above measured.
    const std::size_t cluster = at == 0 ? 0 : previous_cluster_boundary(text, at);
    std::size_t restart = line_of(Caret{cluster});
    if (restart > 0) --restart;
    // Shaped lines depend on their whole paragraph (bidi levels, UAX #14's
    // context): it is laid out again from its start.
    if (options_.shaping == Shaping::full) {
        while (restart > 0 && lines_[restart - 1].wrapped) --restart;
    }

    // Old lines that begin past the edit can resume; they move by `delta`.
    const auto delta = static_cast<std::ptrdiff_t>(inserted) - static_cast<std::ptrdiff_t>(removed);
    std::size_t old = static_cast<std::size_t>(
        std::lower_bound(lines_.begin() + static_cast<std::ptrdiff_t>(restart), lines_.end(), at + removed,
                         [](const IndexedLine& l, std::size_t i) { return l.begin < i; }) -
        lines_.begin());
    const auto resumes = [&](std::size_t begin) {
        if (begin < at + inserted) return false;
        while (old < lines_.size() && static_cast<std::ptrdiff_t>(lines_[old].begin) + delta <
                                          static_cast<std::ptrdiff_t>(begin)) {
            ++old;
        }
        return old < lines_.size() && static_cast<std::ptrdiff_t>(lines_[old].begin) + delta ==
                                          static_cast<std::ptrdiff_t>(begin);
    };
    fresh_.clear();
    bool resumed = false;
    if (auto ok = append_lines(fonts, text, lines_[restart].begin, update_slice_bytes, fresh_, resumes, &resumed);
        !ok) {
        return ok;  // the index still describes the old text
    }
    const std::size_t kept_from = resumed ? old : lines_.size();
    for (std::size_t i = kept_from; i < lines_.size(); ++i) {
        lines_[i].begin = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(lines_[i].begin) + delta);
        lines_[i].end = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(lines_[i].end) + delta);
    }
    const auto first = lines_.begin() + static_cast<std::ptrdiff_t>(restart);
    const auto replaced = static_cast<std::ptrdiff_t>(kept_from - restart);
    const auto common = std::min(replaced, static_cast<std::ptrdiff_t>(fresh_.size()));
    std::copy(fresh_.begin(), fresh_.begin() + common, first);
    if (replaced > common) {
        lines_.erase(first + common, first + replaced);
    } else {
        lines_.insert(first + common, fresh_.begin() + common, fresh_.end());
    }
    text_size_ = text.size();
    // Shaping brought into a simple text: all of it goes to HarfBuzz.
    if (automatic_ && options_.shaping == Shaping::simple && !fresh_.empty()) {
        const std::size_t b = lines_[restart].begin, e = lines_[restart + fresh_.size() - 1].end;
        TextLayoutOptions probe = options_;
        probe.shaping = Shaping::automatic;
        if (!takes_simple_path(fonts, text.substr(b, e - b), size_px_, probe)) {
            TextLayoutOptions full = options_;
            full.shaping = Shaping::full;
            auto ok = reset(fonts, text, size_px_, full);
            automatic_ = true;
            return ok;
        }
    }
    return Ok{};
}

Status TextLineIndex::append_lines(FontFallback& fonts, std::string_view text, std::size_t begin, std::size_t slice,
                                   std::vector<IndexedLine>& out, const std::function<bool(std::size_t)>& resumes,
                                   bool* resumed) {
    *resumed = false;
    // Without a wrap width every line ends at a line break: a slice cannot
    // be cut inside one.
    // Shaped text is cut only at line breaks, for the same reason.
    const bool can_cut = options_.wrap && options_.max_width.has_value() && options_.shaping != Shaping::full;
    std::size_t pos = begin;
    while (true) {
        const std::size_t from = std::min(text.size(), pos + slice);
        std::size_t end = after_next_break(text, from);
        if (end == std::string_view::npos) end = text.size();
        bool cut = false;
        if (can_cut && end - pos > slice_cap_factor * slice) {
            const std::size_t cap = pos + slice_cap_factor * slice;
            end = is_cluster_boundary(text, cap) ? cap : previous_cluster_boundary(text, cap);
            cut = end > pos;
            if (!cut) end = text.size();  // a cluster of megabytes: lay it out whole
        }
        const std::string_view piece = text.substr(pos, end - pos);
        double line_height = 0;
        if (auto ok = layout_text_lines(scratch_, line_height, fonts, piece, size_px_, options_); !ok) return ok;
        line_height_ = line_height;
        laid_out_bytes_ += piece.size();
        const auto& lines = scratch_;
        std::size_t keep = lines.size(), next = end;
        if (end < text.size()) {
            if (cut) {
                // The last line may end where the cut is, and the one before
                // it measured the first cluster of the last (and its kerning
                // with the next glyph): both are laid out again.
                if (keep <= 2) {
                    slice *= 2;  // too few lines in this slice to keep any
                    continue;
                }
                keep -= 2;
                next = pos + lines[keep].begin;
            } else {
                keep -= 1;  // the empty line after the slice's last line break
            }
        }
        for (std::size_t i = 0; i < keep; ++i) {
            const IndexedLine line{pos + lines[i].begin, pos + lines[i].end, lines[i].wrapped};
            if (resumes && resumes(line.begin)) {
                *resumed = true;
                return Ok{};
            }
            out.push_back(line);
        }
        if (end >= text.size()) return Ok{};
        pos = next;
        slice = std::min(slice * 2, reset_slice_bytes);
    }
}

std::size_t TextLineIndex::line_of(Caret caret) const {
    if (lines_.empty()) return 0;
    const std::size_t index = std::min(caret.index, lines_.back().end);
    const auto after = std::upper_bound(lines_.begin(), lines_.end(), index,
                                        [](std::size_t i, const IndexedLine& line) { return i < line.begin; });
    std::size_t n = after == lines_.begin() ? 0 : static_cast<std::size_t>(after - lines_.begin()) - 1;
    if (caret.affinity == CaretAffinity::upstream && n > 0 && lines_[n].begin == index && lines_[n - 1].wrapped) --n;
    return n;
}

std::size_t TextLineIndex::line_at_y(double y) const {
    if (lines_.empty() || !(y > 0) || !(line_height_ > 0)) return 0;
    const double row = std::floor(y / line_height_);
    return row >= static_cast<double>(lines_.size()) ? lines_.size() - 1 : static_cast<std::size_t>(row);
}

Status layout_lines(TextLayout& out, FontFallback& fonts, std::string_view text, const TextLineIndex& index,
                    std::size_t first, std::size_t count) {
    if (index.empty()) {
        out = {};
        return Ok{};
    }
    first = std::min(first, index.size() - 1);
    const std::size_t last = first + std::max<std::size_t>(1, std::min(count, index.size() - first)) - 1;
    const std::size_t begin = index.line(first).begin, end = index.line(last).end;
    if (end > text.size() || begin > end) {
        out = {};
        return make_error(ErrorCode::invalid_argument, "layout_lines: the text is not the indexed one (" +
                                                           std::to_string(text.size()) + " bytes, lines up to " +
                                                           std::to_string(end) + ")");
    }
    return layout_text(out, fonts, text.substr(begin, end - begin), index.size_px(), index.options());
}

}  // namespace lucid
