// A glyph that no atlas page can hold (issue #17): the glyph cache hands out
// the missing-glyph box, or an empty entry when even that does not fit, and
// the font warns once; so DrawList and the UI's paint pass draw the rest of
// the text instead of failing it.
#include <lucid/text/missing_glyph_box.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/utf8.hpp>
#include <lucid/ui/ui.hpp>

#include "support/atlas_read_back.hpp"
#include "support/test_fonts.hpp"
#include "tests/broken_fonts.hpp"

using namespace lucid;

namespace {

std::size_t lit_pixels(const GlyphBitmap& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < b.rgb.size(); i += 3) n += b.rgb[i] == 255 && b.rgb[i + 1] == 255 && b.rgb[i + 2] == 255;
    return n;
}

// test_fonts::oversized_glyph_font(): 'C' (glyph 3) is clipped to a
// 388x12 bitmap at 48 px, which a 256-texel page cannot hold.
constexpr GlyphId square = 1, long_bar = 3;

}  // namespace

TEST(MissingGlyphBox, IsAHollowEmSquareOnTheBaseline) {
    const GlyphBitmap box = missing_glyph_box(48);
    EXPECT_EQ(box.width, 48 + glyph_pad_left_px + glyph_pad_right_px);
    EXPECT_EQ(box.height, 48);
    EXPECT_EQ(box.left, -glyph_pad_left_px);
    EXPECT_EQ(box.top, -48);
    EXPECT_EQ(lit_pixels(box), 48u * 48 - 42u * 42);  // lines of 48 / 16 = 3 px
    EXPECT_EQ(std::count(box.rgb.begin(), box.rgb.end(), 0) + std::count(box.rgb.begin(), box.rgb.end(), 255),
              static_cast<std::ptrdiff_t>(box.rgb.size()));  // full coverage or none
    auto at = [&](int x, int y) { return box.rgb[(static_cast<std::size_t>(y) * box.width + x) * 3]; };
    EXPECT_EQ(at(glyph_pad_left_px, 0), 255);
    EXPECT_EQ(at(glyph_pad_left_px + 2, 24), 255);
    EXPECT_EQ(at(glyph_pad_left_px + 3, 24), 0);  // inside
    EXPECT_EQ(at(glyph_pad_left_px + 47, 47), 255);
    for (int y = 0; y < box.height; ++y)
        for (int x : {0, 1, box.width - 2, box.width - 1}) EXPECT_EQ(at(x, y), 0) << "padding";

    const GlyphBitmap tiny = missing_glyph_box(0.25);  // 2 px, lines of 1: all lit
    EXPECT_EQ(tiny.height, 2);
    EXPECT_EQ(lit_pixels(tiny), 4u);
    const GlyphBitmap large = missing_glyph_box(1024);
    EXPECT_EQ(lit_pixels(large), 1024u * 1024 - 896u * 896);  // lines of 64 px
}

TEST(MissingGlyphBox, StandsInForAGlyphNoAtlasPageHolds) {
    const Font font = test::load_font(test_fonts::oversized_glyph_font(), "oversized.ttf");
    GlyphAtlas atlas(256, 256, 256);
    GlyphCache cache(atlas);
    auto c = cache.get_or_insert(font, long_bar, 48);
    ASSERT_TRUE(c) << c.error().message;
    const GlyphBitmap box = missing_glyph_box(48);
    EXPECT_EQ(c->rect.width, box.width);
    EXPECT_EQ(c->rect.height, box.height);
    EXPECT_EQ(c->left, box.left);
    EXPECT_EQ(c->top, box.top);
    EXPECT_EQ(test::read_back(atlas, c->rect), box.rgb);

    // Cached: a hit, not another raster; other sizes are replaced without
    // another warning (the raster warned of the clip first).
    EXPECT_TRUE(cache.get_or_insert(font, long_bar, 48));
    EXPECT_EQ(cache.stats().hits, 1u);
    EXPECT_TRUE(cache.get_or_insert(font, long_bar, 40));
    EXPECT_TRUE(cache.get_or_insert(font, square, 48));
    const auto warnings = font.warnings();
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find("glyph 3 reaches 125.0 em"), std::string::npos) << warnings[0];
    EXPECT_EQ(warnings[1],
              "'oversized.ttf': glyph 3 at 48 px: glyph bitmap of 388x12 texels does not fit the largest atlas page "
              "of 256x256 texels (with its 1-texel gap); it is drawn as a missing-glyph box (the font's other such "
              "glyphs are replaced without another warning)");
}

TEST(MissingGlyphBox, AGlyphWhoseBoxDoesNotFitEitherIsSkipped) {
    const Font font = test::load_font(test_fonts::oversized_glyph_font(), "oversized.ttf");
    GlyphAtlas atlas(16, 16, 32);
    GlyphCache cache(atlas);
    auto c = cache.get_or_insert(font, long_bar, 48);  // the 52x48 box needs more than 32 texels too
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_TRUE(c->empty());
    auto a = cache.get_or_insert(font, square, 48);  // 28x24: fits
    ASSERT_TRUE(a) << a.error().message;
    EXPECT_FALSE(a->empty());
    ASSERT_EQ(font.warnings().size(), 2u);
    EXPECT_NE(font.warnings()[1].find("it is skipped, since the missing-glyph box does not fit either"),
              std::string::npos)
        << font.warnings()[1];
}

// "ABCAB" at 48 px, pens 30 px apart from 8, baseline 60: the box where C
// is, A and B around it as always.
TEST(MissingGlyphBox, DrawListDrawsTheWholeTextAroundIt) {
    const Font font = test::load_font(test_fonts::oversized_glyph_font(), "oversized.ttf");
    GlyphAtlas atlas(256, 256, 256);
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font, 48, decode_utf8("ABCAB"));
    ASSERT_TRUE(line);
    auto ok = list.add_text(cache, font, 48, *line, 8, 60, TextStyle{});
    ASSERT_TRUE(ok) << ok.error().message;
    const auto glyphs = list.layer_instances(Layer::content);
    ASSERT_EQ(glyphs.size(), 5u);
    const GlyphBitmap box = missing_glyph_box(48);
    EXPECT_EQ(glyphs[2].x, 8 + 60 + box.left);
    EXPECT_EQ(glyphs[2].y, 60 - 48);
    EXPECT_EQ(glyphs[2].width, box.width);
    EXPECT_EQ(glyphs[2].height, box.height);
    for (std::size_t i : {0u, 3u}) {  // the A squares: [6, 30] x [0, 24] px from their pens
        EXPECT_EQ(glyphs[i].x, 8 + 30 * static_cast<int>(i) + 6 - glyph_pad_left_px);
        EXPECT_EQ(glyphs[i].width, 24 + glyph_pad_left_px + glyph_pad_right_px);
        EXPECT_EQ(glyphs[i].height, 24);
    }
    EXPECT_EQ(glyphs[1].height, 36);  // B
    EXPECT_EQ(font.warnings().size(), 2u);
}

// The retained UI paints a label through the same cache: the frame
// succeeds and the label has all three glyphs.
TEST(MissingGlyphBox, TheUiPaintPassDrawsTheWholeLabel) {
    const Font font = test::load_font(test_fonts::oversized_glyph_font(), "oversized.ttf");
    FontFallback fonts = FontFallback::create({&font}).value();
    GlyphAtlas atlas(256, 256, 256);
    GlyphCache cache(atlas);
    DrawList list;
    ui::Ui ui;
    ui.set_fonts(&fonts);
    ASSERT_TRUE(ui.set_viewport(400, 100).ok());
    const ui::NodeId label = ui.tree().create().value();
    ASSERT_TRUE(ui.tree().append_child(ui.tree().root(), label).ok());
    ASSERT_TRUE(ui.tree().set_text(label, "ABC").ok());
    ASSERT_TRUE(ui.tree().set_font_size(label, 48).ok());
    cache.begin_frame();
    auto frame = ui.frame(list, cache);
    ASSERT_TRUE(frame) << frame.error().message;
    std::size_t drawn = 0, boxes = 0;
    for (const Instance& i : list.layer_instances(Layer::content)) {
        if (i.kind != static_cast<std::uint8_t>(InstanceKind::glyph) || i.width == 0) continue;
        ++drawn;
        boxes += i.width == 52 && i.height == 48;
    }
    EXPECT_EQ(drawn, 3u);
    EXPECT_EQ(boxes, 1u);
}
