// Text outlines and soft shadows (TextStyle::outline, TextStyle::shadow):
// HUD text that stays legible over a bright sky and a dark sea. They are
// drawn in the same draw call as the text, before it, from halo entries of
// the same atlas (lucid/text/glyph_halo.hpp); GL's pixels equal the CPU
// model's within one level.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/png_io.hpp>
#include <lucid/gfx/shading_model.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"

namespace lucid {
namespace {

constexpr Rgba8 sky{226, 236, 250, 255};
constexpr Rgba8 sea{18, 40, 62, 255};
constexpr Rgba8 white{255, 255, 255, 255};
constexpr int width = 200, height = 60;

class TextHalos : public test::GlTest {
protected:
    Font font_ = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas_;
    GlyphCache cache_{atlas_};

    // A bright top half and a dark bottom half, and white text across both.
    DrawList scene(const TextStyle& style) {
        DrawList list;
        EXPECT_TRUE(list.add_rect(0, 0, width, height / 2.0, sky));
        EXPECT_TRUE(list.add_rect(0, height / 2.0, width, height / 2.0, sea));
        auto line = layout_line(font_, 22.0, decode_utf8("Harbour 42"));
        EXPECT_TRUE(line);
        auto ok = list.add_text(cache_, font_, 22.0, *line, 10.4, 38, style);
        EXPECT_TRUE(ok) << ok.error().message;
        return list;
    }

    static TextStyle white_text() {
        TextStyle style;
        style.color = white;
        return style;
    }

    static std::size_t count_kind(const DrawList& list, InstanceKind kind) {
        std::size_t n = 0;
        for (const Instance& in : list.flattened()) n += in.kind == static_cast<std::uint8_t>(kind);
        return n;
    }
};

TEST_F(TextHalos, OutlineAndShadowAreDrawnBeforeTheGlyphsTheyRing) {
    TextStyle style = white_text();
    style.outline = {{0, 0, 0, 255}, 1.5f};
    style.shadow = {{0, 0, 0, 160}, 2.0f, 1.0f, 2.0f};
    DrawList list = scene(style);
    const auto instances = list.flattened();
    const std::size_t glyphs = count_kind(list, InstanceKind::glyph);
    ASSERT_GT(glyphs, 5u);
    EXPECT_EQ(count_kind(list, InstanceKind::glyph_halo), 2 * glyphs);
    // Background rects, then every shadow, every outline, every glyph.
    ASSERT_EQ(instances.size(), 2 + 3 * glyphs);
    for (std::size_t i = 0; i < glyphs; ++i) {
        const Instance& shadow = instances[2 + i];
        const Instance& outline = instances[2 + glyphs + i];
        const Instance& glyph = instances[2 + 2 * glyphs + i];
        EXPECT_EQ(shadow.flags, flag_halo_soft | flag_linear_shift);  // halos always shift linearly
        EXPECT_EQ(outline.flags, flag_linear_shift);
        EXPECT_EQ(outline.param1, 0.0f);  // the entry holds the halo; no coverage adjustment
        EXPECT_EQ(shadow.param1, 0.0f);
        // The outline rings the glyph exactly: its entry is the glyph's box
        // grown by the margin (one more column right), at the same shift.
        const int m = glyph_halo_margin({HaloShape::outline, 1.5f});
        EXPECT_EQ(outline.x, glyph.x - m);
        EXPECT_EQ(outline.y, glyph.y - m);
        EXPECT_EQ(outline.width, glyph.width + 2 * m + 1);
        EXPECT_EQ(outline.height, glyph.height + 2 * m);
        EXPECT_EQ(outline.param0, glyph.param0);
        EXPECT_FALSE(outline.atlas_x == glyph.atlas_x && outline.atlas_y == glyph.atlas_y);
        // The shadow is the same glyph one pixel right and two down.
        const int ms = glyph_halo_margin({HaloShape::soft, 2.0f});
        EXPECT_EQ(shadow.y + ms, glyph.y + 2);
        EXPECT_DOUBLE_EQ(shadow.x + ms + shadow.param0, glyph.x + glyph.param0 + 1.0);
    }
}

TEST_F(TextHalos, GlyphInstancesAreTheSameWithOrWithoutAHalo) {
    DrawList plain = scene(white_text());
    TextStyle style = white_text();
    style.outline = {{0, 0, 0, 255}, 2.0f};
    DrawList ringed = scene(style);
    std::vector<Instance> a, b;
    for (const Instance& in : plain.flattened()) if (in.kind == 1) a.push_back(in);
    for (const Instance& in : ringed.flattened()) if (in.kind == 1) b.push_back(in);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Instance)), 0);
}

TEST_F(TextHalos, GlMatchesTheCpuModelWithinOneLevel) {
    for (const bool soft : {false, true}) {
        SCOPED_TRACE(soft ? "soft shadow" : "outline");
        TextStyle style = white_text();
        if (soft) {
            style.shadow = {{0, 0, 0, 200}, 1.5f, 1.0f, 1.0f};
        } else {
            style.outline = {{10, 10, 10, 255}, 1.25f};
        }
        DrawList list = scene(style);
        const auto gl = render(list, atlas_, width, height, sky);
        shading::CpuFramebuffer cpu(width, height, sky, BlendSpace::perceptual);
        cpu.draw(list.flattened(), atlas_, list.clips());
        EXPECT_LE(test::max_channel_difference(gl, cpu.rgba()), 1);
        EXPECT_EQ(renderer_->last_frame().draw_calls, 1u);
    }
}

// White text alone is barely darker than the sky anywhere; the outline puts
// pixels far darker than the background around every glyph, over the bright
// sky and over the dark sea alike.
TEST_F(TextHalos, OutlineDarkensThePixelsAroundTheTextOverBrightAndDark) {
    // Pixels of rows [y0, y1) whose green is below `below`.
    const auto darker = [&](const std::vector<std::uint8_t>& rgba, int y0, int y1, int below) {
        int n = 0;
        for (int y = y0; y < y1; ++y) {
            for (int x = 0; x < width; ++x) n += rgba[(static_cast<std::size_t>(y) * width + x) * 4 + 1] < below;
        }
        return n;
    };
    DrawList plain = scene(white_text());
    const auto without = render(plain, atlas_, width, height, sky);
    TextStyle style = white_text();
    style.outline = {{0, 0, 0, 255}, 1.5f};
    DrawList ringed = scene(style);
    const auto with = render(ringed, atlas_, width, height, sky);
    // For a person to look at: the outlined text over both halves.
    EXPECT_TRUE(write_png(::testing::TempDir() + "lucid_text_halo_outline.png", {width, height, with}));
    const int sky_green = sky.g - 100, sea_green = sea.g - 20;
    EXPECT_EQ(darker(without, 0, height / 2, sky_green), 0);
    EXPECT_EQ(darker(without, height / 2, height, sea_green), 0);
    EXPECT_GT(darker(with, 0, height / 2, sky_green), 60);
    EXPECT_GT(darker(with, height / 2, height, sea_green), 60);
    // The glyphs stay on top: full-coverage stems are exactly white.
    int white_pixels = 0;
    for (std::size_t i = 0; i < with.size(); i += 4) white_pixels += with[i] == 255 && with[i + 1] == 255 && with[i + 2] == 255;
    EXPECT_GT(white_pixels, 40);
}

TEST_F(TextHalos, BadHalosAreRejectedByName) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    struct Case {
        TextHalo outline, shadow;
        const char* message;
    } cases[] = {
        {{{0, 0, 0, 255}, 0.0f}, {}, "outline radius"},
        {{{0, 0, 0, 255}, -1.0f}, {}, "outline radius"},
        {{{0, 0, 0, 255}, nan}, {}, "outline radius"},
        {{{0, 0, 0, 255}, 9.0f}, {}, "outline radius"},
        {{}, {{0, 0, 0, 255}, 2.0f, nan, 0.0f}, "shadow offset"},
        {{}, {{0, 0, 0, 255}, 2.0f, 0.0f, inf}, "shadow offset"},
        {{}, {{0, 0, 0, 255}, 2.0f, 65.0f, 0.0f}, "shadow offset"},
    };
    auto line = layout_line(font_, 14.0, decode_utf8("x"));
    ASSERT_TRUE(line);
    for (const Case& c : cases) {
        TextStyle style;
        style.outline = c.outline;
        style.shadow = c.shadow;
        DrawList list;
        auto ok = list.add_text(cache_, font_, 14.0, *line, 0, 10, style);
        ASSERT_FALSE(ok) << c.message;
        EXPECT_EQ(ok.error().code, ErrorCode::invalid_argument);
        EXPECT_NE(ok.error().message.find(c.message), std::string::npos) << ok.error().message;
        EXPECT_TRUE(list.flattened().empty());  // nothing half-drawn
    }
    // A transparent halo is no halo, whatever its radius.
    TextStyle off;
    off.outline = {{0, 0, 0, 0}, nan};
    DrawList list;
    EXPECT_TRUE(list.add_text(cache_, font_, 14.0, *line, 0, 10, off));
    EXPECT_EQ(count_kind(list, InstanceKind::glyph_halo), 0u);
}

}  // namespace
}  // namespace lucid
