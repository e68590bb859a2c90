// validate_font: the file and collection headers, the table directory, the
// metric tables (head, hhea, maxp, hmtx, OS/2) and cmap, then the outline and
// kerning families in their own files. What is checked mirrors what
// stb_truetype reads (stbtt_InitFont, FindGlyphIndex, GetGlyphHMetrics,
// GetFontVMetrics*, GetGlyphShape, GetGlyphKernAdvance), since it checks nothing.
//
// Contract for callers of stb_truetype on an accepted font (stb reads out of
// bounds otherwise, and validation cannot prevent it):
//  - init with stbtt_InitFont(&info, data, face_offset), not through
//    stbtt_GetFontOffsetForIndex (it reads the collection header unchecked);
//  - pass only glyph ids < maxp.numGlyphs (cmap may map to larger ids; treat
//    them as glyph 0), and none of FontValidation::bad_glyphs to outline calls
//    (GetGlyphShape/Box/Bitmap*/SDF, IsGlyphEmpty);
//  - pass only codepoints >= 0 (cmap format 0 indexes with a negative one);
//  - do not call the name-table (GetFontNameString, FindMatchingFont) or SVG
//    accessors, which read tables not validated here.
#include <lucid/text/font_validation.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "text/font_validation_detail.hpp"

namespace lucid {
namespace fontcheck {

Error table_error(std::string_view tag, std::string_view problem) {
    std::string m = "font table '";
    m.append(tag);
    m += "' ";
    m.append(problem);
    return make_error(ErrorCode::corrupt_font, std::move(m));
}

Error header_error(std::string_view problem) {
    std::string m = "font file header: ";
    m.append(problem);
    return make_error(ErrorCode::corrupt_font, std::move(m));
}

}  // namespace fontcheck

namespace {

using fontcheck::Bytes;
using fontcheck::header_error;
using fontcheck::num;
using fontcheck::table_error;

constexpr std::uint32_t kSfntTrueType = 0x00010000u;
constexpr std::uint32_t kSfntApple = 0x74727565u;  // 'true'
constexpr std::uint32_t kSfntCff = 0x4F54544Fu;    // 'OTTO'

// The face's table directory, looked up the way stbtt__find_table does it:
// the first record with the tag wins, and offset 0 means "absent" to stb.
struct Directory {
    Bytes file;
    std::uint64_t start = 0;  // offset of the directory (face offset + 12)
    std::uint32_t count = 0;

    std::optional<Bytes> find(std::string_view tag) const {
        const auto record = fontcheck::find_table_record(file, start, count, tag);
        if (!record || record->offset == 0) return std::nullopt;
        return file.sub(record->offset, record->length);
    }
};

// Offset of face `face_index`'s sfnt header, through the 'ttcf' header if any.
Result<std::uint64_t> locate_face(Bytes file, int face_index) {
    if (file.size() < 12)
        return header_error("the file is " + num(file.size()) +
                            " bytes, shorter than the 12-byte sfnt header");
    if (!file.tag_is(0, "ttcf")) {
        if (face_index != 0)
            return header_error("face index " + std::to_string(face_index) +
                                " requested but the file holds a single face");
        return std::uint64_t{0};
    }
    const std::uint32_t version = file.u32(4);
    if (version != 0x00010000u && version != 0x00020000u)
        return header_error("unknown 'ttcf' collection version " + num(version));
    const std::uint32_t faces = file.u32(8);
    if (!file.has(12, 4ull * faces))
        return header_error("'ttcf' collection lists " + num(faces) + " faces but the file is only " +
                            num(file.size()) + " bytes");
    if (face_index < 0 || static_cast<std::uint64_t>(face_index) >= faces)
        return header_error("face index " + std::to_string(face_index) + " is outside the " +
                            num(faces) + " faces of the collection");
    return std::uint64_t{file.u32(12 + 4ull * static_cast<std::uint64_t>(face_index))};
}

Result<Directory> read_directory(Bytes file, std::uint64_t face) {
    if (!file.has(face, 12))
        return header_error("the sfnt header at offset " + num(face) + " lies outside the " +
                            num(file.size()) + "-byte file");
    const std::uint32_t version = file.u32(face);
    if (version != kSfntTrueType && version != kSfntApple && version != kSfntCff)
        return header_error("unknown sfnt version " + num(version) +
                            " (expected 0x00010000, 'true' or 'OTTO')");
    Directory dir{file, face + 12, file.u16(face + 4)};
    if (!file.has(dir.start, 16ull * dir.count))
        return header_error("the table directory of " + num(dir.count) +
                            " entries runs past the end of the " + num(file.size()) + "-byte file");
    for (std::uint32_t i = 0; i < dir.count; ++i) {
        const std::uint64_t rec = dir.start + 16ull * i;
        const std::uint32_t offset = file.u32(rec + 8), length = file.u32(rec + 12);
        if (!file.has(offset, length)) {
            std::string tag;
            for (int k = 0; k < 4; ++k) {
                const char c = static_cast<char>(file.u8(rec + k));
                tag += (c >= 32 && c < 127) ? c : '?';
            }
            return table_error(tag, "at offset " + num(offset) + " with length " + num(length) +
                                        " runs past the end of the " + num(file.size()) +
                                        "-byte file");
        }
    }
    return dir;
}

Result<Bytes> require(const Directory& dir, std::string_view tag) {
    if (auto t = dir.find(tag)) return *t;
    return table_error(tag, "is missing (it is required)");
}

Status check_min_length(std::string_view tag, Bytes t, std::uint64_t need) {
    if (t.size() < need)
        return table_error(tag, "is " + num(t.size()) + " bytes, shorter than its " + num(need) +
                                    "-byte header");
    return Ok{};
}

struct Metrics {
    int index_to_loc_format = 0;
    std::uint32_t num_glyphs = 0;
};

// head, maxp, hhea, hmtx: what stbtt_InitFont, GetGlyphHMetrics,
// GetFontVMetrics, GetFontBoundingBox and ScaleFor* read.
Result<Metrics> check_metrics(Bytes head, Bytes maxp, Bytes hhea, Bytes hmtx) {
    if (auto s = check_min_length("head", head, 54); !s) return s.error();
    const std::uint16_t units_per_em = head.u16(18);
    if (units_per_em < 16 || units_per_em > 16384)
        return table_error("head", "has unitsPerEm=" + num(units_per_em) +
                                       ", outside [16, 16384]");
    Metrics m;
    m.index_to_loc_format = head.s16(50);
    if (m.index_to_loc_format != 0 && m.index_to_loc_format != 1)
        return table_error("head", "has indexToLocFormat=" + std::to_string(m.index_to_loc_format) +
                                       " (expected 0 or 1)");

    if (auto s = check_min_length("maxp", maxp, 6); !s) return s.error();
    m.num_glyphs = maxp.u16(4);
    if (m.num_glyphs == 0) return table_error("maxp", "has numGlyphs=0");

    if (auto s = check_min_length("hhea", hhea, 36); !s) return s.error();
    // stbtt_ScaleForPixelHeight divides by ascender - descender.
    const int ascender = hhea.s16(4), descender = hhea.s16(6);
    if (ascender <= descender)
        return table_error("hhea", "has ascender=" + std::to_string(ascender) + " not above descender=" +
                                       std::to_string(descender));
    const std::uint32_t long_metrics = hhea.u16(34);
    if (long_metrics < 1 || long_metrics > m.num_glyphs)
        return table_error("hhea", "has numberOfHMetrics=" + num(long_metrics) +
                                       ", outside [1, numGlyphs=" + num(m.num_glyphs) + "]");
    const std::uint64_t need = 4ull * long_metrics + 2ull * (m.num_glyphs - long_metrics);
    if (hmtx.size() < need)
        return table_error("hmtx", "is " + num(hmtx.size()) + " bytes but numberOfHMetrics=" +
                                       num(long_metrics) + " and numGlyphs=" + num(m.num_glyphs) +
                                       " need at least " + num(need));
    return m;
}

// stbtt_FindGlyphIndex, format 4: the binary search reads endCode entries
// chosen by searchRange/entrySelector/rangeShift as stored, and the segment
// arrays at the index it lands on. Every index it can land on must be a segment.
Status check_cmap_format4(Bytes cmap, std::uint64_t at) {
    const Bytes t = cmap.from(at);
    if (!t.has(0, 14)) return table_error("cmap", "format 4 subtable header is truncated");
    const std::uint32_t segs = t.u16(6) >> 1;
    std::uint32_t range = t.u16(8) >> 1;
    const std::uint32_t selector = t.u16(10);
    const std::uint32_t shift = t.u16(12) >> 1;
    if (segs == 0) return table_error("cmap", "format 4 subtable has segCount=0");
    // endCode[segs], pad, startCode[segs], idDelta[segs], idRangeOffset[segs]
    if (!t.has(0, 16 + 8ull * segs))
        return table_error("cmap", "format 4 subtable with segCount=" + num(segs) +
                                       " runs past the end of the table");
    std::uint64_t reach = shift;  // largest segment index the search can land on
    for (std::uint32_t i = 0; i < selector && i < 17; ++i) {
        range >>= 1;
        reach += range;
    }
    if (reach >= segs)
        return table_error("cmap", "format 4 search parameters (searchRange, entrySelector, "
                                   "rangeShift) reach segment " + num(reach) +
                                       " but segCount=" + num(segs));
    const std::uint64_t ends = 14, starts = 16 + 2ull * segs, range_offsets = 16 + 6ull * segs;
    for (std::uint32_t i = 0; i < segs; ++i) {
        const std::uint32_t start = t.u16(starts + 2ull * i), end = t.u16(ends + 2ull * i);
        const std::uint32_t ro = t.u16(range_offsets + 2ull * i);
        if (ro == 0 || start > end) continue;  // idDelta only, or never matched
        // glyph = *(&idRangeOffset[i] + ro + 2 * (c - start)), c in [start, end]
        const std::uint64_t last = range_offsets + 2ull * i + ro + 2ull * (end - start);
        if (!t.has(last, 2))
            return table_error("cmap", "format 4 segment " + num(i) + " (U+" + num(start) +
                                           "..) has an idRangeOffset pointing past the table");
    }
    return Ok{};
}

// The subtable stbtt_InitFont selects (the last Unicode one: platform 0, or
// platform 3 encoding 1/10) and what FindGlyphIndex reads of it. Formats it
// does not handle would hit an assert in FindGlyphIndex, so they are errors.
Status check_cmap(Bytes cmap) {
    if (!cmap.has(0, 4)) return table_error("cmap", "is shorter than its 4-byte header");
    const std::uint32_t records = cmap.u16(2);
    if (!cmap.has(4, 8ull * records))
        return table_error("cmap", "lists " + num(records) +
                                       " encoding records but they run past the table");
    std::optional<std::uint32_t> chosen;
    for (std::uint32_t i = 0; i < records; ++i) {
        const std::uint64_t rec = 4 + 8ull * i;
        const std::uint16_t platform = cmap.u16(rec), encoding = cmap.u16(rec + 2);
        if (platform == 0 || (platform == 3 && (encoding == 1 || encoding == 10)))
            chosen = cmap.u32(rec + 4);
    }
    if (!chosen) return table_error("cmap", "has no Unicode subtable (platform 0, or 3 with encoding 1/10)");
    const std::uint64_t at = *chosen;
    if (!cmap.has(at, 4))
        return table_error("cmap", "Unicode subtable offset " + num(at) + " lies outside the table");
    const Bytes t = cmap.from(at);
    const std::uint16_t format = t.u16(0);
    switch (format) {
        case 0: {  // glyphIdArray[length - 6], indexed by the codepoint
            const std::uint32_t length = t.u16(2);
            if (!t.has(0, length))
                return table_error("cmap", "format 0 subtable of length " + num(length) +
                                               " runs past the table");
            return Ok{};
        }
        case 4: return check_cmap_format4(cmap, at);
        case 6: {
            if (!t.has(0, 10)) return table_error("cmap", "format 6 subtable header is truncated");
            const std::uint32_t count = t.u16(8);
            if (!t.has(10, 2ull * count))
                return table_error("cmap", "format 6 subtable with entryCount=" + num(count) +
                                               " runs past the table");
            return Ok{};
        }
        case 12:
        case 13: {
            if (!t.has(0, 16))
                return table_error("cmap", "format " + num(format) + " subtable header is truncated");
            const std::uint32_t groups = t.u32(12);
            if (!t.has(16, 12ull * groups))
                return table_error("cmap", "format " + num(format) + " subtable with numGroups=" +
                                               num(groups) + " runs past the table");
            return Ok{};
        }
        default:
            return table_error("cmap", "Unicode subtable has format " + num(format) +
                                           ", which stb_truetype cannot read");
    }
}

}  // namespace

Result<FontValidation> validate_font(std::span<const std::uint8_t> bytes, int face_index) {
    // stb_truetype keeps offsets in int.
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        return header_error("the file is larger than 2 GiB");
    const Bytes file(bytes);
    auto face = locate_face(file, face_index);
    if (!face) return face.error();
    auto dir = read_directory(file, *face);
    if (!dir) return dir.error();

    auto head = require(*dir, "head");
    if (!head) return head.error();
    auto maxp = require(*dir, "maxp");
    if (!maxp) return maxp.error();
    auto hhea = require(*dir, "hhea");
    if (!hhea) return hhea.error();
    auto hmtx = require(*dir, "hmtx");
    if (!hmtx) return hmtx.error();
    auto cmap = require(*dir, "cmap");
    if (!cmap) return cmap.error();

    auto metrics = check_metrics(*head, *maxp, *hhea, *hmtx);
    if (!metrics) return metrics.error();
    // stbtt_GetFontVMetricsOS2 reads up to sTypoLineGap (bytes 72..73).
    if (auto os2 = dir->find("OS/2"); os2 && os2->size() < 74)
        return table_error("OS/2", "is " + num(os2->size()) + " bytes, too short for sTypoLineGap");
    if (auto s = check_cmap(*cmap); !s) return s.error();

    FontValidation out;
    out.face_offset = static_cast<std::uint32_t>(*face);
    // Same choice as stbtt_InitFont: a 'glyf' table means TrueType outlines.
    if (auto glyf = dir->find("glyf")) {
        auto loca = dir->find("loca");
        if (!loca) return table_error("loca", "is missing (required with 'glyf')");
        if (auto s = fontcheck::check_glyf(*loca, *glyf, metrics->index_to_loc_format,
                                           metrics->num_glyphs, out.bad_glyphs);
            !s)
            return s.error();
    } else if (auto cff = dir->find("CFF ")) {
        if (auto s = fontcheck::check_cff(*cff, metrics->num_glyphs, out.bad_glyphs); !s)
            return s.error();
    } else {
        return table_error("glyf", "is missing, and there is no 'CFF ' table either");
    }

    // A damaged kern/GPOS rejects the font rather than being ignored: Font
    // hands stb the whole file, and stb would read whatever table is there.
    if (auto kern = dir->find("kern"))
        if (auto s = fontcheck::check_kern(*kern); !s) return s.error();
    if (auto gpos = dir->find("GPOS"))
        if (auto s = fontcheck::check_gpos(*gpos); !s) return s.error();

    std::sort(out.bad_glyphs.begin(), out.bad_glyphs.end());
    out.bad_glyphs.erase(std::unique(out.bad_glyphs.begin(), out.bad_glyphs.end()),
                         out.bad_glyphs.end());
    return out;
}

}  // namespace lucid
