// KerningTable::build: finds the kern lookups (or the legacy 'kern' table),
// enumerates every kerned pair once and stores the sums in the hash table.
//
// [SECTION] Limits and small readers (table directory, value records)
// [SECTION] Coverage and ClassDef
// [SECTION] GDEF glyph properties, for lookup flags
// [SECTION] PairPos subtables
// [SECTION] GPOS lookups for 'kern': what HarfBuzz applies to Latin text
// [SECTION] Flattening: GPOS subtables into pairs
// [SECTION] Legacy 'kern' table
// KerningTable::build: the pairs summed into the hash table
//
// Each table is read through fontcheck::Bytes (reads outside it yield 0),
// and every offset and array is checked with has() before it is trusted.
#include <lucid/text/kerning.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "text/font_validation_detail.hpp"

namespace lucid {
namespace {

using fontcheck::Bytes;
using fontcheck::num;
using fontcheck::table_error;

// =============================================================================
// [SECTION] Limits and small readers
// =============================================================================

// Offsets in GPOS may alias, so a few hundred bytes can describe billions
// of pairs. The limits bound the memory (pairs, before summing: 12 MiB) and
// the time a font can cost; real fonts stay far below (DejaVu Sans: 2727).
constexpr std::size_t kMaxPairs = std::size_t{1} << 20;
constexpr std::uint64_t kMaxSteps = std::uint64_t{1} << 26;   // glyphs and pairs visited, table probes

constexpr std::uint16_t kIgnoreFlags = 0x000E;       // IgnoreBaseGlyphs | IgnoreLigatures | IgnoreMarks
constexpr std::uint16_t kIgnoreMarks = 0x0008;
constexpr std::uint16_t kUseMarkFilteringSet = 0x0010;
constexpr std::uint16_t kMarkAttachmentType = 0xFF00;

constexpr std::uint32_t tag_of(const char (&s)[5]) {
    return (std::uint32_t(std::uint8_t(s[0])) << 24) | (std::uint32_t(std::uint8_t(s[1])) << 16) |
           (std::uint32_t(std::uint8_t(s[2])) << 8) | std::uint32_t(std::uint8_t(s[3]));
}

// A table of the face, the first directory record with the tag (as stb and
// the validator choose); nullopt when absent.
Result<std::optional<Bytes>> find_table(Bytes file, std::uint64_t face, std::string_view tag) {
    if (!file.has(face, 12)) return table_error(tag, "cannot be found: the sfnt header is outside the file");
    const std::uint32_t count = file.u16(face + 4);
    if (!file.has(face + 12, 16ull * count))
        return table_error(tag, "cannot be found: the table directory runs past the file");
    const auto record = fontcheck::find_table_record(file, face + 12, count, tag);
    if (!record || record->offset == 0) return std::optional<Bytes>{};
    if (!file.has(record->offset, record->length))
        return table_error(tag, "at offset " + num(record->offset) + " with length " + num(record->length) +
                                    " runs past the end of the file");
    return std::optional<Bytes>{file.sub(record->offset, record->length)};
}

// A ValueRecord layout. HarfBuzz sizes a record by all 16 format bits and
// reads the fields in bit order; so does this.
struct ValueFormat {
    std::uint16_t bits = 0;
    std::uint64_t size() const { return 2u * static_cast<unsigned>(std::popcount(bits)); }
    std::int32_t field(Bytes t, std::uint64_t record, std::uint16_t flag) const {
        if (!(bits & flag)) return 0;
        return t.s16(record + 2u * static_cast<unsigned>(std::popcount(std::uint16_t(bits & (flag - 1)))));
    }
};
constexpr std::uint16_t kXPlacement = 0x0001;
constexpr std::uint16_t kXAdvance = 0x0004;

// The table an Offset16 at `field` points to, from `base`; nullopt for the
// null offset 0, which HarfBuzz reads as an empty table.
std::optional<std::uint64_t> offset16(Bytes t, std::uint64_t base, std::uint64_t field) {
    if (const std::uint16_t o = t.u16(field)) return base + o;
    return std::nullopt;
}

// Work counter shared by one build; every loop over font data charges it.
struct Budget {
    std::uint64_t steps = 0;
    bool spend(std::uint64_t n) { return (steps += n) <= kMaxSteps; }
};

Error too_complex(std::string_view tag) {
    return table_error(tag, "describes more kerning work than Lucid allows (" + num(kMaxSteps) +
                                " steps or " + num(kMaxPairs) + " pairs)");
}

// =============================================================================
// [SECTION] Coverage and ClassDef
// =============================================================================

// Both are looked up by binary search, as HarfBuzz does, so a font with
// unsorted arrays gets the same answers; enumeration goes through the same
// lookup to stay consistent with it.
struct Coverage {
    Bytes t;
    std::uint64_t at = 0;
    std::uint16_t format = 0;  // 0: a format HarfBuzz does not know: covers nothing
    std::uint32_t count = 0;

    std::optional<std::uint32_t> index_of(std::uint32_t glyph) const {
        std::uint32_t lo = 0, hi = count;
        while (lo < hi) {
            const std::uint32_t mid = lo + (hi - lo) / 2;
            if (format == 1) {
                const std::uint32_t g = t.u16(at + 4 + 2ull * mid);
                if (glyph < g) hi = mid;
                else if (glyph > g) lo = mid + 1;
                else return mid;
            } else {
                const std::uint64_t r = at + 4 + 6ull * mid;
                if (glyph < t.u16(r)) hi = mid;
                else if (glyph > t.u16(r + 2)) lo = mid + 1;
                else return std::uint32_t{t.u16(r + 4)} + (glyph - t.u16(r));
            }
        }
        return std::nullopt;
    }
    // f(glyph) for every listed glyph (duplicates possible) until f returns false.
    template <typename F>
    void for_each_listed(F&& f) const {
        for (std::uint32_t i = 0; i < count; ++i) {
            if (format == 1) {
                if (!f(std::uint32_t{t.u16(at + 4 + 2ull * i)})) return;
            } else {
                const std::uint64_t r = at + 4 + 6ull * i;
                for (std::uint32_t g = t.u16(r), end = t.u16(r + 2); g <= end; ++g)
                    if (!f(g)) return;
            }
        }
    }
};

Result<Coverage> read_coverage(Bytes t, std::optional<std::uint64_t> where, std::string_view tag) {
    if (!where) return Coverage{};
    const std::uint64_t at = *where;
    if (!t.has(at, 4)) return table_error(tag, "has a Coverage table at " + num(at) + " outside the table");
    Coverage c{t, at, t.u16(at), t.u16(at + 2)};
    if (c.format != 1 && c.format != 2) return Coverage{};
    const std::uint64_t record = c.format == 1 ? 2 : 6;
    if (!t.has(at + 4, record * c.count))
        return table_error(tag, "has a Coverage table of " + num(c.count) + " entries running past the table");
    return c;
}

struct ClassDef {
    Bytes t;
    std::uint64_t at = 0;
    std::uint16_t format = 0;  // 0: absent or unknown: every glyph is in class 0
    std::uint32_t first = 0;   // format 1: startGlyph
    std::uint32_t count = 0;

    std::uint32_t class_of(std::uint32_t glyph) const {
        if (format == 1) return glyph >= first && glyph - first < count ? t.u16(at + 6 + 2ull * (glyph - first)) : 0;
        std::uint32_t lo = 0, hi = format == 2 ? count : 0;
        while (lo < hi) {
            const std::uint32_t mid = lo + (hi - lo) / 2;
            const std::uint64_t r = at + 4 + 6ull * mid;
            if (glyph < t.u16(r)) hi = mid;
            else if (glyph > t.u16(r + 2)) lo = mid + 1;
            else return t.u16(r + 4);
        }
        return 0;
    }
    // f(glyph) for every glyph given a class explicitly (duplicates possible)
    // until f returns false.
    template <typename F>
    void for_each_listed(F&& f) const {
        if (format == 1) {
            for (std::uint32_t i = 0; i < count; ++i)
                if (!f(first + i)) return;
        } else if (format == 2) {
            for (std::uint32_t i = 0; i < count; ++i) {
                const std::uint64_t r = at + 4 + 6ull * i;
                for (std::uint32_t g = t.u16(r), end = t.u16(r + 2); g <= end; ++g)
                    if (!f(g)) return;
            }
        }
    }
};

Result<ClassDef> read_class_def(Bytes t, std::optional<std::uint64_t> where, std::string_view tag) {
    if (!where) return ClassDef{};
    const std::uint64_t at = *where;
    if (!t.has(at, 2)) return table_error(tag, "has a ClassDef table at " + num(at) + " outside the table");
    ClassDef c{t, at, t.u16(at)};
    if (c.format == 1) {
        c.first = t.u16(at + 2);
        c.count = t.u16(at + 4);
        if (!t.has(at, 6) || !t.has(at + 6, 2ull * c.count))
            return table_error(tag, "has a format 1 ClassDef table running past the table");
    } else if (c.format == 2) {
        c.count = t.u16(at + 2);
        if (!t.has(at, 4) || !t.has(at + 4, 6ull * c.count))
            return table_error(tag, "has a format 2 ClassDef table running past the table");
    } else {
        return ClassDef{};
    }
    return c;
}

// =============================================================================
// [SECTION] GDEF glyph properties
// =============================================================================

// HarfBuzz's glyph properties: base 0x02, ligature 0x04, mark 0x08 with the
// mark attachment class in the high byte, 0 for classes 0 and 4. Without a
// GlyphClassDef HarfBuzz guesses marks from Unicode; here every glyph is then
// a base glyph (the kerning tables know glyphs, not characters).
struct GlyphProps {
    std::vector<std::uint16_t> props;  // per glyph; empty: all base
    Bytes gdef;
    std::uint64_t mark_sets = 0;       // MarkGlyphSetsDef offset, 0 if none
    std::uint32_t mark_set_count = 0;

    std::uint16_t of(std::uint32_t glyph) const {
        if (props.empty()) return 0x02;
        return glyph < props.size() ? props[glyph] : 0;
    }

    Result<bool> in_mark_set(std::uint32_t set, std::uint32_t glyph, Budget& budget) const {
        if (set >= mark_set_count) return false;  // HarfBuzz: an empty set
        if (!budget.spend(16)) return too_complex("GDEF");
        const std::uint32_t offset = gdef.u32(mark_sets + 4 + 4ull * set);
        auto coverage = read_coverage(gdef, offset ? std::optional<std::uint64_t>(mark_sets + offset) : std::nullopt, "GDEF");
        if (!coverage) return coverage.error();
        return coverage->index_of(glyph).has_value();
    }

    // Whether a lookup with these flags skips the glyph (HarfBuzz's check_glyph_property).
    Result<bool> skips(std::uint16_t flags, std::uint16_t filter_set, std::uint32_t glyph, Budget& budget) const {
        const std::uint16_t p = of(glyph);
        if (p & flags & kIgnoreFlags) return true;
        if (!(p & 0x08)) return false;
        if (flags & kUseMarkFilteringSet) {
            auto in = in_mark_set(filter_set, glyph, budget);
            if (!in) return in.error();
            return !*in;
        }
        if (flags & kMarkAttachmentType) return (flags & kMarkAttachmentType) != (p & kMarkAttachmentType);
        return false;
    }
};

Result<GlyphProps> read_glyph_props(std::optional<Bytes> gdef, std::uint32_t glyph_count, Budget& budget) {
    GlyphProps out;
    if (!gdef) return out;
    const Bytes t = *gdef;
    if (!t.has(0, 12)) return table_error("GDEF", "is shorter than its 12-byte header");
    if (t.u16(0) != 1) return out;  // unknown major version: HarfBuzz ignores the table
    out.gdef = t;
    if (t.u16(2) >= 2 && t.has(0, 14) && t.u16(12) != 0) {
        out.mark_sets = t.u16(12);
        if (!t.has(out.mark_sets, 4)) return table_error("GDEF", "has its MarkGlyphSetsDef outside the table");
        if (t.u16(out.mark_sets) == 1) {
            out.mark_set_count = t.u16(out.mark_sets + 2);
            if (!t.has(out.mark_sets + 4, 4ull * out.mark_set_count))
                return table_error("GDEF", "has a MarkGlyphSetsDef of " + num(out.mark_set_count) +
                                               " sets running past the table");
        }
    }
    if (t.u16(4) == 0) return out;
    auto classes = read_class_def(t, offset16(t, 0, 4), "GDEF");
    if (!classes) return classes.error();
    auto attach = read_class_def(t, offset16(t, 0, 10), "GDEF");
    if (!attach) return attach.error();
    if (!budget.spend(2ull * glyph_count)) return too_complex("GDEF");
    out.props.resize(glyph_count);
    for (std::uint32_t g = 0; g < glyph_count; ++g) {
        switch (classes->class_of(g)) {
            case 1: out.props[g] = 0x02; break;
            case 2: out.props[g] = 0x04; break;
            case 3: out.props[g] = static_cast<std::uint16_t>(0x08 | ((attach->class_of(g) & 0xFF) << 8)); break;
            default: out.props[g] = 0; break;
        }
    }
    return out;
}

// =============================================================================
// [SECTION] PairPos subtables
// =============================================================================

struct PairPos {
    std::uint16_t format = 0;  // 1 or 2
    std::uint64_t at = 0;      // in GPOS
    ValueFormat v1, v2;
    Coverage coverage;
    std::uint32_t set_count = 0;                      // format 1
    ClassDef class1, class2;                          // format 2
    std::uint32_t class1_count = 0, class2_count = 0; // format 2

    std::uint64_t record_size() const { return v1.size() + v2.size(); }
    // The second glyph's XAdvance moves the rest of the line but not the
    // glyph itself, so it folds into `advance` and is taken back in `offset`.
    PairKerning value_at(Bytes t, std::uint64_t record) const {
        const std::int32_t advance2 = v2.field(t, record + v1.size(), kXAdvance);
        return {v1.field(t, record, kXAdvance) + advance2,
                v2.field(t, record + v1.size(), kXPlacement) - advance2};
    }
    // Format 1: the record for `right` in PairSet `set` (HarfBuzz's binary search).
    std::optional<std::uint64_t> find_in_set(Bytes t, std::uint32_t set, std::uint32_t right) const {
        const auto where = set < set_count ? offset16(t, at, at + 10 + 2ull * set) : std::nullopt;
        if (!where) return std::nullopt;
        const std::uint64_t base = *where;
        const std::uint64_t stride = 2 + record_size();
        std::uint32_t lo = 0, hi = t.u16(base);
        while (lo < hi) {
            const std::uint32_t mid = lo + (hi - lo) / 2;
            const std::uint64_t r = base + 2 + stride * mid;
            const std::uint32_t g = t.u16(r);
            if (right < g) hi = mid;
            else if (right > g) lo = mid + 1;
            else return r + 2;
        }
        return std::nullopt;
    }
    // Whether HarfBuzz's apply() takes the pair (ending the lookup's search
    // through its subtables), and with which value. Format 2 takes every
    // pair whose first glyph is covered: class 0 of ClassDef2 (the glyphs it
    // does not list) has its own column. (HarfBuzz 6.0 does so; later
    // versions let class 0 fall through to the next subtable.)
    std::optional<PairKerning> match(Bytes t, std::uint32_t left, std::uint32_t right) const {
        const auto index = coverage.index_of(left);
        if (!index) return std::nullopt;
        if (format == 1) {
            const auto record = find_in_set(t, *index, right);
            if (!record) return std::nullopt;
            return value_at(t, *record);
        }
        const std::uint32_t c2 = class2.class_of(right);
        const std::uint32_t c1 = class1.class_of(left);
        if (c1 >= class1_count || c2 >= class2_count) return std::nullopt;
        return value_at(t, at + 16 + (std::uint64_t{c1} * class2_count + c2) * record_size());
    }
};

// A PairPos subtable with every array it refers to checked; nullopt for a
// format HarfBuzz does not know.
Result<std::optional<PairPos>> read_pair_pos(Bytes t, std::uint64_t at) {
    if (!t.has(at, 8)) return table_error("GPOS", "has a PairPos subtable at " + num(at) + " outside the table");
    PairPos p;
    p.format = t.u16(at);
    p.at = at;
    if (p.format != 1 && p.format != 2) return std::optional<PairPos>{};
    p.v1.bits = t.u16(at + 4);
    p.v2.bits = t.u16(at + 6);
    auto coverage = read_coverage(t, offset16(t, at, at + 2), "GPOS");
    if (!coverage) return coverage.error();
    p.coverage = *coverage;
    if (p.format == 1) {
        if (!t.has(at, 10)) return table_error("GPOS", "has a truncated PairPos format 1 subtable");
        p.set_count = t.u16(at + 8);
        if (!t.has(at + 10, 2ull * p.set_count))
            return table_error("GPOS", "has a PairPos subtable with pairSetCount=" + num(p.set_count) +
                                           " running past the table");
        for (std::uint32_t i = 0; i < p.set_count; ++i) {
            const auto where = offset16(t, at, at + 10 + 2ull * i);
            if (!where) continue;
            const std::uint64_t set = *where;
            if (!t.has(set, 2) || !t.has(set + 2, (2 + p.record_size()) * t.u16(set)))
                return table_error("GPOS", "has a PairSet running past the table");
        }
    } else {
        if (!t.has(at, 16)) return table_error("GPOS", "has a truncated PairPos format 2 subtable");
        auto c1 = read_class_def(t, offset16(t, at, at + 8), "GPOS");
        if (!c1) return c1.error();
        auto c2 = read_class_def(t, offset16(t, at, at + 10), "GPOS");
        if (!c2) return c2.error();
        p.class1 = *c1;
        p.class2 = *c2;
        p.class1_count = t.u16(at + 12);
        p.class2_count = t.u16(at + 14);
        if (!t.has(at + 16, std::uint64_t{p.class1_count} * p.class2_count * p.record_size()))
            return table_error("GPOS", "has a PairPos class matrix of " + num(p.class1_count) + "x" +
                                           num(p.class2_count) + " running past the table");
    }
    return std::optional<PairPos>{p};
}

// =============================================================================
// [SECTION] GPOS lookups for 'kern': what HarfBuzz applies to Latin text
// =============================================================================

struct Lookup {
    std::uint16_t flags = 0;
    std::uint16_t filter_set = 0;
    std::vector<PairPos> subtables;  // PairPos only, in order
};

// What HarfBuzz decides for Latin text: whether the chosen script and
// language list a 'kern' feature (if not, the legacy 'kern' table is used),
// and the PairPos lookups to apply, in index order.
struct GposKerning {
    bool kern_feature = false;
    std::vector<Lookup> lookups;
};

// A list of tag + Offset16 records (ScriptList, FeatureList, LangSys records
// of a Script) at `list`: its count, checked to fit; 0 for a null list.
Result<std::uint32_t> record_count(Bytes t, std::optional<std::uint64_t> list, std::string_view what) {
    if (!list) return 0u;
    if (!t.has(*list, 2) || !t.has(*list + 2, 6ull * t.u16(*list)))
        return table_error("GPOS", "has a " + std::string(what) + " running past the table");
    return std::uint32_t{t.u16(*list)};
}

// Index of the first record tagged `tag`, or nullopt.
std::optional<std::uint32_t> find_record(Bytes t, std::uint64_t list, std::uint32_t count, std::uint32_t tag) {
    for (std::uint32_t i = 0; i < count; ++i)
        if (t.u32(list + 2 + 6ull * i) == tag) return i;
    return std::nullopt;
}

Result<Lookup> read_lookup(Bytes t, std::uint64_t at) {
    if (!t.has(at, 6)) return table_error("GPOS", "has a lookup at " + num(at) + " outside the table");
    const std::uint16_t type = t.u16(at);
    Lookup lookup;
    lookup.flags = t.u16(at + 2);
    const std::uint32_t count = t.u16(at + 4);
    if (!t.has(at + 6, 2ull * count + ((lookup.flags & kUseMarkFilteringSet) ? 2 : 0)))
        return table_error("GPOS", "has a lookup with " + num(count) + " subtables running past the table");
    if (lookup.flags & kUseMarkFilteringSet) lookup.filter_set = t.u16(at + 6 + 2ull * count);
    if (type != 2 && type != 9) return lookup;
    for (std::uint32_t i = 0; i < count; ++i) {
        auto sub = offset16(t, at, at + 6 + 2ull * i);
        if (sub && type == 9) {  // Extension: format 1, extensionLookupType, Offset32
            if (!t.has(*sub, 8)) return table_error("GPOS", "has an Extension subtable outside the table");
            const std::uint32_t offset = t.u32(*sub + 4);
            if (t.u16(*sub) != 1 || t.u16(*sub + 2) != 2 || offset == 0) continue;
            sub = *sub + offset;
        }
        if (!sub) continue;
        auto pair = read_pair_pos(t, *sub);
        if (!pair) return pair.error();
        if (*pair) lookup.subtables.push_back(**pair);
    }
    return lookup;
}

Result<GposKerning> read_gpos(std::optional<Bytes> table) {
    GposKerning out;
    if (!table) return out;
    const Bytes t = *table;
    if (!t.has(0, 10)) return table_error("GPOS", "is shorter than its 10-byte header");
    if (t.u16(0) != 1) return out;  // HarfBuzz reads version 1.x only

    const auto features = offset16(t, 0, 6);
    auto feature_count = record_count(t, features, "FeatureList");
    if (!feature_count) return feature_count.error();

    // Script 'latn', else 'DFLT', else 'dflt'; then its language record
    // 'dflt', else its default LangSys (no language is asked for).
    const auto scripts = offset16(t, 0, 4);
    auto script_count = record_count(t, scripts, "ScriptList");
    if (!script_count) return script_count.error();
    std::optional<std::uint32_t> script;
    for (const std::uint32_t tag : {tag_of("latn"), tag_of("DFLT"), tag_of("dflt")})
        if (!script && scripts) script = find_record(t, *scripts, *script_count, tag);
    if (!script) return out;
    const auto s = offset16(t, *scripts, *scripts + 2 + 6ull * *script + 4);
    if (!s) return out;
    if (!t.has(*s, 2)) return table_error("GPOS", "has a Script table outside the table");
    auto lang_count = record_count(t, *s + 2, "Script table");
    if (!lang_count) return lang_count.error();
    auto lang = offset16(t, *s, *s);
    if (auto dflt = find_record(t, *s + 2, *lang_count, tag_of("dflt")))
        lang = offset16(t, *s, *s + 2 + 2 + 6ull * *dflt + 4);
    if (!lang) return out;
    if (!t.has(*lang, 6) || !t.has(*lang + 6, 2ull * t.u16(*lang + 4)))
        return table_error("GPOS", "has a LangSys table running past the table");

    // The first 'kern' feature listed (HarfBuzz takes only that one), and the
    // required feature if it is a 'kern' feature too.
    auto is_kern = [&](std::uint32_t f) {
        return f < *feature_count && t.u32(*features + 2 + 6ull * f) == tag_of("kern");
    };
    std::vector<std::uint32_t> chosen;
    if (const std::uint32_t required = t.u16(*lang + 2); is_kern(required)) chosen.push_back(required);
    for (std::uint32_t i = 0, n = t.u16(*lang + 4); i < n; ++i) {
        if (const std::uint32_t f = t.u16(*lang + 6 + 2ull * i); is_kern(f)) {
            chosen.push_back(f);
            out.kern_feature = true;
            break;
        }
    }
    if (chosen.empty()) return out;

    const auto lookups = offset16(t, 0, 8);
    if (lookups && (!t.has(*lookups, 2) || !t.has(*lookups + 2, 2ull * t.u16(*lookups))))
        return table_error("GPOS", "has a LookupList running past the table");
    const std::uint32_t lookup_count = lookups ? t.u16(*lookups) : 0;
    std::vector<std::uint32_t> indices;
    for (const std::uint32_t f : chosen) {
        const auto feature = offset16(t, *features, *features + 2 + 6ull * f + 4);
        if (!feature) continue;
        if (!t.has(*feature, 4) || !t.has(*feature + 4, 2ull * t.u16(*feature + 2)))
            return table_error("GPOS", "has a Feature table running past the table");
        for (std::uint32_t i = 0, n = t.u16(*feature + 2); i < n; ++i) {
            const std::uint32_t index = t.u16(*feature + 4 + 2ull * i);
            if (index < lookup_count) indices.push_back(index);  // HarfBuzz skips others
        }
    }
    // Each lookup once, in index order (HarfBuzz merges duplicates).
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    for (const std::uint32_t index : indices) {
        const auto at = offset16(t, *lookups, *lookups + 2 + 2ull * index);
        if (!at) continue;
        auto lookup = read_lookup(t, *at);
        if (!lookup) return lookup.error();
        if (!lookup->subtables.empty()) out.lookups.push_back(std::move(*lookup));
    }
    return out;
}

// =============================================================================
// [SECTION] Flattening: GPOS subtables into pairs
// =============================================================================

struct Entry {
    std::uint32_t key;
    PairKerning value;
};

// Collects every pair a source kerns, then sums and stores them.
class Flattener {
public:
    Flattener(std::uint32_t glyph_count, Budget& budget) : seen_(glyph_count, 0), budget_(budget) {}

    // Glyphs the font does not have are dropped: no lookup can ask for them.
    Status add(std::uint32_t left, std::uint32_t right, PairKerning v, std::string_view tag) {
        if (v == PairKerning{} || left >= glyph_count() || right >= glyph_count()) return Ok{};
        if (entries_.size() >= kMaxPairs) return too_complex(tag);
        entries_.push_back({(left << 16) | right, v});
        return Ok{};
    }

    // The glyphs that `listed` (a Coverage or ClassDef) lists, each once and
    // below glyph_count: a fresh stamp marks the ones already taken.
    template <typename Listed>
    Result<std::vector<std::uint32_t>> unique_glyphs(const Listed& listed, std::string_view tag) {
        ++stamp_;
        std::vector<std::uint32_t> out;
        bool over = false;
        listed.for_each_listed([&](std::uint32_t g) {
            if (!budget_.spend(1)) return !(over = true);
            if (g < seen_.size() && seen_[g] != stamp_) {
                seen_[g] = stamp_;
                out.push_back(g);
            }
            return true;
        });
        if (over) return too_complex(tag);
        return out;
    }

    Budget& budget() { return budget_; }
    std::uint32_t glyph_count() const { return static_cast<std::uint32_t>(seen_.size()); }

    // Sums the entries of equal pairs, drops zero sums, and returns them
    // sorted. Sums saturate: thousands of lookups could overflow 32 bits.
    std::vector<Entry> finish() {
        std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
        std::vector<Entry> out;
        for (std::size_t i = 0; i < entries_.size();) {
            std::int64_t advance = 0, offset = 0;
            std::size_t j = i;
            for (; j < entries_.size() && entries_[j].key == entries_[i].key; ++j) {
                advance += entries_[j].value.advance;
                offset += entries_[j].value.offset;
            }
            const PairKerning sum{saturate(advance), saturate(offset)};
            if (sum != PairKerning{}) out.push_back({entries_[i].key, sum});
            i = j;
        }
        return out;
    }

private:
    static std::int32_t saturate(std::int64_t v) {
        using limits = std::numeric_limits<std::int32_t>;
        return static_cast<std::int32_t>(std::clamp<std::int64_t>(v, limits::min(), limits::max()));
    }

    std::vector<Entry> entries_;
    std::vector<std::uint32_t> seen_;
    std::uint32_t stamp_ = 0;
    Budget& budget_;
};

// Whether `lookup` skips either glyph of the pair because of its flags.
Result<bool> lookup_skips(const Lookup& lookup, const GlyphProps& props, std::uint32_t left, std::uint32_t right,
                          Budget& budget) {
    for (const std::uint32_t g : {left, right}) {
        auto s = props.skips(lookup.flags, lookup.filter_set, g, budget);
        if (!s) return s.error();
        if (*s) return true;
    }
    return false;
}

// Adds the pairs that subtable `k` of `lookup` decides: those it matches
// and no earlier subtable of the lookup matches (HarfBuzz stops at the
// first subtable that matches, even with a zero value).
Status flatten_subtable(Bytes gpos, const Lookup& lookup, std::size_t k, const GlyphProps& props, Flattener& out) {
    const PairPos& p = lookup.subtables[k];
    Budget& budget = out.budget();
    auto emit = [&](std::uint32_t left, std::uint32_t right, PairKerning v) -> Status {
        if (v == PairKerning{}) return Ok{};
        if (!budget.spend(1 + k)) return too_complex("GPOS");
        for (std::size_t e = 0; e < k; ++e)
            if (lookup.subtables[e].match(gpos, left, right)) return Ok{};
        auto skipped = lookup_skips(lookup, props, left, right, budget);
        if (!skipped) return skipped.error();
        if (*skipped) return Ok{};
        return out.add(left, right, v, "GPOS");
    };

    // Left glyphs: each covered glyph once, at the index the lookup finds.
    auto lefts = out.unique_glyphs(p.coverage, "GPOS");
    if (!lefts) return lefts.error();

    if (p.format == 1) {
        const std::uint64_t stride = 2 + p.record_size();
        for (const std::uint32_t left : *lefts) {
            const auto found = p.coverage.index_of(left);
            if (!found || *found >= p.set_count) continue;
            const std::uint32_t set = *found;
            const auto where = offset16(gpos, p.at, p.at + 10 + 2ull * set);
            if (!where) continue;
            const std::uint64_t base = *where;
            const std::uint32_t n = gpos.u16(base);
            if (!budget.spend(n)) return too_complex("GPOS");
            for (std::uint32_t i = 0; i < n; ++i) {
                const std::uint64_t r = base + 2 + stride * i;
                const std::uint32_t right = gpos.u16(r);
                // A repeated second glyph counts once: where the search lands.
                if (p.find_in_set(gpos, set, right) != r + 2) continue;
                if (auto s = emit(left, right, p.value_at(gpos, r + 2)); !s) return s;
            }
        }
        return Ok{};
    }

    // Format 2: right glyphs grouped by class. Class 0 holds every glyph
    // ClassDef2 does not list: they are gathered only if a value needs them.
    auto rights = out.unique_glyphs(p.class2, "GPOS");
    if (!rights) return rights.error();
    std::vector<std::vector<std::uint32_t>> by_class(p.class2_count);
    for (const std::uint32_t right : *rights)
        if (const std::uint32_t c = p.class2.class_of(right); c != 0 && c < p.class2_count) by_class[c].push_back(right);
    bool class0_gathered = p.class2_count == 0;
    auto gather_class0 = [&]() -> Status {
        class0_gathered = true;
        if (!budget.spend(out.glyph_count())) return too_complex("GPOS");
        for (std::uint32_t g = 0; g < out.glyph_count(); ++g)
            if (p.class2.class_of(g) == 0) by_class[0].push_back(g);
        return Ok{};
    };
    for (const std::uint32_t left : *lefts) {
        const std::uint32_t c1 = p.class1.class_of(left);
        if (c1 >= p.class1_count || !p.coverage.index_of(left)) continue;
        const std::uint64_t row = p.at + 16 + std::uint64_t{c1} * p.class2_count * p.record_size();
        if (!budget.spend(p.class2_count)) return too_complex("GPOS");
        for (std::uint32_t c2 = 0; c2 < p.class2_count; ++c2) {
            const PairKerning v = p.value_at(gpos, row + std::uint64_t{c2} * p.record_size());
            if (v == PairKerning{}) continue;
            if (c2 == 0 && !class0_gathered)
                if (auto s = gather_class0(); !s) return s;
            for (const std::uint32_t right : by_class[c2])
                if (auto s = emit(left, right, v); !s) return s;
        }
    }
    return Ok{};
}

// =============================================================================
// [SECTION] Legacy 'kern' table
// =============================================================================

// Version 0 only. HarfBuzz steps from subtable to subtable by `length` but
// bounds a format 0 pair array by the table (a big subtable overflows its
// 16-bit length), and skips a second glyph that is a mark.
Status flatten_kern(Bytes t, const GlyphProps& props, Flattener& out) {
    if (!t.has(0, 4)) return table_error("kern", "is shorter than its 4-byte header");
    if (t.u16(0) != 0) return Ok{};  // Apple's version 1: not supported
    std::uint64_t at = 4;
    for (std::uint32_t i = 0, n = t.u16(2); i < n; ++i) {
        if (!t.has(at, 6)) return table_error("kern", "has subtable " + num(i) + " outside the table");
        const std::uint32_t length = t.u16(at + 2);
        const std::uint16_t format = t.u16(at + 4) >> 8, coverage = t.u16(at + 4) & 0xFF;
        if (format == 0 && (coverage & 0x01) && !(coverage & 0x04)) {
            if (!t.has(at, 14)) return table_error("kern", "has a truncated format 0 subtable");
            const std::uint32_t pairs = t.u16(at + 6);
            if (!t.has(at + 14, 6ull * pairs))
                return table_error("kern", "has a format 0 subtable with nPairs=" + num(pairs) +
                                               " running past the table");
            if (!out.budget().spend(pairs)) return too_complex("kern");
            std::uint32_t previous = 0;
            for (std::uint32_t k = 0; k < pairs; ++k) {
                const std::uint64_t r = at + 14 + 6ull * k;
                const std::uint32_t key = t.u32(r);
                // HarfBuzz binary-searches the sorted pairs; a repeated pair counts once.
                if (k > 0 && key == previous) continue;
                previous = key;
                auto skip = props.skips(kIgnoreMarks, 0, key & 0xFFFF, out.budget());
                if (!skip) return skip.error();
                if (*skip) continue;
                if (auto s = out.add(key >> 16, key & 0xFFFF, {t.s16(r + 4), 0}, "kern"); !s) return s;
            }
        }
        if (i + 1 < n && length < 6) return table_error("kern", "has subtable " + num(i) + " of length " + num(length));
        at += length;
    }
    return Ok{};
}

}  // namespace

Result<KerningTable> KerningTable::build(std::span<const std::uint8_t> bytes, std::uint32_t face_offset,
                                         std::uint32_t glyph_count) {
    const Bytes file(bytes);
    glyph_count = std::min<std::uint32_t>(glyph_count, 0xFFFF);
    Budget budget;
    auto gpos_table = find_table(file, face_offset, "GPOS");
    if (!gpos_table) return gpos_table.error();
    auto gpos = read_gpos(*gpos_table);
    if (!gpos) return gpos.error();

    std::optional<Bytes> kern;
    if (!gpos->kern_feature) {
        auto k = find_table(file, face_offset, "kern");
        if (!k) return k.error();
        kern = *k;
    }
    KerningTable table;
    if (gpos->lookups.empty() && !kern) return table;
    table.source_ = kern ? KerningSource::kern_table : KerningSource::gpos;

    auto gdef = find_table(file, face_offset, "GDEF");
    if (!gdef) return gdef.error();
    auto props = read_glyph_props(*gdef, glyph_count, budget);
    if (!props) return props.error();

    Flattener flat(glyph_count, budget);
    for (const Lookup& lookup : gpos->lookups)
        for (std::size_t k = 0; k < lookup.subtables.size(); ++k)
            if (auto s = flatten_subtable(**gpos_table, lookup, k, *props, flat); !s) return s.error();
    if (kern)
        if (auto s = flatten_kern(*kern, *props, flat); !s) return s.error();

    const std::vector<Entry> entries = flat.finish();
    table.pairs_ = entries.size();
    if (entries.empty()) return table;
    const unsigned bits = static_cast<unsigned>(std::bit_width(2 * entries.size() - 1));  // at most half full
    table.slots_.assign(std::size_t{1} << bits, Slot{empty_key, 0, 0});
    table.mask_ = static_cast<std::uint32_t>(table.slots_.size() - 1);
    table.shift_ = 64 - bits;
    for (const Entry& e : entries) {
        std::uint32_t i = table.slot_of(e.key);
        while (table.slots_[i].key != empty_key) i = (i + 1) & table.mask_;
        table.slots_[i] = {e.key, e.value.advance, e.value.offset};
    }
    return table;
}

}  // namespace lucid
