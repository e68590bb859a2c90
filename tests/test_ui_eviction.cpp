// Retained text and the glyph cache's LRU eviction: a node that is not
// repainted keeps instances pointing into the atlas. When painting evicts
// glyphs to make room, those rects may then hold other glyphs, so Ui::frame
// repaints what depends on the atlas. The retained frame must always look
// exactly like the same tree painted from scratch.
#include <gtest/gtest.h>

#include <string>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include "support/test_fonts.hpp"
#include <lucid/text/font_fallback.hpp>
#include <lucid/ui/ui.hpp>

namespace lucid::ui {
namespace {

constexpr int W = 200, H = 60;

struct Scene {
    Ui ui;
    NodeId steady, changing;

    explicit Scene(FontFallback& fonts) {
        NodeTree& t = ui.tree();
        ui.set_fonts(&fonts);
        EXPECT_TRUE(ui.set_viewport(W, H).ok());
        steady = t.create().value();
        changing = t.create().value();
        EXPECT_TRUE(t.append_child(t.root(), steady).ok());
        EXPECT_TRUE(t.append_child(t.root(), changing).ok());
        EXPECT_TRUE(t.set_text(steady, "abcd").ok());
    }
};

std::vector<std::uint8_t> draw(const DrawList& list, const GlyphAtlas& atlas) {
    shading::CpuFramebuffer fb(W, H, {255, 255, 255, 255}, BlendSpace::perceptual);
    fb.draw(list.flattened(), atlas, list.clips());
    return fb.rgba();
}

}  // namespace

TEST(UiEviction, RetainedTextStaysCorrectWhenItsGlyphsAreEvicted) {
    const Font font = test::load_font(test::dejavu_sans());
    FontFallback fonts = FontFallback::create({&font}).value();
    GlyphAtlas small(64, 32, 64);  // room for a dozen glyphs: eviction is certain
    GlyphCache cache(small);
    Scene retained(fonts);
    DrawList list;
    const std::string alphabet = "efghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
    for (std::size_t frame = 0; frame + 4 <= alphabet.size(); frame += 4) {
        ASSERT_TRUE(retained.ui.tree().set_text(retained.changing, alphabet.substr(frame, 4)).ok());
        cache.begin_frame();
        auto changed = retained.ui.frame(list, cache);
        ASSERT_TRUE(changed.ok()) << changed.error().message;

        // The same tree painted from scratch into a roomy atlas.
        GlyphAtlas roomy;
        GlyphCache fresh_cache(roomy);
        Scene fresh(fonts);
        ASSERT_TRUE(fresh.ui.tree().set_text(fresh.changing, alphabet.substr(frame, 4)).ok());
        DrawList fresh_list;
        ASSERT_TRUE(fresh.ui.frame(fresh_list, fresh_cache).ok());
        ASSERT_EQ(draw(list, small), draw(fresh_list, roomy)) << "frame " << frame / 4;
    }
    EXPECT_GT(cache.stats().evictions, 0u);  // the case really happened
}

}  // namespace lucid::ui
