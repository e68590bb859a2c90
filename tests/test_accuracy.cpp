// Accuracy: Lucid's GL output against the exact reference renderer
// (tests/reference), which shares nothing with the shader path: outlines
// read exactly, placed at their exact fractional positions, covered exactly
// per subpixel, filtered and blended in double.
//
// Also shows that the article demo's two flaws are gone: curve flatness
// (stb's 0.35 px, a whole subpixel at 3x) and placement (lsb * scale instead
// of the 3x bitmap's own box). Run the binary to see the table; the figures
// in docs/ACCURACY.md come from it.
#include <gtest/gtest.h>

#include <stb/stb_truetype.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "gfx/draw_list.hpp"
#include "gfx/render_target.hpp"
#include "reference/exact_text_reference.hpp"
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include "text/utf8.hpp"

using namespace lucid;
namespace ref = lucid::reference;

namespace {

enum class Flaw { none, stb_flatness, demo_placement };

struct ColourCase {
    const char* name;
    Rgba8 fg, bg;
};
constexpr ColourCase dark_on_light{"dark on light", {0, 0, 0, 255}, {255, 255, 255, 255}};
constexpr ColourCase light_on_dark{"light on dark", {240, 240, 232, 255}, {24, 26, 32, 255}};
constexpr ColourCase colour_on_colour{"colour on colour", {30, 140, 255, 255}, {120, 40, 30, 255}};
constexpr ColourCase translucent{"translucent", {200, 30, 60, 128}, {230, 240, 200, 255}};

constexpr const char* sample = "Hamburgefonstiv AVA 0.1";
constexpr int margin = 4;

ref::ReferenceColor to_reference(Rgba8 c) { return {c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0}; }

using Accumulator = ref::ErrorSummary;

class AccuracyTest : public test::GlTest {
protected:
    // Lucid's pixels for one line, and the exact reference's error statistics.
    ref::ErrorStats measure(const std::string& font_path, double size, double pen, const ColourCase& colours,
                            Flaw flaw = Flaw::none) {
        const Font font = test::load_font(font_path);
        auto line = layout_line(font, size, decode_utf8(sample));
        EXPECT_TRUE(line);
        const int width = static_cast<int>(std::ceil(pen + line->advance)) + 2 * margin;
        const double baseline = margin + std::ceil(line->ascent);
        const int height = static_cast<int>(std::ceil(baseline + line->descent)) + margin;

        TextStyle style;
        style.color = colours.fg;
        if (flaw == Flaw::stb_flatness) style.raster.curve_flatness_px = stb_default_flatness_px;
        if (flaw == Flaw::demo_placement) {
            // The demo put each bitmap at pen + lsb * scale, although its
            // 3x raster starts at floor(lsb * 3 * scale) / 3: off by up to 1/3 px.
            const double s = font.scale_for_size(size);
            for (PositionedGlyph& g : line->glyphs) {
                int advance = 0, lsb = 0;
                stbtt_GetGlyphHMetrics(&font.stb_info(), static_cast<int>(g.glyph), &advance, &lsb);
                g.x += lsb * s - std::floor(lsb * s * 3) / 3;
            }
        }
        GlyphAtlas atlas;
        GlyphCache cache(atlas);
        DrawList list;
        EXPECT_TRUE(list.add_text(cache, font, size, *line, pen, baseline, style));
        const auto pixels = render(list, atlas, width, height, colours.bg);

        ref::ReferenceTextOptions options;
        options.size_px = size;
        options.pen_x = pen;
        options.baseline_y = baseline;
        options.foreground = to_reference(colours.fg);
        options.background = to_reference(colours.bg);
        const std::vector<std::uint8_t> bytes(font.bytes().begin(), font.bytes().end());
        std::string error;
        const ref::ReferenceImage exact = ref::render_reference_text(bytes, 0, decode_utf8(sample), options, width, height, &error);
        EXPECT_TRUE(error.empty()) << error;
        auto stats = ref::compare_with_reference(exact, pixels, options);
        EXPECT_TRUE(stats);
        return stats.value_or(ref::ErrorStats{});
    }
};

const std::string fonts[] = {"DejaVuSans.ttf", "DejaVuSerif.ttf", "LiberationSans-Regular.ttf"};
std::string font_path(const std::string& name) {
    return name.rfind("Liberation", 0) == 0 ? test::liberation(name.c_str()) : test::dejavu(name.c_str());
}
constexpr double sizes[] = {9, 12, 16, 24.5};
constexpr double pens[] = {4.0, 4.25, 4.5, 4.77};

}  // namespace

TEST_F(AccuracyTest, LucidIsCloseToTheExactReference) {
    Accumulator all;
    std::printf("%-28s %6s %5s %9s %8s %8s\n", "font", "size", "pen", "mean", "max", "PSNR");
    for (const std::string& f : fonts) {
        for (double size : sizes) {
            for (double pen : pens) {
                const ref::ErrorStats s = measure(font_path(f), size, pen, dark_on_light);
                std::printf("%-28s %6.1f %5.2f %9.3f %8.1f %8.1f\n", f.c_str(), size, pen, s.mean_abs, s.max_abs, s.psnr_db);
                all.add(s);
                // Stated bounds (measured on llvmpipe: worst line 3.5, see
                // docs/ACCURACY.md), in 8-bit levels over the touched pixels.
                EXPECT_LT(s.mean_abs, 4.5) << f << " " << size << " " << pen;
            }
        }
    }
    std::printf("dark on light, %d lines: mean %.3f levels, worst pixel %.1f, mean PSNR %.1f dB\n", all.lines,
                all.mean(), all.worst, all.psnr());
    EXPECT_LT(all.mean(), 3.0);   // measured 2.11
    EXPECT_GT(all.psnr(), 33.0);  // measured 36.9 dB
}

TEST_F(AccuracyTest, EveryColourCaseIsClose) {
    for (const ColourCase& c : {light_on_dark, colour_on_colour, translucent}) {
        Accumulator acc;
        for (const std::string& f : fonts) acc.add(measure(font_path(f), 16, 4.37, c));
        std::printf("%-18s mean %.3f levels, worst %.1f, PSNR %.1f dB\n", c.name, acc.mean(), acc.worst, acc.psnr());
        EXPECT_LT(acc.mean(), 2.5) << c.name;  // measured 0.7 .. 1.7
    }
}

TEST_F(AccuracyTest, TheDemosFlawsCostAccuracyAndLucidAvoidsThem) {
    Accumulator fixed, coarse, misplaced;
    for (const std::string& f : fonts) {
        for (double size : {12.0, 16.0, 24.5}) {
            fixed.add(measure(font_path(f), size, 4.37, dark_on_light));
            coarse.add(measure(font_path(f), size, 4.37, dark_on_light, Flaw::stb_flatness));
            misplaced.add(measure(font_path(f), size, 4.37, dark_on_light, Flaw::demo_placement));
        }
    }
    std::printf("Lucid:                    mean %.3f levels, worst %.1f, PSNR %.1f dB\n", fixed.mean(), fixed.worst, fixed.psnr());
    std::printf("stb flatness 0.35 px:     mean %.3f levels, worst %.1f, PSNR %.1f dB\n", coarse.mean(), coarse.worst, coarse.psnr());
    std::printf("demo placement (lsb*s):   mean %.3f levels, worst %.1f, PSNR %.1f dB\n", misplaced.mean(), misplaced.worst, misplaced.psnr());
    // Measured: 1.85 vs 6.4 (stb flatness) vs 14.9 (demo placement).
    EXPECT_LT(fixed.mean() * 2, coarse.mean());
    EXPECT_LT(fixed.mean() * 4, misplaced.mean());
}
