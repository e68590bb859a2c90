// BlendSpace::gamma22 (issue #6): colours decoded with pow(c, 2.2) in the
// shaders, blended in linear light by an sRGB target whose own curve stays
// exact. GL pixels against the CPU model, against the exact reference of the
// same blend, and the distortion of flat dark shades it exists to show.
#include <gtest/gtest.h>

#include <cmath>

#include <lucid/gfx/color.hpp>
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/gfx/shading_model.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"

namespace lucid {
namespace {

TEST(Gamma22, DecodeForBlendUsesEachSpacesCurve) {
    for (double c : {0.0, 0.02, 0.04045, 0.3, 0.5, 1.0}) {
        EXPECT_EQ(decode_for_blend(c, BlendSpace::perceptual), c);
        EXPECT_EQ(decode_for_blend(c, BlendSpace::linear_light), srgb_to_linear(c));
        EXPECT_EQ(decode_for_blend(c, BlendSpace::gamma22), std::pow(c, 2.2));
    }
    EXPECT_FALSE(blends_in_linear_light(BlendSpace::perceptual));
    EXPECT_TRUE(blends_in_linear_light(BlendSpace::linear_light));
    EXPECT_TRUE(blends_in_linear_light(BlendSpace::gamma22));
}

class Gamma22Gl : public test::GlTest {};

// A w x h RGBA icon: a red ramp over constant green and blue, alpha rising.
std::vector<std::uint8_t> icon_pixels(int w, int h) {
    std::vector<std::uint8_t> icon(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t i = 0; i < icon.size(); i += 4) {
        icon[i] = static_cast<std::uint8_t>(i * 5);
        icon[i + 1] = 90;
        icon[i + 2] = 200;
        icon[i + 3] = static_cast<std::uint8_t>(60 + i);
    }
    return icon;
}

TEST_F(Gamma22Gl, OpaqueGreysComeOutAsTheExactEncodeOfPow22) {
    DrawList list;
    for (int v = 0; v < 256; ++v) {
        const auto g = static_cast<std::uint8_t>(v);
        ASSERT_TRUE(list.add_rect(v, 0, 1, 2, Rgba8{g, g, g, 255}));
    }
    GlyphAtlas atlas;
    const auto pow22 = render(list, atlas, 256, 2, {0, 0, 0, 255}, BlendSpace::gamma22);
    const auto exact = render(list, atlas, 256, 2, {0, 0, 0, 255}, BlendSpace::linear_light);
    int worst_shortcut = 0;
    for (int v = 0; v < 256; ++v) {
        const double expected = 255.0 * linear_to_srgb(std::pow(v / 255.0, 2.2));
        EXPECT_NEAR(pow22[static_cast<std::size_t>(v) * 4], expected, 1.0) << v;
        EXPECT_NEAR(exact[static_cast<std::size_t>(v) * 4], v, 1.0) << v;
        worst_shortcut = std::max(worst_shortcut, std::abs(int{pow22[static_cast<std::size_t>(v) * 4]} - v));
    }
    // The shortcut's mismatch with the target's curve: dark shades come out darker (level 15 -> 6).
    EXPECT_GE(worst_shortcut, 8);
    EXPECT_LT(pow22[15 * 4], 15);
}

TEST_F(Gamma22Gl, TextRectsAndImagesMatchTheShadingModel) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    ImageAtlas images;
    auto entry = images.insert(8, 6, icon_pixels(8, 6));
    ASSERT_TRUE(entry) << entry.error().message;
    auto line = layout_line(font, 15, U"Hamburgefonstiv");
    ASSERT_TRUE(line);
    DrawList list;
    ASSERT_TRUE(list.add_rect(2.5, 3, 40, 10, Rgba8{30, 140, 255, 160}));
    ASSERT_TRUE(list.add_image(50, 2, 8, 6, *entry, {255, 200, 120, 255}));
    TextStyle style;
    style.color = {200, 30, 60, 255};
    ASSERT_TRUE(list.add_text(cache, font, 15, *line, 3.37, 24, style));
    constexpr int w = 130, h = 30;
    constexpr Rgba8 bg{120, 40, 30, 255};
    const auto gpu = render(list, atlas, w, h, bg, BlendSpace::gamma22, &images);
    shading::CpuFramebuffer cpu(w, h, bg, BlendSpace::gamma22);
    cpu.draw(list.flattened(), atlas, list.clips(), &images);
    EXPECT_LE(test::max_channel_difference(gpu, cpu.rgba()), 1);
    // And the two spaces really differ (the test would pass vacuously otherwise).
    shading::CpuFramebuffer exact(w, h, bg, BlendSpace::linear_light);
    exact.draw(list.flattened(), atlas, list.clips(), &images);
    EXPECT_GE(test::max_channel_difference(gpu, exact.rgba()), 3);
}

// Each blend space has its own program, its decode a constant of it: one
// renderer switching between them frame by frame draws each as the shading
// model does, and the first space again as it did the first time.
TEST_F(Gamma22Gl, OneRendererDrawsEverySpaceInTurn) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    ImageAtlas images;
    auto entry = images.insert(4, 4, icon_pixels(4, 4));
    ASSERT_TRUE(entry) << entry.error().message;
    auto line = layout_line(font, 13, U"Wavy 0.1");
    ASSERT_TRUE(line);
    DrawList list;
    ASSERT_TRUE(list.add_rect(1, 2, 30, 9, Rgba8{30, 140, 255, 160}));
    ASSERT_TRUE(list.add_image(34, 3, 4, 4, *entry));  // its own size: the CPU model samples nearest
    ASSERT_TRUE(list.add_text(cache, font, 13, *line, 2.6, 22, TextStyle{}));
    constexpr int w = 70, h = 28;
    constexpr Rgba8 bg{235, 230, 220, 255};
    std::vector<std::uint8_t> first;
    for (BlendSpace space : {BlendSpace::perceptual, BlendSpace::gamma22, BlendSpace::linear_light, BlendSpace::perceptual}) {
        SCOPED_TRACE(static_cast<int>(space));
        const auto gpu = render(list, atlas, w, h, bg, space, &images);
        shading::CpuFramebuffer cpu(w, h, bg, space);
        cpu.draw(list.flattened(), atlas, list.clips(), &images);
        EXPECT_LE(test::max_channel_difference(gpu, cpu.rgba()), 1);
        if (first.empty()) {
            first = gpu;
        } else if (space == BlendSpace::perceptual) {
            EXPECT_EQ(gpu, first);
        }
    }
}

TEST_F(Gamma22Gl, TextIsCloseToTheExactReferenceOfTheSameBlend) {
    auto font = report::open_corpus_font(report::corpus_fonts[0], LUCID_DEJAVU_DIR, LUCID_LIBERATION_DIR);
    ASSERT_TRUE(font) << font.error().message;
    auto gl = HeadlessSession::create();
    ASSERT_TRUE(gl) << gl.error().message;
    for (const report::ColourCase& colours : report::colour_cases) {
        report::LineCase c;
        c.font = &*font;
        c.size_px = 16;
        c.pen_x = report::line_margin_px + 0.37;
        c.text = decode_utf8("Hamburgefonstiv AVA 0.1");
        c.foreground = colours.foreground;
        c.background = colours.background;
        c.blend = BlendSpace::gamma22;
        auto m = report::measure_line(**gl, c);
        ASSERT_TRUE(m) << m.error().message;
        // The same bound test_accuracy holds for one line of the default path.
        EXPECT_LT(m->stats.mean_abs, report::max_line_mean_error) << colours.name;
    }
}

TEST_F(Gamma22Gl, ABlendSpaceOutsideTheEnumIsRejected) {
    DrawList list;
    ASSERT_TRUE(list.add_rect(0, 0, 4, 4, Rgba8{1, 2, 3, 255}));
    GlyphAtlas atlas;
    auto ok = renderer_->render(list, atlas, {8, 8, static_cast<BlendSpace>(7)});
    ASSERT_FALSE(ok);
    EXPECT_EQ(ok.error().code, ErrorCode::invalid_argument);
    EXPECT_NE(ok.error().message.find("blend space"), std::string::npos);
}

TEST(Gamma22Reference, DecodesTheForegroundWithPowAndEncodesExactly) {
    namespace ref = lucid::reference;
    const ref::ReferenceColor fg{0.3, 0.6, 0.9, 1}, bg{0.2, 0.1, 0.05, 1};
    const auto px = ref::blend_pixel(fg, bg, ref::ReferenceBlend::gamma22, {1.0, 0.5, 0.0});
    EXPECT_NEAR(px[0], ref::linear_to_srgb(std::pow(0.3, 2.2)), 1e-12);
    EXPECT_NEAR(px[1], ref::linear_to_srgb(0.5 * std::pow(0.6, 2.2) + 0.5 * ref::srgb_to_linear(0.1)), 1e-12);
    EXPECT_NEAR(px[2], 0.05, 1e-12);  // no coverage: the background, round-tripped exactly
    EXPECT_EQ(report::to_reference_blend(BlendSpace::gamma22), ref::ReferenceBlend::gamma22);
}

}  // namespace
}  // namespace lucid
