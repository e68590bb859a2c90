// A Font's HarfBuzz view, made on first use and kept with the font
// (Font::shaping_face()): the hb_font_t that shapes its runs, scaled to its
// units per em so HarfBuzz's positions are exact font units, and what
// the simple layout path needs to know to leave HarfBuzz out.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

struct hb_font_t;

namespace lucid {

class ShapingFace {
public:
    // `face_index`: the face within a collection. Never fails: HarfBuzz
    // sanitizes what it reads, and a table it rejects shapes as absent.
    ShapingFace(std::span<const std::uint8_t> bytes, int face_index, std::uint32_t glyph_count);
    ~ShapingFace();
    ShapingFace(const ShapingFace&) = delete;
    ShapingFace& operator=(const ShapingFace&) = delete;

    hb_font_t* font() const { return font_; }

    // What the simple layout path must know of a glyph to tell whether
    // shaping could lay a run out differently (its text then goes to
    // HarfBuzz). Flags, from the lookups of the features HarfBuzz applies by
    // default to horizontal text, kerning aside (pair kerning is what the
    // simple path does itself):
    enum : std::uint8_t {
        changes_alone = 1,      // a substitution applies to it without context, a positioning other
                                // than kerning covers it, GDEF calls it a mark (shaping zeroes its
                                // advance), or it is .notdef (HarfBuzz may decompose what the font
                                // lacks): shaping may change any run holding it
        changes_in_sequence = 2,  // the input of a substitution of several glyphs (a ligature):
                                  // shaping may change a run where sequence_may_change says so
        changes_in_context = 4,   // substituted alone only within a context: shaping may change a
                                  // run holding a glyph of `context_glyph` too
        context_glyph = 8,
    };
    std::uint8_t flags(std::uint32_t glyph) const {
        return glyph < flags_.size() ? flags_[glyph] : std::uint8_t{changes_alone};
    }
    // The table flags() reads, for a caller that keeps it at hand.
    std::span<const std::uint8_t> flag_table() const { return flags_; }

    // Two adjacent changes_in_sequence glyphs: whether a substitution of
    // several glyphs may start with them (HarfBuzz asked of every sequence
    // of up to max_probed_sequence such glyphs that starts with the pair).
    // A font with more than max_probed_glyphs of them: every pair may.
    bool sequence_may_change(std::uint32_t first, std::uint32_t second) const {
        if (sequence_index_.empty()) return true;
        const std::uint8_t a = sequence_index_[first], b = sequence_index_[second];
        return (pairs_[a] >> b & 1) != 0;
    }
    static constexpr std::size_t max_probed_glyphs = 16;
    static constexpr std::size_t max_probed_sequence = 4;

private:
    void collect_flags();
    void probe_sequences(const std::vector<std::uint32_t>& lookups);

    hb_font_t* font_ = nullptr;
    std::vector<std::uint8_t> flags_;  // per glyph id
    std::vector<std::uint8_t> sequence_index_;  // per glyph id: its index among the changes_in_sequence glyphs
    std::array<std::uint32_t, max_probed_glyphs> pairs_{};  // pairs_[a] bit b: the pair (a, b) may change
};

}  // namespace lucid
