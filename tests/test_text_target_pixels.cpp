// The text target's pixels (lucid/gfx/subpixel_order.hpp), read back from
// the GL path: what each stripe order puts in which channel, the shift
// down stacked stripes, and the grayscale fallback.
#include <gtest/gtest.h>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>

#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"

using namespace lucid;

namespace {

constexpr int width = 64, height = 28;

class TextTargetPixels : public test::GlTest {
protected:
    std::vector<std::uint8_t> draw(const TextTarget& target, double baseline, Rgba8 fg, Rgba8 bg,
                                   TextRender render = TextRender::subpixel) {
        DrawList list;
        list.set_text_target(target);
        auto line = layout_line(font_, 15, decode_utf8("Ravg"));
        EXPECT_TRUE(line);
        TextStyle style;
        style.color = fg;
        style.render = render;
        auto ok = list.add_text(cache_, font_, 15, *line, 4.3, baseline, style);
        EXPECT_TRUE(ok) << ok.error().message;
        return render_list(list, bg);
    }
    std::vector<std::uint8_t> render_list(DrawList& list, Rgba8 bg) { return render(list, atlas_, width, height, bg); }

    Font font_ = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas_;
    GlyphCache cache_{atlas_};
};

// Every pixel's red and blue exchanged.
void expect_red_and_blue_swapped(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    ASSERT_EQ(a.size(), b.size());
    int coloured = 0;
    for (std::size_t i = 0; i < a.size(); i += 4) {
        ASSERT_EQ(b[i], a[i + 2]) << "pixel " << i / 4;
        ASSERT_EQ(b[i + 1], a[i + 1]) << "pixel " << i / 4;
        ASSERT_EQ(b[i + 2], a[i]) << "pixel " << i / 4;
        coloured += a[i] != a[i + 2];
    }
    EXPECT_GT(coloured, 20);  // subpixel edges: the two orders do differ
}

}  // namespace

TEST_F(TextTargetPixels, BgrIsRgbWithRedAndBlueExchanged) {
    // Grey on grey: each channel blends its own stripe's coverage with the
    // same colours, so the orders differ by exactly the exchange.
    const Rgba8 fg{32, 32, 32, 255}, bg{224, 224, 224, 255};
    expect_red_and_blue_swapped(draw({}, 20, fg, bg), draw({SubpixelOrder::bgr}, 20, fg, bg));
    expect_red_and_blue_swapped(draw({SubpixelOrder::vrgb}, 20.4, fg, bg), draw({SubpixelOrder::vbgr}, 20.4, fg, bg));
}

TEST_F(TextTargetPixels, StackedStripesRunDownTheColumnAndAThirdMovesOneStripe) {
    const Rgba8 black{0, 0, 0, 255}, white{255, 255, 255, 255};
    const auto a = draw({SubpixelOrder::vrgb}, 20, black, white);
    const auto b = draw({SubpixelOrder::vrgb}, 20 + 1.0 / 3.0, black, white);
    // Stripe s of column x: row s / 3, channel s % 3 (red on top).
    const auto stripe = [](const std::vector<std::uint8_t>& img, int x, int s) {
        return int{img[(static_cast<std::size_t>(s / 3) * width + x) * 4 + s % 3]};
    };
    int inked = 0;
    for (int x = 0; x < width; ++x) {
        for (int s = 0; s + 1 < 3 * height; ++s) {
            EXPECT_NEAR(stripe(b, x, s + 1), stripe(a, x, s), 1) << x << "," << s;  // the shift in float
            inked += stripe(a, x, s) < 128;
        }
    }
    EXPECT_GT(inked, 100);
    // Across a row of a stacked raster the channels agree where a column is
    // evenly covered top to bottom: the colour runs vertically. A stem of
    // 'R' is such a column; the same stem on RGB has coloured edges sideways.
    int vertical_fringes = 0, horizontal_fringes = 0;
    const auto rgb = draw({}, 20, black, white);
    for (std::size_t i = 0; i < a.size(); i += 4) {
        vertical_fringes += a[i] != a[i + 2];
        horizontal_fringes += rgb[i] != rgb[i + 2];
    }
    EXPECT_GT(vertical_fringes, 0);
    EXPECT_GT(horizontal_fringes, 0);
}

TEST_F(TextTargetPixels, TargetsWithoutSubpixelsDrawGreyPixelsAsGrayscaleDoes) {
    const Rgba8 fg{20, 60, 200, 255}, bg{250, 240, 220, 255};
    const auto asked = draw({}, 20, fg, bg, TextRender::grayscale);
    for (const TextTarget& t : {TextTarget{SubpixelOrder::none}, TextTarget{SubpixelOrder::unknown},
                                TextTarget{SubpixelOrder::rgb, false}, TextTarget{SubpixelOrder::vrgb, true, true}}) {
        EXPECT_EQ(draw(t, 20, fg, bg), asked) << subpixel_order_name(t.order);
    }
    // One coverage per pixel: black on white comes out grey.
    const auto grey = draw({SubpixelOrder::none}, 20, {0, 0, 0, 255}, {255, 255, 255, 255});
    int inked = 0;
    for (std::size_t i = 0; i < grey.size(); i += 4) {
        ASSERT_EQ(grey[i], grey[i + 1]);
        ASSERT_EQ(grey[i], grey[i + 2]);
        inked += grey[i] < 128;
    }
    EXPECT_GT(inked, 20);
}
