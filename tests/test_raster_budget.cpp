// The glyph cache's raster budget (lucid/text/glyph_cache.hpp): once frames
// have begun, the new glyphs of one frame cost at most the budget's raster
// work; the rest are deferred, drawn empty, and drawn in later frames, so a
// hostile font whose every glyph passes the per-glyph bounds (issue #17:
// bounded per glyph, not per text) stalls no frame. The UI repaints for the
// deferred glyphs and ends, frame by frame, exactly where an unbudgeted
// paint is.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/missing_glyph_box.hpp>
#include <lucid/ui/ui.hpp>

#include "support/test_fonts.hpp"
#include "tests/broken_fonts.hpp"

namespace lucid {
namespace {

// What a glyph costs: its plan's samples and the fixed part.
std::uint64_t work_of(const Font& font, GlyphId glyph, double size) {
    auto b = rasterize_glyph(font, glyph, size);
    EXPECT_TRUE(b.ok());
    return b->empty() ? 0 : glyph_raster_overhead_work + 3ull * b->width * b->height;
}

// The texels of a cached glyph, as rasterize_glyph makes them.
void expect_cached_as_rasterized(const GlyphAtlas& atlas, const Font& font, GlyphId glyph, double size,
                                 const CachedGlyph& cached) {
    auto b = rasterize_glyph(font, glyph, size);
    ASSERT_TRUE(b.ok());
    ASSERT_EQ(cached.rect.width, b->width) << "glyph " << glyph;
    ASSERT_EQ(cached.rect.height, b->height) << "glyph " << glyph;
    for (int y = 0; y < b->height; ++y) {
        const auto* row = atlas.pixels().data() + (static_cast<std::size_t>(cached.rect.y + y) * atlas.width() + cached.rect.x) * 3;
        ASSERT_TRUE(std::equal(row, row + b->width * 3, b->rgb.data() + static_cast<std::size_t>(y) * b->width * 3))
            << "glyph " << glyph << " row " << y;
    }
}

}  // namespace

// 20 glyphs of 'a'..'t' at 48 px, with a budget of about three of them: each
// frame rasterizes what fits and defers the rest, never spending more than
// the budget; every glyph is drawn in the end, exactly as it rasterizes.
TEST(RasterBudget, AFrameRasterizesWhatFitsAndDefersTheRest) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    std::vector<GlyphId> glyphs;
    std::uint64_t largest = 0, total = 0;
    for (char c = 'a'; c <= 't'; ++c) {
        glyphs.push_back(font.glyph_for(static_cast<char32_t>(c)));
        largest = std::max(largest, work_of(font, glyphs.back(), 48));
        total += work_of(font, glyphs.back(), 48);
    }
    const std::uint64_t budget = 3 * largest;
    cache.set_raster_budget(budget);
    std::vector<bool> drawn(glyphs.size(), false);
    int frames = 0;
    for (; frames < 50 && std::find(drawn.begin(), drawn.end(), false) != drawn.end(); ++frames) {
        cache.begin_frame();
        std::size_t rasterized = 0;
        for (std::size_t i = 0; i < glyphs.size(); ++i) {
            auto g = cache.get_or_insert(font, glyphs[i], 48);
            ASSERT_TRUE(g.ok()) << g.error().message;
            if (g->deferred) {
                EXPECT_TRUE(g->empty());
                EXPECT_FALSE(drawn[i]) << "a cached glyph is never deferred";
                continue;
            }
            if (!drawn[i]) ++rasterized;
            drawn[i] = true;
            expect_cached_as_rasterized(atlas, font, glyphs[i], 48, *g);
        }
        EXPECT_LE(cache.frame_work(), budget) << "frame " << frames;
        EXPECT_GE(rasterized, 1u) << "every frame makes progress";
    }
    EXPECT_EQ(std::count(drawn.begin(), drawn.end(), true), static_cast<long>(glyphs.size()));
    // Each frame but the last spends more than budget - largest.
    EXPECT_GE(frames, static_cast<int>(total / budget));
    EXPECT_LE(frames, static_cast<int>(total / (budget - largest)) + 1);
    EXPECT_GT(cache.stats().deferred, 0u);
    EXPECT_EQ(cache.stats().misses, glyphs.size()) << "a deferred lookup is not a miss";
    EXPECT_EQ(cache.stats().raster_work, total);
}

// A program that never begins a frame (lucid-render, one-shot images) gets
// every glyph at once, however much it costs.
TEST(RasterBudget, WithoutFramesNothingIsDeferred) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    cache.set_raster_budget(work_of(font, font.glyph_for(U'm'), 48));
    for (char c = 'a'; c <= 'z'; ++c) {
        auto g = cache.get_or_insert(font, font.glyph_for(static_cast<char32_t>(c)), 48);
        ASSERT_TRUE(g.ok());
        EXPECT_FALSE(g->deferred) << c;
    }
    EXPECT_EQ(cache.stats().deferred, 0u);
}

// A glyph whose raster alone costs more than the budget would be deferred
// forever: it is drawn as the missing-glyph box instead, with the font's
// one warning, and no other glyph is affected. no_raster_budget lifts both.
TEST(RasterBudget, AGlyphCostingMoreThanTheWholeBudgetIsDrawnAsABox) {
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId w = font.glyph_for(U'W'), dot = font.glyph_for(U'.');
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    cache.set_raster_budget(work_of(font, w, 200) - 1);
    cache.begin_frame();
    auto big = cache.get_or_insert(font, w, 200);
    ASSERT_TRUE(big.ok());
    EXPECT_FALSE(big->deferred);
    EXPECT_FALSE(big->empty()) << "the box";
    auto box = missing_glyph_box(200);
    EXPECT_EQ(big->rect.width, box.width);
    EXPECT_EQ(big->rect.height, box.height);
    ASSERT_EQ(font.warnings().size(), 1u);
    EXPECT_NE(font.warnings()[0].find("more than a frame's budget"), std::string::npos) << font.warnings()[0];
    auto small = cache.get_or_insert(font, dot, 200);
    ASSERT_TRUE(small.ok());
    expect_cached_as_rasterized(atlas, font, dot, 200, *small);

    GlyphAtlas other;
    GlyphCache unbudgeted(other);
    unbudgeted.set_raster_budget(no_raster_budget);
    unbudgeted.begin_frame();
    for (int i = 0; i < 3; ++i) {
        auto g = unbudgeted.get_or_insert(font, font.glyph_for(static_cast<char32_t>(U'W' + i)), 200);
        ASSERT_TRUE(g.ok());
        expect_cached_as_rasterized(other, font, font.glyph_for(static_cast<char32_t>(U'W' + i)), 200, *g);
    }
}

// Issue #17's remaining stall: glyphs each within every per-glyph bound,
// each about 50 ms at 48 px (30 at 32 px). With a budget of two and a half
// of them a frame spends at most that; eight are complete in the fourth
// frame. Work, not time, is what is asserted.
TEST(RasterBudget, AHostileFontOfLargeGlyphsIsSpreadOverFrames) {
    const Font font = test::load_font(test_fonts::many_large_glyphs_font(8), "many-large.ttf");
    const std::uint64_t each = work_of(font, 1, 32);
    EXPECT_GT(each, 600'000u);
    const std::uint64_t budget = 2 * each + each / 2;
    GlyphAtlas atlas(4096, 1024, 4096);  // room for all of them
    GlyphCache cache(atlas);
    cache.set_raster_budget(budget);
    int frames = 0;
    std::size_t drawn = 0;
    while (drawn < 8 && frames < 10) {
        cache.begin_frame();
        ++frames;
        drawn = 0;
        for (GlyphId g = 1; g <= 8; ++g) {
            auto c = cache.get_or_insert(font, g, 32);
            ASSERT_TRUE(c.ok()) << c.error().message;
            drawn += !c->deferred;
        }
        EXPECT_LE(cache.frame_work(), budget);
        EXPECT_EQ(drawn, std::min<std::size_t>(8, 2 * static_cast<std::size_t>(frames)));
    }
    EXPECT_EQ(frames, 4);
    EXPECT_TRUE(font.warnings().empty()) << "nothing was clipped or replaced";
    const std::uint64_t at48 = work_of(font, 1, 48);
    EXPECT_GT(default_raster_budget / at48, 8u) << "the default lets about ten such glyphs through a frame";
    EXPECT_LT(default_raster_budget / at48, 12u);
}

namespace ui {

// A label of 26 distinct glyphs with a budget of about four: the first
// frame draws some, says glyphs_pending(), and each later frame (no input)
// repaints and draws more, until the frame is exactly the unbudgeted one.
TEST(RasterBudget, TheUiRepaintsUntilItsDeferredGlyphsAreDrawn) {
    const Font font = test::load_font(test::dejavu_sans());
    FontFallback fonts = FontFallback::create({&font}).value();
    constexpr int W = 900, H = 80;
    auto scene = [&](Ui& ui) {
        ui.set_fonts(&fonts);
        ASSERT_TRUE(ui.set_viewport(W, H).ok());
        NodeId label = ui.tree().create().value();
        ASSERT_TRUE(ui.tree().append_child(ui.tree().root(), label).ok());
        ASSERT_TRUE(ui.tree().set_text(label, "abcdefghijklmnopqrstuvwxyz").ok());
    };
    // Retained ranges keep empty slots; the glyphs are what is compared.
    auto glyph_instances = [](const DrawList& list) {
        const auto all = list.flattened();
        return static_cast<std::size_t>(std::count_if(all.begin(), all.end(), [](const Instance& i) {
            return i.kind == static_cast<std::uint8_t>(InstanceKind::glyph);
        }));
    };
    auto draw = [&](const DrawList& list, const GlyphAtlas& atlas) {
        shading::CpuFramebuffer fb(W, H, {255, 255, 255, 255}, BlendSpace::perceptual);
        fb.draw(list.flattened(), atlas, list.clips());
        return fb.rgba();
    };

    Ui reference;
    scene(reference);
    GlyphAtlas roomy;
    GlyphCache unbudgeted(roomy);
    DrawList expected;
    unbudgeted.begin_frame();
    ASSERT_TRUE(reference.frame(expected, unbudgeted).ok());
    EXPECT_FALSE(reference.glyphs_pending());

    Ui budgeted;
    scene(budgeted);
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    cache.set_raster_budget(4 * work_of(font, font.glyph_for(U'm'), 16));  // 16 px: TextOptions::font_size
    DrawList list;
    int frames = 0;
    std::size_t instances = 0;
    do {
        cache.begin_frame();
        auto changed = budgeted.frame(list, cache);
        ASSERT_TRUE(changed.ok()) << changed.error().message;
        ++frames;
        if (frames > 1 && budgeted.stats().glyphs_deferred + instances > 0) {
            EXPECT_TRUE(*changed) << "frame " << frames << " drew the glyphs deferred before it";
        }
        EXPECT_GE(glyph_instances(list), instances) << "frame " << frames;
        instances = glyph_instances(list);
    } while (budgeted.glyphs_pending() && frames < 20);
    EXPECT_GT(frames, 2);
    EXPECT_EQ(instances, 26u);
    EXPECT_FALSE(budgeted.glyphs_pending());
    EXPECT_EQ(instances, glyph_instances(expected));
    EXPECT_EQ(draw(list, atlas), draw(expected, roomy));

    // Settled: the next frame has nothing to do.
    cache.begin_frame();
    auto idle = budgeted.frame(list, cache);
    ASSERT_TRUE(idle.ok());
    EXPECT_FALSE(*idle);
}

}  // namespace ui
}  // namespace lucid
