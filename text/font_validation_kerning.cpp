// kern and GPOS, the parts stb_truetype reads: the first 'kern' subtable
// (stbtt_GetKerningTable*, stbtt__GetGlyphKernInfoAdvance) and GPOS pair
// adjustment lookups (stbtt__GetGlyphGPOSInfoAdvance). Every offset stb will
// follow must land inside the table; stb checks none of them.
#include <algorithm>
#include <cstdint>
#include <string>

#include "text/font_validation_detail.hpp"

namespace lucid::fontcheck {
namespace {

Error gpos_error(const std::string& problem) { return table_error("GPOS", problem); }

// Offsets are 16-bit and may all point at the same large subtable, so the
// walk is bounded by the number of array entries it visits. Real fonts need
// tens of thousands; stb itself walks every subtable on each kerning query.
constexpr std::uint64_t kMaxGposEntries = std::uint64_t{1} << 22;

struct Budget {
    std::uint64_t left = kMaxGposEntries;
    bool spend(std::uint64_t n) {
        if (n > left) return false;
        left -= n;
        return true;
    }
};
Error too_complex() {
    return gpos_error("has more than " + num(kMaxGposEntries) + " lookup, subtable and coverage entries");
}

// A Coverage table as stbtt__GetCoverageIndex reads it. `max_index` gets the
// largest coverage index it can return (-1 when none), because stb indexes
// the PairSet offsets with it before comparing it with pairSetCount.
Status check_coverage(Bytes gpos, std::uint64_t at, std::int64_t& max_index, Budget& budget) {
    max_index = -1;
    if (!gpos.has(at, 2)) return gpos_error("has a Coverage table outside the table");
    const std::uint16_t format = gpos.u16(at);
    if (format != 1 && format != 2) return Ok{};  // stb returns "not covered"
    if (!gpos.has(at, 4)) return gpos_error("has a truncated Coverage table");
    const std::uint32_t count = gpos.u16(at + 2);
    const std::uint64_t record = format == 1 ? 2 : 6;
    if (!gpos.has(at + 4, record * count))
        return gpos_error("has a Coverage table of " + num(count) + " entries running past the table");
    if (format == 1) {
        max_index = static_cast<std::int64_t>(count) - 1;
        return Ok{};
    }
    if (!budget.spend(count)) return too_complex();
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint64_t r = at + 4 + 6ull * i;
        const std::uint16_t start = gpos.u16(r), end = gpos.u16(r + 2);
        if (start > end) continue;  // never matched
        max_index = std::max<std::int64_t>(max_index, std::int64_t{gpos.u16(r + 4)} + (end - start));
    }
    return Ok{};
}

// A ClassDef table as stbtt__GetGlyphClass reads it.
Status check_class_def(Bytes gpos, std::uint64_t at) {
    if (!gpos.has(at, 2)) return gpos_error("has a ClassDef table outside the table");
    const std::uint16_t format = gpos.u16(at);
    if (format == 1) {
        if (!gpos.has(at, 6) || !gpos.has(at + 6, 2ull * gpos.u16(at + 4)))
            return gpos_error("has a format 1 ClassDef table running past the table");
    } else if (format == 2) {
        if (!gpos.has(at, 4) || !gpos.has(at + 4, 6ull * gpos.u16(at + 2)))
            return gpos_error("has a format 2 ClassDef table running past the table");
    }
    return Ok{};
}

// One PairPos subtable (lookup type 2). stb only uses valueFormat1 = 4
// (XAdvance), valueFormat2 = 0, and reads nothing else of other formats.
Status check_pair_pos(Bytes gpos, std::uint64_t at, Budget& budget) {
    if (!gpos.has(at, 4)) return gpos_error("has a PairPos subtable outside the table");
    const std::uint16_t format = gpos.u16(at);
    std::int64_t max_coverage = -1;
    if (auto s = check_coverage(gpos, at + gpos.u16(at + 2), max_coverage, budget); !s) return s;
    if (format != 1 && format != 2) return Ok{};
    if (!gpos.has(at, 8)) return gpos_error("has a truncated PairPos subtable");
    if (gpos.u16(at + 4) != 4 || gpos.u16(at + 6) != 0) return Ok{};

    if (format == 1) {
        if (!gpos.has(at, 10)) return gpos_error("has a truncated PairPos format 1 subtable");
        const std::uint32_t sets = gpos.u16(at + 8);
        if (max_coverage >= static_cast<std::int64_t>(sets))
            return gpos_error("has a PairPos subtable whose Coverage reaches index " +
                              num(static_cast<std::uint64_t>(max_coverage)) +
                              " but pairSetCount=" + num(sets));
        if (!gpos.has(at + 10, 2ull * sets))
            return gpos_error("has a PairPos subtable with pairSetCount=" + num(sets) +
                              " running past the table");
        if (!budget.spend(sets)) return too_complex();
        for (std::uint32_t i = 0; i < sets; ++i) {
            const std::uint64_t set = at + gpos.u16(at + 10 + 2ull * i);
            // pairValueCount, then {secondGlyph, xAdvance} records
            if (!gpos.has(set, 2) || !gpos.has(set + 2, 4ull * gpos.u16(set)))
                return gpos_error("has a PairSet running past the table");
        }
        return Ok{};
    }
    if (!gpos.has(at, 16)) return gpos_error("has a truncated PairPos format 2 subtable");
    if (auto s = check_class_def(gpos, at + gpos.u16(at + 8)); !s) return s;
    if (auto s = check_class_def(gpos, at + gpos.u16(at + 10)); !s) return s;
    const std::uint64_t class1 = gpos.u16(at + 12), class2 = gpos.u16(at + 14);
    if (!gpos.has(at + 16, 2 * class1 * class2))
        return gpos_error("has a PairPos class matrix of " + num(class1) + "x" + num(class2) +
                          " running past the table");
    return Ok{};
}

}  // namespace

Status check_kern(Bytes kern) {
    // version, nTables, then the first subtable: version, length, coverage,
    // nPairs, searchRange, entrySelector, rangeShift, pairs[6 each].
    if (!kern.has(0, 4)) return table_error("kern", "is shorter than its 4-byte header");
    if (kern.u16(2) < 1) return Ok{};  // no subtable (or Apple's 32-bit version): stb stops
    if (!kern.has(0, 10)) return table_error("kern", "has a truncated subtable header");
    if (kern.u16(8) != 1) return Ok{};  // not horizontal format 0: stb stops
    if (!kern.has(0, 18)) return table_error("kern", "has a truncated format 0 subtable");
    const std::uint32_t pairs = kern.u16(10);
    if (!kern.has(18, 6ull * pairs))
        return table_error("kern", "is " + num(kern.size()) + " bytes but nPairs=" + num(pairs) +
                                       " needs " + num(18 + 6ull * pairs));
    return Ok{};
}

Status check_gpos(Bytes gpos) {
    if (!gpos.has(0, 4)) return gpos_error("is shorter than its version field");
    if (gpos.u16(0) != 1 || gpos.u16(2) != 0) return Ok{};  // stb only reads version 1.0
    if (!gpos.has(0, 10)) return gpos_error("is shorter than its 10-byte header");
    const std::uint64_t list = gpos.u16(8);
    if (!gpos.has(list, 2)) return gpos_error("has its LookupList outside the table");
    const std::uint32_t lookups = gpos.u16(list);
    if (!gpos.has(list + 2, 2ull * lookups))
        return gpos_error("has a LookupList of " + num(lookups) + " lookups running past the table");
    Budget budget;
    for (std::uint32_t i = 0; i < lookups; ++i) {
        const std::uint64_t lookup = list + gpos.u16(list + 2 + 2ull * i);
        // stb reads lookupType and subTableCount of every lookup
        if (!gpos.has(lookup, 6)) return gpos_error("has lookup " + num(i) + " outside the table");
        if (gpos.u16(lookup) != 2) continue;
        const std::uint32_t subtables = gpos.u16(lookup + 4);
        if (!gpos.has(lookup + 6, 2ull * subtables))
            return gpos_error("has lookup " + num(i) + " with " + num(subtables) +
                              " subtables running past the table");
        if (!budget.spend(1 + subtables)) return too_complex();
        for (std::uint32_t k = 0; k < subtables; ++k)
            if (auto s = check_pair_pos(gpos, lookup + gpos.u16(lookup + 6 + 2ull * k), budget); !s) return s;
    }
    return Ok{};
}

}  // namespace lucid::fontcheck
