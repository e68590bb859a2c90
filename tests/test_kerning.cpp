// text/kerning: the pair values agree with HarfBuzz (a test-only oracle),
// on the system fonts and on hand-made tables that exercise each rule the
// reader follows; layout applies them; damaged tables are errors, never
// garbage; a lookup allocates nothing.
#include <lucid/text/kerning.hpp>

#include <gtest/gtest.h>
#include <hb-ot.h>
#include <hb.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <new>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/test_fonts.hpp"
#include "tests/broken_fonts.hpp"
#include <lucid/text/line_layout.hpp>


using namespace lucid;
using test_fonts::Bytes;

namespace {

// =============================================================================
// HarfBuzz as the oracle
// =============================================================================

// Shapes two characters at a scale of one unit per font unit. HarfBuzz may
// put a pair's adjustment on either glyph (its legacy 'kern' path splits it
// between them), so the comparison is on what is seen: where the second
// glyph is drawn and where the pen ends, relative to the nominal advances.
class HarfBuzz {
public:
    explicit HarfBuzz(const Bytes& bytes) {
        blob_ = hb_blob_create(reinterpret_cast<const char*>(bytes.data()), static_cast<unsigned>(bytes.size()),
                               HB_MEMORY_MODE_READONLY, nullptr, nullptr);
        face_ = hb_face_create(blob_, 0);
        font_ = hb_font_create(face_);
        const int upem = static_cast<int>(hb_face_get_upem(face_));
        hb_font_set_scale(font_, upem, upem);
        buffer_ = hb_buffer_create();
    }
    ~HarfBuzz() {
        hb_buffer_destroy(buffer_);
        hb_font_destroy(font_);
        hb_face_destroy(face_);
        hb_blob_destroy(blob_);
    }
    HarfBuzz(const HarfBuzz&) = delete;
    HarfBuzz& operator=(const HarfBuzz&) = delete;

    struct Pair {
        GlyphId left = 0, right = 0;
        PairKerning kerning;
        int left_offset = 0;  // the first glyph's own shift, which a pair table cannot express
        bool ligated = false; // default features merged the pair; shaped again without 'liga'
    };

    // Default features (LTR, Latin, no language). Where a ligature would
    // leave no pair to compare (DejaVu's "fi"), 'liga' is turned off.
    Pair shape(char32_t left, char32_t right) {
        Pair p = shape_with(left, right, nullptr, 0);
        if (p.ligated) {
            hb_feature_t no_liga;
            hb_feature_from_string("-liga", -1, &no_liga);
            p = shape_with(left, right, &no_liga, 1);
            p.ligated = true;
        }
        return p;
    }

    hb_font_t* font() const { return font_; }

private:
    Pair shape_with(char32_t left, char32_t right, const hb_feature_t* features, unsigned count) {
        hb_buffer_clear_contents(buffer_);
        const std::uint32_t text[2] = {left, right};
        hb_buffer_add_utf32(buffer_, text, 2, 0, 2);
        hb_buffer_set_direction(buffer_, HB_DIRECTION_LTR);
        hb_buffer_set_script(buffer_, HB_SCRIPT_LATIN);  // language left unset: default LangSys
        hb_shape(font_, buffer_, features, count);
        unsigned n = 0;
        const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer_, &n);
        const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buffer_, &n);
        Pair p;
        if (n != 2) {
            p.ligated = true;
            return p;
        }
        p.left = info[0].codepoint;
        p.right = info[1].codepoint;
        const int extra1 = pos[0].x_advance - hb_font_get_glyph_h_advance(font_, p.left);
        const int extra2 = pos[1].x_advance - hb_font_get_glyph_h_advance(font_, p.right);
        p.kerning = {extra1 + extra2, pos[1].x_offset - extra2};
        p.left_offset = pos[0].x_offset;
        return p;
    }

    hb_blob_t* blob_ = nullptr;
    hb_face_t* face_ = nullptr;
    hb_font_t* font_ = nullptr;
    hb_buffer_t* buffer_ = nullptr;
};

struct Agreement {
    int compared = 0, kerned = 0, ligated = 0, mismatches = 0;
    std::string first_mismatches;
};

// Compares every pair of `chars` between Lucid's table and HarfBuzz.
Agreement compare_with_harfbuzz(const Bytes& bytes, std::u32string_view chars) {
    auto font = Font::load_memory(bytes);
    EXPECT_TRUE(font) << (font ? "" : font.error().message);
    Agreement a;
    if (!font) return a;
    HarfBuzz hb(bytes);
    for (const char32_t l : chars) {
        for (const char32_t r : chars) {
            const HarfBuzz::Pair want = hb.shape(l, r);
            const GlyphId gl = font->glyph_for(l), gr = font->glyph_for(r);
            const PairKerning got = font->kerning().lookup(gl, gr);
            ++a.compared;
            a.ligated += want.ligated;
            a.kerned += want.kerning != PairKerning{};
            const bool same = want.left == gl && want.right == gr && want.left_offset == 0 && want.kerning == got;
            if (!same && ++a.mismatches <= 8) {
                a.first_mismatches += " U+" + std::to_string(l) + ",U+" + std::to_string(r) + ": HarfBuzz " +
                                      std::to_string(want.kerning.advance) + "/" +
                                      std::to_string(want.kerning.offset) + " (offset of first " +
                                      std::to_string(want.left_offset) + "), Lucid " + std::to_string(got.advance) +
                                      "/" + std::to_string(got.offset) + ";";
            }
        }
    }
    return a;
}

std::u32string printable_ascii() {
    std::u32string s;
    for (char32_t c = 0x20; c < 0x7F; ++c) s += c;
    return s;
}

// The font with its directory record `from` renamed `to` (hides a table from
// both readers without moving anything).
Bytes with_tag_renamed(Bytes font, const std::string& from, const std::string& to) {
    auto record = test_fonts::find_table(font, from);
    EXPECT_TRUE(record) << from;
    if (record) std::copy(to.begin(), to.end(), font.begin() + static_cast<std::ptrdiff_t>(record->record_at));
    return font;
}

// The font with table `tag` replaced (or added, or removed when empty).
Bytes with_table(const Bytes& font, const std::string& tag, const Bytes& data) {
    std::vector<test_fonts::Table> tables = test_fonts::split_sfnt(font);
    std::erase_if(tables, [&](const test_fonts::Table& t) { return t.tag == tag; });
    if (!data.empty()) tables.push_back({tag, data});
    std::sort(tables.begin(), tables.end(), [](const auto& a, const auto& b) { return a.tag < b.tag; });
    return test_fonts::build_sfnt(test_fonts::get_u32(font, 0), tables);
}

Result<KerningTable> build(const Bytes& font) {
    return KerningTable::build(font, 0, test_fonts::get_u16(font, test_fonts::find_table(font, "maxp")->offset + 4));
}

// =============================================================================
// Hand-made OpenType tables
// =============================================================================

// A table being built: its bytes and its Offset16/Offset32 fields, which
// serialize() points at child tables laid out after it (an offset counts
// from the start of the table that holds it, as everywhere in GPOS).
struct Node;
using NodePtr = std::shared_ptr<Node>;
struct Node {
    Bytes bytes;
    struct Link {
        std::size_t at;
        NodePtr to;
        bool wide;
    };
    std::vector<Link> links;

    Node& u16(int v) {
        bytes.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFF));
        bytes.push_back(static_cast<std::uint8_t>(v & 0xFF));
        return *this;
    }
    Node& u32(std::uint32_t v) { return u16(static_cast<int>(v >> 16)).u16(static_cast<int>(v & 0xFFFF)); }
    Node& tag(const char* t) {
        bytes.insert(bytes.end(), t, t + 4);
        return *this;
    }
    Node& values(const std::vector<int>& vs) {
        for (int v : vs) u16(v);
        return *this;
    }
    Node& off16(NodePtr n) {
        if (!n) return u16(0);
        links.push_back({bytes.size(), std::move(n), false});
        return u16(0);
    }
    Node& off32(NodePtr n) {
        links.push_back({bytes.size(), std::move(n), true});
        return u32(0);
    }
};
NodePtr node() { return std::make_shared<Node>(); }

Bytes serialize(const NodePtr& root) {
    std::vector<const Node*> order{root.get()};
    std::map<const Node*, std::size_t> at{{root.get(), 0}};
    std::size_t size = root->bytes.size();
    for (std::size_t i = 0; i < order.size(); ++i) {
        for (const Node::Link& l : order[i]->links) {
            if (!at.emplace(l.to.get(), size).second) continue;
            order.push_back(l.to.get());
            size += l.to->bytes.size();
        }
    }
    Bytes out;
    for (const Node* n : order) out.insert(out.end(), n->bytes.begin(), n->bytes.end());
    for (const Node* n : order) {
        for (const Node::Link& l : n->links) {
            const std::size_t offset = at[l.to.get()] - at[n];
            if (l.wide) test_fonts::put_u32(out, at[n] + l.at, static_cast<std::uint32_t>(offset));
            else test_fonts::put_u16(out, at[n] + l.at, static_cast<std::uint16_t>(offset));
        }
    }
    return out;
}

NodePtr coverage(const std::vector<int>& glyphs) {  // format 1
    NodePtr c = node();
    c->u16(1).u16(static_cast<int>(glyphs.size())).values(glyphs);
    return c;
}
NodePtr coverage_ranges(const std::vector<std::array<int, 3>>& ranges) {  // format 2: start, end, index
    NodePtr c = node();
    c->u16(2).u16(static_cast<int>(ranges.size()));
    for (const auto& r : ranges) c->u16(r[0]).u16(r[1]).u16(r[2]);
    return c;
}
NodePtr class_def1(int first, const std::vector<int>& classes) {
    NodePtr c = node();
    c->u16(1).u16(first).u16(static_cast<int>(classes.size())).values(classes);
    return c;
}
NodePtr class_def2(const std::vector<std::array<int, 3>>& ranges) {  // start, end, class
    NodePtr c = node();
    c->u16(2).u16(static_cast<int>(ranges.size()));
    for (const auto& r : ranges) c->u16(r[0]).u16(r[1]).u16(r[2]);
    return c;
}

struct PairValue {
    int second;
    std::vector<int> value1, value2;  // one entry per bit set in the value formats
};
// Sorts the first glyphs and each PairSet, as the binary searches need.
NodePtr pair_pos1(int format1, int format2, std::vector<std::pair<int, std::vector<PairValue>>> sets) {
    std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<int> firsts;
    for (const auto& s : sets) firsts.push_back(s.first);
    NodePtr p = node();
    p->u16(1).off16(coverage(firsts)).u16(format1).u16(format2).u16(static_cast<int>(sets.size()));
    for (auto& s : sets) {
        std::sort(s.second.begin(), s.second.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
        NodePtr set = node();
        set->u16(static_cast<int>(s.second.size()));
        for (const PairValue& v : s.second) set->u16(v.second).values(v.value1).values(v.value2);
        p->off16(set);
    }
    return p;
}
NodePtr pair_pos2(int format1, int format2, NodePtr cov, NodePtr class1, NodePtr class2, int class1_count,
                  int class2_count, const std::vector<int>& records) {
    NodePtr p = node();
    p->u16(2).off16(std::move(cov)).u16(format1).u16(format2).off16(std::move(class1)).off16(std::move(class2));
    p->u16(class1_count).u16(class2_count).values(records);
    return p;
}
NodePtr extension(int type, NodePtr sub) {
    NodePtr e = node();
    e->u16(1).u16(type).off32(std::move(sub));
    return e;
}
NodePtr lookup(int type, int flags, const std::vector<NodePtr>& subtables, int filter_set = -1) {
    NodePtr l = node();
    l->u16(type).u16(flags).u16(static_cast<int>(subtables.size()));
    for (const NodePtr& s : subtables) l->off16(s);
    if (filter_set >= 0) l->u16(filter_set);
    return l;
}
NodePtr lang_sys(int required, const std::vector<int>& features) {
    NodePtr l = node();
    l->u16(0).u16(required).u16(static_cast<int>(features.size())).values(features);
    return l;
}
struct Script {
    const char* tag;
    NodePtr default_lang;
    std::vector<std::pair<const char*, NodePtr>> langs;
};
struct Feature {
    const char* tag;
    std::vector<int> lookups;
};
Bytes gpos(const std::vector<Script>& scripts, const std::vector<Feature>& features,
           const std::vector<NodePtr>& lookups) {
    NodePtr script_list = node(), feature_list = node(), lookup_list = node();
    script_list->u16(static_cast<int>(scripts.size()));
    for (const Script& s : scripts) {
        NodePtr script = node();
        script->off16(s.default_lang).u16(static_cast<int>(s.langs.size()));
        for (const auto& [tag, lang] : s.langs) script->tag(tag).off16(lang);
        script_list->tag(s.tag).off16(script);
    }
    feature_list->u16(static_cast<int>(features.size()));
    for (const Feature& f : features) {
        NodePtr feature = node();
        feature->u16(0).u16(static_cast<int>(f.lookups.size())).values(f.lookups);
        feature_list->tag(f.tag).off16(feature);
    }
    lookup_list->u16(static_cast<int>(lookups.size()));
    for (const NodePtr& l : lookups) lookup_list->off16(l);
    NodePtr root = node();
    root->u16(1).u16(0).off16(script_list).off16(feature_list).off16(lookup_list);
    return serialize(root);
}

// Glyphs of the hand-made fonts: 'A'..'H' are glyphs 1..8. A-D are base
// glyphs, E is unclassified, F a ligature, G and H marks (attachment classes
// 1 and 2; G is in mark set 0). Marks have no advance, as HarfBuzz zeroes it.
enum : int { A = 1, B, C, D, E, F, G, H };
constexpr int kGlyphs = 9;

Bytes gdef_table() {
    NodePtr mark_sets = node();
    mark_sets->u16(1).u16(1).off32(coverage({G}));
    NodePtr root = node();
    root->u16(1).u16(2)
        .off16(class_def2({{{A, D, 1}}, {{F, F, 2}}, {{G, H, 3}}}))
        .u16(0).u16(0)
        .off16(class_def1(G, {1, 2}))
        .off16(mark_sets);
    return serialize(root);
}

Bytes hmtx_with_marks() {
    NodePtr h = node();
    for (int g = 0; g < kGlyphs; ++g) h->u16(g == G || g == H ? 0 : 600).u16(50);
    return h->bytes;
}

// A tiny TrueType font with the given GPOS and kern (empty: none) and GDEF.
Bytes hand_made_font(const Bytes& gpos_table, const Bytes& kern_table) {
    Bytes font = test_fonts::tiny_truetype(std::vector<Bytes>(kGlyphs));
    font = with_table(font, "GPOS", gpos_table);
    font = with_table(font, "kern", kern_table);
    font = with_table(font, "GDEF", gdef_table());
    return with_table(font, "hmtx", hmtx_with_marks());
}

// A GPOS exercising the lookup rules; the expected pairs are in
// HandMadeGposFollowsTheLookupRules. Lookup 0 has three subtables:
//   0  format 1: A-B -10, A-C 0
//   1  format 2 over A, B, D: ClassDef1 A, D = 1 (B unlisted: 0); ClassDef2
//      B, C = 1, E = 2, the rest 0; values row 0: 11 -21 -22, row 1: -30 -31 -32
//   2  format 1: C-E -9 (reached: no earlier subtable covers C)
// Lookup 1 is an extension: E-F with first XAdvance -7, second XPlacement 3
// and XAdvance 4. Lookups 2-6 test the flags: IgnoreMarks (A-B -5, A-G -20),
// MarkAttachmentType 1 (A-G -30, A-H -40), IgnoreLigatures (A-F -50, D-E -2),
// IgnoreBaseGlyphs (A-E -60, E-A -4, E-E -3), mark filtering set 0 (A-G -6,
// A-H -70). Lookup 10 is the required feature (C-D -8). Lookups 7, 8, 9 must
// not apply: the LangSys' second 'kern', a 'kern' of the DFLT script and of
// the default LangSys that the 'dflt' record shadows, and 'ss01'.
Bytes rules_gpos() {
    const int xpl_ypl_xadv = 0x0007, xadv = 0x0004, xadv_device = 0x0014, xpl_xadv = 0x0005;
    std::vector<NodePtr> lookups;
    lookups.push_back(lookup(2, 0, {
        pair_pos1(xpl_ypl_xadv, 0, {{A, {{B, {0, 5, -10}, {}}, {C, {0, 0, 0}, {}}}}}),
        pair_pos2(xadv_device, 0, coverage_ranges({{{A, B, 0}}, {{D, D, 2}}}), class_def1(A, {1, 0, 0, 1}),
                  class_def2({{{B, C, 1}}, {{E, E, 2}}}), 2, 3,
                  {11, 0, -21, 0, -22, 0,    // class1 0: class2 0, 1, 2 (XAdvance, device offset)
                   -30, 0, -31, 0, -32, 0}),  // class1 1
        pair_pos1(xadv, 0, {{C, {{E, {-9}, {}}}}}),
    }));
    lookups.push_back(lookup(9, 0, {extension(2, pair_pos1(xadv, xpl_xadv, {{E, {{F, {-7}, {3, 4}}}}}))}));
    lookups.push_back(lookup(2, 0x0008, {pair_pos1(xadv, 0, {{A, {{B, {-5}, {}}, {G, {-20}, {}}}}})}));
    lookups.push_back(lookup(2, 0x0100, {pair_pos1(xadv, 0, {{A, {{G, {-30}, {}}, {H, {-40}, {}}}}})}));
    lookups.push_back(lookup(2, 0x0004, {pair_pos1(xadv, 0, {{A, {{F, {-50}, {}}}}, {D, {{E, {-2}, {}}}}})}));
    lookups.push_back(lookup(2, 0x0002, {pair_pos1(xadv, 0, {{A, {{E, {-60}, {}}}}, {E, {{A, {-4}, {}}, {E, {-3}, {}}}}})}));
    lookups.push_back(lookup(2, 0x0010, {pair_pos1(xadv, 0, {{A, {{G, {-6}, {}}, {H, {-70}, {}}}}})}, 0));
    lookups.push_back(lookup(2, 0, {pair_pos1(xadv, 0, {{B, {{A, {-100}, {}}}}})}));   // 7: second 'kern'
    lookups.push_back(lookup(2, 0, {pair_pos1(xadv, 0, {{B, {{C, {-101}, {}}}}})}));   // 8: DFLT only
    lookups.push_back(lookup(2, 0, {pair_pos1(xadv, 0, {{B, {{D, {-102}, {}}}}})}));   // 9: 'ss01'
    lookups.push_back(lookup(2, 0, {pair_pos1(xadv, 0, {{C, {{D, {-8}, {}}}}})}));     // 10: required
    const std::vector<Feature> features = {
        {"kern", {0, 1, 2, 3, 4, 5, 6, 99}},  // 99: no such lookup (skipped)
        {"kern", {7}}, {"kern", {8}}, {"ss01", {9}}, {"kern", {10}}};
    return gpos({{"DFLT", lang_sys(0xFFFF, {2}), {}},
                 {"latn", lang_sys(0xFFFF, {2}), {{"dflt", lang_sys(4, {0, 1, 3})}}}},
                features, lookups);
}

// A legacy 'kern' table. Expected: A-B -14 (-10 -3 -1: horizontal subtables
// add up, the override bit changes nothing), B-A 7, C-A 5, C-D -4 (the
// "minimum" bit is ignored), A-G 0 (a mark as second glyph is skipped);
// cross-stream, vertical and unknown-format subtables are skipped.
Bytes rules_kern() {
    NodePtr k = node();
    auto subtable = [&](int coverage_bits, const std::vector<std::array<int, 3>>& pairs) {
        k->u16(0).u16(14 + 6 * static_cast<int>(pairs.size())).u16(coverage_bits);
        k->u16(static_cast<int>(pairs.size())).u16(6).u16(0).u16(0);
        for (const auto& p : pairs) k->u16(p[0]).u16(p[1]).u16(p[2]);
    };
    k->u16(0).u16(7);
    subtable(0x0001, {{{A, B, -10}}, {{A, G, -15}}, {{C, A, 5}}});
    subtable(0x0005, {{{A, B, -99}}});  // cross-stream
    subtable(0x0000, {{{A, C, -98}}});  // vertical
    subtable(0x0003, {{{A, B, -3}}, {{B, A, 7}}, {{C, D, -4}}});
    k->u16(0).u16(10).u16(0x0501).u16(0).u16(0);  // format 5: unknown, skipped by its length
    subtable(0x0009, {{{A, B, -1}}});
    subtable(0x0001, {});
    return k->bytes;
}

const std::u32string kHandMadeChars = U"ABCDEFGH";

// =============================================================================
// The system fonts against HarfBuzz
// =============================================================================

struct SystemFont {
    const char* label;
    std::string path;
};
std::vector<SystemFont> system_fonts() {
    return {{"DejaVuSans", test::dejavu("DejaVuSans.ttf")},
            {"DejaVuSerif", test::dejavu("DejaVuSerif.ttf")},
            {"LiberationSans", test::liberation("LiberationSans-Regular.ttf")},
            {"LiberationSerif", test::liberation("LiberationSerif-Regular.ttf")}};
}

void PrintTo(const SystemFont& font, std::ostream* out) { *out << font.label; }

class KerningSystemFont : public ::testing::TestWithParam<SystemFont> {};

TEST_P(KerningSystemFont, GposPairsAgreeWithHarfBuzzOverAllPrintableAsciiPairs) {
    const Bytes bytes = test_fonts::read_file(GetParam().path);
    ASSERT_FALSE(bytes.empty());
    const Agreement a = compare_with_harfbuzz(bytes, printable_ascii());
    EXPECT_EQ(a.compared, 95 * 95);
    EXPECT_GT(a.kerned, 50) << "these fonts kern many Latin pairs";
    EXPECT_EQ(a.mismatches, 0) << a.first_mismatches;
    std::printf("[ kerning  ] %s GPOS: %d pairs compared, %d kerned, %d ligated by default, %d mismatches\n",
                GetParam().label, a.compared, a.kerned, a.ligated, a.mismatches);
    EXPECT_EQ(test::load_font(GetParam().path).kerning().source(), KerningSource::gpos);
}

// With GPOS hidden, both fall back to the legacy 'kern' table all four have.
TEST_P(KerningSystemFont, KernTablePairsAgreeWithHarfBuzzWhenGposIsHidden) {
    const Bytes bytes = with_tag_renamed(test_fonts::read_file(GetParam().path), "GPOS", "XPOS");
    const Agreement a = compare_with_harfbuzz(bytes, printable_ascii());
    EXPECT_GT(a.kerned, 50);
    EXPECT_EQ(a.mismatches, 0) << a.first_mismatches;
    std::printf("[ kerning  ] %s kern: %d pairs compared, %d kerned, %d mismatches\n", GetParam().label,
                a.compared, a.kerned, a.mismatches);
    auto font = Font::load_memory(bytes);
    ASSERT_TRUE(font);
    EXPECT_EQ(font->kerning().source(), KerningSource::kern_table);
}

INSTANTIATE_TEST_SUITE_P(Fonts, KerningSystemFont, ::testing::ValuesIn(system_fonts()),
                         [](const auto& test) { return std::string(test.param.label); });

TEST(Kerning, FontKerningUnitsIsTheTablesAdvance) {
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId T = font.glyph_for(U'T'), o = font.glyph_for(U'o');
    EXPECT_NE(font.kerning_units(T, o), 0);
    EXPECT_EQ(font.kerning_units(T, o), font.kerning().lookup(T, o).advance);
    EXPECT_EQ(font.kerning_units(T, 0x10000), 0);
    EXPECT_EQ(font.kerning_units(0xFFFFFFFFu, o), 0);
}

// =============================================================================
// Hand-made tables: each rule, checked against HarfBuzz and stated exactly
// =============================================================================

TEST(Kerning, HandMadeGposAgreesWithHarfBuzz) {
    const Agreement a = compare_with_harfbuzz(hand_made_font(rules_gpos(), {}), kHandMadeChars);
    EXPECT_EQ(a.compared, 64);
    EXPECT_EQ(a.kerned, 27);
    EXPECT_EQ(a.mismatches, 0) << a.first_mismatches;
}

TEST(Kerning, HandMadeGposFollowsTheLookupRules) {
    auto t = build(hand_made_font(rules_gpos(), {}));
    ASSERT_TRUE(t) << t.error().message;
    EXPECT_EQ(t->source(), KerningSource::gpos);
    std::map<std::pair<int, int>, PairKerning> want;
    // Subtable 1 decides every pair after A, B and D that subtable 0 does not
    // list, through class 0 too (notdef, A, D, F, G, H).
    for (const int r : {0, int{A}, int{D}, int{F}, int{G}, int{H}}) {
        want[{A, r}] = {-30, 0};
        want[{B, r}] = {11, 0};
        want[{D, r}] = {-30, 0};
    }
    want[{A, B}] = {-10 - 5, 0};   // subtable 0, plus lookup 2 (lookups add up)
    want[{A, E}] = {-32, 0};       // A-C stays 0: subtable 0 lists it with 0
    want[{A, G}] = {-30 - 30 - 6, 0};  // lookup 0, 3 (attachment class 1), 6 (in the set); not 2
    want[{B, B}] = {-21, 0};
    want[{B, C}] = {-21, 0};
    want[{B, E}] = {-22, 0};
    want[{D, B}] = {-31, 0};
    want[{D, C}] = {-31, 0};
    want[{D, E}] = {-32 - 2, 0};   // lookup 4 ignores ligatures, not base glyphs
    want[{C, E}] = {-9, 0};        // subtable 2
    want[{C, D}] = {-8, 0};        // the required feature
    want[{E, E}] = {-3, 0};        // lookup 5 ignores base glyphs; E is unclassified
    want[{E, F}] = {-7 + 4, 3 - 4};
    for (int l = 0; l < kGlyphs; ++l) {
        for (int r = 0; r < kGlyphs; ++r) {
            const auto it = want.find({l, r});
            EXPECT_EQ(t->lookup(l, r), it == want.end() ? PairKerning{} : it->second) << l << "," << r;
        }
    }
    EXPECT_EQ(t->pair_count(), want.size());
}

TEST(Kerning, HandMadeKernTableAgreesWithHarfBuzz) {
    const Agreement a = compare_with_harfbuzz(hand_made_font({}, rules_kern()), kHandMadeChars);
    EXPECT_EQ(a.compared, 64);
    EXPECT_EQ(a.kerned, 4);
    EXPECT_EQ(a.mismatches, 0) << a.first_mismatches;
}

TEST(Kerning, HandMadeKernTableSumsHorizontalFormat0Subtables) {
    auto t = build(hand_made_font({}, rules_kern()));
    ASSERT_TRUE(t) << t.error().message;
    EXPECT_EQ(t->source(), KerningSource::kern_table);
    EXPECT_EQ(t->lookup(A, B), (PairKerning{-14, 0}));
    EXPECT_EQ(t->lookup(B, A), (PairKerning{7, 0}));
    EXPECT_EQ(t->lookup(C, A), (PairKerning{5, 0}));
    EXPECT_EQ(t->lookup(C, D), (PairKerning{-4, 0}));
    EXPECT_EQ(t->lookup(A, G), PairKerning{});
    EXPECT_EQ(t->lookup(A, C), PairKerning{});
    EXPECT_EQ(t->pair_count(), 4u);
}

// HarfBuzz uses the legacy table when the script and language it picks
// list no GPOS 'kern' feature; a 'kern' for Cyrillic alone does not count.
TEST(Kerning, KernTableIsUsedWhenLatinHasNoGposKernFeature) {
    const auto gpos_kerning_ab = [](const char* script, const char* feature) {
        return gpos({{script, lang_sys(0xFFFF, {0}), {}}}, {{feature, {0}}},
                    {lookup(2, 0, {pair_pos1(0x0004, 0, {{A, {{B, {-77}, {}}}}})})});
    };
    for (const Bytes& table : {gpos_kerning_ab("cyrl", "kern"), gpos_kerning_ab("latn", "ss01")}) {
        const Bytes font = hand_made_font(table, rules_kern());
        const Agreement a = compare_with_harfbuzz(font, kHandMadeChars);
        EXPECT_EQ(a.mismatches, 0) << a.first_mismatches;
        EXPECT_EQ(a.kerned, 4);
        auto t = build(font);
        ASSERT_TRUE(t);
        EXPECT_EQ(t->source(), KerningSource::kern_table);
        EXPECT_EQ(t->lookup(A, B), (PairKerning{-14, 0}));
    }
}

TEST(Kerning, KernTableIsIgnoredWhenLatinHasAGposKernFeature) {
    const Bytes table = gpos({{"latn", lang_sys(0xFFFF, {0}), {}}}, {{"kern", {0}}},
                             {lookup(2, 0, {pair_pos1(0x0004, 0, {{A, {{B, {-77}, {}}}}})})});
    const Bytes font = hand_made_font(table, rules_kern());
    const Agreement a = compare_with_harfbuzz(font, kHandMadeChars);
    EXPECT_EQ(a.mismatches, 0) << a.first_mismatches;
    EXPECT_EQ(a.kerned, 1);
    auto t = build(font);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->source(), KerningSource::gpos);
    EXPECT_EQ(t->lookup(A, B), (PairKerning{-77, 0}));
    EXPECT_EQ(t->pair_count(), 1u);
}

TEST(Kerning, FontWithoutKerningTablesHasNone) {
    auto t = build(hand_made_font({}, {}));
    ASSERT_TRUE(t);
    EXPECT_EQ(t->source(), KerningSource::none);
    EXPECT_EQ(t->lookup(A, B), PairKerning{});
    EXPECT_EQ(t->memory_bytes(), 0u);
}

// =============================================================================
// Layout
// =============================================================================

// A whole line: with kerning on, every glyph sits where HarfBuzz puts it.
TEST(Kerning, LayoutWithKerningOnMatchesHarfBuzzAndOffUsesPlainAdvances) {
    const std::string path = test::liberation("LiberationSans-Regular.ttf");
    const Bytes bytes = test_fonts::read_file(path);
    const Font font = test::load_font(path);
    const std::u32string text = U"AVATAR Type \"LTA\" Wolf, y.";
    const int upem = font.metrics().units_per_em;
    const double size = upem / 2.0;  // 1024 px: half a pixel per font unit, exact in double

    auto on = layout_line(font, size, text, {true});
    auto off = layout_line(font, size, text, {false});
    ASSERT_TRUE(on && off);

    HarfBuzz hb(bytes);
    hb_buffer_t* buffer = hb_buffer_create();
    hb_buffer_add_utf32(buffer, reinterpret_cast<const std::uint32_t*>(text.data()), static_cast<int>(text.size()),
                        0, static_cast<int>(text.size()));
    hb_buffer_set_direction(buffer, HB_DIRECTION_LTR);
    hb_buffer_set_script(buffer, HB_SCRIPT_LATIN);
    hb_shape(hb.font(), buffer, nullptr, 0);
    unsigned n = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer, &n);
    const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buffer, &n);
    ASSERT_EQ(n, text.size());

    long pen = 0, plain = 0;
    int kerned = 0;
    for (unsigned i = 0; i < n; ++i) {
        EXPECT_EQ(on->glyphs[i].glyph, info[i].codepoint);
        EXPECT_EQ(on->glyphs[i].x * 2, static_cast<double>(pen + pos[i].x_offset)) << "glyph " << i;
        EXPECT_EQ(off->glyphs[i].x * 2, static_cast<double>(plain)) << "glyph " << i;
        kerned += on->glyphs[i].x != off->glyphs[i].x;
        pen += pos[i].x_advance;
        plain += font.advance_units(info[i].codepoint);
    }
    EXPECT_EQ(on->advance * 2, static_cast<double>(pen));
    EXPECT_EQ(off->advance * 2, static_cast<double>(plain));
    EXPECT_GT(kerned, 5);
    hb_buffer_destroy(buffer);
}

// =============================================================================
// Damaged tables: an error naming the table, or (where the damage lies in
// parts the reader never reads) exactly the undamaged result
// =============================================================================

std::vector<PairKerning> ascii_values(const KerningTable& t, const Font& font) {
    std::vector<PairKerning> out;
    for (const char32_t l : printable_ascii())
        for (const char32_t r : printable_ascii()) out.push_back(t.lookup(font.glyph_for(l), font.glyph_for(r)));
    return out;
}

void expect_error_naming(const Result<KerningTable>& t, const std::string& table, const std::string& what) {
    ASSERT_FALSE(t) << what;
    EXPECT_EQ(t.error().code, ErrorCode::corrupt_font);
    EXPECT_NE(t.error().message.find("font table '" + table + "'"), std::string::npos)
        << what << ": " << t.error().message;
}

// (In these fonts the kern lookups come last, so every cut is an error.)
TEST(Kerning, TruncatedGposIsAnErrorOrChangesNothing) {
    for (const char* file : {"DejaVuSans.ttf", "DejaVuSerif.ttf"}) {
        const Bytes full = test_fonts::read_file(test::dejavu(file));
        const Font font = test::load_font(test::dejavu(file));
        const std::vector<PairKerning> want = ascii_values(font.kerning(), font);
        const std::uint32_t length = test_fonts::find_table(full, "GPOS")->length;
        int errors = 0;
        for (std::uint32_t cut = 0; cut < length; cut += 97) {
            const auto t = build(test_fonts::with_record_length(full, "GPOS", cut));
            if (!t) {
                ++errors;
                expect_error_naming(t, "GPOS", "cut at " + std::to_string(cut));
                continue;
            }
            EXPECT_EQ(ascii_values(*t, font), want) << "cut at " << cut;
        }
        EXPECT_GT(errors, 0);
    }
}

TEST(Kerning, OffsetsPastTheEndAreErrors) {
    const Bytes dejavu = test_fonts::read_file(test::dejavu_sans());
    const Bytes liberation = test_fonts::read_file(test::liberation("LiberationSans-Regular.ttf"));
    const auto gpos_at = [](const Bytes& f) { return test_fonts::find_table(f, "GPOS")->offset; };
    // The kern lookup of Liberation Sans: LookupList -> lookup 0 -> subtable 0 (PairPos format 1).
    const std::size_t list = test_fonts::get_u16(liberation, gpos_at(liberation) + 8);
    const std::size_t lookup0 = list + test_fonts::get_u16(liberation, gpos_at(liberation) + list + 2);
    const std::size_t pair = lookup0 + test_fonts::get_u16(liberation, gpos_at(liberation) + lookup0 + 6);
    const std::size_t set0 = pair + test_fonts::get_u16(liberation, gpos_at(liberation) + pair + 10);
    const struct {
        const char* what;
        Bytes font;
    } cases[] = {
        {"ScriptList offset", test_fonts::with_table_u16(dejavu, "GPOS", 4, 0xFFF0)},
        {"FeatureList offset", test_fonts::with_table_u16(dejavu, "GPOS", 6, 0xFFF0)},
        {"LookupList offset", test_fonts::with_table_u16(dejavu, "GPOS", 8, 0xFFF0)},
        {"lookup count", test_fonts::with_table_u16(liberation, "GPOS", list, 0xFFFF)},
        {"lookup offset", test_fonts::with_table_u16(liberation, "GPOS", list + 2, 0xFFF0)},
        {"subtable count", test_fonts::with_table_u16(liberation, "GPOS", lookup0 + 4, 0xFFFF)},
        {"Coverage offset", test_fonts::with_table_u16(liberation, "GPOS", pair + 2, 0xFFF0)},
        {"pairSetCount", test_fonts::with_table_u16(liberation, "GPOS", pair + 8, 0xFFFF)},
        {"PairSet offset", test_fonts::with_table_u16(liberation, "GPOS", pair + 10, 0xFFF0)},
        {"pairValueCount", test_fonts::with_table_u16(liberation, "GPOS", set0, 0xFFFF)},
        {"GPOS record length", test_fonts::with_record_length(dejavu, "GPOS", 0x7FFFFFFF)},
    };
    for (const auto& c : cases) expect_error_naming(build(c.font), "GPOS", c.what);
}

TEST(Kerning, ClassMatrixPastTheEndIsAnError) {
    const Bytes bad = gpos({{"latn", lang_sys(0xFFFF, {0}), {}}}, {{"kern", {0}}},
                           {lookup(2, 0, {pair_pos2(0x0004, 0, coverage({A}), class_def1(A, {1}),
                                                    class_def1(B, {1}), 200, 200, {0, 0, 0, -5})})});
    expect_error_naming(build(hand_made_font(bad, {})), "GPOS", "class1Count x class2Count");
}

TEST(Kerning, ExtensionOffsetPastTheEndIsAnError) {
    Bytes table = gpos({{"latn", lang_sys(0xFFFF, {0}), {}}}, {{"kern", {0}}},
                       {lookup(9, 0, {extension(2, pair_pos1(0x0004, 0, {{A, {{B, {-5}, {}}}}}))})});
    // The Offset32 is the last field before the PairPos it points at; aim it far away.
    auto t = build(hand_made_font(table, {}));
    ASSERT_TRUE(t);
    ASSERT_EQ(t->lookup(A, B), (PairKerning{-5, 0}));
    for (std::size_t at = 0; at + 8 <= table.size(); ++at) {
        if (test_fonts::get_u32(table, at) == 0x00010002u && test_fonts::get_u32(table, at + 4) == 8u) {
            test_fonts::put_u32(table, at + 4, 0x7FFFFFF0u);
            expect_error_naming(build(hand_made_font(table, {})), "GPOS", "extension offset");
            return;
        }
    }
    ADD_FAILURE() << "extension subtable not found";
}

TEST(Kerning, DamagedKernTableIsAnError) {
    const Bytes font = hand_made_font({}, rules_kern());
    expect_error_naming(build(test_fonts::with_table_u16(font, "kern", 2, 200)), "kern", "nTables");
    expect_error_naming(build(test_fonts::with_table_u16(font, "kern", 4 + 6, 0x4000)), "kern", "nPairs");
    expect_error_naming(build(test_fonts::with_record_length(font, "kern", 20)), "kern", "truncated");
}

TEST(Kerning, DamagedGdefIsAnError) {
    const Bytes font = hand_made_font(rules_gpos(), {});
    expect_error_naming(build(test_fonts::with_table_u16(font, "GDEF", 4, 0xFFF0)), "GDEF", "GlyphClassDef");
    expect_error_naming(build(test_fonts::with_record_length(font, "GDEF", 8)), "GDEF", "header");
}

// Offsets may alias, so a few hundred bytes can describe billions of pairs.
TEST(Kerning, HugeFlattenedKerningIsRefused) {
    const Bytes bomb = gpos({{"latn", lang_sys(0xFFFF, {0}), {}}}, {{"kern", {0}}},
                            {lookup(2, 0, {pair_pos2(0x0004, 0, coverage_ranges({{{0, 65000, 0}}}),
                                                     nullptr, class_def2({{{0, 65000, 1}}}), 1, 2, {0, -1})})});
    const Bytes font = hand_made_font(bomb, {});
    const auto t = KerningTable::build(font, 0, 65001);
    expect_error_naming(t, "GPOS", "a 65001 x 65001 class pair");
    EXPECT_NE(t.error().message.find("more kerning work"), std::string::npos) << t.error().message;
}

// Random flips in the tables the reader reads must never crash it (the
// sanitizer build checks every read); the result is an error or a table.
TEST(Kerning, RandomByteFlipsNeverCrash) {
    const Bytes dejavu = test_fonts::read_file(test::dejavu_sans());
    const Bytes liberation = test_fonts::read_file(test::liberation("LiberationSans-Regular.ttf"));
    const struct {
        Bytes font;
        const char* table;
    } targets[] = {{dejavu, "GPOS"}, {liberation, "GPOS"}, {dejavu, "GDEF"},
                   {with_tag_renamed(dejavu, "GPOS", "XPOS"), "kern"}};
    std::mt19937 rng(1234);
    int errors = 0, tables = 0;
    for (const auto& target : targets) {
        const auto record = *test_fonts::find_table(target.font, target.table);
        for (int i = 0; i < 150; ++i) {
            Bytes b = target.font;
            for (int k = 0; k < 3; ++k) b[record.offset + rng() % record.length] = static_cast<std::uint8_t>(rng());
            const auto t = build(b);
            if (t) {
                ++tables;
            } else {
                ++errors;
                EXPECT_EQ(t.error().code, ErrorCode::corrupt_font);
            }
        }
    }
    EXPECT_GT(errors, 0);
    EXPECT_GT(tables, 0);
}

TEST(Kerning, FontLoadRejectsGposTheReaderCannotRead) {
    // The validator checks what stb_truetype read; the ScriptList is only read here.
    const Bytes bad = test_fonts::with_table_u16(test_fonts::read_file(test::dejavu_sans()), "GPOS", 4, 0xFFF0);
    auto font = Font::load_memory(bad);
    ASSERT_FALSE(font);
    EXPECT_EQ(font.error().code, ErrorCode::corrupt_font);
    EXPECT_NE(font.error().message.find("'GPOS'"), std::string::npos) << font.error().message;
}

// =============================================================================
// The cache
// =============================================================================

TEST(Kerning, LookupsAllocateNothing) {
    const Font font = test::load_font(test::dejavu_sans());
    const KerningTable& t = font.kerning();
    const std::size_t before = lucid::test::heap_allocations();
    long sum = 0;
    for (GlyphId l = 0; l < 600; ++l)
        for (GlyphId r = 0; r < 600; ++r) sum += t.lookup(l, r).advance + font.kerning_units(r, l);
    EXPECT_EQ(lucid::test::heap_allocations() - before, 0u);
    EXPECT_NE(sum, 0);
}

TEST(Kerning, TableIsAtMostHalfFull) {
    const Font font = test::load_font(test::dejavu_sans());
    const KerningTable& t = font.kerning();
    EXPECT_GT(t.pair_count(), 1000u);
    EXPECT_GE(t.memory_bytes(), 2 * t.pair_count() * 12);
    EXPECT_LT(t.memory_bytes(), 4 * t.pair_count() * 12 + 1);
}

}  // namespace
