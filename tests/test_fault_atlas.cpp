// Issue #17: an atlas that cannot grow. A glyph atlas at its largest size
// gives atlas_full, the text still draws every glyph that fits, and a glyph
// that did not fit is not rasterized again for each occurrence or each
// redraw until the atlas can have changed (GlyphCache's remembered
// failures). The image atlas's atlas_full is in test_image_atlas, the
// missing-glyph box for a glyph no page can hold in test_missing_glyph_box.
// A UI frame with a full atlas is drawn without the glyphs that did not
// fit, and says how many (FrameStats::glyphs_missing).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>
#include <lucid/ui/ui.hpp>

#include "support/test_fonts.hpp"

namespace lucid {
namespace {

std::size_t glyph_instances(const DrawList& list) {
    std::size_t n = 0;
    for (const Instance& i : list.flattened()) n += i.kind == static_cast<std::uint8_t>(InstanceKind::glyph);
    return n;
}

struct FaultAtlas : ::testing::Test {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas{64, 64, 64};  // cannot grow
    GlyphCache cache{atlas};
    const std::u32string alphabet = U"ABCDEFGHIJKLMNOPQRSTUVWXYZ";
    std::u32string repeated;
    LineLayout line;
    void SetUp() override {
        for (int i = 0; i < 10; ++i) repeated += alphabet;
        auto l = layout_line(font, 16, repeated);
        ASSERT_TRUE(l);
        line = std::move(l).value();
    }
};

TEST_F(FaultAtlas, AFullAtlasDrawsWhatFitsAndRasterizesEachMissingGlyphOnce) {
    cache.begin_frame();
    DrawList list;
    auto r = list.add_text(cache, font, 16, line, 0, 20, {});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::atlas_full);
    EXPECT_NE(r.error().message.find("glyph atlas is full"), std::string::npos) << r.error().message;
    // Which letters made it: each of their ten occurrences is drawn.
    std::set<char32_t> fit;
    for (char32_t c : alphabet) {
        if (cache.get_or_insert(font, font.glyph_for(c), 16)) fit.insert(c);
    }
    ASSERT_GT(fit.size(), 3u);
    ASSERT_LT(fit.size(), alphabet.size());
    EXPECT_EQ(glyph_instances(list), 10 * fit.size());
    // 26 letters, 10 times each: every letter rasterized exactly once.
    EXPECT_EQ(cache.stats().rasterizations, alphabet.size());
    const std::uint64_t remembered = cache.stats().remembered_failures;
    EXPECT_EQ(remembered, 10 * (alphabet.size() - fit.size()));  // 9 repeats in the text, 1 in the loop above

    // Redrawn in the same frame, or in frames without begin_frame() (nothing
    // can be evicted, so nothing can change): no rasterization at all.
    for (int redraw = 0; redraw < 5; ++redraw) {
        DrawList again;
        auto full = again.add_text(cache, font, 16, line, 0, 20, {});
        EXPECT_FALSE(full);
        EXPECT_EQ(glyph_instances(again), 10 * fit.size());
    }
    EXPECT_EQ(cache.stats().rasterizations, alphabet.size());
    EXPECT_EQ(cache.stats().remembered_failures, remembered + 5 * 10 * (alphabet.size() - fit.size()));

    // A new frame makes last frame's glyphs evictable: a missing glyph is
    // tried again, and now fits by evicting.
    cache.begin_frame();
    char32_t missing = 0;
    for (char32_t c : alphabet) {
        if (!fit.count(c)) {
            missing = c;
            break;
        }
    }
    auto later = cache.get_or_insert(font, font.glyph_for(missing), 16);
    ASSERT_TRUE(later) << later.error().message;
    EXPECT_EQ(cache.stats().rasterizations, alphabet.size() + 1);
    EXPECT_GT(cache.stats().evictions, 0u);
}

TEST_F(FaultAtlas, AnEntryFreedInTheAtlasEndsTheRememberedFailure) {
    // No frames at all: nothing is evicted, so a failure is remembered
    // until the atlas's entries change. Here a 24x24 entry of someone
    // else's is freed.
    auto filler = atlas.insert(24, 24, std::vector<std::uint8_t>(24 * 24 * 3, 0));
    ASSERT_TRUE(filler);
    std::size_t i = 0;
    for (; i < alphabet.size(); ++i) {
        if (!cache.get_or_insert(font, font.glyph_for(alphabet[i]), 16)) break;
    }
    ASSERT_LT(i, alphabet.size());
    const GlyphId missing = font.glyph_for(alphabet[i]);
    const auto before = cache.stats().rasterizations;
    EXPECT_FALSE(cache.get_or_insert(font, missing, 16));
    EXPECT_EQ(cache.stats().rasterizations, before);  // remembered
    ASSERT_TRUE(atlas.remove(filler->id));
    auto fits = cache.get_or_insert(font, missing, 16);
    EXPECT_TRUE(fits) << fits.error().message;
    EXPECT_EQ(cache.stats().rasterizations, before + 1);  // tried again, once
}

// Before, the paint pass stopped at the first text with a glyph that did not
// fit and Ui::frame failed: the whole UI kept showing its previous frame.
TEST_F(FaultAtlas, AUiFrameWithAFullAtlasDrawsEverythingElseAndCountsTheMissingGlyphs) {
    FontFallback fonts = FontFallback::create({&font}).value();
    ui::Ui ui;
    ui.set_fonts(&fonts);
    ASSERT_TRUE(ui.set_viewport(4000, 100));
    ui::NodeTree& t = ui.tree();
    const ui::NodeId text = t.create().value(), box = t.create().value();
    ASSERT_TRUE(t.append_child(t.root(), text));
    ASSERT_TRUE(t.append_child(t.root(), box));  // painted after the text
    ASSERT_TRUE(t.set_text(text, "ABCDEFGHIJKLMNOPQRSTUVWXYZ ABCDEFGHIJKLMNOPQRSTUVWXYZ"));
    ASSERT_TRUE(t.set_width(box, ui::Size::px(10)));
    ASSERT_TRUE(t.set_height(box, ui::Size::px(10)));
    ASSERT_TRUE(t.set_fill(box, Rgba8{255, 0, 0, 255}));
    cache.begin_frame();
    DrawList list;
    auto frame = ui.frame(list, cache);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_TRUE(*frame);
    std::set<char32_t> fit;
    for (char32_t c : alphabet) {
        if (cache.get_or_insert(font, font.glyph_for(c), 16)) fit.insert(c);
    }
    ASSERT_GT(fit.size(), 3u);
    ASSERT_LT(fit.size(), alphabet.size());
    EXPECT_EQ(glyph_instances(list), 2 * fit.size());  // each letter that fit, both times
    EXPECT_EQ(ui.stats().glyphs_missing, 2 * (alphabet.size() - fit.size()));
    std::size_t rects = 0;
    for (const Instance& i : list.flattened()) {  // (reserved slots are empty rects)
        rects += i.kind == static_cast<std::uint8_t>(InstanceKind::rect) && i.width > 0;
    }
    EXPECT_EQ(rects, 1u);  // the box after the text
    // With room made (a larger atlas would do; here a text of fewer
    // letters), the text's next paint draws all of it.
    ASSERT_TRUE(t.set_text(text, "ABC"));
    cache.begin_frame();
    frame = ui.frame(list, cache);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(ui.stats().glyphs_missing, 0u);
    EXPECT_EQ(glyph_instances(list), 3u);
}

}  // namespace
}  // namespace lucid
