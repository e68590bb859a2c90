// validate_font against real fonts, hand-made damage with known verdicts,
// and a few thousand generated broken fonts. Whatever validate_font accepts
// is then driven through stb_truetype the way Font uses it, so under the
// sanitizer build any read that validation failed to guard shows up here.
#include <gtest/gtest.h>
#include "text/stb_truetype.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/broken_fonts.hpp"
#include <lucid/text/font_validation.hpp>
#include "text/stb_diagnostics.hpp"

namespace lucid {
namespace {

using namespace test_fonts;

#ifndef LUCID_DEJAVU_DIR
#error "LUCID_DEJAVU_DIR must name the DejaVu font directory (fonts-dejavu-core)"
#endif
#ifndef LUCID_LIBERATION_DIR
#error "LUCID_LIBERATION_DIR must name the Liberation font directory (fonts-liberation)"
#endif

const std::string kDejaVu = LUCID_DEJAVU_DIR;
const std::string kLiberation = LUCID_LIBERATION_DIR;
// No CFF font ships with the required packages; Debian's fonts-urw-base35
// provides these (and is used when installed).
const char* const kCffFonts[] = {
    "/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf",
    "/usr/share/fonts/opentype/urw-base35/D050000L.otf",
    "/usr/share/fonts/opentype/urw-base35/C059-Roman.otf",
};

Bytes load(const std::string& path) {
    Bytes b = read_file(path);
    EXPECT_FALSE(b.empty()) << "cannot read " << path;
    return b;
}

bool is_bad(const FontValidation& v, int glyph) {
    return std::binary_search(v.bad_glyphs.begin(), v.bad_glyphs.end(), static_cast<std::uint32_t>(glyph));
}

// Everything Font asks of stb_truetype, under the validation contract:
// glyph ids below numGlyphs, no outline calls for bad glyphs.
void exercise_stb(const Bytes& font, const FontValidation& v) {
    // No stb assertion may fire on an accepted font (they are counted, not
    // fatal, so the count is checked on the way out).
    struct AssertionCheck {
        unsigned before = lucid::stb_assertion_failures();
        ~AssertionCheck() { EXPECT_EQ(lucid::stb_assertion_failures(), before) << "stb_truetype assertion failed"; }
    } assertion_check;
    ASSERT_TRUE(std::is_sorted(v.bad_glyphs.begin(), v.bad_glyphs.end()));
    ASSERT_TRUE(std::adjacent_find(v.bad_glyphs.begin(), v.bad_glyphs.end()) == v.bad_glyphs.end());
    stbtt_fontinfo info;
    ASSERT_EQ(stbtt_InitFont(&info, font.data(), static_cast<int>(v.face_offset)), 1);
    const int glyphs = info.numGlyphs;
    if (!v.bad_glyphs.empty()) {
        ASSERT_LT(v.bad_glyphs.back(), static_cast<std::uint32_t>(glyphs));
    }

    int a, b, c, d;
    stbtt_GetFontVMetrics(&info, &a, &b, &c);
    stbtt_GetFontVMetricsOS2(&info, &a, &b, &c);
    stbtt_GetFontBoundingBox(&info, &a, &b, &c, &d);
    EXPECT_GT(stbtt_ScaleForPixelHeight(&info, 16.0f), 0.0f);

    std::vector<int> ascii(128);
    for (int cp = 0; cp < 128; ++cp) {
        const int g = stbtt_FindGlyphIndex(&info, cp);
        ascii[cp] = g >= 0 && g < glyphs ? g : 0;
    }
    for (int cp : {0xA0, 0xE9, 0x20AC, 0xFFFD, 0xFFFF, 0x10000, 0x1F600, 0x10FFFF}) stbtt_FindGlyphIndex(&info, cp);

    for (int g = 0; g < glyphs; ++g) {
        stbtt_GetGlyphHMetrics(&info, g, &a, &b);
        if (is_bad(v, g)) continue;
        stbtt_vertex* vertices = nullptr;
        stbtt_GetGlyphShape(&info, g, &vertices);
        stbtt_FreeShape(&info, vertices);
        stbtt_GetGlyphBox(&info, g, &a, &b, &c, &d);
    }
    if (glyphs <= 64) {  // the synthesized fonts: every pair
        for (int l = 0; l < glyphs; ++l)
            for (int r = 0; r < glyphs; ++r) stbtt_GetGlyphKernAdvance(&info, l, r);
    } else {
        const char pairs[] = "AVTaWoLy.,";
        for (char l : pairs)
            for (char r : pairs) stbtt_GetGlyphKernAdvance(&info, ascii[l & 127], ascii[r & 127]);
    }
    const int kerns = stbtt_GetKerningTableLength(&info);
    std::vector<stbtt_kerningentry> table(static_cast<std::size_t>(std::max(kerns, 1)));
    stbtt_GetKerningTable(&info, table.data(), kerns);
}

// The invariant for any input: a corrupt_font error naming a table or the
// file header, or a font stb_truetype can be driven through safely.
void check_mutant(const Mutant& m, int& accepted) {
    SCOPED_TRACE(m.name);
    auto r = validate_font(m.bytes, 0);
    if (!r) {
        EXPECT_EQ(r.error().code, ErrorCode::corrupt_font);
        const std::string& msg = r.error().message;
        EXPECT_TRUE(msg.starts_with("font table '") || msg.starts_with("font file header")) << msg;
        return;
    }
    ++accepted;
    exercise_stb(m.bytes, *r);
}

std::string error_of(const Bytes& font, int face = 0) {
    auto r = validate_font(font, face);
    if (r) return "(accepted)";
    EXPECT_EQ(r.error().code, ErrorCode::corrupt_font);
    return r.error().message;
}

void expect_valid(const Bytes& font, const std::string& what) {
    SCOPED_TRACE(what);
    auto r = validate_font(font, 0);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->bad_glyphs.empty());
    exercise_stb(font, *r);
}

TEST(FontValidation, RealTrueTypeFontsPass) {
    for (const std::string& path :
         {kDejaVu + "/DejaVuSans.ttf", kDejaVu + "/DejaVuSerif.ttf", kDejaVu + "/DejaVuSansMono.ttf",
          kLiberation + "/LiberationSans-Regular.ttf", kLiberation + "/LiberationSerif-Regular.ttf"}) {
        const Bytes font = load(path);
        if (!font.empty()) expect_valid(font, path);
    }
}

TEST(FontValidation, RealCffFontsPass) {
    int found = 0;
    for (const char* path : kCffFonts) {
        const Bytes font = read_file(path);
        if (font.empty()) continue;
        ++found;
        expect_valid(font, path);
    }
    if (found == 0) GTEST_SKIP() << "no CFF font installed (Debian: fonts-urw-base35)";
}

TEST(FontValidation, SynthesizedFontsPass) {
    const Bytes square = simple_glyph({{{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
    const Bytes tt = tiny_truetype({{}, square, composite_glyph({{1, 10, 10}}), square});
    expect_valid(tt, "tiny TrueType");
    stbtt_fontinfo info;
    ASSERT_EQ(stbtt_InitFont(&info, tt.data(), 0), 1);
    EXPECT_EQ(stbtt_GetGlyphKernAdvance(&info, 1, 2), -50);  // GPOS format 1
    EXPECT_EQ(stbtt_GetGlyphKernAdvance(&info, 2, 3), -30);  // GPOS format 2 (classes 1, 1)
    EXPECT_EQ(stbtt_GetKerningTableLength(&info), 1);
    for (bool cid : {false, true}) {
        SCOPED_TRACE(cid ? "CID CFF" : "CFF");
        const Bytes font = tiny_cff(cid);
        auto r = validate_font(font, 0);
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->bad_glyphs, std::vector<std::uint32_t>{4});  // the truncated hintmask
        exercise_stb(font, *r);
        ASSERT_EQ(stbtt_InitFont(&info, font.data(), 0), 1);
        for (int g : {1, 2, 3}) {  // the subroutine and hintmask glyphs really draw
            stbtt_vertex* v = nullptr;
            EXPECT_GT(stbtt_GetGlyphShape(&info, g, &v), 0) << "glyph " << g;
            stbtt_FreeShape(&info, v);
        }
    }
}

TEST(FontValidation, CollectionFaces) {
    const Bytes font = load(kLiberation + "/LiberationSans-Regular.ttf");
    ASSERT_FALSE(font.empty());
    const Bytes ttc = build_collection(font, 2);
    const std::uint32_t dir_size = 12 + 16 * get_u16(font, 4);
    for (int face : {0, 1}) {
        auto r = validate_font(ttc, face);
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->face_offset, 20 + dir_size * static_cast<std::uint32_t>(face));
        exercise_stb(ttc, *r);
    }
    EXPECT_NE(error_of(ttc, 2).find("header"), std::string::npos);
    EXPECT_NE(error_of(ttc, -1).find("header"), std::string::npos);
    EXPECT_NE(error_of(font, 1).find("header"), std::string::npos);
    Bytes lying = ttc;
    put_u32(lying, 8, 0x40000000);  // numFonts far beyond the file
    EXPECT_NE(error_of(lying).find("header"), std::string::npos);
    lying = ttc;
    put_u32(lying, 12, static_cast<std::uint32_t>(ttc.size() - 4));  // face 0 directory at the end
    EXPECT_NE(error_of(lying).find("header"), std::string::npos);
}

TEST(FontValidation, HandMadeDamageIsNamed) {
    const Bytes f = load(kLiberation + "/LiberationSans-Regular.ttf");
    ASSERT_FALSE(f.empty());
    const std::size_t cmap_sub = unicode_cmap_subtable(f);
    const std::uint16_t glyphs = get_u16(f, find_table(f, "maxp")->offset + 4);
    Bytes renamed = f;
    renamed[find_table(f, "cmap")->record_at] = 'x';
    Bytes no_glyf = f;
    no_glyf[find_table(f, "glyf")->record_at] = 'x';
    struct Case {
        const char* what;
        Bytes font;
        std::vector<const char*> expect;  // substrings of the message
    };
    const std::vector<Case> cases = {
        {"empty file", {}, {"header", "0 bytes"}},
        {"11 bytes", Bytes(f.begin(), f.begin() + 11), {"header", "11 bytes"}},
        {"bad sfnt version", [&] { Bytes b = f; put_u32(b, 0, 0x12345678); return b; }(), {"header", "version"}},
        {"numTables 65535", [&] { Bytes b = f; put_u16(b, 4, 0xFFFF); return b; }(), {"header", "directory"}},
        {"truncated directory", Bytes(f.begin(), f.begin() + 100), {"header", "directory"}},
        {"hmtx too short", with_record_length(f, "hmtx", 120), {"'hmtx'", "120 bytes", "numberOfHMetrics"}},
        {"numberOfHMetrics 0", with_table_u16(f, "hhea", 34, 0), {"'hhea'", "numberOfHMetrics=0"}},
        {"numberOfHMetrics > numGlyphs", with_table_u16(f, "hhea", 34, glyphs + 1), {"'hhea'"}},
        {"numGlyphs 65535", with_table_u16(f, "maxp", 4, 0xFFFF), {"'hmtx'"}},
        {"numGlyphs 0", with_table_u16(f, "maxp", 4, 0), {"'maxp'", "numGlyphs=0"}},
        {"unitsPerEm 0", with_table_u16(f, "head", 18, 0), {"'head'", "unitsPerEm"}},
        {"unitsPerEm 65535", with_table_u16(f, "head", 18, 0xFFFF), {"'head'", "unitsPerEm"}},
        {"indexToLocFormat 2", with_table_u16(f, "head", 50, 2), {"'head'", "indexToLocFormat"}},
        {"head 53 bytes", with_record_length(f, "head", 53), {"'head'", "53 bytes"}},
        {"cmap missing", renamed, {"'cmap'", "missing"}},
        {"glyf missing", no_glyf, {"'glyf'", "missing"}},
        {"glyf past the end", with_record_offset(f, "glyf", static_cast<std::uint32_t>(f.size() - 8)), {"'glyf'", "past the end"}},
        {"loca too short", with_record_length(f, "loca", 2u * glyphs), {"'loca'", "numGlyphs"}},
        {"maxp offset 0", with_record_offset(f, "maxp", 0), {"'maxp'", "missing"}},
        {"cmap segCountX2 65534", with_table_u16(f, "cmap", cmap_sub + 6, 0xFFFE), {"'cmap'", "segCount"}},
        {"cmap segCountX2 0", with_table_u16(f, "cmap", cmap_sub + 6, 0), {"'cmap'", "segCount=0"}},
        {"cmap rangeShift", with_table_u16(f, "cmap", cmap_sub + 12, 0x2000), {"'cmap'", "search"}},
        {"cmap format 14", with_table_u16(f, "cmap", cmap_sub, 14), {"'cmap'", "format 14"}},
        {"cmap subtable offset", with_table_u32(f, "cmap", 4 + 8 * (get_u16(f, find_table(f, "cmap")->offset + 2) - 1) + 4, 0xFFFFFF), {"'cmap'", "outside"}},
        {"kern nPairs 65535", with_table_u16(f, "kern", 10, 0xFFFF), {"'kern'", "nPairs=65535"}},
        {"GPOS LookupList offset", with_table_u16(f, "GPOS", 8, 0xFFF0), {"'GPOS'", "LookupList"}},
        {"GPOS lookup count", with_table_u16(f, "GPOS", get_u16(f, find_table(f, "GPOS")->offset + 8), 0xFFFF), {"'GPOS'"}},
        {"OS/2 too short", with_record_length(f, "OS/2", 60), {"'OS/2'"}},
    };
    for (const Case& c : cases) {
        const std::string msg = error_of(c.font);
        for (const char* e : c.expect) EXPECT_NE(msg.find(e), std::string::npos) << c.what << ": " << msg;
    }
}

TEST(FontValidation, HandMadeKerningDamageIsNamed) {
    const Bytes square = simple_glyph({{{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
    const Bytes f = tiny_truetype({{}, square, square, square});
    struct Case {
        std::size_t at;
        std::uint16_t value;
        const char* expect;
    };
    const Case gpos_cases[] = {
        {8, 200, "LookupList outside"},
        {10, 0x100, "lookups running past"},
        {20, 0x1000, "subtables running past"},
        {26, 0x1000, "Coverage table outside"},
        {32, 0, "reaches index 0 but pairSetCount=0"},
        {44, 2, "reaches index 1 but pairSetCount=1"},
        {34, 0x1000, "PairSet running past"},
        {36, 0x100, "PairSet running past"},
        {70, 0x7FFF, "class matrix of 2x32767"},
        {64, 0x1000, "ClassDef table outside"},
        {94, 0x100, "format 1 ClassDef"},
        {104, 0x100, "format 2 ClassDef"},
        {82, 0x100, "Coverage table of 256 entries"},
    };
    for (const Case& c : gpos_cases) {
        const std::string msg = error_of(with_table_u16(f, "GPOS", c.at, c.value));
        EXPECT_NE(msg.find("font table 'GPOS'"), std::string::npos) << msg;
        EXPECT_NE(msg.find(c.expect), std::string::npos) << "GPOS +" << c.at << ": " << msg;
    }
    // What stb does not read may be anything.
    for (const auto& [at, value] : std::vector<std::pair<std::size_t, std::uint16_t>>{
             {2, 1}, {28, 5}, {56, 3}, {16, 1}, {42, 3}, {90, 7}}) {
        const Bytes b = with_table_u16(f, "GPOS", at, value);
        auto r = validate_font(b, 0);
        ASSERT_TRUE(r.ok()) << "GPOS +" << at << ": " << r.error().message;
        exercise_stb(b, *r);
    }
    EXPECT_NE(error_of(with_table_u16(f, "kern", 10, 4)).find("'kern'"), std::string::npos);
    EXPECT_NE(error_of(with_record_length(f, "kern", 9)).find("'kern'"), std::string::npos);
    EXPECT_TRUE(validate_font(with_table_u16(f, "kern", 8, 0x8001), 0).ok());  // not format 0
}

// 16-bit offsets can all point at one large subtable; validation must stay
// bounded (and reject such a GPOS) instead of walking 10^10 entries.
TEST(FontValidation, PathologicalGposIsBounded) {
    const Bytes square = simple_glyph({{{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
    std::vector<Table> tables = split_sfnt(tiny_truetype({{}, square, square}));
    const std::uint32_t lookups = 20000, subtables = 1000, sets = 1000;
    Bytes gpos(10 + 2 + 2 * lookups, 0);
    put_u16(gpos, 0, 1);
    put_u16(gpos, 8, 10);
    put_u16(gpos, 10, static_cast<std::uint16_t>(lookups));
    const std::uint32_t lookup = 2 + 2 * lookups;  // relative to the LookupList
    for (std::uint32_t i = 0; i < lookups; ++i) put_u16(gpos, 12 + 2 * i, static_cast<std::uint16_t>(lookup));
    Bytes l(6 + 2 * subtables, 0);  // type 2, every subtable offset the same
    put_u16(l, 0, 2);
    put_u16(l, 4, static_cast<std::uint16_t>(subtables));
    for (std::uint32_t i = 0; i < subtables; ++i) put_u16(l, 6 + 2 * i, static_cast<std::uint16_t>(l.size()));
    Bytes pair(10 + 2 * sets + 6, 0);  // PairPos 1, empty coverage, `sets` PairSets all empty
    put_u16(pair, 0, 1);
    put_u16(pair, 2, static_cast<std::uint16_t>(10 + 2 * sets + 2));  // Coverage after the empty PairSet
    put_u16(pair, 4, 4);
    put_u16(pair, 8, static_cast<std::uint16_t>(sets));
    for (std::uint32_t i = 0; i < sets; ++i) put_u16(pair, 10 + 2 * i, static_cast<std::uint16_t>(10 + 2 * sets));
    put_u16(pair, 10 + 2 * sets + 2, 1);  // Coverage format 1, 0 glyphs
    gpos.insert(gpos.end(), l.begin(), l.end());
    gpos.insert(gpos.end(), pair.begin(), pair.end());
    for (Table& t : tables)
        if (t.tag == "GPOS") t.data = gpos;
    const Bytes font = build_sfnt(0x00010000, tables);
    // The validator stops at its work bound and says so; how long that took
    // depends on the machine and its load, so it is not asserted.
    const std::string msg = error_of(font);
    EXPECT_NE(msg.find("font table 'GPOS' has more than"), std::string::npos) << msg;
}

TEST(FontValidation, CmapFormats) {
    const Bytes square = simple_glyph({{{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
    const std::vector<Bytes> glyphs = {{}, square, square, square};
    for (const Bytes& sub : {cmap_format0(3), cmap_format6(3), cmap_format12(3)}) {
        const Bytes f = tiny_truetype(glyphs, sub);
        SCOPED_TRACE(get_u16(sub, 0));
        auto r = validate_font(f, 0);
        ASSERT_TRUE(r.ok()) << r.error().message;
        exercise_stb(f, *r);
        stbtt_fontinfo info;
        ASSERT_EQ(stbtt_InitFont(&info, f.data(), 0), 1);
        EXPECT_EQ(stbtt_FindGlyphIndex(&info, 'B'), 2);
    }
    const std::size_t sub = 12;  // the subtable's place in 'cmap'
    const std::string f0 = error_of(with_table_u16(tiny_truetype(glyphs, cmap_format0(3)), "cmap", sub + 2, 0x2000));
    EXPECT_NE(f0.find("format 0 subtable of length 8192"), std::string::npos) << f0;
    const std::string f6 = error_of(with_table_u16(tiny_truetype(glyphs, cmap_format6(3)), "cmap", sub + 8, 100));
    EXPECT_NE(f6.find("entryCount=100"), std::string::npos) << f6;
    const std::string f12 = error_of(with_table_u32(tiny_truetype(glyphs, cmap_format12(3)), "cmap", sub + 12, 0x10000000));
    EXPECT_NE(f12.find("numGroups=268435456"), std::string::npos) << f12;
    const std::string f2 = error_of(with_table_u16(tiny_truetype(glyphs, cmap_format6(3)), "cmap", sub, 2));
    EXPECT_NE(f2.find("format 2"), std::string::npos) << f2;
}

TEST(FontValidation, HandMadeCffDamageIsNamed) {
    for (bool cid : {false, true}) {
        const Bytes f = tiny_cff(cid);
        const TableRecord cff = *find_table(f, "CFF ");
        Bytes b = f;
        b[cff.offset + 4 + 2] = 0;  // Name INDEX offSize
        EXPECT_NE(error_of(b).find("'CFF ' Name INDEX has offSize 0"), std::string::npos) << error_of(b);
        b = f;
        b[cff.offset + 4 + 6 + 5] = 255;  // first Top DICT byte: reserved operand
        EXPECT_NE(error_of(b).find("reserved operand byte 255"), std::string::npos) << error_of(b);
        b = f;
        put_u16(b, cff.offset + 4 + 6, 0);  // empty Top DICT INDEX
        EXPECT_NE(error_of(b).find("'CFF '"), std::string::npos) << error_of(b);
        b = with_record_length(f, "CFF ", 40);
        EXPECT_NE(error_of(b).find("'CFF '"), std::string::npos) << error_of(b);
        // Top DICT's first operand (the CharStrings offset) aimed far away
        b = f;
        put_u32(b, cff.offset + 4 + 6 + 5 + 1, 0x7FFFFF00);
        EXPECT_NE(error_of(b).find("CharStrings INDEX at offset"), std::string::npos) << error_of(b);
        if (cid) {
            b = f;
            b[cff.offset + cff.length - 3] = 1;  // FDSelect range -> FD 1 of 1
            EXPECT_NE(error_of(b).find("FDSelect maps glyph 0 to Font DICT 1"), std::string::npos) << error_of(b);
            b = f;
            b[cff.offset + cff.length - 8] = 5;  // FDSelect format 5
            EXPECT_NE(error_of(b).find("FDSelect has format 5"), std::string::npos) << error_of(b);
        }
    }
}

TEST(FontValidation, DamagedGlyphsAreListedNotFatal) {
    const Bytes square = simple_glyph({{{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
    Bytes decreasing = simple_glyph({{{0, 0}, {10, 0}, {10, 10}}, {{20, 20}, {30, 20}, {30, 30}}});
    put_u16(decreasing, 12, 1);  // endPtsOfContours {2, 5} -> {2, 1}
    Bytes point_matching = composite_glyph({{1, 0, 0}});
    put_u16(point_matching, 10, 0x0001);  // ARGS_ARE_WORDS without ARGS_ARE_XY_VALUES
    const Bytes short_flags(square.begin(), square.end() - 3);

    std::vector<Bytes> g(30);
    g[1] = square;
    g[2] = composite_glyph({{1, 5, 5}});
    g[3] = composite_glyph({{3}});                                                      // self cycle
    g[4] = composite_glyph({{5}});                                                      // 4 -> 5 -> 4
    g[5] = composite_glyph({{4}});
    g[6] = point_matching;
    g[7] = simple_glyph({{{0, 0}, {10, 0}, {10, 10}}, {{5, 5, false}}});               // stb reads past its buffer
    g[8] = decreasing;
    g[9] = short_flags;
    g[10] = composite_glyph({{1}, {200}});                                              // glyph id >= numGlyphs
    g[11] = composite_glyph({{1}, {7}});                                                // uses a bad glyph
    for (int i = 12; i < 21; ++i) g[i] = composite_glyph({{static_cast<std::uint16_t>(i + 1)}});
    g[21] = composite_glyph({{1}});                                                     // chain 12 -> ... -> 21 -> 1
    g[22] = Bytes(square.begin(), square.begin() + 6);                                  // header cut short
    g[23] = composite_glyph(std::vector<Component>(2000, Component{1}));               // too costly
    g[24] = composite_glyph(std::vector<Component>(10, Component{2}));
    g[25] = simple_glyph({{{0, 0, false}}, {{1, 1}, {2, 2}, {3, 1}}});                  // first contour off: fine
    g[26] = simple_glyph({{{-32000, -32000}, {32000, -32000}, {32000, 32000}}});
    g[27] = composite_glyph({{26, 20000, 0}});  // x beyond int16: float->short UB in stb
    g[28] = composite_glyph({{26, 700, 700}});
    Bytes font = tiny_truetype(g);
    auto r = validate_font(font, 0);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const std::vector<std::uint32_t> expected = {3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 22, 23, 27};
    EXPECT_EQ(r->bad_glyphs, expected);
    exercise_stb(font, *r);

    // loca: an entry going backwards or past glyf spoils only its glyphs.
    font = tiny_truetype({{}, square, square, square});
    const TableRecord loca = *find_table(font, "loca");
    Bytes back = font;
    put_u32(back, loca.offset + 4 * 2, get_u32(font, loca.offset + 4 * 3) + 4);
    r = validate_font(back, 0);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->bad_glyphs, (std::vector<std::uint32_t>{2}));
    exercise_stb(back, *r);
    Bytes past = font;
    put_u32(past, loca.offset + 4 * 3, 0x00FFFFFF);
    r = validate_font(past, 0);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->bad_glyphs, (std::vector<std::uint32_t>{2, 3}));
    exercise_stb(past, *r);
}

// Flips aimed at each table in turn, with that table moved to the end of the
// file: ASan only sees reads past the buffer, not past a table in the middle.
void add_flips_per_table(std::vector<std::pair<std::string, std::vector<Mutant>>>& sets,
                         const std::string& name, const Bytes& font, int per_table) {
    std::uint32_t seed = 1000;
    for (const TableRecord& r : table_records(font)) {
        static const char* const read_by_stb[] = {"cmap", "head", "hhea", "hmtx", "maxp", "loca",
                                                  "glyf", "kern", "GPOS", "CFF ", "OS/2"};
        if (std::find(std::begin(read_by_stb), std::end(read_by_stb), r.tag) == std::end(read_by_stb)) continue;
        sets.emplace_back(name + " flips in '" + r.tag + "' placed last",
                          byte_flips(with_table_last(font, r.tag), ++seed, per_table, r.tag));
    }
}

// A few thousand broken fonts; each must be rejected with a named table or
// be safe to use. Liberation Sans is the real base font because it is small
// (681 glyphs), which keeps the full stb pass per accepted mutant cheap.
TEST(FontValidation, BrokenFontsAreRejectedOrSafe) {
    const auto start = std::chrono::steady_clock::now();
    const Bytes ttf = load(kLiberation + "/LiberationSans-Regular.ttf");
    ASSERT_FALSE(ttf.empty());
    std::vector<std::pair<std::string, std::vector<Mutant>>> sets;
    sets.emplace_back("truncations", truncations(ttf, 48));
    sets.emplace_back("lying directory", lying_directory(ttf));
    sets.emplace_back("huge counts", huge_counts(ttf));
    sets.emplace_back("scrambled directory", scrambled_directories(ttf, 7, 40));
    sets.emplace_back("byte flips", byte_flips(ttf, 12345, 400));
    add_flips_per_table(sets, "Liberation", ttf, 40);

    const Bytes square = simple_glyph({{{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
    const Bytes curve = simple_glyph({{{0, 0, false}, {50, 100}, {100, 0, false}}, {{10, 10}, {20, 20}, {30, 10}}});
    const Bytes tt = tiny_truetype({{}, square, curve, composite_glyph({{1, 10, 10}, {2, 0, 0}}),
                                    composite_glyph({{3, 5, 5}})});
    sets.emplace_back("tiny TrueType huge counts", huge_counts(tt));
    add_flips_per_table(sets, "tiny TrueType", tt, 120);
    for (const Bytes& sub : {cmap_format0(4), cmap_format6(4), cmap_format12(4)}) {
        const Bytes f = with_table_last(tiny_truetype({{}, square, curve, square, square}, sub), "cmap");
        sets.emplace_back("cmap format " + std::to_string(get_u16(sub, 0)) + " flips",
                          byte_flips(f, get_u16(sub, 0), 150, "cmap"));
    }
    for (bool cid : {false, true}) {
        const Bytes cff = tiny_cff(cid);
        const std::string name = cid ? "tiny CID CFF" : "tiny CFF";
        sets.emplace_back(name + " truncations", truncations(cff, 16));
        sets.emplace_back(name + " huge counts", huge_counts(cff));
        sets.emplace_back(name + " byte flips", byte_flips(cff, cid ? 99 : 98, 300));
        add_flips_per_table(sets, name, cff, 80);
    }
    const Bytes otf = read_file(kCffFonts[1]);  // small (203 glyphs) when installed
    if (!otf.empty()) {
        sets.emplace_back("OTF lying directory", lying_directory(otf));
        sets.emplace_back("OTF huge counts", huge_counts(otf));
        sets.emplace_back("OTF byte flips", byte_flips(otf, 4242, 200));
        add_flips_per_table(sets, "OTF", otf, 30);
    }
    int total = 0, accepted = 0;
    for (const auto& [name, mutants] : sets) {
        SCOPED_TRACE(name);
        for (const Mutant& m : mutants) check_mutant(m, accepted);
        total += static_cast<int>(mutants.size());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("[ mutants  ] %d broken fonts, %d accepted (and driven through stb_truetype), %.1f s\n", total,
                accepted, seconds);
    EXPECT_GT(total, 2000);
}

}  // namespace
}  // namespace lucid
