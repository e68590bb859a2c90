// Internal to the font validation files (font_validation*.cpp): the
// bounds-checked big-endian view they all read through, the error wording,
// and the per-table-family checks that validate_font calls.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/text/error.hpp>

namespace lucid::fontcheck {

// A window on font bytes. Reads are big-endian, byte by byte (no misaligned
// loads), and a read outside the window yields 0 instead of UB, so a missed
// check can only produce a wrong verdict, never a crash. The checks themselves
// use has() before trusting any offset.
class Bytes {
public:
    Bytes() = default;
    explicit Bytes(std::span<const std::uint8_t> data) : data_(data) {}

    std::uint64_t size() const { return data_.size(); }
    // Whether [offset, offset + length) lies inside; 64-bit math, no overflow.
    bool has(std::uint64_t offset, std::uint64_t length) const {
        return offset <= size() && length <= size() - offset;
    }
    std::uint8_t u8(std::uint64_t offset) const { return has(offset, 1) ? data_[offset] : 0; }
    std::uint16_t u16(std::uint64_t offset) const {
        return static_cast<std::uint16_t>((u8(offset) << 8) | u8(offset + 1));
    }
    std::int16_t s16(std::uint64_t offset) const { return static_cast<std::int16_t>(u16(offset)); }
    std::uint32_t u32(std::uint64_t offset) const {
        return (std::uint32_t{u16(offset)} << 16) | u16(offset + 2);
    }
    // The sub-window [offset, offset + length), or an empty one if it does not fit.
    Bytes sub(std::uint64_t offset, std::uint64_t length) const {
        return has(offset, length) ? Bytes(data_.subspan(offset, length)) : Bytes();
    }
    // The sub-window from offset to the end (empty if offset is past the end).
    Bytes from(std::uint64_t offset) const {
        return offset <= size() ? Bytes(data_.subspan(offset)) : Bytes();
    }
    bool tag_is(std::uint64_t offset, std::string_view tag) const {
        if (!has(offset, 4) || tag.size() != 4) return false;
        for (std::size_t i = 0; i < 4; ++i)
            if (data_[offset + i] != static_cast<std::uint8_t>(tag[i])) return false;
        return true;
    }

private:
    std::span<const std::uint8_t> data_;
};

// A record of an sfnt table directory: where its table lies in the file.
struct TableRecord {
    std::uint32_t offset = 0, length = 0;
};
// The first record with `tag` among the `count` records at `directory` (the
// face offset + 12), as stbtt__find_table chooses; nullopt when there is none.
// The caller has checked that the directory lies in the file.
inline std::optional<TableRecord> find_table_record(Bytes file, std::uint64_t directory, std::uint32_t count,
                                                    std::string_view tag) {
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint64_t rec = directory + 16ull * i;
        if (file.tag_is(rec, tag)) return TableRecord{file.u32(rec + 8), file.u32(rec + 12)};
    }
    return std::nullopt;
}

// "font table 'hmtx' <problem>": every validation error names its table.
Error table_error(std::string_view tag, std::string_view problem);
// "font file header: <problem>" for the sfnt / collection headers.
Error header_error(std::string_view problem);
inline std::string num(std::uint64_t v) { return std::to_string(v); }

// A simple glyph's points (numberOfContours > 0), decoded from its glyf slice
// `g` as stbtt__GetGlyphShapeTT decodes them (coordinates as int16 running
// sums). False when the data runs out or contour ends do not increase. The
// vectors are reused between glyphs (font_validation_glyf.cpp).
struct SimpleGlyphPoints {
    std::vector<std::uint16_t> contour_ends;  // index of each contour's last point
    std::vector<std::uint8_t> flags;          // bit 0: on the curve
    std::vector<std::int16_t> xs, ys;
};
bool decode_simple_glyph(Bytes g, std::uint32_t contours, SimpleGlyphPoints& out);

// glyf + loca (font_validation_glyf.cpp). Damaged glyphs are appended to bad_glyphs.
Status check_glyf(Bytes loca, Bytes glyf, int index_to_loc_format, std::uint32_t num_glyphs,
                  std::vector<std::uint32_t>& bad_glyphs);

// 'CFF ' (font_validation_cff.cpp). Glyphs whose charstrings stb_truetype
// would assert on or that cost too much are appended to bad_glyphs.
Status check_cff(Bytes cff, std::uint32_t num_glyphs, std::vector<std::uint32_t>& bad_glyphs);

// kern and GPOS, the parts stb_truetype reads (font_validation_kerning.cpp).
Status check_kern(Bytes kern);
Status check_gpos(Bytes gpos);

}  // namespace lucid::fontcheck
