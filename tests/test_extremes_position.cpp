// Issue #6, stability at the extremes: positions. Text far out in a
// document, scrolled into view, must look exactly like the same text drawn
// near the origin; and the smallest and largest framebuffers GL allows must
// show text where it was put.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>

namespace lucid {
namespace {

constexpr Rgba8 ink{20, 20, 30, 255};
constexpr Rgba8 paper{250, 250, 245, 255};
constexpr double screen_x = 7.3;   // where every scrolled case lands
constexpr double screen_y = 20.0;  // baseline (add_text) or box top (add_text_layout)

// A document offset and the scroll that brings it to `on_screen`, both in
// double as a scrolling view computes them: offset - scroll is exact
// (Sterbenz), so the only error left is the rounding of `scroll` itself,
// half an ulp of the offset (6e-8 px at 1e9).
double scrolled_origin(double offset, double on_screen) {
    const double scroll = offset - on_screen;
    return offset - scroll;
}

double ulp(double v) { return std::nextafter(std::fabs(v), INFINITY) - std::fabs(v); }

std::size_t differing_pixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4) {
        n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2] || a[i + 3] != b[i + 3];
    }
    return n;
}

std::size_t inked_pixels(const std::vector<std::uint8_t>& rgba, Rgba8 background) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        n += rgba[i] != background.r || rgba[i + 1] != background.g || rgba[i + 2] != background.b;
    }
    return n;
}

class ExtremesPosition : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        GLint texture = 0, renderbuffer = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
        max_target_side_ = std::min(texture, renderbuffer);
    }

    // The glyph instances of one line "Wavy lines 0.37 AV" with its origin at (x, baseline).
    struct Line {
        GlyphAtlas atlas;
        std::vector<Instance> instances;
    };
    Line line_list(double x, double baseline) {
        Line out;
        GlyphCache cache(out.atlas);
        DrawList list;
        auto line = layout_line(font_, 14.5, decode_utf8("Wavy lines 0.37 AV"));
        EXPECT_TRUE(line);
        TextStyle style;
        style.color = ink;
        auto ok = list.add_text(cache, font_, 14.5, *line, x, baseline, style);
        EXPECT_TRUE(ok) << ok.error().message;
        EXPECT_EQ(list.size(), 15u);  // every glyph but the three spaces
        out.instances = list.flattened();
        return out;
    }
    std::vector<std::uint8_t> render_list(Line& line) {
        auto target = RenderTarget::create(160, 32, BlendSpace::perceptual);
        EXPECT_TRUE(target);
        target->bind();
        target->clear(paper);
        auto ok = renderer_->render(line.instances, line.atlas, {160, 32});
        EXPECT_TRUE(ok) << ok.error().message;
        return target->read_rgba();
    }

    // Four wrapped, centred lines with the layout's top-left at (x, y).
    std::vector<std::uint8_t> layout_at(double x, double y) {
        auto fonts = FontFallback::create({&font_});
        EXPECT_TRUE(fonts);
        TextLayoutOptions options;
        options.max_width = 120;
        options.align = TextAlign::center;
        options.line_height = 19;  // whole: every baseline has the same fraction
        auto layout = layout_text(*fonts, "Wavy lines, 0.37 px apart, AV{}@ and more", 14.5, options);
        EXPECT_TRUE(layout);
        EXPECT_EQ(layout->lines.size(), 4u);
        // Baselines snap with floor(y + 0.5); a fraction near .5 would let a
        // 1e-7 px error pick the other row, which is correct but not the point here.
        const double fraction = (y + layout->lines[0].baseline) - std::floor(y + layout->lines[0].baseline);
        EXPECT_GT(std::fabs(fraction - 0.5), 1e-3);
        GlyphAtlas atlas;
        GlyphCache cache(atlas);
        DrawList list;
        TextStyle style;
        style.color = ink;
        auto ok = list.add_text_layout(cache, *fonts, 14.5, *layout, x, y, style);
        EXPECT_TRUE(ok) << ok.error().message;
        return render(list, atlas, 140, 80, paper);
    }

    const Font font_ = test::load_font(test::dejavu_sans());
    int max_target_side_ = 0;
};

TEST_F(ExtremesPosition, ScrolledLineLandingOnAnExactFractionMatchesTheDirectLineExactly) {
    // 7.25 survives every magnitude here (1e9 + 7.25 needs 32 of double's 53
    // bits), so offset - scroll is exactly 7.25: bit-identical instances.
    auto direct_list = line_list(7.25, screen_y);
    const auto direct = render_list(direct_list);
    ASSERT_GT(inked_pixels(direct, paper), 300u);
    for (double offset : {1e6, 1e9, -1e9}) {
        SCOPED_TRACE(offset);
        const double x = scrolled_origin(offset, 7.25), y = scrolled_origin(offset, screen_y);
        ASSERT_EQ(x, 7.25);
        auto far_list = line_list(x, y);
        EXPECT_EQ(std::memcmp(far_list.instances.data(), direct_list.instances.data(),
                              direct_list.instances.size() * sizeof(Instance)), 0);
        EXPECT_EQ(test::max_channel_difference(render_list(far_list), direct), 0);
    }
}

TEST_F(ExtremesPosition, ScrolledLineFarInTheDocumentMatchesTheSameLineNearTheOrigin) {
    // 7.3 is not: the scroll (offset - 7.3) rounds to its ulp, 1.2e-7 px at
    // 1e9, so the text really lands up to 6e-8 px off 7.3. At 1e6 that is
    // 1e-10 px, below the float shift's resolution (3e-8 at 0.3): identical
    // instances. At 1e9 the shifts differ by 1-2 float ulps (6e-8). A shift
    // of 0.3 px is 0.9 subpixel, so an interpolated coverage sits exactly on
    // a half level wherever neighbours differ by an odd multiple of 5
    // levels, and any change breaks that tie the other way: 1 level, in 9
    // of ~400 inked pixels (measured; the CPU model shows the same, 12
    // channels). Allowed: 1 level, in at most 5% of the inked pixels.
    auto direct_list = line_list(screen_x, screen_y);
    const auto direct = render_list(direct_list);
    ASSERT_GT(inked_pixels(direct, paper), 300u);
    for (double offset : {1e6, 1e9, -1e9}) {
        SCOPED_TRACE(offset);
        const double x = scrolled_origin(offset, screen_x), y = scrolled_origin(offset, screen_y);
        EXPECT_LE(std::fabs(x - screen_x), 0.5 * ulp(offset));
        EXPECT_EQ(y, screen_y);  // whole numbers are exact
        auto far_list = line_list(x, y);
        ASSERT_EQ(far_list.instances.size(), direct_list.instances.size());
        for (std::size_t i = 0; i < far_list.instances.size(); ++i) {
            const Instance &a = far_list.instances[i], &b = direct_list.instances[i];
            EXPECT_EQ(a.x, b.x) << i;  // the same whole pixel, never the neighbour
            EXPECT_EQ(a.y, b.y) << i;
            EXPECT_NEAR(a.param0, b.param0, 0.5 * ulp(offset) + 1e-7) << i;  // + float rounding of the shift
        }
        const auto far = render_list(far_list);
        if (std::fabs(offset) <= 1e6) {
            EXPECT_EQ(test::max_channel_difference(far, direct), 0);
        } else {
            EXPECT_LE(test::max_channel_difference(far, direct), 1);
            EXPECT_LE(differing_pixels(far, direct), inked_pixels(direct, paper) / 20);
            RecordProperty("differing_pixels_" + std::to_string(offset), static_cast<int>(differing_pixels(far, direct)));
        }
    }
}

TEST_F(ExtremesPosition, ScrolledMultiLineLayoutFarInTheDocumentMatchesItNearTheOrigin) {
    const auto direct = layout_at(7.25, screen_y);
    ASSERT_GT(inked_pixels(direct, paper), 600u);
    const auto direct_7_3 = layout_at(screen_x, screen_y);
    for (double offset : {1e6, 1e9, -1e9}) {
        SCOPED_TRACE(offset);
        const auto far = layout_at(scrolled_origin(offset, 7.25), scrolled_origin(offset, screen_y));
        EXPECT_EQ(test::max_channel_difference(far, direct), 0);  // exact, as for one line
        const auto far_7_3 = layout_at(scrolled_origin(offset, screen_x), scrolled_origin(offset, screen_y));
        EXPECT_LE(test::max_channel_difference(far_7_3, direct_7_3), std::fabs(offset) <= 1e6 ? 0 : 1);
        EXPECT_LE(differing_pixels(far_7_3, direct_7_3), inked_pixels(direct_7_3, paper) / 20);
        RecordProperty("differing_pixels_" + std::to_string(offset), static_cast<int>(differing_pixels(far_7_3, direct_7_3)));
    }
    RecordProperty("inked_pixels", static_cast<int>(inked_pixels(direct_7_3, paper)));
}

TEST_F(ExtremesPosition, UnscrolledTextFarOffEveryTargetIsSkippedWithoutError) {
    // Beyond 2^24 px a float cannot hold whole pixels; such glyphs are on no
    // framebuffer (16384 px at most), so DrawList drops them (draw_list.cpp).
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font_, 14.5, U"far away");
    ASSERT_TRUE(line);
    for (double at : {1e9, -1e9, 1e300, -1e300}) {
        EXPECT_TRUE(list.add_text(cache, font_, 14.5, *line, at, 20, {})) << at;
        EXPECT_TRUE(list.add_text(cache, font_, 14.5, *line, 10, at, {})) << at;
    }
    EXPECT_EQ(list.size(), 0u);
    const auto pixels = render(list, atlas, 8, 8, paper);
    EXPECT_EQ(inked_pixels(pixels, paper), 0u);
}

TEST_F(ExtremesPosition, OneByOneTargetShowsTheStemOverItsOnlyPixel) {
    // H's left stem at 64 px spans about x = [-2.7, 3.5] with the pen at -9,
    // and rows [-26, 20] with the baseline at 20: pixel (0, 0) is deep inside.
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font_, 64, U"H");
    ASSERT_TRUE(line);
    TextStyle style;
    style.color = ink;
    ASSERT_TRUE(list.add_text(cache, font_, 64, *line, -9, 20, style));
    const auto pixels = render(list, atlas, 1, 1, paper);
    ASSERT_EQ(pixels.size(), 4u);
    EXPECT_EQ(pixels[0], ink.r);  // full coverage: exactly the text colour
    EXPECT_EQ(pixels[1], ink.g);
    EXPECT_EQ(pixels[2], ink.b);
    EXPECT_EQ(pixels[3], 255);
    // Beside the stem, the one pixel stays the background.
    DrawList beside;
    ASSERT_TRUE(beside.add_text(cache, font_, 64, *line, 4, 20, style));
    const auto empty = render(beside, atlas, 1, 1, paper);
    EXPECT_EQ(inked_pixels(empty, paper), 0u);
}

// The same line near the left edge, in the middle and at the right edge of
// the widest target renders the same pixels at each place, and the whole
// frame matches the CPU model.
TEST_F(ExtremesPosition, WidestTargetShowsTextAtItsLeftMiddleAndRightEdges) {
    const int width = std::min(16384, max_target_side_), height = 24;
    ASSERT_GE(width, 4096) << "GL_MAX_TEXTURE_SIZE is only " << max_target_side_;
    RecordProperty("width", width);
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font_, 14.5, U"AVxy");
    ASSERT_TRUE(line);
    TextStyle style;
    style.color = ink;
    const double span = std::ceil(line->advance) + 2;
    const double pens[] = {1.3, width / 2 + 0.3, width - span + 0.3};
    for (double pen : pens) ASSERT_TRUE(list.add_text(cache, font_, 14.5, *line, pen, 17, style));
    const auto gl = render(list, atlas, width, height, paper);
    shading::CpuFramebuffer cpu(width, height, paper, BlendSpace::perceptual);
    cpu.draw(list.flattened(), atlas, list.clips());
    EXPECT_LE(test::max_channel_difference(gl, cpu.rgba()), 1);
    // Every copy shows the same pixels as the first: no precision is lost
    // at x = 16383 (floats hold whole pixels exactly up to 2^24).
    const auto crop = [&](double pen) {
        std::vector<std::uint8_t> out;
        const int x0 = static_cast<int>(std::floor(pen)) - 1;
        for (int y = 0; y < height; ++y) {
            for (int x = x0; x < x0 + static_cast<int>(span); ++x) {
                for (int c = 0; c < 4; ++c) {
                    out.push_back(gl[(static_cast<std::size_t>(y) * width + x) * 4 + c]);
                }
            }
        }
        return out;
    };
    const auto first = crop(pens[0]);
    EXPECT_GT(inked_pixels(first, paper), 100u);
    EXPECT_EQ(test::max_channel_difference(crop(pens[1]), first), 0);
    EXPECT_EQ(test::max_channel_difference(crop(pens[2]), first), 0);
    // Nothing else was drawn.
    EXPECT_EQ(inked_pixels(gl, paper), 3 * inked_pixels(first, paper));
}

TEST_F(ExtremesPosition, TallestTargetShowsTextAtItsTopAndBottomRows) {
    const int width = 48, height = std::min(16384, max_target_side_);
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font_, 14.5, U"Hg");
    ASSERT_TRUE(line);
    TextStyle style;
    style.color = ink;
    ASSERT_TRUE(list.add_text(cache, font_, 14.5, *line, 2.6, 14, style));
    ASSERT_TRUE(list.add_text(cache, font_, 14.5, *line, 2.6, height - 6, style));
    const auto gl = render(list, atlas, width, height, paper);
    const auto rows = [&](int y0, int y1) {
        return std::vector<std::uint8_t>(gl.begin() + static_cast<std::ptrdiff_t>(y0) * width * 4,
                                         gl.begin() + static_cast<std::ptrdiff_t>(y1) * width * 4);
    };
    const auto top = rows(0, 20), bottom = rows(height - 20, height);
    EXPECT_GT(inked_pixels(top, paper), 60u);
    EXPECT_EQ(test::max_channel_difference(top, bottom), 0);  // baseline on row 14 of both 20-row bands
    EXPECT_EQ(inked_pixels(gl, paper), 2 * inked_pixels(top, paper));
}

}  // namespace
}  // namespace lucid
