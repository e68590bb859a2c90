// Issue #6, stability at the extremes: a million glyphs. One line and one
// wrapped text of a million characters lay out exactly, become a DrawList
// of a million instances (44 MB), and the frame that holds all of them
// shows the same pixels as one holding only the visible few.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"

namespace lucid {
namespace {

constexpr std::size_t million = 1'000'000;
constexpr Rgba8 ink{20, 20, 30, 255};
constexpr Rgba8 paper{250, 250, 245, 255};

class ExtremesMillion : public test::GlTest {
protected:
    const Font font_ = test::load_font(test::dejavu_sans());
};

TEST_F(ExtremesMillion, AMillionGlyphLineLaysOutExactlyAndDrawsLikeItsVisibleStart) {
    // Ten glyphs with no space, repeated: every character has an outline.
    const std::u32string unit = U"abcdefghij";
    std::u32string text;
    text.reserve(million);
    while (text.size() < million) text += unit;
    auto line = layout_line(font_, 14, text);
    ASSERT_TRUE(line);
    ASSERT_EQ(line->glyphs.size(), million);
    // The pen sums integer font units: the end is exact, not a float sum.
    long long units = 0;
    GlyphId previous = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const GlyphId g = font_.glyph_for(text[i]);
        if (i > 0) units += font_.kerning_units(previous, g);
        units += font_.advance_units(g);
        previous = g;
    }
    EXPECT_EQ(line->advance, static_cast<double>(units) * font_.scale_for_size(14));
    ASSERT_LT(line->advance, 1 << 24);  // all of it on the float grid, so no glyph is dropped

    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    TextStyle style;
    style.color = ink;
    DrawList all;
    ASSERT_TRUE(all.add_text(cache, font_, 14, *line, 3.3, 16, style));
    ASSERT_EQ(all.size(), million);
    EXPECT_EQ(cache.size(), unit.size());  // ten atlas entries serve them all
    const auto instances = all.layer_instances(Layer::content);
    for (std::size_t i = 1; i < instances.size(); ++i) {
        ASSERT_GE(instances[i].x, instances[i - 1].x) << i;  // finite and in order
    }
    EXPECT_GT(instances.back().x, 0.9 * line->advance);

    // The whole list in one frame (llvmpipe culls what is off the target)
    // against a list of the first 40 glyphs only: the same pixels.
    LineLayout start = *line;
    start.glyphs.resize(40);
    DrawList visible;
    ASSERT_TRUE(visible.add_text(cache, font_, 14, start, 3.3, 16, style));
    const auto expected = render(visible, atlas, 200, 24, paper);
    const auto got = render(all, atlas, 200, 24, paper);
    EXPECT_EQ(renderer_->last_frame().instances, million);
    EXPECT_EQ(renderer_->last_frame().draw_calls, 1u);
    EXPECT_EQ(test::max_channel_difference(got, expected), 0);
}

TEST_F(ExtremesMillion, AMillionByteWrappedTextLaysOutMeasuresAndBuildsItsDrawList) {
    // "abcdefghi " a hundred thousand times: a million bytes, 900,000 inked
    // glyphs, wrapped at 600 px into lines that each end after a space.
    std::string text;
    text.reserve(million);
    while (text.size() < million) text += "abcdefghi ";
    ASSERT_EQ(text.size(), million);
    auto fonts = FontFallback::create({&font_});
    ASSERT_TRUE(fonts);
    TextLayoutOptions options;
    options.max_width = 600;
    auto layout = layout_text(*fonts, text, 14, options);
    ASSERT_TRUE(layout) << layout.error().message;
    EXPECT_EQ(layout->glyphs.size(), million);  // spaces are glyphs (they hang at the wraps)
    EXPECT_EQ(layout->text_size, million);
    const std::size_t lines = layout->lines.size();
    EXPECT_GT(lines, 1000u);
    EXPECT_EQ(layout->height, static_cast<double>(lines) * layout->line_height);
    EXPECT_LE(layout->width, 600.0);
    // Lines tile the text without gaps: each begins where the last ended.
    for (std::size_t i = 1; i < lines; ++i) {
        ASSERT_EQ(layout->lines[i].begin, layout->lines[i - 1].end) << i;
        ASSERT_EQ(layout->lines[i].top, static_cast<double>(i) * layout->line_height) << i;
    }
    EXPECT_EQ(layout->lines.back().end, million);
    auto size = measure_text(*fonts, text, 14, options);
    ASSERT_TRUE(size);
    EXPECT_EQ(size->lines, lines);
    EXPECT_EQ(size->height, layout->height);
    EXPECT_EQ(size->width, layout->width);

    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    ASSERT_TRUE(list.add_text_layout(cache, *fonts, 14, *layout, 0, 0, {}));
    EXPECT_EQ(list.size(), million - million / 10);  // the spaces have no outline
}

}  // namespace
}  // namespace lucid
