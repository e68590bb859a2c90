// ui/paint's translation path: a node moved by NodeTree::set_translation is
// neither laid out nor painted again, yet its instances are byte-for-byte
// those of a fresh paint at the new place (rect snapping and glyph subpixel
// shifts included); opacity rewrites alpha only; bad translations are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "support/test_fonts.hpp"
#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/glyph_atlas.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/hit_test.hpp>
#include <lucid/ui/ui.hpp>

namespace lucid::ui {
namespace {

bool same_bytes(const std::vector<Instance>& a, const std::vector<Instance>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Instance)) == 0;
}

// The first instance where two lists differ, for a readable failure.
std::string first_difference(const std::vector<Instance>& a, const std::vector<Instance>& b) {
    if (a.size() != b.size()) return "sizes " + std::to_string(a.size()) + " and " + std::to_string(b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        if (std::memcmp(&a[k], &b[k], sizeof(Instance)) != 0) {
            return "instance " + std::to_string(k) + ": x " + std::to_string(a[k].x) + " vs " +
                   std::to_string(b[k].x) + ", y " + std::to_string(a[k].y) + " vs " + std::to_string(b[k].y) +
                   ", shift " + std::to_string(a[k].param0) + " vs " + std::to_string(b[k].param0);
        }
    }
    return "none";
}

struct Fonts {
    Font font = test::load_font(test::dejavu_sans());
    FontFallback fonts = FontFallback::create({&font}).value();
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
};

// A nameplate: a rounded, bordered, shadowed column holding a name and a
// health bar (track and fill), at the top left of the root.
struct Plate {
    Ui ui;
    DrawList list;
    NodeId plate, name, track, fill;

    Plate(Fonts& f, float scale, bool snap, bool clip = false) {
        NodeTree& t = ui.tree();
        ui.set_fonts(&f.fonts);
        EXPECT_TRUE(ui.set_viewport(800, 600).ok());
        list.set_scale(scale, snap);
        plate = add(t.root());
        EXPECT_TRUE(t.set_anchor(plate, Anchor::top_left).ok());
        EXPECT_TRUE(t.set_direction(plate, Direction::column).ok());
        EXPECT_TRUE(t.set_padding(plate, Edges::all(3.5f)).ok());
        EXPECT_TRUE(t.set_gap(plate, 2).ok());
        EXPECT_TRUE(t.set_fill(plate, Rgba8{20, 20, 30, 200}).ok());
        EXPECT_TRUE(t.set_border(plate, 1.3f, Rgba8{200, 200, 220, 255}).ok());
        EXPECT_TRUE(t.set_radii(plate, CornerRadii::all(4)).ok());
        const ShadowStyle shadow{};
        EXPECT_TRUE(t.set_shadow(plate, &shadow).ok());
        EXPECT_TRUE(t.set_clip_children(plate, clip).ok());
        name = add(plate);
        EXPECT_TRUE(t.set_text(name, "Grimbold the Red").ok());
        EXPECT_TRUE(t.set_font_size(name, 13).ok());
        EXPECT_TRUE(t.set_text_color(name, Rgba8{255, 230, 180, 255}).ok());
        track = add(plate);
        EXPECT_TRUE(t.set_width(track, Size::px(90.25f)).ok());
        EXPECT_TRUE(t.set_height(track, Size::px(5.5f)).ok());
        EXPECT_TRUE(t.set_fill(track, Rgba8{60, 0, 0, 255}).ok());
        fill = add(track);
        EXPECT_TRUE(t.set_width(fill, Size::percent(63)).ok());
        EXPECT_TRUE(t.set_height(fill, Size::percent(100)).ok());
        EXPECT_TRUE(t.set_fill(fill, Rgba8{220, 30, 30, 255}).ok());
    }

    NodeId add(NodeId parent) {
        NodeId n = ui.tree().create().value();
        EXPECT_TRUE(ui.tree().append_child(parent, n).ok());
        return n;
    }

    void frame(Fonts& f) {
        f.cache.begin_frame();
        auto changed = ui.frame(list, f.cache);
        ASSERT_TRUE(changed.ok()) << changed.error().message;
    }
};

// Translations with every kind of fraction: glyph pens cross pixel and
// subpixel boundaries, snapped rect edges round both ways, negatives floor.
const double places[][2] = {{10.3, 20.7},       {123.456, 77.891}, {-3.25, 5.5},  {400.9999, 300.0001},
                            {0.1666, 0.8333}, {517.5, 211.49},  {-40.01, -7.77}, {1e4 + 0.37, 3e3 + 0.61}};

void expect_translation_matches_fresh_paint(float scale, bool snap, bool clip) {
    Fonts f;
    Plate moving(f, scale, snap, clip);
    moving.frame(f);
    for (const auto& p : places) {
        SCOPED_TRACE(testing::Message() << "translation " << p[0] << ", " << p[1]);
        ASSERT_TRUE(moving.ui.tree().set_translation(moving.plate, p[0], p[1]).ok());
        moving.frame(f);
        const FrameStats& s = moving.ui.stats();
        EXPECT_EQ(s.layout_calls, 0u);
        EXPECT_EQ(s.paint_calls, 0u);
        EXPECT_EQ(s.translated, 4u);  // plate, name, track, fill
        EXPECT_FALSE(s.rebuilt);      // a moved clip moves its table entry; the slots are rewritten in place

        Plate fresh(f, scale, snap, clip);
        ASSERT_TRUE(fresh.ui.tree().set_translation(fresh.plate, p[0], p[1]).ok());
        fresh.frame(f);
        EXPECT_GT(fresh.ui.stats().paint_calls, 0u);
        const auto a = moving.list.flattened(), b = fresh.list.flattened();
        EXPECT_TRUE(same_bytes(a, b)) << first_difference(a, b);
        EXPECT_EQ(moving.list.clips().size(), fresh.list.clips().size());
        for (std::size_t k = 0; k < std::min(moving.list.clips().size(), fresh.list.clips().size()); ++k) {
            EXPECT_EQ(std::memcmp(&moving.list.clips()[k], &fresh.list.clips()[k], sizeof(ClipRect)), 0) << k;
        }
        // The nodes' absolute boxes (read by hit testing) moved too.
        EXPECT_EQ(moving.ui.tree().get(moving.name)->abs_x, fresh.ui.tree().get(fresh.name)->abs_x);
        EXPECT_EQ(moving.ui.tree().get(moving.name)->abs_y, fresh.ui.tree().get(fresh.name)->abs_y);
    }
}

TEST(UiTranslate, TranslatedInstancesEqualAFreshPaintAtScale1) { expect_translation_matches_fresh_paint(1, false, false); }
TEST(UiTranslate, TranslatedInstancesEqualAFreshPaintWithSnappedRectsAt1_5x) {
    expect_translation_matches_fresh_paint(1.5f, true, false);
}
TEST(UiTranslate, TranslatedClippingNodeEqualsAFreshPaint) { expect_translation_matches_fresh_paint(1.25f, true, true); }

// Exact text (TextQuality::exact) has a raster per pen phase: a move to
// another phase paints the node again, one within its phase moves it; the
// instances are a fresh paint's either way, and nothing is laid out.
TEST(UiTranslate, ExactTextMovedEqualsAFreshPaint) {
    Fonts f;
    Plate moving(f, 1, false);
    ASSERT_TRUE(moving.ui.tree().set_text_quality(moving.name, TextQuality::exact).ok());
    moving.frame(f);
    for (const auto& p : places) {
        SCOPED_TRACE(testing::Message() << "translation " << p[0] << ", " << p[1]);
        ASSERT_TRUE(moving.ui.tree().set_translation(moving.plate, p[0], p[1]).ok());
        moving.frame(f);
        EXPECT_EQ(moving.ui.stats().layout_calls, 0u);
        Plate fresh(f, 1, false);
        ASSERT_TRUE(fresh.ui.tree().set_text_quality(fresh.name, TextQuality::exact).ok());
        ASSERT_TRUE(fresh.ui.tree().set_translation(fresh.plate, p[0], p[1]).ok());
        fresh.frame(f);
        const auto a = moving.list.flattened(), b = fresh.list.flattened();
        EXPECT_TRUE(same_bytes(a, b)) << first_difference(a, b);
    }
    // Exact glyphs carry no shift for the shader.
    const Node& name = *moving.ui.tree().get(moving.name);
    for (std::size_t k = name.first_glyph_instance; k < name.instances.size(); ++k) EXPECT_EQ(name.instances[k].param0, 0.0f);
}

TEST(UiTranslate, GlyphShiftsFollowTheExactPen) {
    Fonts f;
    Plate p(f, 1, false);
    p.frame(f);
    const Node& name = *p.ui.tree().get(p.name);
    ASSERT_FALSE(name.glyph_sources.empty());
    const Instance before = name.instances[name.first_glyph_instance];
    // A quarter pixel right: the first glyph's shift grows by 0.25 (or wraps
    // to the next pixel), exactly as floor splits the new pen.
    ASSERT_TRUE(p.ui.tree().set_translation(p.plate, 0.25, 0).ok());
    p.frame(f);
    const Instance after = name.instances[name.first_glyph_instance];
    const double pen_before = before.x + before.param0, pen_after = after.x + after.param0;
    EXPECT_NEAR(pen_after - pen_before, 0.25, 1e-6);
    EXPECT_EQ(after.y, before.y);
    EXPECT_GE(after.param0, 0.0f);
    EXPECT_LT(after.param0, 1.0f);
}

TEST(UiTranslate, OpacityChangesAlphaOnlyWithoutLayoutOrPaint) {
    Fonts f;
    Plate p(f, 1, false);
    p.frame(f);
    const std::vector<Instance> before = p.list.flattened();
    ASSERT_TRUE(p.ui.tree().set_opacity(p.plate, 0.5f).ok());
    p.frame(f);
    EXPECT_EQ(p.ui.stats().layout_calls, 0u);
    EXPECT_EQ(p.ui.stats().paint_calls, 0u);
    EXPECT_EQ(p.ui.stats().translated, 0u);
    EXPECT_EQ(p.ui.stats().recoloured, 4u);
    const std::vector<Instance> after = p.list.flattened();
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t k = 0; k < after.size(); ++k) {
        Instance expected = before[k];
        const auto half = [](std::uint32_t c) {
            return (c & 0xffffffu) | static_cast<std::uint32_t>(std::lround((c >> 24) * 0.5f)) << 24;
        };
        expected.color = half(expected.color);
        expected.color2 = half(expected.color2);
        EXPECT_EQ(std::memcmp(&expected, &after[k], sizeof(Instance)), 0) << "instance " << k;
    }
    // Nested opacities multiply; back to 1 restores the exact bytes.
    ASSERT_TRUE(p.ui.tree().set_opacity(p.track, 0.5f).ok());
    p.frame(f);
    const Instance track_rect = p.list.flattened()[p.ui.tree().get(p.track)->first_instance];
    EXPECT_EQ(track_rect.color >> 24, 64u);  // 255 * 0.25, rounded
    ASSERT_TRUE(p.ui.tree().set_opacity(p.track, 1).ok());
    ASSERT_TRUE(p.ui.tree().set_opacity(p.plate, 1).ok());
    p.frame(f);
    EXPECT_TRUE(same_bytes(p.list.flattened(), before));
}

TEST(UiTranslate, OnlyMovedNodesAreTouched) {
    Fonts f;
    Plate p(f, 1, false);
    const NodeId other = p.add(p.ui.tree().root());
    ASSERT_TRUE(p.ui.tree().set_text(other, "Quest log").ok());
    p.frame(f);
    p.list.mark_uploaded();
    const std::uint64_t other_paints = p.ui.tree().get(other)->paint_count;
    ASSERT_TRUE(p.ui.tree().set_translation(p.track, 7, 0).ok());  // the bar alone
    p.frame(f);
    EXPECT_EQ(p.ui.stats().translated, 2u);  // track and fill
    EXPECT_EQ(p.ui.stats().paint_calls, 0u);
    EXPECT_FALSE(p.ui.stats().rebuilt);
    EXPECT_EQ(p.ui.tree().get(other)->paint_count, other_paints);
    EXPECT_EQ(p.ui.tree().get(p.name)->translate_count, 0u);
    // In place: the bar's slots only are dirty.
    const auto dirty = p.list.dirty_ranges(Layer::content);
    ASSERT_EQ(dirty.size(), 1u);
    EXPECT_EQ(dirty[0].first, p.ui.tree().get(p.track)->first_instance);
    EXPECT_EQ(dirty[0].count, 2u);
    // Hit testing reads the moved boxes.
    const Node& track = *p.ui.tree().get(p.track);
    EXPECT_EQ(hit_test(p.ui.tree(), track.abs_x + 1, track.abs_y + 1), p.fill);
}

TEST(UiTranslate, AMoveAndARepaintInOneFrameStillMatchAFreshPaint) {
    Fonts f;
    Plate moving(f, 1.25f, true);
    moving.frame(f);
    ASSERT_TRUE(moving.ui.tree().set_translation(moving.plate, 33.3, 44.4).ok());
    ASSERT_TRUE(moving.ui.tree().set_fill(moving.fill, Rgba8{0, 200, 0, 255}).ok());
    moving.frame(f);
    EXPECT_EQ(moving.ui.stats().paint_calls, 1u);  // the fill; the rest translated
    EXPECT_EQ(moving.ui.stats().translated, 3u);
    Plate fresh(f, 1.25f, true);
    ASSERT_TRUE(fresh.ui.tree().set_translation(fresh.plate, 33.3, 44.4).ok());
    ASSERT_TRUE(fresh.ui.tree().set_fill(fresh.fill, Rgba8{0, 200, 0, 255}).ok());
    fresh.frame(f);
    EXPECT_TRUE(same_bytes(moving.list.flattened(), fresh.list.flattened()));
}

TEST(UiTranslate, BadTranslationsAndOpacitiesAreRefused) {
    Fonts f;
    Plate p(f, 1, false);
    NodeTree& t = p.ui.tree();
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (double bad : {nan, inf, -inf, 1e8, -(1 << 25) * 1.0}) {
        const Status s = t.set_translation(p.plate, bad, 0);
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().code, ErrorCode::invalid_argument);
        EXPECT_NE(s.error().message.find("finite and within +-2^24"), std::string::npos) << s.error().message;
        EXPECT_FALSE(t.set_translation(p.plate, 0, bad).ok());
    }
    for (float bad : {-0.01f, 1.01f, std::numeric_limits<float>::quiet_NaN()}) {
        const Status s = t.set_opacity(p.plate, bad);
        ASSERT_FALSE(s.ok());
        EXPECT_NE(s.error().message.find("within [0, 1]"), std::string::npos) << s.error().message;
    }
    EXPECT_EQ(t.get(p.plate)->translate_x, 0);
    EXPECT_EQ(t.get(p.plate)->opacity, 1);
    const NodeId gone = t.create().value();
    ASSERT_TRUE(t.destroy(gone).ok());
    EXPECT_FALSE(t.set_translation(gone, 1, 1).ok());
    EXPECT_FALSE(t.set_opacity(gone, 1).ok());
    // The same value again marks nothing.
    p.frame(f);
    ASSERT_TRUE(t.set_translation(p.plate, 0, 0).ok());
    EXPECT_FALSE(t.needs_paint());
}

TEST(UiTranslate, AbsolutePositionIncludesTranslations) {
    Fonts f;
    Plate p(f, 1, false);
    p.frame(f);
    ASSERT_TRUE(p.ui.tree().set_translation(p.plate, 100.5, 50.25).ok());
    ASSERT_TRUE(p.ui.tree().set_translation(p.track, 1, 2).ok());
    p.frame(f);
    const auto at = p.ui.tree().absolute_position(p.fill).value();
    const Node& fill = *p.ui.tree().get(p.fill);
    EXPECT_EQ(at.first, fill.abs_x);
    EXPECT_EQ(at.second, fill.abs_y);
}

}  // namespace
}  // namespace lucid::ui
