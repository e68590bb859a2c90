#include <lucid/gfx/draw_list.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <cstring>

#include <lucid/text/font_fallback.hpp>
#include <lucid/text/text_layout.hpp>

#include "support/test_fonts.hpp"

using namespace lucid;

TEST(DrawList, GlyphInstancesCarryPlacementColourShiftAndAdjustment) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font, 16, U"l");
    TextStyle style;
    style.color = {10, 20, 30, 40};
    style.coverage_adjust = 0.25f;
    ASSERT_TRUE(list.add_text(cache, font, 16, *line, 10.25, 19.6, style));
    ASSERT_EQ(list.size(), 1u);
    const Instance& g = list.layer_instances(Layer::content)[0];
    auto cached = cache.get_or_insert(font, font.glyph_for(U'l'), 16);
    EXPECT_EQ(g.kind, static_cast<std::uint8_t>(InstanceKind::glyph));
    EXPECT_EQ(g.x, 10.0f + cached->left);
    EXPECT_EQ(g.y, 20.0f + cached->top);  // baseline 19.6 rounds to 20
    EXPECT_EQ(g.param0, 0.25f);  // shift
    EXPECT_EQ(g.param1, 0.25f);  // coverage adjustment
    EXPECT_EQ(g.color, pack_rgba8({10, 20, 30, 40}));  // straight alpha: premultiplied on the GPU
    EXPECT_EQ(g.width, g.atlas_w);
    EXPECT_EQ(g.flags, 0);
}

TEST(DrawList, SpacesEmitNothing) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font, 16, U"a b");
    ASSERT_TRUE(list.add_text(cache, font, 16, *line, 0, 20, {}));
    EXPECT_EQ(list.size(), 2u);
}

TEST(DrawList, FlagsFollowTheStyle) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font, 16, U"a");
    TextStyle style;
    style.render = TextRender::grayscale;
    style.curve = CoverageCurve::pow;
    style.coverage_adjust = 1.43f;
    ASSERT_TRUE(list.add_text(cache, font, 16, *line, 0, 20, style));
    EXPECT_EQ(list.layer_instances(Layer::content)[0].flags, flag_grayscale | flag_coverage_pow);
}

TEST(DrawList, RejectsNonFiniteAndOutOfRangeInput) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font, 16, U"a");
    EXPECT_FALSE(list.add_text(cache, font, 16, *line, std::nan(""), 0, {}));
    EXPECT_FALSE(list.add_text(cache, font, 16, *line, 0, INFINITY, {}));
    TextStyle bad;
    bad.coverage_adjust = 11.0f;
    EXPECT_FALSE(list.add_text(cache, font, 16, *line, 0, 0, bad));
    bad.curve = CoverageCurve::pow;
    bad.coverage_adjust = 0.0f;  // the pow neutral is 1, and 0 would erase the text
    EXPECT_FALSE(list.add_text(cache, font, 16, *line, 0, 0, bad));
    bad.coverage_adjust = std::nanf("");
    EXPECT_FALSE(list.add_text(cache, font, 16, *line, 0, 0, bad));
    EXPECT_FALSE(list.add_rect(0, 0, -1, 5, Rgba8{}));
    EXPECT_FALSE(list.add_rect(0, std::nan(""), 1, 5, Rgba8{}));
    EXPECT_FALSE(list.add_rect(1e30, 0, 1, 5, Rgba8{}));
    EXPECT_EQ(list.size(), 0u);  // nothing half-added
}

TEST(DrawList, CoverageAdjustmentLimitsAreInclusive) {
    TextStyle s;
    for (float k : {-10.0f, -1.0f, 0.0f, 1.0f, 10.0f}) {
        s.coverage_adjust = k;
        EXPECT_TRUE(check_text_style(s)) << k;
    }
    s.curve = CoverageCurve::pow;
    for (float k : {0.1f, 1.0f, 10.0f}) {
        s.coverage_adjust = k;
        EXPECT_TRUE(check_text_style(s)) << k;
    }
}

TEST(DrawList, SlotsAppendEmptyUnderTheClipAndRewriteInPlace) {
    DrawList list;
    ASSERT_TRUE(list.add_rect(1, 2, 3, 4, Rgba8{10, 20, 30, 255}));
    list.mark_uploaded();
    ASSERT_TRUE(list.push_clip(0, 0, 100, 100));
    const std::span<Instance> slots = list.append_slots({}, 3);
    ASSERT_EQ(slots.size(), 3u);
    for (const Instance& s : slots) {
        EXPECT_EQ(s.width, 0.0f);  // draws nothing until written
        EXPECT_EQ(s.height, 0.0f);
        EXPECT_EQ(s.color, 0u);
        EXPECT_EQ(s.clip, 1u);
    }
    slots[1].x = 7;
    ASSERT_EQ(list.layer_instances(Layer::content).size(), 4u);
    EXPECT_EQ(list.layer_instances(Layer::content)[2].x, 7.0f);
    auto dirty = list.dirty_ranges(Layer::content);
    ASSERT_EQ(dirty.size(), 1u);  // one range for the three, however many slots
    EXPECT_EQ(dirty[0].first, 1u);
    EXPECT_EQ(dirty[0].count, 3u);

    list.mark_uploaded();
    const std::span<Instance> again = list.rewrite_slots(Layer::content, 0, 2);
    ASSERT_EQ(again.size(), 2u);
    EXPECT_EQ(again[0].x, 1.0f);  // the instances as they were, to overwrite
    dirty = list.dirty_ranges(Layer::content);
    ASSERT_EQ(dirty.size(), 1u);
    EXPECT_EQ(dirty[0].first, 0u);
    EXPECT_EQ(dirty[0].count, 2u);

    list.mark_uploaded();
    EXPECT_EQ(list.rewrite_slots(Layer::content, 3, 10).size(), 1u);  // clamped to the layer
    EXPECT_TRUE(list.rewrite_slots(Layer::content, 9, 1).empty());
    EXPECT_TRUE(list.append_slots({}, 0).empty());
    ASSERT_EQ(list.dirty_ranges(Layer::content).size(), 1u);
    EXPECT_EQ(list.dirty_ranges(Layer::content)[0].first, 3u);
    EXPECT_EQ(list.dirty_ranges(Layer::content)[0].count, 1u);

    // Painted instances first, as they are, then empties up to the count.
    Instance painted[2]{};
    painted[0].x = 11;
    painted[1].x = 12;
    painted[1].clip = 7;
    const std::span<Instance> copied = list.append_slots(painted, 4);
    ASSERT_EQ(copied.size(), 4u);
    EXPECT_EQ(copied[0].x, 11.0f);
    EXPECT_EQ(copied[1].x, 12.0f);
    EXPECT_EQ(copied[1].clip, 7u);
    EXPECT_EQ(copied[2].width, 0.0f);
    EXPECT_EQ(copied[3].clip, 1u);
    EXPECT_EQ(list.append_slots(painted, 1).size(), 2u);  // never fewer than painted
}

namespace {
bool same_instance(const Instance& a, const Instance& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

// add_text_glyphs (what retained paint uses) makes the instances
// add_text_layout makes, glyph by glyph with their passes, and says for each
// which glyph it came from and where it was put.
TEST(DrawList, TextGlyphsMakeTheLayoutsInstancesAndSayWhereEachWent) {
    const Font font = test::load_font(test::dejavu_sans());
    FontFallback fonts = FontFallback::create({&font}).value();
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    TextLayoutOptions options;
    options.max_width = 60;
    const TextLayout layout = layout_text(fonts, "AVA to wrap, twice", 13.5, options).value();
    for (const bool outlined : {false, true}) {
        TextStyle style;
        if (outlined) style.outline = TextHalo{Rgba8{0, 0, 0, 255}, 1.5f, 0.0f, 0.0f};
        DrawList whole, by_glyph;
        ASSERT_TRUE(whole.add_text_layout(cache, fonts, 13.5, layout, 10.3, 20.7, style));
        auto run = by_glyph.begin_text(13.5, style);
        ASSERT_TRUE(run);
        std::vector<DrawList::PlacedRunInstance> placed;
        std::size_t left_out = 99;
        ASSERT_TRUE(by_glyph.add_text_glyphs(cache, fonts, *run, layout.glyphs, 10.3, 20.7, placed, left_out));
        EXPECT_EQ(left_out, 0u);
        const auto a = whole.layer_instances(Layer::content), b = by_glyph.layer_instances(Layer::content);
        ASSERT_EQ(a.size(), b.size());
        ASSERT_EQ(placed.size(), b.size());
        EXPECT_EQ(by_glyph.pass_count(*run), outlined ? 2u : 1u);
        // The whole text is ordered by pass (outlines first), the run by glyph.
        std::size_t matched = 0;
        for (std::size_t k = 0; k < b.size(); ++k) {
            matched += std::any_of(a.begin(), a.end(), [&](const Instance& i) { return same_instance(i, b[k]); });
            if (!outlined) {
                EXPECT_TRUE(same_instance(a[k], b[k])) << k;
            }
            if (k > 0) {
                EXPECT_LE(placed[k - 1].glyph, placed[k].glyph);
            }
            const TextGlyph& g = layout.glyphs[placed[k].glyph];
            const DrawList::PlacedInstance& at = placed[k].at;
            EXPECT_EQ(at.pass, b[k].kind == static_cast<std::uint8_t>(InstanceKind::glyph) ? 2 : 1) << k;
            // Scale 1, no halo offset: the pen's pixel and the rounded baseline.
            EXPECT_EQ(b[k].x, static_cast<float>(std::floor(10.3 + g.x) + at.left)) << k;
            EXPECT_EQ(b[k].y, static_cast<float>(std::floor(20.7 + g.y + 0.5) + at.top)) << k;
            EXPECT_EQ(at.variant, 0);
        }
        EXPECT_EQ(matched, b.size());
    }
}

// set_clip moves a clip as if it had been pushed there, and the clips
// nested in it with it; the others stay.
TEST(DrawList, AMovedClipReNestsTheClipsInsideIt) {
    DrawList list;
    list.set_scale(2.0f, false);
    ASSERT_TRUE(list.push_clip(10, 10, 100, 100, CornerRadii::all(4)));  // 1
    ASSERT_TRUE(list.push_clip(50, 50, 100, 100));                      // 2, inside 1
    list.pop_clip();
    list.pop_clip();
    ASSERT_TRUE(list.push_clip(300, 0, 20, 20));                        // 3, on its own
    list.mark_uploaded();
    ASSERT_TRUE(list.set_clip(1, 40, 20, 100, 100, CornerRadii::all(4)));
    EXPECT_TRUE(list.clips_dirty());

    DrawList fresh;  // the same clips pushed where they now are
    fresh.set_scale(2.0f, false);
    ASSERT_TRUE(fresh.push_clip(40, 20, 100, 100, CornerRadii::all(4)));
    ASSERT_TRUE(fresh.push_clip(50, 50, 100, 100));
    fresh.pop_clip();
    fresh.pop_clip();
    ASSERT_TRUE(fresh.push_clip(300, 0, 20, 20));
    ASSERT_EQ(list.clips().size(), fresh.clips().size());
    for (std::size_t i = 0; i < fresh.clips().size(); ++i) {
        EXPECT_EQ(std::memcmp(&list.clips()[i], &fresh.clips()[i], sizeof(ClipRect)), 0) << i;
    }
    EXPECT_EQ(list.clips()[2].x0, 100.0f);  // the child still starts at its own edge
    EXPECT_EQ(list.clips()[2].x1, 280.0f);  // and ends at its new parent's

    EXPECT_FALSE(list.set_clip(0, 0, 0, 1, 1));  // "no clip" is not a clip
    EXPECT_FALSE(list.set_clip(9, 0, 0, 1, 1));
    auto bad = list.set_clip(1, 0, 0, -1, 1);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(list.clips()[1].x0, 80.0f);  // a refused move leaves the clip as it was
}
