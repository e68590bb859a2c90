#include "text/shaping_face.hpp"

#include <array>
#include <span>
#include <vector>

#include <hb-ot.h>
#include <hb.h>

#include "text/layout_chars.hpp"

namespace lucid {

namespace {

// HarfBuzz's default features for horizontal text that can change what a
// run of simple-script glyphs becomes (hb-ot-shape.cc and the shapers),
// kerning aside: pair kerning is what the simple path does itself.
constexpr std::array<hb_tag_t, 9> substitution_features{
    HB_TAG('c', 'c', 'm', 'p'), HB_TAG('l', 'o', 'c', 'l'), HB_TAG('r', 'l', 'i', 'g'),
    HB_TAG('r', 'v', 'r', 'n'), HB_TAG('l', 'i', 'g', 'a'), HB_TAG('c', 'l', 'i', 'g'),
    HB_TAG('c', 'a', 'l', 't'), HB_TAG('r', 'c', 'l', 't'), HB_TAG('l', 'j', 'm', 'o')};
constexpr std::array<hb_tag_t, 4> positioning_features{
    HB_TAG('c', 'u', 'r', 's'), HB_TAG('d', 'i', 's', 't'), HB_TAG('a', 'b', 'v', 'm'),
    HB_TAG('b', 'l', 'w', 'm')};

}  // namespace

ShapingFace::ShapingFace(std::span<const std::uint8_t> bytes, int face_index, std::uint32_t glyph_count)
    : flags_(glyph_count, 0) {
    // The font owns its bytes for longer than this object: no copy.
    hb_blob_t* blob = hb_blob_create(reinterpret_cast<const char*>(bytes.data()),
                                     static_cast<unsigned>(bytes.size()), HB_MEMORY_MODE_READONLY, nullptr, nullptr);
    hb_face_t* face = hb_face_create(blob, static_cast<unsigned>(face_index));
    hb_blob_destroy(blob);
    font_ = hb_font_create(face);
    const auto upem = static_cast<int>(hb_face_get_upem(face));
    hb_font_set_scale(font_, upem, upem);  // positions in font units, exactly
    hb_face_destroy(face);
    hb_font_make_immutable(font_);  // shared by threads: const from now on
    collect_flags();
    // .notdef: HarfBuzz may decompose a character the font lacks, or draw a
    // space it lacks as another space.
    if (!flags_.empty()) flags_[0] |= changes_alone;
}

ShapingFace::~ShapingFace() { hb_font_destroy(font_); }

void ShapingFace::collect_flags() {
    hb_face_t* face = hb_font_get_face(font_);
    hb_set_t* lookups = hb_set_create();
    hb_set_t* input = hb_set_create();
    hb_set_t* context = hb_set_create();
    const auto lookups_of = [&](hb_tag_t table, std::span<const hb_tag_t> features) {
        std::vector<hb_tag_t> terminated(features.begin(), features.end());
        terminated.push_back(HB_TAG_NONE);
        hb_set_clear(lookups);
        hb_ot_layout_collect_lookups(face, table, nullptr, nullptr, terminated.data(), lookups);
    };
    const auto mark = [&](hb_codepoint_t glyph, std::uint8_t flag) {
        if (glyph < flags_.size()) flags_[glyph] |= flag;
    };

    // First what changes a run on its own: a glyph of these in a run sends
    // it to HarfBuzz whatever surrounds it.
    lookups_of(HB_OT_TAG_GSUB, substitution_features);
    hb_set_t* gsub_lookups = hb_set_copy(lookups);
    for (hb_codepoint_t lookup = HB_SET_VALUE_INVALID; hb_set_next(gsub_lookups, &lookup);) {
        hb_set_clear(input);
        hb_ot_layout_lookup_collect_glyphs(face, HB_OT_TAG_GSUB, lookup, nullptr, input, nullptr, nullptr);
        for (hb_codepoint_t g = HB_SET_VALUE_INVALID; hb_set_next(input, &g);) {
            if (hb_ot_layout_lookup_would_substitute(face, lookup, &g, 1, true)) mark(g, changes_alone);
        }
    }
    lookups_of(HB_OT_TAG_GPOS, positioning_features);
    hb_set_clear(input);
    for (hb_codepoint_t lookup = HB_SET_VALUE_INVALID; hb_set_next(lookups, &lookup);) {
        hb_ot_layout_lookup_collect_glyphs(face, HB_OT_TAG_GPOS, lookup, nullptr, input, nullptr, nullptr);
    }
    if (hb_ot_layout_has_glyph_classes(face)) {
        hb_ot_layout_get_glyphs_in_class(face, HB_OT_LAYOUT_GLYPH_CLASS_MARK, input);
    }
    for (hb_codepoint_t g = HB_SET_VALUE_INVALID; hb_set_next(input, &g);) mark(g, changes_alone);
    const auto alone = [&](hb_codepoint_t g) { return g >= flags_.size() || (flags_[g] & changes_alone) != 0; };

    // Then sequences and contexts, of the lookups that can fire at all on
    // glyphs the simple path keeps (those of its code points, less the ones
    // above): HarfBuzz's closure of those glyphs under the lookup (which
    // honours each rule's context) grows only if one can.
    // A lookup whose rules all need a glyph that changes alone (a mark,
    // mostly: dotless i before a mark above) marks nothing.
    hb_set_t* kept = hb_set_create();
    hb_set_t* unicodes = hb_set_create();
    hb_face_collect_unicodes(face, unicodes);
    for (hb_codepoint_t c = HB_SET_VALUE_INVALID; hb_set_next(unicodes, &c);) {
        hb_codepoint_t g = 0;
        if (!layout_chars::needs_shaping(c) && hb_font_get_nominal_glyph(font_, c, &g) && !alone(g)) hb_set_add(kept, g);
    }
    hb_set_destroy(unicodes);
    hb_set_t* closure = hb_set_create();
    hb_set_t* one = hb_set_create();
    std::vector<std::uint32_t> sequence_lookups;
    for (hb_codepoint_t lookup = HB_SET_VALUE_INVALID; hb_set_next(gsub_lookups, &lookup);) {
        hb_set_set(closure, kept);
        hb_set_clear(one);
        hb_set_add(one, lookup);
        hb_ot_layout_lookups_substitute_closure(face, one, closure);
        if (hb_set_get_population(closure) == hb_set_get_population(kept)) continue;
        hb_set_clear(input);
        hb_set_clear(context);
        hb_ot_layout_lookup_collect_glyphs(face, HB_OT_TAG_GSUB, lookup, context, input, context, nullptr);
        bool reachable_context = false;
        for (hb_codepoint_t g = HB_SET_VALUE_INVALID; hb_set_next(context, &g);) reachable_context |= !alone(g);
        for (hb_codepoint_t g = HB_SET_VALUE_INVALID; hb_set_next(input, &g);) {
            if (alone(g)) continue;
            if (!hb_ot_layout_lookup_would_substitute(face, lookup, &g, 1, false)) {
                mark(g, changes_in_sequence);
                if (sequence_lookups.empty() || sequence_lookups.back() != lookup) sequence_lookups.push_back(lookup);
            } else if (reachable_context) {
                mark(g, changes_in_context);
            }
        }
        if (!reachable_context) continue;
        for (hb_codepoint_t g = HB_SET_VALUE_INVALID; hb_set_next(context, &g);) {
            if (!alone(g)) mark(g, context_glyph);
        }
    }
    probe_sequences(sequence_lookups);
    hb_set_destroy(one);
    hb_set_destroy(closure);
    hb_set_destroy(kept);
    hb_set_destroy(gsub_lookups);
    hb_set_destroy(context);
    hb_set_destroy(input);
    hb_set_destroy(lookups);
}

void ShapingFace::probe_sequences(const std::vector<std::uint32_t>& lookups) {
    std::vector<hb_codepoint_t> glyphs;
    for (hb_codepoint_t g = 0; g < flags_.size(); ++g) {
        if ((flags_[g] & changes_in_sequence) && !(flags_[g] & changes_alone)) glyphs.push_back(g);
    }
    if (glyphs.size() > max_probed_glyphs) return;  // sequence_index_ stays empty: every pair may change
    sequence_index_.assign(flags_.size(), 0);
    for (std::size_t i = 0; i < glyphs.size(); ++i) sequence_index_[glyphs[i]] = static_cast<std::uint8_t>(i);
    hb_face_t* face = hb_font_get_face(font_);
    // Depth-first over sequences that start with the pair (a, b).
    std::array<hb_codepoint_t, max_probed_sequence> sequence{};
    const auto would_change = [&](auto&& self, std::size_t length) -> bool {
        for (const std::uint32_t lookup : lookups) {
            if (hb_ot_layout_lookup_would_substitute(face, lookup, sequence.data(), static_cast<unsigned>(length),
                                                     false)) {
                return true;
            }
        }
        if (length == max_probed_sequence) return false;
        for (const hb_codepoint_t next : glyphs) {
            sequence[length] = next;
            if (self(self, length + 1)) return true;
        }
        return false;
    };
    for (std::size_t a = 0; a < glyphs.size(); ++a) {
        for (std::size_t b = 0; b < glyphs.size(); ++b) {
            sequence[0] = glyphs[a];
            sequence[1] = glyphs[b];
            if (would_change(would_change, 2)) pairs_[a] |= std::uint32_t{1} << b;
        }
    }
}

}  // namespace lucid
