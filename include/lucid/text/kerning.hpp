// Pair kerning read from the font's own tables, applied the way HarfBuzz
// (6.0) applies it to horizontal left-to-right Latin text:
//
//  - GPOS: the script 'latn' (else 'DFLT', else 'dflt'), its language record
//    'dflt' (else its default LangSys), the first 'kern' feature that lists,
//    plus the required feature when it is a 'kern' feature. Of its lookups,
//    type 2 (PairPos) formats 1 and 2, also wrapped in type 9 (Extension);
//    Coverage and ClassDef formats 1 and 2. In one lookup the first subtable
//    that matches a pair decides it (format 1: the second glyph is in the
//    first one's PairSet; format 2: the first glyph is covered, whatever the
//    second: class 0 has its own values), even with a zero value; the
//    lookups' values add up. Lookup flags IgnoreBaseGlyphs/Ligatures/Marks,
//    MarkAttachmentType and mark filtering sets exclude a pair whose glyph
//    the GDEF classes that way.
//  - The legacy 'kern' table, version 0: format 0 subtables that are
//    horizontal and not cross-stream, summed (HarfBuzz ignores the override
//    and minimum bits); a mark as second glyph is skipped. Used, as in
//    HarfBuzz, only when that script and language list no GPOS 'kern'
//    feature (GPOS is then ignored, but for a required 'kern' feature).
//
// Of the value records, the XAdvance of either glyph and the XPlacement of
// the second are kept, as the positions HarfBuzz gives both glyphs and the
// pen after them (PairKerning). Not kept: the first glyph's XPlacement (it
// would move a glyph the previous pair placed), Y fields, and Device tables
// (HarfBuzz applies none without a ppem). Every field is still skipped at its
// correct size. Not supported: other lookup types in 'kern' (contextual or
// single adjustments), the Apple 'kern' (version 1) and 'kerx' tables,
// feature variations, the 'dist' feature, languages other than the default,
// and what only whole-run shaping does (a value record 2 consuming the
// second glyph, marks skipped between two glyphs).
//
// Everything is flattened at load into an open-addressing hash table keyed
// by (left, right), so a lookup is one probe and never allocates.
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <lucid/text/error.hpp>
#include <lucid/text/font.hpp>

namespace lucid {

// The second glyph is drawn at pen + advance + offset; the pen after it is
// pen + advance + its own advance (pen: after the first glyph's advance).
struct PairKerning {            // font units
    std::int32_t advance = 0;   // moves the second glyph and the rest of the line
    std::int32_t offset = 0;    // moves the second glyph only
    friend bool operator==(const PairKerning&, const PairKerning&) = default;
};

enum class KerningSource {
    none,
    gpos,        // the GPOS 'kern' feature of the script and language chosen above
    kern_table,  // the legacy 'kern' table (no GPOS 'kern' feature there)
};

class LUCID_API KerningTable {
public:
    KerningTable() = default;  // no kerning

    // Reads GPOS / kern (and GDEF, for lookup flags) of the face whose sfnt
    // header is at `face_offset` in `file`. Every read is bounds-checked: an
    // offset or array outside its table is a corrupt_font error naming the
    // table; formats it does not know are skipped, as HarfBuzz skips them.
    static Result<KerningTable> build(std::span<const std::uint8_t> file, std::uint32_t face_offset,
                                      std::uint32_t glyph_count);

    // The adjustment for `left` followed by `right`; zero when unkerned.
    PairKerning lookup(GlyphId left, GlyphId right) const {
        if (slots_.empty() || left >= 0xFFFF || right >= 0xFFFF) return {};
        const std::uint32_t key = (left << 16) | right;
        for (std::uint32_t i = slot_of(key);; i = (i + 1) & mask_) {
            const Slot& s = slots_[i];
            if (s.key == key) return {s.advance, s.offset};
            if (s.key == empty_key) return {};
        }
    }

    KerningSource source() const { return source_; }
    std::size_t pair_count() const { return pairs_; }             // kerned pairs stored
    std::size_t memory_bytes() const { return slots_.size() * sizeof(Slot); }

private:
    struct Slot {               // 12 bytes
        std::uint32_t key;      // left << 16 | right; empty_key when free
        std::int32_t advance;
        std::int32_t offset;
    };
    static_assert(sizeof(Slot) == 12);
    // Glyph ids are below 65535 (maxp.numGlyphs is 16-bit): no pair has this key.
    static constexpr std::uint32_t empty_key = 0xFFFFFFFFu;

    std::uint32_t slot_of(std::uint32_t key) const {  // Fibonacci hashing
        return static_cast<std::uint32_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
    }

    std::vector<Slot> slots_;   // power-of-two size, at most half full
    std::uint32_t mask_ = 0;
    std::uint32_t shift_ = 63;
    std::size_t pairs_ = 0;
    KerningSource source_ = KerningSource::none;
};

}  // namespace lucid
