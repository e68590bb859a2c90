#include <lucid/text/glyph_raster.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "text/stb_truetype.hpp"

#include "support/test_fonts.hpp"

using namespace lucid;

namespace {

struct Box { int x0, y0, x1, y1; };
Box glyph_box(const Font& font, GlyphId g) {
    Box b{};
    stbtt_GetGlyphBox(&font.stb_info(), static_cast<int>(g), &b.x0, &b.y0, &b.x1, &b.y1);
    return b;
}

std::uint8_t subpixel(const GlyphBitmap& b, int x_sub, int y) {
    return b.rgb[static_cast<std::size_t>(y) * b.width * 3 + x_sub];
}

}  // namespace

TEST(GlyphRaster, PaddingColumnsAreEmpty) {
    const Font font = test::load_font(test::dejavu_sans());
    for (char32_t c : {U'W', U'l', U'o', U'j', U'@'}) {
        auto b = rasterize_glyph(font, font.glyph_for(c), 17.5);
        ASSERT_TRUE(b) << b.error().message;
        ASSERT_FALSE(b->empty());
        for (int y = 0; y < b->height; ++y) {
            for (int s = 0; s < 3; ++s) {
                EXPECT_EQ(subpixel(*b, s, y), 0) << "left zero pixel, char " << static_cast<int>(c);
                EXPECT_EQ(subpixel(*b, (b->width - 1) * 3 + s, y), 0) << "right shift room, char " << static_cast<int>(c);
            }
        }
    }
}

TEST(GlyphRaster, BitmapBoxComesFromTheThreeTimesRaster) {
    const Font font = test::load_font(test::dejavu_sans());
    const double size = 13.0;
    const double scale3 = font.scale_for_size(size) * 3;
    for (char32_t c : {U'l', U'H', U'v', U'y', U'.'}) {
        const GlyphId g = font.glyph_for(c);
        const Box box = glyph_box(font, g);
        auto b = rasterize_glyph(font, g, size);
        ASSERT_TRUE(b);
        const int first_subpixel = static_cast<int>(std::floor(box.x0 * scale3));
        const int first_pixel = static_cast<int>(std::floor(first_subpixel / 3.0));
        EXPECT_EQ(b->left, first_pixel - glyph_pad_left_px) << static_cast<int>(c);
        EXPECT_EQ(b->top, static_cast<int>(std::floor(-box.y1 * font.scale_for_size(size))));
    }
}

TEST(GlyphRaster, StemEdgeLandsWhereTheOutlineIs) {
    // The demo placed glyphs at lsb * scale and so drifted up to 1/3 px from
    // the raster. Here the 3x raster's own origin is used: the left edge of
    // 'l' found in the unfiltered coverage matches the outline's x.
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId g = font.glyph_for(U'l');
    for (double size : {9.0, 12.0, 15.5, 24.0, 31.25}) {
        auto b = rasterize_glyph(font, g, size, {RasterMode::lcd_unfiltered});
        ASSERT_TRUE(b);
        const int row = b->height / 2;
        int first = 0;
        while (subpixel(*b, first, row) == 0) ++first;
        const double measured = b->left * 3 + first + (1.0 - subpixel(*b, first, row) / 255.0);
        const double expected = glyph_box(font, g).x0 * font.scale_for_size(size) * 3;
        EXPECT_NEAR(measured, expected, 0.01) << "size " << size;  // subpixels; 8-bit coverage
    }
}

TEST(GlyphRaster, FilledStemInteriorIsFullyCovered) {
    const Font font = test::load_font(test::dejavu_sans());
    auto b = rasterize_glyph(font, font.glyph_for(U'l'), 48);
    ASSERT_TRUE(b);
    const int row = b->height / 2;
    int peak = 0;
    for (int s = 0; s < b->width * 3; ++s) peak = std::max<int>(peak, subpixel(*b, s, row));
    EXPECT_EQ(peak, 255);
}

TEST(GlyphRaster, PixelModeReplicatesOneCoverageIntoRgb) {
    const Font font = test::load_font(test::dejavu_sans());
    auto b = rasterize_glyph(font, font.glyph_for(U'a'), 16, {RasterMode::pixel});
    ASSERT_TRUE(b);
    for (std::size_t i = 0; i < b->rgb.size(); i += 3) {
        EXPECT_EQ(b->rgb[i], b->rgb[i + 1]);
        EXPECT_EQ(b->rgb[i], b->rgb[i + 2]);
    }
}

TEST(GlyphRaster, SpaceHasNoBitmap) {
    const Font font = test::load_font(test::dejavu_sans());
    auto b = rasterize_glyph(font, font.glyph_for(U' '), 16);
    ASSERT_TRUE(b);
    EXPECT_TRUE(b->empty());
}

TEST(GlyphRaster, FinerFlatnessChangesCurvedGlyphsOnly) {
    const Font font = test::load_font(test::dejavu_sans());
    auto coarse_o = rasterize_glyph(font, font.glyph_for(U'o'), 40, {RasterMode::lcd, stb_default_flatness_px});
    auto fine_o = rasterize_glyph(font, font.glyph_for(U'o'), 40, {RasterMode::lcd, 0.01});
    ASSERT_TRUE(coarse_o && fine_o);
    EXPECT_NE(coarse_o->rgb, fine_o->rgb);
    auto coarse_l = rasterize_glyph(font, font.glyph_for(U'l'), 40, {RasterMode::lcd, stb_default_flatness_px});
    auto fine_l = rasterize_glyph(font, font.glyph_for(U'l'), 40, {RasterMode::lcd, 0.01});
    EXPECT_EQ(coarse_l->rgb, fine_l->rgb);  // straight edges: nothing to flatten
}

TEST(GlyphRaster, RejectsBadSizesAndGlyphs) {
    const Font font = test::load_font(test::dejavu_sans());
    for (double size : {0.0, -3.0, std::nan(""), double(INFINITY), 1e6}) {
        auto b = rasterize_glyph(font, 5, size);
        ASSERT_FALSE(b) << size;
        EXPECT_EQ(b.error().code, ErrorCode::invalid_argument);
    }
    auto missing = rasterize_glyph(font, font.glyph_count() + 10, 12);
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("glyph id"), std::string::npos);
    auto flat = rasterize_glyph(font, 5, 12, {RasterMode::lcd, 0.0});
    EXPECT_FALSE(flat);
}

TEST(GlyphRaster, CffOutlinesRasterizeLikeTrueType) {
    // Debian's fonts-urw-base35 (installed by tools/dev.sh) ships CFF fonts.
    const std::string path = "/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "install fonts-urw-base35 for a CFF font";
    const Font font = test::load_font(path);
    auto b = rasterize_glyph(font, font.glyph_for(U'O'), 24);
    ASSERT_TRUE(b) << b.error().message;
    ASSERT_FALSE(b->empty());
    int peak = 0;
    for (std::uint8_t v : b->rgb) peak = std::max<int>(peak, v);
    EXPECT_EQ(peak, 255);  // the ring is thick enough to cover whole subpixels
    for (int y = 0; y < b->height; ++y) EXPECT_EQ(subpixel(*b, 0, y), 0);  // padding holds for CFF too
}

// ---- The vertical axis (displays with stacked subpixels) --------------------

namespace {

// Subpixel row `y_sub` of pixel column x in a vertical raster: r, g, b are
// the pixel's top, middle and bottom thirds.
std::uint8_t stacked(const GlyphBitmap& b, int x, int y_sub) {
    return b.rgb[(static_cast<std::size_t>(y_sub / 3) * b.width + x) * 3 + y_sub % 3];
}

RasterSettings vertical(RasterMode mode) {
    RasterSettings s;
    s.mode = mode;
    s.axis = RasterAxis::vertical;
    return s;
}

double ink(const GlyphBitmap& b) {
    double sum = 0;
    for (std::uint8_t v : b.rgb) sum += v;
    return sum / 255.0;
}

}  // namespace

TEST(GlyphRaster, VerticalPaddingRowsAreEmptyAndColumnsUnpadded) {
    const Font font = test::load_font(test::dejavu_sans());
    for (char32_t c : {U'W', U'l', U'o', U'j', U'@'}) {
        auto b = rasterize_glyph(font, font.glyph_for(c), 17.5, vertical(RasterMode::lcd));
        ASSERT_TRUE(b) << b.error().message;
        ASSERT_FALSE(b->empty());
        for (int x = 0; x < b->width; ++x) {
            for (int s = 0; s < 3; ++s) {
                EXPECT_EQ(stacked(*b, x, s), 0) << "top zero row, char " << static_cast<int>(c);
                EXPECT_EQ(stacked(*b, x, (b->height - 1) * 3 + s), 0) << "bottom shift room, char " << static_cast<int>(c);
            }
        }
        // Sideways the box is the 1x raster's: no padding, ink in the first and last column.
        auto flat = rasterize_glyph(font, font.glyph_for(c), 17.5, vertical(RasterMode::lcd_unfiltered));
        ASSERT_TRUE(flat);
        for (int column : {0, flat->width - 1}) {
            int sum = 0;
            for (int s = 0; s < flat->height * 3; ++s) sum += stacked(*flat, column, s);
            EXPECT_GT(sum, 0) << "column " << column << ", char " << static_cast<int>(c);
        }
    }
}

TEST(GlyphRaster, VerticalRasterPutsTheStemTopWhereTheOutlineIs) {
    // The top of 'l' found in the unfiltered coverage, in thirds of a pixel,
    // is the outline's: the box is aligned to whole pixels, 3 rows each.
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId g = font.glyph_for(U'l');
    for (double size : {9.0, 12.0, 15.5, 24.0, 31.25}) {
        auto b = rasterize_glyph(font, g, size, vertical(RasterMode::lcd_unfiltered));
        ASSERT_TRUE(b);
        // The fullest column, and its coverage in the middle of the stem:
        // a column the stem only partly covers sideways is that full.
        const int middle = b->height * 3 / 2;
        int column = 0;
        for (int x = 0; x < b->width; ++x)
            if (stacked(*b, x, middle) > stacked(*b, column, middle)) column = x;
        const double full = stacked(*b, column, middle);
        ASSERT_GT(full, 100);
        int first = 0;
        while (stacked(*b, column, first) == 0) ++first;
        const double measured = b->top * 3 + first + (1.0 - stacked(*b, column, first) / full);
        const double expected = -glyph_box(font, g).y1 * font.scale_for_size(size) * 3;
        EXPECT_NEAR(measured, expected, 0.02) << "size " << size;  // thirds; 8-bit coverage
        // The stem stands on the baseline: its last covered third ends at row 0.
        int last = b->height * 3 - 1;
        while (stacked(*b, column, last) == 0) --last;
        EXPECT_EQ(b->top * 3 + last + 1, 0) << "size " << size;
    }
}

TEST(GlyphRaster, VerticalRasterHoldsTheSameInkAsTheHorizontalOne) {
    // Both cover the outline's area in thirds of a pixel; the filter keeps it.
    const Font font = test::load_font(test::dejavu("DejaVuSerif.ttf"));
    for (char32_t c : {U'a', U'g', U'W', U'%'}) {
        for (RasterMode mode : {RasterMode::lcd_unfiltered, RasterMode::lcd}) {
            auto across = rasterize_glyph(font, font.glyph_for(c), 21, {mode});
            auto stacked_bitmap = rasterize_glyph(font, font.glyph_for(c), 21, vertical(mode));
            ASSERT_TRUE(across && stacked_bitmap);
            // 8-bit coverage per sample: half a level of 255 each, at most.
            const double samples = static_cast<double>(across->rgb.size() + stacked_bitmap->rgb.size());
            EXPECT_NEAR(ink(*stacked_bitmap), ink(*across), 0.5 / 255 * samples) << static_cast<int>(c);
            EXPECT_GT(ink(*across), 10);
        }
    }
    // Pixel mode has no axis.
    auto a = rasterize_glyph(font, font.glyph_for(U'a'), 16, {RasterMode::pixel});
    auto b = rasterize_glyph(font, font.glyph_for(U'a'), 16, vertical(RasterMode::pixel));
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->rgb, b->rgb);
    EXPECT_EQ(a->width, b->width);
}
