// Accuracy: Lucid's GL output against the exact reference renderer
// (tests/reference), which shares nothing with the shader path: outlines
// read exactly, placed at their exact fractional positions, covered exactly
// per subpixel, filtered and blended in double.
//
// Also shows that the article demo's two flaws are gone: curve flatness
// (stb's 0.35 px, a whole subpixel at 3x) and placement (lsb * scale instead
// of the 3x bitmap's own box). The measurement is lucid-report's
// (tools/lucid_report/line_error.hpp), which makes docs/ACCURACY.md over a
// larger corpus; run the binary to see this corpus's table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "support/corpus_session.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"

using namespace lucid;
using namespace lucid::report;
namespace ref = lucid::reference;

namespace {

enum class Flaw { none, stb_flatness, demo_placement };

constexpr const char* sample = "Hamburgefonstiv AVA 0.1";

using Accumulator = ref::ErrorSummary;

class AccuracyTest : public test::CorpusSessionTest {
protected:
    // The exact reference's error statistics for one line of Lucid's GL output
    // (the measurement docs/ACCURACY.md is made of: tools/lucid_report/line_error).
    ref::ErrorStats measure(const std::string& font_path, double size, double pen, const ColourCase& colours,
                            Flaw flaw = Flaw::none) {
        const LineCase c = line_case(font_path, size, pen, colours, decode_utf8(sample));
        auto prepared = prepare_line_reference(c);
        EXPECT_TRUE(prepared) << prepared.error().message;
        if (!prepared) return {};
        TextStyle style;
        if (flaw == Flaw::stb_flatness) style.raster.curve_flatness_px = stb_default_flatness_px;
        const LineLayout misplaced = with_demo_placement(c.font->font(), size, prepared->layout);
        auto m = measure_line(*session_, c, *prepared, style, flaw == Flaw::demo_placement ? &misplaced : nullptr);
        EXPECT_TRUE(m) << m.error().message;
        return m ? m->stats : ref::ErrorStats{};
    }

    // The same for one text target and render mode, against the exact image
    // of that mode: the target's stripe order, or exact grayscale.
    ref::ErrorStats measure_on(const std::string& font_path, double size, double pen, const TextTarget& target,
                               TextRender render, double baseline_fraction = 0,
                               ShiftKernel kernel = ShiftKernel::cubic) {
        LineCase c;
        c.font = &font(font_path);
        c.size_px = size;
        c.pen_x = pen;
        c.text = decode_utf8(sample);
        c.target = target;
        c.baseline_fraction = baseline_fraction;
        if (render == TextRender::grayscale) {
            c.reference.subpixel = false;
            c.reference.filter = ref::ReferenceFilter::none;
        }
        TextStyle style;
        style.render = render;
        style.shift_kernel = kernel;
        auto m = measure_line(*session_, c, style);
        EXPECT_TRUE(m) << m.error().message;
        return m ? m->stats : ref::ErrorStats{};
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
                // Stated bounds (docs/ACCURACY.md states them with the measured figures).
                EXPECT_LT(s.mean_abs, max_line_mean_error) << f << " " << size << " " << pen;
            }
        }
    }
    std::printf("dark on light, %d lines: mean %.3f levels, worst pixel %.1f, mean PSNR %.1f dB\n", all.lines,
                all.mean(), all.worst, all.psnr());
    EXPECT_LT(all.mean(), max_corpus_mean_error);  // measured 2.11
    EXPECT_GT(all.psnr(), min_corpus_psnr_db);     // measured 36.9 dB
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
    Accumulator lucid_default, coarse, misplaced;
    for (const std::string& f : fonts) {
        for (double size : {12.0, 16.0, 24.5}) {
            lucid_default.add(measure(font_path(f), size, 4.37, dark_on_light));
            coarse.add(measure(font_path(f), size, 4.37, dark_on_light, Flaw::stb_flatness));
            misplaced.add(measure(font_path(f), size, 4.37, dark_on_light, Flaw::demo_placement));
        }
    }
    std::printf("Lucid:                    mean %.3f levels, worst %.1f, PSNR %.1f dB\n", lucid_default.mean(), lucid_default.worst, lucid_default.psnr());
    std::printf("stb flatness 0.35 px:     mean %.3f levels, worst %.1f, PSNR %.1f dB\n", coarse.mean(), coarse.worst, coarse.psnr());
    std::printf("demo placement (lsb*s):   mean %.3f levels, worst %.1f, PSNR %.1f dB\n", misplaced.mean(), misplaced.worst, misplaced.psnr());
    // Measured: 1.85 vs 6.4 (stb flatness) vs 14.9 (demo placement).
    EXPECT_LT(lucid_default.mean() * min_stb_flatness_error_ratio, coarse.mean());
    EXPECT_LT(lucid_default.mean() * min_demo_placement_error_ratio, misplaced.mean());
}

// Issue #19: grayscale text and every stripe order, each against its own
// exact image, on the same lines as RGB subpixel text against its own:
// within max_mode_error_ratio of RGB with the linear shift they were made
// for. The cubic shift (the default, issue #18) brings every mode closer to
// exact, RGB most: measured 2.51 -> 1.37 levels, grayscale 3.30 -> 2.56,
// stacked stripes 3.53 -> 3.07 (whose x phases it does not touch), so their
// ratio to RGB rises to 2.25x.
TEST_F(AccuracyTest, GrayscaleAndEveryStripeOrderAreNearlyAsCloseAsRgb) {
    struct Mode {
        const char* name;
        TextTarget target;
        TextRender render;
        Accumulator error, linear;
    };
    Mode modes[] = {
        {"rgb", {}, TextRender::subpixel, {}, {}},
        {"bgr", {SubpixelOrder::bgr}, TextRender::subpixel, {}, {}},
        {"vrgb", {SubpixelOrder::vrgb}, TextRender::subpixel, {}, {}},
        {"vbgr", {SubpixelOrder::vbgr}, TextRender::subpixel, {}, {}},
        {"grayscale", {}, TextRender::grayscale, {}, {}},
        {"no stripes", {SubpixelOrder::none}, TextRender::subpixel, {}, {}},  // falls back to grayscale
    };
    for (const std::string& f : fonts) {
        for (double size : {9.0, 12.0, 16.0}) {
            for (double pen : {4.1, 4.45, 4.8}) {
                for (Mode& m : modes) {
                    // Stacked stripes keep a fractional baseline: several of them.
                    const double fraction = stacked_stripes(m.target.order) ? std::fmod(pen * 3.7, 1.0) : 0.0;
                    const ref::ErrorStats s = measure_on(font_path(f), size, pen, m.target, m.render, fraction);
                    m.error.add(s);
                    m.linear.add(measure_on(font_path(f), size, pen, m.target, m.render, fraction, ShiftKernel::linear));
                    EXPECT_LT(s.mean_abs, max_mode_error_ratio * max_line_mean_error) << m.name << " " << f << " " << size;
                }
            }
        }
    }
    const Accumulator& rgb = modes[0].error;
    for (const Mode& m : modes) {
        std::printf("%-10s mean %.3f levels, worst %.1f, PSNR %.1f dB (%.2fx rgb); linear shift %.3f (%.2fx rgb)\n",
                    m.name, m.error.mean(), m.error.worst, m.error.psnr(), m.error.mean() / rgb.mean(), m.linear.mean(),
                    m.linear.mean() / modes[0].linear.mean());
        EXPECT_LT(m.linear.mean(), max_mode_error_ratio * modes[0].linear.mean()) << m.name;  // measured up to 1.41x
        EXPECT_LT(m.error.mean(), m.linear.mean()) << m.name;
    }
    EXPECT_LT(rgb.mean(), max_corpus_mean_error);
    // BGR is RGB with two channels exchanged, against a reference exchanged alike.
    // (The same errors, summed over the channels in another order.)
    EXPECT_NEAR(modes[1].error.mean(), rgb.mean(), 1e-9);
    EXPECT_NEAR(modes[1].error.worst, rgb.worst, 1e-9);
    // A target without stripes draws exactly what grayscale draws.
    EXPECT_EQ(modes[5].error.mean(), modes[4].error.mean());
    EXPECT_EQ(modes[5].error.worst, modes[4].error.worst);
}
