// The text target (lucid/gfx/subpixel_order.hpp): the display's stripe
// order read from fontconfig, and how DrawList draws text for each target,
// down to the instances it makes. No GL: tests/test_text_target_pixels.cpp
// checks the pixels.
#include <lucid/gfx/subpixel_order.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/glyph_atlas.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>

#include "support/test_fonts.hpp"

using namespace lucid;

namespace {

// A fontconfig file of its own that sets (or, with no value, leaves) rgba.
class FontconfigFile {
public:
    explicit FontconfigFile(const std::string& body) {
        path_ = std::filesystem::temp_directory_path() /
                ("lucid-fontconfig-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                 std::to_string(counter_++) + ".conf");
        std::ofstream out(path_);
        out << "<?xml version=\"1.0\"?>\n<!DOCTYPE fontconfig SYSTEM \"urn:fontconfig:fonts.dtd\">\n<fontconfig>\n"
            << body << "</fontconfig>\n";
    }
    ~FontconfigFile() { std::filesystem::remove(path_); }
    const char* path() const { return path_.c_str(); }

private:
    std::filesystem::path path_;
    static inline int counter_ = 0;
};

std::string rgba_rule(const char* value) {
    return std::string("<match target=\"pattern\"><edit name=\"rgba\" mode=\"assign\"><const>") + value +
           "</const></edit></match>\n";
}

}  // namespace

TEST(SubpixelOrder, NamesRoundTripAndUnknownWordsAreRefused) {
    for (SubpixelOrder o : {SubpixelOrder::rgb, SubpixelOrder::bgr, SubpixelOrder::vrgb, SubpixelOrder::vbgr,
                            SubpixelOrder::none, SubpixelOrder::unknown}) {
        const auto back = parse_subpixel_order(subpixel_order_name(o));
        ASSERT_TRUE(back);
        EXPECT_EQ(*back, o);
    }
    EXPECT_EQ(subpixel_order_name(SubpixelOrder::vbgr), "vbgr");
    EXPECT_FALSE(parse_subpixel_order("RGB"));
    EXPECT_FALSE(parse_subpixel_order(""));
    EXPECT_FALSE(parse_subpixel_order("grb"));
    EXPECT_EQ(subpixel_order_name(static_cast<SubpixelOrder>(77)), "unknown");
}

TEST(SubpixelOrder, FontconfigsRgbaIsTheSystemsOrder) {
    const std::pair<const char*, SubpixelOrder> cases[] = {
        {"rgb", SubpixelOrder::rgb},   {"bgr", SubpixelOrder::bgr},   {"vrgb", SubpixelOrder::vrgb},
        {"vbgr", SubpixelOrder::vbgr}, {"none", SubpixelOrder::none}, {"unknown", SubpixelOrder::unknown},
    };
    for (const auto& [value, order] : cases) {
        const FontconfigFile file(rgba_rule(value));
        EXPECT_EQ(system_subpixel_order(file.path()), order) << value;
    }
    // A configuration that says nothing, one that does not parse, and a
    // file that is not there: unknown, never a guess.
    EXPECT_EQ(system_subpixel_order(FontconfigFile("").path()), SubpixelOrder::unknown);
    EXPECT_EQ(system_subpixel_order(FontconfigFile("<match><edit name=").path()), SubpixelOrder::unknown);
    EXPECT_EQ(system_subpixel_order("/nonexistent/lucid/fonts.conf"), SubpixelOrder::unknown);
    // The system's own configuration answers too, whatever it says.
    const SubpixelOrder system = system_subpixel_order();
    EXPECT_TRUE(parse_subpixel_order(subpixel_order_name(system)));
}

TEST(TextTarget, SubpixelTextIsPossibleOnlyOnStripedOpaqueUntransformedTargets) {
    EXPECT_TRUE(subpixel_text_possible({}));
    for (SubpixelOrder o : {SubpixelOrder::rgb, SubpixelOrder::bgr, SubpixelOrder::vrgb, SubpixelOrder::vbgr}) {
        EXPECT_TRUE(subpixel_text_possible({o}));
        EXPECT_FALSE(subpixel_text_possible({o, false}));
        EXPECT_FALSE(subpixel_text_possible({o, true, true}));
    }
    EXPECT_FALSE(subpixel_text_possible({SubpixelOrder::none}));
    EXPECT_FALSE(subpixel_text_possible({SubpixelOrder::unknown}));
    EXPECT_FALSE(subpixel_text_possible({static_cast<SubpixelOrder>(9)}));
}

TEST(TextTarget, StyleOnTargetPicksRenderFilterAndAxis) {
    DrawList list;
    const TextStyle subpixel{};
    // The default target: as asked.
    TextStyle drawn = list.style_on_target(subpixel);
    EXPECT_EQ(drawn.render, TextRender::subpixel);
    EXPECT_EQ(drawn.raster.mode, RasterMode::lcd);
    EXPECT_EQ(drawn.raster.axis, RasterAxis::horizontal);
    // Grayscale is rasterized unfiltered, on any target; pixel mode stays.
    TextStyle gray;
    gray.render = TextRender::grayscale;
    gray.raster.mode = RasterMode::lcd_light;
    EXPECT_EQ(list.style_on_target(gray).raster.mode, RasterMode::lcd_unfiltered);
    gray.raster.mode = RasterMode::pixel;
    EXPECT_EQ(list.style_on_target(gray).raster.mode, RasterMode::pixel);
    // Stacked stripes: a vertical raster, the filter kept.
    list.set_text_target({SubpixelOrder::vbgr});
    drawn = list.style_on_target(subpixel);
    EXPECT_EQ(drawn.render, TextRender::subpixel);
    EXPECT_EQ(drawn.raster.mode, RasterMode::lcd);
    EXPECT_EQ(drawn.raster.axis, RasterAxis::vertical);
    EXPECT_TRUE(list.stacks_text(subpixel));
    EXPECT_FALSE(list.stacks_text(gray));  // grayscale is never stacked
    // Every target where subpixel text cannot be right: grayscale, as if asked for.
    for (const TextTarget& t : {TextTarget{SubpixelOrder::none}, TextTarget{SubpixelOrder::unknown},
                                TextTarget{SubpixelOrder::rgb, false}, TextTarget{SubpixelOrder::vrgb, true, true}}) {
        list.set_text_target(t);
        for (TextRender asked : {TextRender::subpixel, TextRender::single_alpha}) {
            TextStyle s;
            s.render = asked;
            drawn = list.style_on_target(s);
            EXPECT_EQ(drawn.render, TextRender::grayscale);
            EXPECT_EQ(drawn.raster.mode, RasterMode::lcd_unfiltered);
            EXPECT_EQ(drawn.raster.axis, RasterAxis::horizontal);
        }
    }
}

class TextTargetInstances : public ::testing::Test {
protected:
    // One line's glyph instances for `target` at (pen_x, baseline).
    std::vector<Instance> glyphs(const TextTarget& target, double pen_x, double baseline, const TextStyle& style = {},
                                 const char* text = "Hx") {
        DrawList list;
        list.set_text_target(target);
        auto line = layout_line(font_, 16, decode_utf8(text));
        EXPECT_TRUE(line);
        auto ok = list.add_text(cache_, font_, 16, *line, pen_x, baseline, style);
        EXPECT_TRUE(ok) << ok.error().message;
        return list.flattened();
    }
    Font font_ = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas_;
    GlyphCache cache_{atlas_};
};

TEST_F(TextTargetInstances, OrdersSetTheirFlagsAndBgrSharesRgbsEntries) {
    const auto rgb = glyphs({}, 10.25, 20);
    const auto bgr = glyphs({SubpixelOrder::bgr}, 10.25, 20);
    ASSERT_EQ(rgb.size(), 2u);
    ASSERT_EQ(bgr.size(), rgb.size());
    for (std::size_t i = 0; i < rgb.size(); ++i) {
        EXPECT_EQ(rgb[i].flags, 0);
        EXPECT_EQ(bgr[i].flags, flag_blue_first);
        // Same entry, same place, same shift: only the swizzle differs.
        EXPECT_EQ(bgr[i].atlas_x, rgb[i].atlas_x);
        EXPECT_EQ(bgr[i].atlas_y, rgb[i].atlas_y);
        EXPECT_EQ(bgr[i].x, rgb[i].x);
        EXPECT_EQ(bgr[i].param0, rgb[i].param0);
    }
    const auto vbgr = glyphs({SubpixelOrder::vbgr}, 10.25, 20);
    ASSERT_EQ(vbgr.size(), 2u);
    for (const Instance& i : vbgr) EXPECT_EQ(i.flags, flag_blue_first | flag_stacked);
    // The fallbacks draw what grayscale draws, instance for instance.
    TextStyle gray;
    gray.render = TextRender::grayscale;
    const auto asked = glyphs({}, 10.25, 20, gray);
    for (const TextTarget& t : {TextTarget{SubpixelOrder::none}, TextTarget{SubpixelOrder::bgr, false},
                                TextTarget{SubpixelOrder::vrgb, true, true}}) {
        const auto fallen = glyphs(t, 10.25, 20);
        ASSERT_EQ(fallen.size(), asked.size());
        for (std::size_t i = 0; i < asked.size(); ++i) {
            EXPECT_EQ(std::memcmp(&fallen[i], &asked[i], sizeof(Instance)), 0) << i;
            EXPECT_EQ(fallen[i].flags, flag_grayscale);
        }
    }
}

TEST_F(TextTargetInstances, StackedStripesKeepTheBaselinesFractionAndRoundThePenToQuarters) {
    // Across: the nearest of stacked_x_phases rasters; down: the row, and
    // the shader's shift the rest.
    const TextTarget v{SubpixelOrder::vrgb};
    TextStyle quarters;
    quarters.stacked_x_phases = 4;
    const auto at = [&](double pen, double baseline) { return glyphs(v, pen, baseline, quarters, "l").at(0); };
    const Instance base = at(10.0, 20.0);
    EXPECT_EQ(base.param0, 0.0f);
    const Instance lower = at(10.0, 20.4);
    EXPECT_EQ(lower.y, base.y);
    EXPECT_FLOAT_EQ(lower.param0, 0.4f);
    const Instance next_row = at(10.0, 21.0);
    EXPECT_EQ(next_row.y, base.y + 1);
    EXPECT_EQ(next_row.param0, 0.0f);
    // x, at 4 phases: rasters a quarter pixel apart; 0.1 rounds to the first, 0.9 to the next pixel's.
    const Instance near_first = at(10.1, 20.0);
    EXPECT_EQ(near_first.x, base.x);
    EXPECT_EQ(near_first.atlas_x, base.atlas_x);
    EXPECT_EQ(near_first.atlas_y, base.atlas_y);
    const Instance near_next = at(10.9, 20.0);
    EXPECT_EQ(near_next.x, base.x + 1);
    const Instance half = at(10.5, 20.0);
    EXPECT_TRUE(half.atlas_x != base.atlas_x || half.atlas_y != base.atlas_y);  // another raster
    // The default's twelfths: 0.1 is its own raster, 0.04 rounds to the first.
    const auto fine = [&](double pen) { return glyphs(v, pen, 20.0, {}, "l").at(0); };
    const Instance fine_base = fine(10.0);
    EXPECT_EQ(fine(10.04).atlas_x, fine_base.atlas_x);
    EXPECT_EQ(fine(10.04).atlas_y, fine_base.atlas_y);
    const Instance twelfth = fine(10.1);
    EXPECT_TRUE(twelfth.atlas_x != fine_base.atlas_x || twelfth.atlas_y != fine_base.atlas_y);
    // Counts that are not a whole number of the cache's offset units are refused.
    for (int bad : {0, 5, 7, 8, 13, -1}) {
        TextStyle s;
        s.stacked_x_phases = bad;
        EXPECT_FALSE(check_text_style(s)) << bad;
    }
    // Horizontal orders keep rounding the baseline.
    const float rgb_row = glyphs({}, 10.0, 20.0, {}, "l").at(0).y;
    EXPECT_EQ(glyphs({}, 10.0, 20.4, {}, "l").at(0).y, rgb_row);
    EXPECT_EQ(glyphs({}, 10.0, 20.6, {}, "l").at(0).y, rgb_row + 1);
    EXPECT_EQ(glyphs({}, 10.0, 20.4, {}, "l").at(0).param0, 0.0f);
    // A baseline just below a whole pixel, where the fraction rounds to 1 in float.
    const Instance edge = at(10.0, std::nextafter(21.0, 0.0));
    EXPECT_LT(edge.param0, 1.0f);
    EXPECT_EQ(edge.y, base.y);
}

TEST_F(TextTargetInstances, HalosOnStackedStripesShiftDownWithTheirGlyphs) {
    TextStyle style;
    style.outline = {{255, 255, 255, 255}, 1.0f};
    const auto out = glyphs({SubpixelOrder::vrgb}, 10.0, 20.5, style, "l");
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].kind, static_cast<std::uint8_t>(InstanceKind::glyph_halo));
    EXPECT_EQ(out[0].flags, flag_stacked | flag_linear_shift);  // halos always shift linearly
    EXPECT_FLOAT_EQ(out[0].param0, 0.5f);
    EXPECT_EQ(out[1].flags, flag_stacked);
    EXPECT_FLOAT_EQ(out[1].param0, 0.5f);
}
