#include "tools/lucid_render/command_line.hpp"

#include <gtest/gtest.h>

using namespace lucid;

namespace {
std::vector<std::string> base() { return {"--font", "f.ttf", "--size", "16", "--text", "Hi", "--out", "o.png"}; }
std::vector<std::string> with(std::vector<std::string> extra) {
    auto a = base();
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}
std::string error_of(const std::vector<std::string>& args) {
    auto r = parse_render_command(args);
    return r ? std::string() : r.error().message;
}
}  // namespace

TEST(CommandLine, DefaultsAreBlackOnWhiteKerningOnSubpixel) {
    auto r = parse_render_command(base());
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->job.foreground, (Rgba8{0, 0, 0, 255}));
    EXPECT_EQ(r->job.background, (Rgba8{255, 255, 255, 255}));
    EXPECT_TRUE(r->job.kerning);
    EXPECT_EQ(r->job.style.render, TextRender::subpixel);
    EXPECT_EQ(r->job.blend, BlendSpace::perceptual);
    EXPECT_TRUE(r->job.style.subpixel_positioning);
    EXPECT_FALSE(r->job.y.has_value());
}

TEST(CommandLine, ParsesEveryOption) {
    auto r = parse_render_command(with({"--x", "3.25", "--y", "-2", "--width", "100", "--height", "40", "--fg",
                                        "ff000080", "--bg", "#102030", "--kerning", "off", "--mode", "grayscale",
                                        "--coverage-curve", "pow", "--coverage-adjust", "1.43", "--blend", "linear",
                                        "--no-subpixel-positioning", "--stats", "--flatness", "0.1", "--filter", "light"}));
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->job.x, 3.25);
    EXPECT_EQ(*r->job.y, -2);
    EXPECT_EQ(*r->job.width, 100);
    EXPECT_EQ(r->job.foreground, (Rgba8{255, 0, 0, 128}));
    EXPECT_FALSE(r->job.kerning);
    EXPECT_EQ(r->job.style.render, TextRender::grayscale);
    EXPECT_EQ(r->job.style.curve, CoverageCurve::pow);
    EXPECT_FLOAT_EQ(r->job.style.coverage_adjust, 1.43f);
    EXPECT_EQ(r->job.blend, BlendSpace::linear_light);
    EXPECT_FALSE(r->job.style.subpixel_positioning);
    EXPECT_TRUE(r->print_stats);
    EXPECT_EQ(r->job.style.raster.curve_flatness_px, 0.1);
    EXPECT_EQ(r->job.style.raster.mode, RasterMode::lcd_light);
}

TEST(CommandLine, SubpixelOrderNamesTheDisplaysStripes) {
    EXPECT_EQ(parse_render_command(base())->job.target, TextTarget{});
    for (const auto& [word, order] : {std::pair{"rgb", SubpixelOrder::rgb}, std::pair{"bgr", SubpixelOrder::bgr},
                                      std::pair{"vrgb", SubpixelOrder::vrgb}, std::pair{"vbgr", SubpixelOrder::vbgr},
                                      std::pair{"none", SubpixelOrder::none}}) {
        auto r = parse_render_command(with({"--subpixel-order", word}));
        ASSERT_TRUE(r) << word << ": " << r.error().message;
        EXPECT_EQ(r->job.target.order, order) << word;
    }
    // system: whatever fontconfig says, unknown included (drawn grayscale).
    auto system = parse_render_command(with({"--subpixel-order", "system"}));
    ASSERT_TRUE(system) << system.error().message;
    EXPECT_EQ(system->job.target.order, system_subpixel_order());
    for (const char* bad : {"unknown", "RGB", "horizontal", ""}) {
        EXPECT_NE(error_of(with({"--subpixel-order", bad})).find("--subpixel-order"), std::string::npos) << bad;
    }
}

TEST(CommandLine, PowCurveDefaultsToTheNeutralExponent) {
    auto r = parse_render_command(with({"--coverage-curve", "pow"}));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->job.style.coverage_adjust, 1.0f);
}

TEST(CommandLine, QualityAndShiftKernelPickTheTrade) {
    auto defaults = parse_render_command(base());
    ASSERT_TRUE(defaults);
    EXPECT_EQ(defaults->job.style.quality, TextQuality::standard);
    EXPECT_EQ(defaults->job.style.shift_kernel, ShiftKernel::cubic);
    auto r = parse_render_command(with({"--quality", "exact", "--shift-kernel", "linear"}));
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->job.style.quality, TextQuality::exact);
    EXPECT_EQ(r->job.style.shift_kernel, ShiftKernel::linear);
    EXPECT_NE(error_of(with({"--quality", "best"})).find("--quality"), std::string::npos);
    EXPECT_NE(error_of(with({"--shift-kernel", "lanczos"})).find("--shift-kernel"), std::string::npos);
}

TEST(CommandLine, EachBadArgumentGetsAMessageNamingIt) {
    EXPECT_NE(error_of({"--size", "16", "--text", "a", "--out", "o.png"}).find("--font"), std::string::npos);
    EXPECT_NE(error_of({"--font", "f", "--text", "a", "--out", "o.png"}).find("--size"), std::string::npos);
    EXPECT_NE(error_of({"--font", "f", "--size", "3", "--out", "o.png"}).find("--text"), std::string::npos);
    EXPECT_NE(error_of({"--font", "f", "--size", "3", "--text", "a"}).find("--out"), std::string::npos);
    for (const char* size : {"0", "-4", "nan", "inf", "1e9", "12px", ""}) {
        auto args = base();
        args[3] = size;
        EXPECT_NE(error_of(args).find("--size"), std::string::npos) << size;
    }
    EXPECT_NE(error_of(with({"--fg", "red"})).find("--fg"), std::string::npos);
    EXPECT_NE(error_of(with({"--bg", "12345"})).find("--bg"), std::string::npos);
    EXPECT_NE(error_of(with({"--mode", "lcd"})).find("--mode"), std::string::npos);
    EXPECT_NE(error_of(with({"--kerning", "yes"})).find("--kerning"), std::string::npos);
    EXPECT_NE(error_of(with({"--blend", "gamma"})).find("--blend"), std::string::npos);
    EXPECT_NE(error_of(with({"--coverage-curve", "cubic"})).find("--coverage-curve"), std::string::npos);
    EXPECT_NE(error_of(with({"--coverage-adjust", "50"})).find("--coverage-adjust"), std::string::npos);
    EXPECT_NE(error_of(with({"--width", "0"})).find("--width"), std::string::npos);
    EXPECT_NE(error_of(with({"--height", "2.5"})).find("--height"), std::string::npos);
    EXPECT_NE(error_of(with({"--x", "nan"})).find("--x"), std::string::npos);
    EXPECT_NE(error_of(with({"--wat"})).find("--wat"), std::string::npos);
    EXPECT_NE(error_of(with({"--x"})).find("needs a value"), std::string::npos);
}
