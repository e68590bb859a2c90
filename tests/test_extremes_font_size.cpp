// Issue #6, stability at the extremes: font sizes. The smallest sizes
// (down to min_font_size_px, 0.25) render without error and with the ink
// their area calls for; the largest (up to max_font_size_px, 1024) render
// whole: the ink box of every glyph is its outline box, nothing clipped or
// blank, in an atlas allowed to grow to GL_MAX_TEXTURE_SIZE.
#include <gtest/gtest.h>

#include "text/stb_truetype.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/glyph_raster.hpp>
#include <lucid/text/utf8.hpp>

namespace lucid {
namespace {

constexpr Rgba8 ink{20, 20, 30, 255};
constexpr Rgba8 paper{250, 250, 245, 255};

// Ink area in px^2: every channel's coverage (how far it went from the
// paper towards the ink), a third per subpixel. Blending is linear in
// coverage and opaque ink hides the paper entirely, so this is exactly the
// summed coverage the shader produced, up to 8-bit rounding.
double ink_area(const std::vector<std::uint8_t>& rgba) {
    const double fg[3] = {double(ink.r), double(ink.g), double(ink.b)}, bg[3] = {double(paper.r), double(paper.g),
                                                                                 double(paper.b)};
    double area = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        for (int c = 0; c < 3; ++c) area += (bg[c] - rgba[i + c]) / (bg[c] - fg[c]) / 3;
    }
    return area;
}

// Pixels that stay between the ink and the paper, channel by channel (one
// level of slack for the blender's 8-bit rounding, see
// test_extremes_coverage.cpp), with an opaque alpha: nothing NaN, nothing
// overflowed.
bool within_blend_range(const std::vector<std::uint8_t>& rgba) {
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        if (rgba[i] + 1 < ink.r || rgba[i] > paper.r + 1 || rgba[i + 1] + 1 < ink.g || rgba[i + 1] > paper.g + 1 ||
            rgba[i + 2] + 1 < ink.b || rgba[i + 2] > paper.b + 1 || rgba[i + 3] != 255) {
            return false;
        }
    }
    return true;
}

struct PixelBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1); empty when x1 <= x0
};

// The box of every pixel not exactly the paper.
PixelBox ink_box(const std::vector<std::uint8_t>& rgba, int width, int height) {
    PixelBox b{width, height, 0, 0};
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
            if (p[0] == paper.r && p[1] == paper.g && p[2] == paper.b) continue;
            b.x0 = std::min(b.x0, x);
            b.y0 = std::min(b.y0, y);
            b.x1 = std::max(b.x1, x + 1);
            b.y1 = std::max(b.y1, y + 1);
        }
    }
    return b;
}

class ExtremesFontSize : public test::GlTest {
protected:
    int max_texture_size() const { return renderer_->capabilities().max_texture_size; }

    // One line at (pen, baseline) into a width x height target.
    std::vector<std::uint8_t> draw(GlyphAtlas& atlas, std::u32string_view text, double size, double pen,
                                   double baseline, int width, int height, DrawList* keep = nullptr) {
        GlyphCache cache(atlas);
        DrawList local;
        DrawList& list = keep ? *keep : local;
        auto line = layout_line(font_, size, text);
        EXPECT_TRUE(line) << line.error().message;
        TextStyle style;
        style.color = ink;
        auto ok = list.add_text(cache, font_, size, *line, pen, baseline, style);
        EXPECT_TRUE(ok) << ok.error().message;
        return render(list, atlas, width, height, paper);
    }

    const Font font_ = test::load_font(test::dejavu_sans());
};

constexpr std::u32string_view sample = U"Hamburgefonstiv";

TEST_F(ExtremesFontSize, TinySizesRasterizeEveryGlyphIntoAValidPaddedBitmap) {
    for (double size : {min_font_size_px, 0.5, 1.0, 2.0, 4.0}) {
        for (char32_t c : sample) {
            auto bitmap = rasterize_glyph(font_, font_.glyph_for(c), size);
            ASSERT_TRUE(bitmap) << size << ": " << bitmap.error().message;
            // Even a glyph smaller than a subpixel gets its padding and a row.
            EXPECT_GE(bitmap->width, glyph_pad_left_px + glyph_pad_right_px + 1) << size;
            EXPECT_GE(bitmap->height, 1) << size;
            EXPECT_EQ(bitmap->rgb.size(), static_cast<std::size_t>(bitmap->width) * bitmap->height * 3);
        }
    }
}

TEST_F(ExtremesFontSize, TinySizesRenderWithTheInkTheirAreaCallsFor) {
    // Coverage is area: the ink of a glyph at size s is its ink at 64 px
    // times (s / 64)^2. Glyphs are drawn 4 px apart, since overlapping
    // coverage adds up to less than its sum (1 - (1 - a)(1 - b) < a + b),
    // and at 1-2 px the filter's spill would overlap the neighbours.
    // Measured ratios (got / expected) at the default flatness of 0.005 px:
    // 0.25 px 1.105, 0.5 px 1.043, 1 px 1.000, 2 px 1.001, 4 px 1.003 (at
    // 0.05 px: 1.093, 1.028, 0.978, 0.983, 0.997). Tolerances, about twice
    // the worst, grow as the 8-bit rounding of a few faint pixels weighs
    // more against less ink.
    const auto apart = [&](double size, int width, int height, double baseline) {
        GlyphAtlas atlas;
        GlyphCache cache(atlas);
        DrawList list;
        TextStyle style;
        style.color = ink;
        double pen = 3.3;
        for (char32_t c : sample) {
            auto line = layout_line(font_, size, std::u32string(1, c));
            EXPECT_TRUE(line);
            auto ok = list.add_text(cache, font_, size, *line, pen, baseline, style);
            EXPECT_TRUE(ok) << ok.error().message;
            pen += line->advance + 4.17;
        }
        EXPECT_LT(pen, width);
        return render(list, atlas, width, height, paper);
    };
    const double reference = ink_area(apart(64, 1200, 70, 50)) / (64.0 * 64.0);
    ASSERT_GT(reference, 1.0);  // the whole sample's ink at 1 px, in px^2
    struct Case {
        double size, tolerance;  // relative
    };
    for (const Case& c : {Case{min_font_size_px, 0.2}, Case{0.5, 0.09}, Case{1, 0.05}, Case{2, 0.04}, Case{4, 0.01}}) {
        SCOPED_TRACE(c.size);
        const auto pixels = apart(c.size, 160, 12, 8);
        EXPECT_TRUE(within_blend_range(pixels));
        const double expected = reference * c.size * c.size, got = ink_area(pixels);
        RecordProperty("ink_ratio_" + std::to_string(c.size), std::to_string(got / expected));
        EXPECT_NEAR(got, expected, c.tolerance * expected);
    }
}

struct GlyphBox {
    double x0, y0, x1, y1;  // outline box in pixels, y up (stbtt_GetGlyphBox * scale)
};

TEST_F(ExtremesFontSize, LargeGlyphsInkExactlyTheirOutlineBoxAndAreNotBlank) {
    // The ink box may exceed the outline box by the LCD filter's spill (two
    // subpixels: 2/3 px, so at most one more pixel column on either side)
    // and fall short of it by the part of a pixel the outline covers too
    // thinly to reach 1/255 after filtering (under one pixel). Rows are not
    // filtered: the box's rows are its outline rows, rounded out.
    // Allowed: 2 px horizontally, 1 px vertically, on every side.
    const int max_side = max_texture_size();
    ASSERT_GE(max_side, 4096);
    double worst_x = 0, worst_y = 0;  // measured: 1.76 and 0.75 px
    for (double size : {256.0, 512.0, 1024.0}) {
        GlyphAtlas atlas(1024, 256, max_side);  // one per size: it grows to hold eight such glyphs
        const double scale = font_.scale_for_size(size);
        for (char32_t c : std::u32string_view(U"HW@gjÅ{O")) {
            SCOPED_TRACE(testing::Message() << size << " px, U+" << std::hex << static_cast<std::uint32_t>(c));
            const GlyphId glyph = font_.glyph_for(c);
            int ux0 = 0, uy0 = 0, ux1 = 0, uy1 = 0;
            ASSERT_TRUE(stbtt_GetGlyphBox(&font_.stb_info(), static_cast<int>(glyph), &ux0, &uy0, &ux1, &uy1));
            const GlyphBox box{ux0 * scale, uy0 * scale, ux1 * scale, uy1 * scale};
            const int margin = 20;
            const double pen = margin - box.x0 + 0.37, baseline = margin + std::ceil(box.y1);
            const int w = static_cast<int>(std::ceil(box.x1 - box.x0)) + 2 * margin;
            const int h = static_cast<int>(std::ceil(box.y1 - box.y0)) + 2 * margin;
            DrawList list;
            const auto pixels = draw(atlas, std::u32string(1, c), size, pen, baseline, w, h, &list);
            ASSERT_EQ(list.size(), 1u);
            const PixelBox got = ink_box(pixels, w, h);
            worst_x = std::max({worst_x, std::fabs(got.x0 - (pen + box.x0)), std::fabs(got.x1 - (pen + box.x1))});
            worst_y = std::max({worst_y, std::fabs(got.y0 - (baseline - box.y1)), std::fabs(got.y1 - (baseline - box.y0))});
            EXPECT_NEAR(got.x0, pen + box.x0, 2.0);
            EXPECT_NEAR(got.x1, pen + box.x1, 2.0);
            EXPECT_NEAR(got.y0, baseline - box.y1, 1.0);
            EXPECT_NEAR(got.y1, baseline - box.y0, 1.0);
            // Nothing clipped: the ink reaches every side of the outline box
            // (to within half a pixel, the sliver too thin to show).
            EXPECT_LE(got.x0, pen + box.x0 + 0.5);
            EXPECT_GE(got.x1, pen + box.x1 - 0.5);
            EXPECT_LE(got.y0, baseline - box.y1 + 0.5);
            EXPECT_GE(got.y1, baseline - box.y0 - 0.5);
            // Not blank: solid interior, at least a tenth of the box is pure ink.
            std::size_t solid = 0;
            for (std::size_t i = 0; i < pixels.size(); i += 4) {
                solid += pixels[i] == ink.r && pixels[i + 1] == ink.g && pixels[i + 2] == ink.b;
            }
            EXPECT_GT(static_cast<double>(solid), 0.1 * (box.x1 - box.x0) * (box.y1 - box.y0));
            EXPECT_TRUE(within_blend_range(pixels));
            if (c == U'H' || c == U'@') {
                // Texel addressing deep inside a grown atlas: GL = the CPU model.
                shading::CpuFramebuffer cpu(w, h, paper, BlendSpace::perceptual);
                cpu.draw(list.flattened(), atlas, list.clips());
                EXPECT_LE(test::max_channel_difference(pixels, cpu.rgba()), 1);
            }
        }
        RecordProperty("atlas_" + std::to_string(int(size)), std::to_string(atlas.width()) + "x" + std::to_string(atlas.height()));
        EXPECT_LE(std::max(atlas.width(), atlas.height()), max_side);
    }
    RecordProperty("worst_x", std::to_string(worst_x));
    RecordProperty("worst_y", std::to_string(worst_y));
}

TEST_F(ExtremesFontSize, TheLargestSizeRendersAWholeLineInAWideTarget) {
    // A line of 1024 px glyphs through one atlas and one frame: every glyph
    // present (an atlas that could not grow would fail add_text).
    GlyphAtlas atlas(1024, 256, max_texture_size());
    DrawList list;
    const auto pixels = draw(atlas, U"AVH", max_font_size_px, 10.5, 1000, 2400, 1150, &list);
    EXPECT_EQ(list.size(), 3u);
    EXPECT_TRUE(within_blend_range(pixels));
    const PixelBox got = ink_box(pixels, 2400, 1150);
    EXPECT_LT(got.x0, 20);     // A starts at the pen
    EXPECT_GT(got.x1, 2000);   // H ends two advances and a stem later
}

}  // namespace
}  // namespace lucid
