#include "tests/broken_fonts.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>

namespace lucid::test_fonts {

// ---- reading and patching ------------------------------------------------

Bytes read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::uint16_t get_u16(std::span<const std::uint8_t> b, std::size_t at) {
    return static_cast<std::uint16_t>((b[at] << 8) | b[at + 1]);
}
std::uint32_t get_u32(std::span<const std::uint8_t> b, std::size_t at) {
    return (std::uint32_t{get_u16(b, at)} << 16) | get_u16(b, at + 2);
}
void put_u16(Bytes& b, std::size_t at, std::uint16_t v) {
    b[at] = static_cast<std::uint8_t>(v >> 8);
    b[at + 1] = static_cast<std::uint8_t>(v);
}
void put_u32(Bytes& b, std::size_t at, std::uint32_t v) {
    put_u16(b, at, static_cast<std::uint16_t>(v >> 16));
    put_u16(b, at + 2, static_cast<std::uint16_t>(v));
}

std::vector<TableRecord> table_records(std::span<const std::uint8_t> font) {
    std::vector<TableRecord> out;
    const std::size_t n = get_u16(font, 4);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t rec = 12 + 16 * i;
        out.push_back({std::string(font.begin() + rec, font.begin() + rec + 4), get_u32(font, rec + 8),
                       get_u32(font, rec + 12), rec});
    }
    return out;
}

std::optional<TableRecord> find_table(std::span<const std::uint8_t> font, const std::string& tag) {
    for (const TableRecord& r : table_records(font))
        if (r.tag == tag) return r;
    return std::nullopt;
}

static TableRecord must_find(const Bytes& font, const std::string& tag) {
    auto r = find_table(font, tag);
    if (!r) throw std::runtime_error("test font has no table " + tag);
    return *r;
}

Bytes with_table_u16(const Bytes& font, const std::string& tag, std::size_t at, std::uint16_t v) {
    Bytes out = font;
    put_u16(out, must_find(font, tag).offset + at, v);
    return out;
}
Bytes with_table_u32(const Bytes& font, const std::string& tag, std::size_t at, std::uint32_t v) {
    Bytes out = font;
    put_u32(out, must_find(font, tag).offset + at, v);
    return out;
}
Bytes with_record_offset(const Bytes& font, const std::string& tag, std::uint32_t offset) {
    Bytes out = font;
    put_u32(out, must_find(font, tag).record_at + 8, offset);
    return out;
}
Bytes with_record_length(const Bytes& font, const std::string& tag, std::uint32_t length) {
    Bytes out = font;
    put_u32(out, must_find(font, tag).record_at + 12, length);
    return out;
}

std::size_t unicode_cmap_subtable(const Bytes& font) {
    const std::size_t cmap = must_find(font, "cmap").offset;
    std::size_t chosen = 0;
    for (std::size_t i = 0, n = get_u16(font, cmap + 2); i < n; ++i) {
        const std::size_t rec = cmap + 4 + 8 * i;
        const std::uint16_t platform = get_u16(font, rec), encoding = get_u16(font, rec + 2);
        if (platform == 0 || (platform == 3 && (encoding == 1 || encoding == 10)))
            chosen = get_u32(font, rec + 4);
    }
    return chosen;
}

// ---- building --------------------------------------------------------------

namespace {

void append_u16(Bytes& b, std::uint32_t v) {
    b.push_back(static_cast<std::uint8_t>(v >> 8));
    b.push_back(static_cast<std::uint8_t>(v));
}
void append_u32(Bytes& b, std::uint32_t v) {
    append_u16(b, v >> 16);
    append_u16(b, v & 0xFFFF);
}
void append(Bytes& b, const Bytes& more) { b.insert(b.end(), more.begin(), more.end()); }

Bytes head_table(int index_to_loc_format) {
    Bytes h(54, 0);
    put_u32(h, 0, 0x00010000);
    put_u32(h, 12, 0x5F0F3CF5);  // magicNumber
    put_u16(h, 18, 1000);        // unitsPerEm
    put_u16(h, 40, 1000);        // xMax
    put_u16(h, 42, 1000);        // yMax
    put_u16(h, 50, static_cast<std::uint16_t>(index_to_loc_format));
    return h;
}

Bytes hhea_table(std::uint16_t long_metrics) {
    Bytes h(36, 0);
    put_u32(h, 0, 0x00010000);
    put_u16(h, 4, 800);                                // ascender
    put_u16(h, 6, static_cast<std::uint16_t>(-200));   // descender
    put_u16(h, 34, long_metrics);
    return h;
}

Bytes maxp_table(std::uint16_t glyphs, bool truetype) {
    Bytes m;
    append_u32(m, truetype ? 0x00010000 : 0x00005000);
    append_u16(m, glyphs);
    if (truetype) m.resize(32, 0);
    return m;
}

Bytes hmtx_table(std::uint16_t glyphs) {
    Bytes h;
    for (std::uint16_t i = 0; i < glyphs; ++i) {
        append_u16(h, 600);
        append_u16(h, 50);
    }
    return h;
}

// A cmap with one platform 3 / encoding 1 subtable.
Bytes cmap_with(const Bytes& sub) {
    Bytes c;
    append_u16(c, 0);  // version
    append_u16(c, 1);  // numTables
    append_u16(c, 3);
    append_u16(c, 1);
    append_u32(c, 12);
    append(c, sub);
    return c;
}

// Format 4, platform 3/1: 'A'.. map to glyphs 1..count.
Bytes cmap_table(std::uint16_t count) {
    Bytes sub;
    const std::uint16_t first = 'A', last = static_cast<std::uint16_t>('A' + count - 1);
    append_u16(sub, 4);
    append_u16(sub, 16 + 8 * 2);  // length
    append_u16(sub, 0);           // language
    append_u16(sub, 4);           // segCountX2
    append_u16(sub, 4);           // searchRange
    append_u16(sub, 1);           // entrySelector
    append_u16(sub, 0);           // rangeShift
    append_u16(sub, last);
    append_u16(sub, 0xFFFF);  // endCode
    append_u16(sub, 0);       // pad
    append_u16(sub, first);
    append_u16(sub, 0xFFFF);                                  // startCode
    append_u16(sub, static_cast<std::uint16_t>(1 - first));  // idDelta
    append_u16(sub, 1);
    append_u16(sub, 0);  // idRangeOffset
    append_u16(sub, 0);
    return cmap_with(sub);
}

Bytes kern_table() {  // one format 0 subtable kerning glyph 1 against glyph 2
    Bytes k;
    append_u16(k, 0);
    append_u16(k, 1);
    append_u16(k, 0);
    append_u16(k, 14 + 6);
    append_u16(k, 1);  // coverage: horizontal, format 0
    append_u16(k, 1);  // nPairs
    append_u16(k, 6);
    append_u16(k, 0);
    append_u16(k, 0);
    append_u16(k, 1);
    append_u16(k, 2);
    append_u16(k, static_cast<std::uint16_t>(-80));
    return k;
}

// Two pair-adjustment lookups: format 1 (glyph 1 then 2) and format 2
// (classes over glyphs 1..3), the parts stb_truetype reads.
Bytes gpos_table() {
    Bytes pair1;  // PairPos format 1 + PairSet + Coverage format 1
    for (std::uint32_t v : {1, 18, 4, 0, 1, 12}) append_u16(pair1, v);
    for (std::uint32_t v : {1, 2, 0xFFCE}) append_u16(pair1, v);  // glyph 2: xAdvance -50
    for (std::uint32_t v : {1, 1, 1}) append_u16(pair1, v);
    Bytes pair2;  // PairPos format 2 + 2x2 class matrix + Coverage 2 + ClassDef 1 + ClassDef 2
    for (std::uint32_t v : {2, 24, 4, 0, 34, 46, 2, 2}) append_u16(pair2, v);
    for (std::uint32_t v : {0, 0, 0, 0xFFE2}) append_u16(pair2, v);
    for (std::uint32_t v : {2, 1, 1, 3, 0}) append_u16(pair2, v);
    for (std::uint32_t v : {1, 1, 3, 0, 1, 1}) append_u16(pair2, v);
    for (std::uint32_t v : {2, 1, 2, 3, 1}) append_u16(pair2, v);
    Bytes g;
    for (std::uint32_t v : {1, 0, 0, 0, 10}) append_u16(g, v);  // version 1.0, LookupList at 10
    append_u16(g, 2);
    append_u16(g, 6);
    append_u16(g, static_cast<std::uint32_t>(6 + 8 + pair1.size()));
    for (const Bytes* sub : {&pair1, &pair2}) {
        for (std::uint32_t v : {2, 0, 1, 8}) append_u16(g, v);  // type 2, one subtable at +8
        append(g, *sub);
    }
    return g;
}

// A CFF INDEX with 1- or 2-byte offsets.
Bytes cff_index(const std::vector<Bytes>& items) {
    Bytes b;
    append_u16(b, static_cast<std::uint32_t>(items.size()));
    if (items.empty()) return b;
    std::size_t total = 1;
    for (const Bytes& i : items) total += i.size();
    const int off_size = total <= 0xFF ? 1 : 2;
    b.push_back(static_cast<std::uint8_t>(off_size));
    std::size_t off = 1;
    auto put_off = [&](std::size_t o) {
        if (off_size == 2) b.push_back(static_cast<std::uint8_t>(o >> 8));
        b.push_back(static_cast<std::uint8_t>(o));
    };
    put_off(off);
    for (const Bytes& i : items) put_off(off += i.size());
    for (const Bytes& i : items) append(b, i);
    return b;
}

// A DICT integer in the fixed 5-byte form, so layouts can be computed first.
void dict_int(Bytes& d, std::uint32_t v) {
    d.push_back(29);
    append_u32(d, v);
}

// A Type 2 charstring number in -107..107.
std::uint8_t cs(int v) { return static_cast<std::uint8_t>(v + 139); }

}  // namespace

Bytes build_sfnt(std::uint32_t version, const std::vector<Table>& tables) {
    Bytes out;
    append_u32(out, version);
    const std::uint16_t n = static_cast<std::uint16_t>(tables.size());
    std::uint16_t power = 1, log2 = 0;
    while (power * 2 <= n) power *= 2, ++log2;
    append_u16(out, n);
    append_u16(out, power * 16);
    append_u16(out, log2);
    append_u16(out, n * 16 - power * 16);
    std::size_t at = 12 + 16 * tables.size();  // already 4-byte aligned
    for (const Table& t : tables) {
        out.insert(out.end(), t.tag.begin(), t.tag.end());
        append_u32(out, 0);  // checksum: stb_truetype and the validator ignore it
        append_u32(out, static_cast<std::uint32_t>(at));
        append_u32(out, static_cast<std::uint32_t>(t.data.size()));
        at += (t.data.size() + 3) & ~std::size_t{3};
    }
    for (const Table& t : tables) {
        out.resize((out.size() + 3) & ~std::size_t{3}, 0);  // pad the previous table
        append(out, t.data);
    }
    return out;
}

std::vector<Table> split_sfnt(const Bytes& font) {
    std::vector<Table> out;
    for (const TableRecord& r : table_records(font))
        out.push_back({r.tag, Bytes(font.begin() + r.offset, font.begin() + r.offset + r.length)});
    return out;
}

Bytes with_table_last(const Bytes& font, const std::string& tag) {
    std::vector<Table> tables = split_sfnt(font);
    std::stable_partition(tables.begin(), tables.end(), [&](const Table& t) { return t.tag != tag; });
    return build_sfnt(get_u32(font, 0), tables);
}

Bytes build_collection(const Bytes& font, int faces) {
    const std::size_t dir_size = 12 + 16 * std::size_t{get_u16(font, 4)};
    const std::size_t header = 12 + 4 * static_cast<std::size_t>(faces);
    const std::size_t base = header + dir_size * static_cast<std::size_t>(faces);
    Bytes out;
    append_u32(out, 0x74746366);  // 'ttcf'
    append_u32(out, 0x00010000);
    append_u32(out, static_cast<std::uint32_t>(faces));
    for (int i = 0; i < faces; ++i) append_u32(out, static_cast<std::uint32_t>(header + dir_size * i));
    for (int i = 0; i < faces; ++i) {
        const std::size_t at = out.size();
        out.insert(out.end(), font.begin(), font.begin() + static_cast<std::ptrdiff_t>(dir_size));
        for (std::size_t r = 12; r < dir_size; r += 16)
            put_u32(out, at + r + 8, static_cast<std::uint32_t>(get_u32(font, r + 8) + base));
    }
    append(out, font);  // tables keep their places, shifted by `base`
    return out;
}

Bytes simple_glyph(const std::vector<std::vector<Point>>& contours) {
    Bytes g;
    std::vector<Point> points;
    append_u16(g, static_cast<std::uint32_t>(contours.size()));
    for (int i = 0; i < 4; ++i) append_u16(g, 0);  // bounding box: unused here
    for (const auto& c : contours) {
        points.insert(points.end(), c.begin(), c.end());
        append_u16(g, static_cast<std::uint32_t>(points.size() - 1));
    }
    append_u16(g, 0);  // no instructions
    for (const Point& p : points) g.push_back(p.on_curve ? 1 : 0);  // 2-byte x and y deltas
    for (int axis = 0; axis < 2; ++axis) {
        int prev = 0;
        for (const Point& p : points) {
            const int v = axis == 0 ? p.x : p.y;
            append_u16(g, static_cast<std::uint16_t>(v - prev));
            prev = v;
        }
    }
    return g;
}

Bytes composite_glyph(const std::vector<Component>& components) {
    Bytes g;
    append_u16(g, 0xFFFF);  // numberOfContours = -1
    for (int i = 0; i < 4; ++i) append_u16(g, 0);
    for (std::size_t i = 0; i < components.size(); ++i) {
        const std::uint16_t more = i + 1 < components.size() ? 0x20 : 0;
        append_u16(g, 0x0001 | 0x0002 | more);  // word args, xy values
        append_u16(g, components[i].glyph);
        append_u16(g, static_cast<std::uint16_t>(components[i].dx));
        append_u16(g, static_cast<std::uint16_t>(components[i].dy));
    }
    return g;
}

Bytes cmap_format0(std::uint16_t count) {
    Bytes sub;
    append_u16(sub, 0);
    append_u16(sub, 6 + 256);
    append_u16(sub, 0);
    for (int c = 0; c < 256; ++c) sub.push_back(c >= 'A' && c < 'A' + count ? static_cast<std::uint8_t>(c - 'A' + 1) : 0);
    return sub;
}

Bytes cmap_format6(std::uint16_t count) {
    Bytes sub;
    for (std::uint32_t v : {6u, 10u + 2u * count, 0u, std::uint32_t{'A'}, std::uint32_t{count}}) append_u16(sub, v);
    for (std::uint16_t i = 0; i < count; ++i) append_u16(sub, i + 1u);
    return sub;
}

Bytes cmap_format12(std::uint16_t count) {
    Bytes sub;
    append_u16(sub, 12);
    append_u16(sub, 0);
    append_u32(sub, 16 + 24);
    append_u32(sub, 0);
    append_u32(sub, 2);  // numGroups
    for (std::uint32_t v : {std::uint32_t{'A'}, std::uint32_t{'A'} + count - 1, 1u}) append_u32(sub, v);
    for (std::uint32_t v : {0x1F600u, 0x1F600u, 1u}) append_u32(sub, v);
    return sub;
}

Bytes tiny_truetype(const std::vector<Bytes>& glyphs, const Bytes& cmap_subtable) {
    const auto n = static_cast<std::uint16_t>(glyphs.size());
    Bytes loca, glyf;
    for (const Bytes& g : glyphs) {
        append_u32(loca, static_cast<std::uint32_t>(glyf.size()));
        append(glyf, g);
    }
    append_u32(loca, static_cast<std::uint32_t>(glyf.size()));
    const Bytes cmap = cmap_subtable.empty() ? cmap_table(static_cast<std::uint16_t>(n - 1)) : cmap_with(cmap_subtable);
    return build_sfnt(0x00010000, {{"cmap", cmap},
                                   {"glyf", glyf},
                                   {"head", head_table(1)},
                                   {"hhea", hhea_table(n)},
                                   {"hmtx", hmtx_table(n)},
                                   {"kern", kern_table()},
                                   {"loca", loca},
                                   {"maxp", maxp_table(n, true)},
                                   {"GPOS", gpos_table()}});
}

Bytes tiny_cff(bool cid) {
    // Glyphs: 0 .notdef, 1 a square, 2 via a local and a global subroutine,
    // 3 with stem hints and a hintmask, 4 a hintmask missing its mask byte.
    const std::vector<Bytes> charstrings = {
        {14},
        {cs(10), cs(10), 21, cs(50), cs(0), 5, cs(0), cs(50), 5, cs(-50), cs(0), 5, 14},
        {cs(-107), 10, cs(-107), 29, 14},
        {cs(0), cs(10), cs(20), cs(10), 18, cs(0), cs(10), 23, 19, 0xE0, cs(5), cs(5), 21, cs(30), cs(30), 5, 14},
        {cs(0), cs(10), 1, 19},
    };
    const Bytes local_subr = {cs(10), cs(10), 21, cs(40), cs(0), 5, cs(0), cs(40), 5, 11};
    const Bytes global_subr = {cs(-40), cs(0), 5, 11};
    const Bytes header = {1, 0, 4, 4};
    const Bytes names = cff_index({{'T'}});
    const Bytes strings = cff_index({});
    const Bytes gsubrs = cff_index({global_subr});
    const Bytes cstrings = cff_index(charstrings);
    const Bytes subrs = cff_index({local_subr});

    // Top DICT: CharStrings, then Private (plain) or FDArray + FDSelect (CID).
    const std::size_t top_size = cid ? 6 + 7 + 7 : 6 + 11;
    const std::size_t top_index_size = 2 + 1 + 2 + top_size;
    const std::size_t charstrings_at = header.size() + names.size() + top_index_size + strings.size() + gsubrs.size();
    const std::size_t private_at = charstrings_at + cstrings.size();
    const std::size_t private_size = 6;  // Subrs offset
    const std::size_t fd_array_at = private_at + private_size + subrs.size();
    Bytes private_dict;
    dict_int(private_dict, static_cast<std::uint32_t>(private_size));
    private_dict.push_back(19);

    Bytes top;
    dict_int(top, static_cast<std::uint32_t>(charstrings_at));
    top.push_back(17);
    Bytes font_dict;  // the one FDArray entry (CID)
    dict_int(font_dict, static_cast<std::uint32_t>(private_size));
    dict_int(font_dict, static_cast<std::uint32_t>(private_at));
    font_dict.push_back(18);
    const Bytes fd_array = cff_index({font_dict});
    if (cid) {
        dict_int(top, static_cast<std::uint32_t>(fd_array_at));
        top.push_back(12);
        top.push_back(36);
        dict_int(top, static_cast<std::uint32_t>(fd_array_at + fd_array.size()));
        top.push_back(12);
        top.push_back(37);
    } else {
        dict_int(top, static_cast<std::uint32_t>(private_size));
        dict_int(top, static_cast<std::uint32_t>(private_at));
        top.push_back(18);
    }
    Bytes cff = header;
    append(cff, names);
    append(cff, cff_index({top}));
    append(cff, strings);
    append(cff, gsubrs);
    append(cff, cstrings);
    append(cff, private_dict);
    append(cff, subrs);
    if (cid) {
        append(cff, fd_array);
        const auto n = static_cast<std::uint16_t>(charstrings.size());
        append(cff, {3, 0, 1, 0, 0, 0});  // format 3, 1 range: glyphs 0.. -> FD 0
        append_u16(cff, n);               // sentinel
    }
    const auto n = static_cast<std::uint16_t>(charstrings.size());
    return build_sfnt(0x4F54544F, {{"CFF ", cff},
                                   {"cmap", cmap_table(static_cast<std::uint16_t>(n - 1))},
                                   {"head", head_table(0)},
                                   {"hhea", hhea_table(n)},
                                   {"hmtx", hmtx_table(n)},
                                   {"maxp", maxp_table(n, false)}});
}

// ---- hostile outlines --------------------------------------------------------

namespace {

std::vector<Point> rectangle(int x0, int y0, int x1, int y1) {  // clockwise, as TrueType fills
    return {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
}

Bytes without_kerning(const Bytes& font) {
    std::vector<Table> tables = split_sfnt(font);
    std::erase_if(tables, [](const Table& t) { return t.tag == "kern" || t.tag == "GPOS"; });
    return build_sfnt(get_u32(font, 0), tables);
}

}  // namespace

Bytes far_reaching_notdef_font() {
    // The specks come first and last, so every 2-byte delta fits (no wrap-around).
    const Bytes notdef = simple_glyph({{{-32000, -32000}, {-32000, -31990}, {-31990, -32000}},
                                       rectangle(100, 0, 600, 500),
                                       {{32000, 32000}, {32000, 31990}, {31990, 32000}}});
    // Spikes alternate in direction, so that each starts where the last ended.
    std::vector<std::vector<Point>> comb = {rectangle(100, 0, 600, 500)};
    for (int i = 0; i < 200; ++i) {
        const Point tip{-12000, -15000 + 150 * i}, low{-24000, -16000}, high{-24000, 16000};
        comb.push_back(i % 2 == 0 ? std::vector<Point>{low, tip, high} : std::vector<Point>{high, tip, low});
    }
    return without_kerning(tiny_truetype({notdef, simple_glyph({rectangle(100, 0, 600, 500)}),
                                          simple_glyph({rectangle(100, 0, 400, 700)}),
                                          simple_glyph({rectangle(0, 0, 6000, 100)}), simple_glyph(comb)}));
}

Bytes many_large_glyphs_font(int count) {
    std::vector<Bytes> glyphs = {simple_glyph({rectangle(100, 0, 600, 500)})};
    for (int i = 0; i < count; ++i) {
        std::vector<Point> hole = rectangle(-100 - i, -100, 100, 100);
        std::reverse(hole.begin(), hole.end());  // counter-clockwise: unfilled
        glyphs.push_back(simple_glyph({rectangle(-7400, -7400, 7400, 7400), hole}));
    }
    return without_kerning(tiny_truetype(glyphs));
}

Bytes oversized_glyph_font() {
    Bytes font = without_kerning(tiny_truetype({simple_glyph({rectangle(16, 0, 112, 160)}),
                                                simple_glyph({rectangle(32, 0, 160, 128)}),
                                                simple_glyph({rectangle(32, 0, 96, 192)}),
                                                simple_glyph({rectangle(0, 0, 32000, 64)})}));
    font = with_table_u16(font, "head", 18, 256);  // unitsPerEm
    font = with_table_u16(font, "hhea", 4, 205);
    font = with_table_u16(font, "hhea", 6, static_cast<std::uint16_t>(-51));
    for (std::size_t g = 0; g < 4; ++g) font = with_table_u16(font, "hmtx", 4 * g, 160);
    return font;
}

// ---- mutants ---------------------------------------------------------------

namespace {

// Deterministic on every platform (std distributions are not).
struct Rng {
    std::mt19937 gen;
    explicit Rng(std::uint32_t seed) : gen(seed) {}
    std::uint32_t below(std::uint32_t n) { return n == 0 ? 0 : static_cast<std::uint32_t>(gen() % n); }
};

// Tables stb_truetype reads (the ones worth aiming mutations at).
bool stb_reads(const std::string& tag) {
    static const char* const tags[] = {"cmap", "head", "hhea", "hmtx", "maxp", "loca", "glyf",
                                       "kern", "GPOS", "CFF ", "OS/2"};
    return std::any_of(std::begin(tags), std::end(tags), [&](const char* t) { return tag == t; });
}

}  // namespace

std::vector<Mutant> truncations(const Bytes& font, int spread) {
    std::vector<Mutant> out;
    auto cut = [&](std::size_t n) {
        out.push_back({"truncated to " + std::to_string(n), Bytes(font.begin(), font.begin() + static_cast<std::ptrdiff_t>(n))});
    };
    for (std::size_t n = 0; n <= 256 && n < font.size(); ++n) cut(n);
    for (int i = 1; i < spread; ++i) cut(256 + (font.size() - 256) * static_cast<std::size_t>(i) / static_cast<std::size_t>(spread));
    for (const TableRecord& r : table_records(font))  // just inside / outside each table's end
        for (std::size_t n : {std::size_t{r.offset} + r.length - 1, std::size_t{r.offset} + r.length / 2})
            if (n < font.size()) cut(n);
    return out;
}

std::vector<Mutant> lying_directory(const Bytes& font) {
    std::vector<Mutant> out;
    const auto size = static_cast<std::uint32_t>(font.size());
    const auto records = table_records(font);
    for (const TableRecord& r : records) {
        const std::uint32_t offsets[] = {0, 1, size, size - 1, size - r.length + 1, r.offset + 1, r.offset + 2,
                                         0xFFFFFFFF, 0x80000000, 0xFFFFFFFF - r.length + 2};
        for (std::uint32_t o : offsets)
            out.push_back({r.tag + " offset " + std::to_string(o), with_record_offset(font, r.tag, o)});
        const std::uint32_t lengths[] = {0, 1, 3, r.length / 2, r.length - 1, r.length + 1, size, 0xFFFFFFFF};
        for (std::uint32_t l : lengths)
            out.push_back({r.tag + " length " + std::to_string(l), with_record_length(font, r.tag, l)});
        // Pointing at another table's bytes
        const TableRecord& other = records[(&r - records.data() + 1) % records.size()];
        Bytes swapped = with_record_offset(font, r.tag, other.offset);
        out.push_back({r.tag + " aimed at " + other.tag, with_record_length(swapped, r.tag, other.length)});
    }
    return out;
}

std::vector<Mutant> huge_counts(const Bytes& font) {
    std::vector<Mutant> out;
    Bytes b = font;
    put_u16(b, 4, 0xFFFF);
    out.push_back({"numTables 65535", b});
    auto field16 = [&](const std::string& tag, std::size_t at, std::uint16_t v, const std::string& what) {
        if (!find_table(font, tag)) return;
        out.push_back({tag + " " + what + " " + std::to_string(v), with_table_u16(font, tag, at, v)});
    };
    for (std::uint16_t v : {0, 1, 0x7FFF, 0xFFFF}) {
        field16("maxp", 4, v, "numGlyphs");
        field16("hhea", 34, v, "numberOfHMetrics");
        field16("cmap", 2, v, "numTables");
        field16("kern", 2, v, "nTables");
        field16("kern", 10, v, "nPairs");
    }
    const std::size_t sub = unicode_cmap_subtable(font);
    for (std::uint16_t v : {0, 2, 0xFFFE, 0xFFFF}) field16("cmap", sub + 6, v, "segCountX2");
    field16("cmap", sub + 8, 0xFFFF, "searchRange");
    field16("cmap", sub + 10, 0xFFFF, "entrySelector");
    field16("cmap", sub + 12, 0xFFFE, "rangeShift");
    if (auto gpos = find_table(font, "GPOS")) {
        const std::size_t list = get_u16(font, gpos->offset + 8);
        field16("GPOS", list, 0xFFFF, "lookupCount");
    }
    if (auto cff = find_table(font, "CFF ")) {  // the four INDEXes after the header
        std::size_t at = font[cff->offset + 2];
        for (const char* name : {"Name", "TopDICT", "String", "GlobalSubr"}) {
            field16("CFF ", at, 0xFFFF, std::string(name) + " INDEX count");
            Bytes z = font;
            z[cff->offset + at + 2] = 0;  // offSize 0
            out.push_back({std::string("CFF ") + name + " INDEX offSize 0", z});
            const std::size_t count = get_u16(font, cff->offset + at);
            if (count == 0) {
                at += 2;
                continue;
            }
            const std::size_t off_size = font[cff->offset + at + 2];
            std::size_t last = 0;
            for (std::size_t k = 0; k < off_size; ++k)
                last = (last << 8) | font[cff->offset + at + 3 + count * off_size + k];
            at += 3 + (count + 1) * off_size + last - 1;
        }
    }
    // Every 16-bit field in each table's first 48 bytes.
    for (const TableRecord& r : table_records(font)) {
        if (!stb_reads(r.tag)) continue;
        for (std::size_t at = 0; at + 2 <= std::min<std::size_t>(48, r.length); at += 2)
            out.push_back({r.tag + " +" + std::to_string(at) + " = 0xFFFF", with_table_u16(font, r.tag, at, 0xFFFF)});
    }
    return out;
}

std::vector<Mutant> scrambled_directories(const Bytes& font, std::uint32_t seed, int count) {
    std::vector<Mutant> out;
    Rng rng(seed);
    const auto records = table_records(font);
    const auto n = static_cast<std::uint32_t>(records.size());
    for (int i = 0; i < count; ++i) {
        Bytes b = font;
        if (i % 2 == 0) {  // shuffle whole records (tags move with their data)
            for (std::uint32_t k = n - 1; k > 0; --k) {
                const std::uint32_t j = rng.below(k + 1);
                std::swap_ranges(b.begin() + static_cast<std::ptrdiff_t>(records[k].record_at),
                                 b.begin() + static_cast<std::ptrdiff_t>(records[k].record_at + 16),
                                 b.begin() + static_cast<std::ptrdiff_t>(records[j].record_at));
            }
            out.push_back({"directory shuffled #" + std::to_string(i), b});
        } else {  // swap offset/length pairs between two tables
            const TableRecord& x = records[rng.below(n)];
            const TableRecord& y = records[rng.below(n)];
            std::swap_ranges(b.begin() + static_cast<std::ptrdiff_t>(x.record_at + 8),
                             b.begin() + static_cast<std::ptrdiff_t>(x.record_at + 16),
                             b.begin() + static_cast<std::ptrdiff_t>(y.record_at + 8));
            out.push_back({"directory swapped " + x.tag + "/" + y.tag, b});
        }
    }
    return out;
}

std::vector<Mutant> byte_flips(const Bytes& font, std::uint32_t seed, int count, const std::string& only) {
    std::vector<Mutant> out;
    Rng rng(seed);
    std::vector<TableRecord> targets;
    for (const TableRecord& r : table_records(font))
        if ((only.empty() ? stb_reads(r.tag) : r.tag == only) && r.length > 0) targets.push_back(r);
    if (targets.empty()) return out;
    const std::size_t directory_end = 12 + 16 * std::size_t{get_u16(font, 4)};
    for (int i = 0; i < count; ++i) {
        Bytes b = font;
        std::string name = "flips";
        const std::uint32_t flips = 1 + rng.below(4);
        for (std::uint32_t k = 0; k < flips; ++k) {
            std::size_t at;
            if (only.empty() && rng.below(10) == 0) {
                at = rng.below(static_cast<std::uint32_t>(directory_end));
            } else {
                const TableRecord& t = targets[rng.below(static_cast<std::uint32_t>(targets.size()))];
                // half the time near the table start, where headers and counts live
                const std::uint32_t span = rng.below(2) ? std::min<std::uint32_t>(t.length, 64) : t.length;
                at = t.offset + rng.below(span);
            }
            b[at] ^= static_cast<std::uint8_t>(1 + rng.below(255));
            name += " @" + std::to_string(at);
        }
        out.push_back({name, std::move(b)});
    }
    return out;
}

}  // namespace lucid::test_fonts
