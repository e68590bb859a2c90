// 'CFF ' (OpenType with PostScript outlines), checked as stbtt_InitFont and
// stbtt__run_charstring read it. stb gives the CFF table a fixed 512 MiB
// window instead of its real length, so none of its stbtt__buf bounds checks
// protect the file: every INDEX and DICT it reaches must lie in the table,
// and the operand bytes it would assert on must not occur. Charstrings are
// then run through a control-flow copy of stb's interpreter so that glyphs
// that would trip one of its asserts, or cost too much, go into bad_glyphs.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "text/font_validation_detail.hpp"

namespace lucid::fontcheck {
namespace {

constexpr std::uint64_t kStbCffWindow = 512ull * 1024 * 1024;
// Interpreter steps (bytes decoded + subroutine calls) for one glyph, and for
// the whole font; real glyphs need a few hundred.
constexpr std::uint64_t kMaxGlyphSteps = std::uint64_t{1} << 17;
constexpr std::uint64_t kMaxFontSteps = std::uint64_t{1} << 27;
// Up to 256 Font DICTs may share one Private DICT range, which stb rescans on
// every callsubr; real ones are well under 1 KiB.
constexpr std::uint32_t kMaxPrivateDict = 65536;

Error cff_error(const std::string& problem) { return table_error("CFF ", problem); }

// stbtt__buf's reading rules: a read past the end yields 0 and does not move.
struct Cursor {
    Bytes bytes;
    std::uint64_t pos = 0;
    bool at_end() const { return pos >= bytes.size(); }
    std::uint8_t peek8() const { return at_end() ? 0 : bytes.u8(pos); }
    std::uint8_t get8() { return at_end() ? 0 : bytes.u8(pos++); }
    std::uint32_t get(int n) {
        std::uint32_t v = 0;
        for (int i = 0; i < n; ++i) v = (v << 8) | get8();
        return v;
    }
};

// stbtt__cff_int for an integer operand byte b0 (28, 29, 32..254), with
// stb's unsigned results (negative values wrap, 28 is not sign-extended).
std::uint32_t cff_int(Cursor& c, std::uint8_t b0) {
    if (b0 >= 32 && b0 <= 246) return static_cast<std::uint32_t>(b0 - 139);
    if (b0 >= 247 && b0 <= 250) return static_cast<std::uint32_t>((b0 - 247) * 256 + c.get8() + 108);
    if (b0 >= 251 && b0 <= 254) return static_cast<std::uint32_t>(-(b0 - 251) * 256 - c.get8() - 108);
    if (b0 == 28) return c.get(2);
    return c.get(4);  // 29
}

// A CFF INDEX, validated: count, offSize 1..4, offsets starting at 1,
// non-decreasing, and the data inside the table.
struct Index {
    Bytes table;
    std::uint64_t begin = 0, end = 0;
    std::uint32_t count = 0, off_size = 0;

    std::uint64_t offset(std::uint32_t i) const {
        std::uint64_t v = 0;
        for (std::uint32_t k = 0; k < off_size; ++k) v = (v << 8) | table.u8(begin + 3 + i * off_size + k);
        return v;
    }
    // Element i; its bytes start at (end of the offset array) + offset(i) - 1.
    Bytes element(std::uint32_t i) const {
        const std::uint64_t data = begin + 2 + (std::uint64_t{count} + 1) * off_size;
        return table.sub(data + offset(i), offset(i + 1) - offset(i));
    }
};

Result<Index> read_index(Bytes cff, std::uint64_t at, const std::string& what) {
    Index ix{cff, at, at, 0, 0};
    if (!cff.has(at, 2)) return cff_error(what + " INDEX at offset " + num(at) + " lies outside the table");
    ix.count = cff.u16(at);
    if (ix.count == 0) {
        ix.end = at + 2;
        return ix;
    }
    if (!cff.has(at, 3)) return cff_error(what + " INDEX at offset " + num(at) + " runs past the table");
    ix.off_size = cff.u8(at + 2);
    if (ix.off_size < 1 || ix.off_size > 4)
        return cff_error(what + " INDEX has offSize " + num(ix.off_size) + " (expected 1..4)");
    const std::uint64_t offsets = (std::uint64_t{ix.count} + 1) * ix.off_size;
    if (!cff.has(at + 3, offsets))
        return cff_error(what + " INDEX with count " + num(ix.count) + " runs past the table");
    std::uint64_t prev = ix.offset(0);
    if (prev != 1) return cff_error(what + " INDEX's first offset is " + num(prev) + ", not 1");
    for (std::uint32_t i = 1; i <= ix.count; ++i) {
        const std::uint64_t o = ix.offset(i);
        if (o < prev) return cff_error(what + " INDEX offsets decrease at entry " + num(i));
        prev = o;
    }
    ix.end = at + 2 + offsets + prev;
    if (ix.end > cff.size())
        return cff_error(what + " INDEX data (" + num(prev - 1) + " bytes) runs past the table");
    return ix;
}

// The first occurrence of each operator in a DICT, found the way
// stbtt__dict_get walks it. Bytes 31 and 255 in operand position make stb
// assert, so they are errors here.
struct Dict {
    struct Entry {
        int op;
        std::vector<std::uint32_t> ints;  // operands as stb decodes them
        std::vector<bool> real;           // which operands are reals
    };
    std::vector<Entry> entries;

    const Entry* find(int op) const {
        for (const Entry& e : entries)
            if (e.op == op) return &e;
        return nullptr;
    }
};

Result<Dict> read_dict(Bytes bytes, const std::string& what) {
    Dict dict;
    Cursor c{bytes};
    while (!c.at_end()) {
        Dict::Entry e{};
        while (c.peek8() >= 28) {
            const std::uint8_t b0 = c.get8();
            if (b0 == 30) {  // real: nibbles up to an 0xF terminator
                while (!c.at_end()) {
                    const std::uint8_t v = c.get8();
                    if ((v & 0xF) == 0xF || (v >> 4) == 0xF) break;
                }
                e.ints.push_back(0);
                e.real.push_back(true);
            } else if (b0 == 31 || b0 == 255) {
                return cff_error(what + " DICT has reserved operand byte " + num(b0));
            } else {
                e.ints.push_back(cff_int(c, b0));
                e.real.push_back(false);
            }
        }
        e.op = c.get8();
        if (e.op == 12) e.op = 0x100 | c.get8();
        if (!dict.find(e.op)) dict.entries.push_back(std::move(e));
    }
    return dict;
}

// The first `count` operands of `op`, as stbtt__dict_get_ints reads them
// (missing ones keep `fallback`; a real one would hit stb's assert).
Result<std::vector<std::uint32_t>> dict_ints(const Dict& dict, int op, std::size_t count,
                                             const std::string& what, std::uint32_t fallback = 0) {
    std::vector<std::uint32_t> out(count, fallback);
    if (const Dict::Entry* e = dict.find(op)) {
        for (std::size_t i = 0; i < count && i < e->ints.size(); ++i) {
            if (e->real[i])
                return cff_error(what + " DICT operator " + num(static_cast<std::uint32_t>(op)) +
                                 " has a real operand where stb_truetype reads an integer");
            out[i] = e->ints[i];
        }
    }
    return out;
}

// stbtt__get_subrs: the Private DICT named by a Top/Font DICT, and the local
// Subrs INDEX it points to (absent is fine: an empty INDEX).
Result<std::optional<Index>> read_subrs(Bytes cff, const Dict& font_dict, const std::string& what) {
    auto priv = dict_ints(font_dict, 18, 2, what);
    if (!priv) return priv.error();
    const std::uint32_t size = (*priv)[0], offset = (*priv)[1];
    if (size == 0 || offset == 0) return std::optional<Index>{};
    if (size > kMaxPrivateDict)
        return cff_error(what + " Private DICT is " + num(size) + " bytes, more than " + num(kMaxPrivateDict));
    if (!cff.has(offset, size))
        return cff_error(what + " Private DICT at offset " + num(offset) + " with size " +
                         num(size) + " runs past the table");
    auto pdict = read_dict(cff.sub(offset, size), what + " Private");
    if (!pdict) return pdict.error();
    auto subrs = dict_ints(*pdict, 19, 1, what + " Private");
    if (!subrs) return subrs.error();
    if ((*subrs)[0] == 0) return std::optional<Index>{};
    const std::uint32_t at = offset + (*subrs)[0];  // uint32 wrap-around, as in stb
    auto ix = read_index(cff, at, what + " Subrs");
    if (!ix) return ix.error();
    return std::optional<Index>{*ix};
}

// FDSelect as stbtt__cid_get_glyph_subrs reads it: every glyph must map to an
// existing Font DICT (stb indexes FDArray with -1 or out of range otherwise).
Result<std::vector<std::uint8_t>> read_fd_select(Bytes cff, std::uint64_t at, std::uint32_t num_glyphs,
                                                 std::uint32_t fd_count) {
    std::vector<std::uint8_t> fd(num_glyphs, 0);
    if (!cff.has(at, 1)) return cff_error("FDSelect at offset " + num(at) + " lies outside the table");
    const std::uint8_t format = cff.u8(at);
    if (format == 0) {
        if (!cff.has(at + 1, num_glyphs)) return cff_error("FDSelect format 0 runs past the table");
        for (std::uint32_t g = 0; g < num_glyphs; ++g) fd[g] = cff.u8(at + 1 + g);
    } else if (format == 3) {
        if (!cff.has(at, 5)) return cff_error("FDSelect format 3 header is truncated");
        const std::uint32_t ranges = cff.u16(at + 1);
        if (ranges == 0 || !cff.has(at + 3, 3ull * ranges + 2))
            return cff_error("FDSelect format 3 with " + num(ranges) + " ranges runs past the table");
        std::uint32_t first = cff.u16(at + 3);
        if (first != 0) return cff_error("FDSelect format 3 does not start at glyph 0");
        for (std::uint32_t r = 0; r < ranges; ++r) {
            const std::uint64_t rec = at + 3 + 3ull * r;
            const std::uint8_t value = cff.u8(rec + 2);
            const std::uint32_t next = cff.u16(rec + 3);  // next range's first, or the sentinel
            if (next <= first) return cff_error("FDSelect format 3 ranges are not increasing");
            for (std::uint32_t g = first; g < next && g < num_glyphs; ++g) fd[g] = value;
            first = next;
        }
        if (first < num_glyphs)
            return cff_error("FDSelect format 3 ends at glyph " + num(first) + " but numGlyphs=" + num(num_glyphs));
    } else {
        return cff_error("FDSelect has format " + num(format) + " (expected 0 or 3)");
    }
    for (std::uint32_t g = 0; g < num_glyphs; ++g)
        if (fd[g] >= fd_count)
            return cff_error("FDSelect maps glyph " + num(g) + " to Font DICT " + num(fd[g]) +
                             " but FDArray has " + num(fd_count));
    return fd;
}

// What the charstring interpreter needs to find subroutines.
struct Outlines {
    Index charstrings, gsubrs;
    std::optional<Index> subrs;                  // Top DICT's Private Subrs
    bool cid = false;
    std::vector<std::optional<Index>> fd_subrs;  // per Font DICT (CID)
    std::vector<std::uint8_t> fd_of_glyph;       // FDSelect (CID)
};

// stbtt__get_subr: subroutine numbers are biased by the INDEX size.
Bytes get_subr(const std::optional<Index>& ix, int n) {
    if (!ix) return Bytes();
    const int count = static_cast<int>(ix->count);
    n += count >= 33900 ? 32768 : count >= 1240 ? 1131 : 107;
    if (n < 0 || n >= count) return Bytes();
    return ix->element(static_cast<std::uint32_t>(n));
}

enum class Run { ok, stb_gives_up, bad };

// The control flow of stbtt__run_charstring (stack depth, stem/mask count,
// subroutine stack) without the geometry. `bad` marks what would hit an stb
// assert (a hintmask running past its charstring), exceed the step budget, or
// move the pen beyond int range (stb converts its float position to int:
// undefined behaviour); `stb_gives_up` is stb returning 0, which is safe.
Run run_charstring(const Outlines& f, std::uint32_t glyph, std::uint64_t& steps) {
    bool in_header = true, has_subrs = false;
    int maskbits = 0, sp = 0;
    float s[48] = {};
    std::optional<Index> subrs = f.subrs;
    std::vector<Cursor> stack;
    // Each operand moves the pen at most three times (flex1 reuses the sum of
    // five deltas), so this bounds |pen| without tracking the geometry.
    double reach = 0;
    Cursor b{f.charstrings.element(glyph)};
    const std::uint64_t limit = steps + kMaxGlyphSteps;
    while (!b.at_end()) {
        if (++steps > limit) return Run::bad;
        bool clear = true;
        const std::uint8_t b0 = b.get8();
        switch (b0) {
            case 0x13: case 0x14:  // hintmask, cntrmask
                if (in_header) maskbits += sp / 2;
                in_header = false;
                if (b.pos + static_cast<std::uint64_t>((maskbits + 7) / 8) > b.bytes.size()) return Run::bad;
                b.pos += static_cast<std::uint64_t>((maskbits + 7) / 8);
                break;
            case 0x01: case 0x03: case 0x12: case 0x17: maskbits += sp / 2; break;
            case 0x15: in_header = false; if (sp < 2) return Run::stb_gives_up; break;
            case 0x04: case 0x16: in_header = false; if (sp < 1) return Run::stb_gives_up; break;
            case 0x05: if (sp < 2) return Run::stb_gives_up; break;
            case 0x06: case 0x07: if (sp < 1) return Run::stb_gives_up; break;
            case 0x1E: case 0x1F: case 0x1A: case 0x1B: if (sp < 4) return Run::stb_gives_up; break;
            case 0x08: if (sp < 6) return Run::stb_gives_up; break;
            case 0x18: {  // rcurveline
                if (sp < 8) return Run::stb_gives_up;
                int i = 0;
                while (i + 5 < sp - 2) i += 6;
                if (i + 1 >= sp) return Run::stb_gives_up;
                break;
            }
            case 0x19: {  // rlinecurve
                if (sp < 8) return Run::stb_gives_up;
                int i = 0;
                while (i + 1 < sp - 6) i += 2;
                if (i + 5 >= sp) return Run::stb_gives_up;
                break;
            }
            case 0x0A:  // callsubr
                if (!has_subrs) {
                    if (f.cid) subrs = f.fd_subrs[f.fd_of_glyph[glyph]];
                    has_subrs = true;
                }
                [[fallthrough]];
            case 0x1D: {  // callgsubr
                if (sp < 1) return Run::stb_gives_up;
                const int v = static_cast<int>(s[--sp]);  // |s| <= 32768: no overflow
                if (stack.size() >= 10) return Run::stb_gives_up;
                stack.push_back(b);
                b = Cursor{b0 == 0x0A ? get_subr(subrs, v) : get_subr(f.gsubrs, v)};
                if (b.bytes.size() == 0) return Run::stb_gives_up;
                clear = false;
                break;
            }
            case 0x0B:  // return
                if (stack.empty()) return Run::stb_gives_up;
                b = stack.back();
                stack.pop_back();
                clear = false;
                break;
            case 0x0E: return Run::ok;  // endchar
            case 0x0C: {
                const std::uint8_t b1 = b.get8();
                const int need = b1 == 0x22 ? 7 : b1 == 0x23 ? 13 : b1 == 0x24 ? 9 : b1 == 0x25 ? 11 : -1;
                if (need < 0 || sp < need) return Run::stb_gives_up;
                break;
            }
            default: {
                if (b0 != 255 && b0 != 28 && b0 < 32) return Run::stb_gives_up;
                float v;
                if (b0 == 255) {
                    v = static_cast<float>(static_cast<std::int32_t>(b.get(4))) / 0x10000;
                } else {
                    v = static_cast<float>(static_cast<std::int16_t>(cff_int(b, b0)));
                }
                if (sp >= 48) return Run::stb_gives_up;
                reach += 3.0 * (v < 0 ? -v : v);
                if (reach >= 1e9) return Run::bad;  // well inside int, with room for float error
                s[sp++] = v;
                clear = false;
                break;
            }
        }
        if (clear) sp = 0;
    }
    return Run::stb_gives_up;  // no endchar
}

}  // namespace

Status check_cff(Bytes cff, std::uint32_t num_glyphs, std::vector<std::uint32_t>& bad_glyphs) {
    if (cff.size() > kStbCffWindow) return cff_error("is larger than stb_truetype's 512 MiB CFF window");
    if (!cff.has(0, 4)) return cff_error("is shorter than its 4-byte header");
    if (cff.u8(0) != 1) return cff_error("has major version " + num(cff.u8(0)) + " (expected 1)");
    const std::uint8_t header_size = cff.u8(2);
    if (header_size < 4) return cff_error("has hdrSize " + num(header_size) + " (expected >= 4)");

    auto names = read_index(cff, header_size, "Name");
    if (!names) return names.error();
    auto top_dicts = read_index(cff, names->end, "Top DICT");
    if (!top_dicts) return top_dicts.error();
    if (top_dicts->count == 0) return cff_error("Top DICT INDEX is empty");
    auto strings = read_index(cff, top_dicts->end, "String");
    if (!strings) return strings.error();
    auto gsubrs = read_index(cff, strings->end, "Global Subrs");
    if (!gsubrs) return gsubrs.error();

    auto top = read_dict(top_dicts->element(0), "Top");
    if (!top) return top.error();
    std::uint32_t values[4];
    const int keys[4] = {17, 0x106, 0x124, 0x125};  // CharStrings, CharstringType, FDArray, FDSelect
    for (int i = 0; i < 4; ++i) {
        auto v = dict_ints(*top, keys[i], 1, "Top", keys[i] == 0x106 ? 2 : 0);
        if (!v) return v.error();
        values[i] = (*v)[0];
    }
    const std::uint32_t charstrings_at = values[0], fd_array_at = values[2], fd_select_at = values[3];
    if (values[1] != 2)
        return cff_error("has CharstringType " + num(values[1]) + "; stb_truetype reads only type 2");
    if (charstrings_at == 0) return cff_error("Top DICT has no CharStrings offset");

    Outlines f;
    f.gsubrs = *gsubrs;
    auto subrs = read_subrs(cff, *top, "Top");
    if (!subrs) return subrs.error();
    f.subrs = *subrs;

    if (fd_array_at != 0) {  // CID-keyed: per-glyph Font DICTs
        if (fd_select_at == 0) return cff_error("Top DICT has FDArray but no FDSelect");
        auto fd_array = read_index(cff, fd_array_at, "FDArray");
        if (!fd_array) return fd_array.error();
        if (fd_array->count == 0) return cff_error("FDArray INDEX is empty");
        // FDSelect holds 8-bit indexes: stb never reaches Font DICTs past 255.
        const std::uint32_t reachable = std::min<std::uint32_t>(fd_array->count, 256);
        for (std::uint32_t i = 0; i < reachable; ++i) {
            auto font_dict = read_dict(fd_array->element(i), "FDArray Font");
            if (!font_dict) return font_dict.error();
            auto fd_subrs = read_subrs(cff, *font_dict, "FDArray Font");
            if (!fd_subrs) return fd_subrs.error();
            f.fd_subrs.push_back(*fd_subrs);
        }
        auto fd = read_fd_select(cff, fd_select_at, num_glyphs, fd_array->count);
        if (!fd) return fd.error();
        f.cid = true;
        f.fd_of_glyph = std::move(*fd);
    }

    auto charstrings = read_index(cff, charstrings_at, "CharStrings");
    if (!charstrings) return charstrings.error();
    // stb asserts that a glyph index is below the CharStrings count.
    if (charstrings->count < num_glyphs)
        return cff_error("CharStrings INDEX has " + num(charstrings->count) + " entries but numGlyphs=" +
                         num(num_glyphs));
    f.charstrings = *charstrings;

    std::uint64_t steps = 0;
    for (std::uint32_t g = 0; g < num_glyphs; ++g) {
        if (run_charstring(f, g, steps) == Run::bad) bad_glyphs.push_back(g);
        if (steps > kMaxFontSteps) return cff_error("charstrings exceed the validation step budget");
    }
    return Ok{};
}

}  // namespace lucid::fontcheck
