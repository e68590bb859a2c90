// Self-tests of the exact text reference (tests/reference/): the outline
// reader against stb_truetype, glyph coverage against outline areas, the
// layout, and the filter, blend, renderer and error measurement against
// hand-computed values. The coverage rasterizer's own tests are in
// test_exact_coverage.cpp.
#include <gtest/gtest.h>

#include "text/stb_truetype.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/reference_test_helpers.hpp"

namespace {

using namespace lucid::reference;
using namespace lucid::reference::test;

// ---- Font outlines ---------------------------------------------------------------

TEST(ReferenceFont, OutlinesMatchStbWithinItsHalfUnitRounding) {
    // stb_truetype floors implied on-curve points to whole units; our reader
    // keeps the half. Segment structure must agree exactly; coordinates within
    // 0.5 unit (DejaVu Sans has no scaled composites, which stb truncates).
    const ReferenceFont font = open_dejavu();
    stbtt_fontinfo info;
    ASSERT_TRUE(stbtt_InitFont(&info, dejavu_sans().data(), 0));
    std::size_t differing = 0, compared = 0;
    double worst = 0.0;
    for (int glyph = 0; glyph < font.glyph_count(); ++glyph) {
        const auto outline = font.outline(glyph);
        ASSERT_TRUE(outline) << glyph;
        stbtt_vertex* raw = nullptr;
        const int n = stbtt_GetGlyphShape(&info, glyph, &raw);
        const auto free_shape = [&info](stbtt_vertex* p) { stbtt_FreeShape(&info, p); };
        const std::unique_ptr<stbtt_vertex, decltype(free_shape)> v(raw, free_shape);
        std::vector<OutlineSegment> flat;
        std::size_t moves = 0;
        for (const OutlineContour& contour : *outline)
            flat.insert(flat.end(), contour.begin(), contour.end());
        std::size_t k = 0;
        for (int i = 0; i < n; ++i) {
            if (v.get()[i].type == STBTT_vmove) {
                // stb keeps one-point contours (a move and a line onto itself);
                // they bound nothing and the reader drops them.
                const bool single = (i + 2 >= n || v.get()[i + 2].type == STBTT_vmove) && i + 1 < n &&
                                    v.get()[i + 1].x == v.get()[i].x && v.get()[i + 1].y == v.get()[i].y;
                if (single) {
                    ++i;
                    continue;
                }
                ++moves;
                continue;
            }
            ASSERT_LT(k, flat.size()) << "glyph " << glyph;
            const OutlineSegment& s = flat[k++];
            EXPECT_EQ(s.kind == OutlineSegment::Kind::quadratic, v.get()[i].type == STBTT_vcurve) << glyph;
            const double d =
                std::max({std::abs(s.p1.x - v.get()[i].x), std::abs(s.p1.y - v.get()[i].y),
                          v.get()[i].type == STBTT_vcurve ? std::abs(s.c0.x - v.get()[i].cx) : 0.0,
                          v.get()[i].type == STBTT_vcurve ? std::abs(s.c0.y - v.get()[i].cy) : 0.0});
            worst = std::max(worst, d);
            differing += d > 0.0;
            ++compared;
        }
        EXPECT_EQ(k, flat.size()) << "glyph " << glyph;
        EXPECT_EQ(moves, outline->size()) << "glyph " << glyph;
    }
    RecordProperty("segments_compared", std::to_string(compared));
    RecordProperty("segments_stb_rounded", std::to_string(differing));
    RecordProperty("worst_difference_units", std::to_string(worst));
    EXPECT_GT(compared, 10000u);
    EXPECT_GT(differing, 0u);  // the rounding this reader exists to avoid
    EXPECT_LE(worst, 0.5);
}

TEST(ReferenceFont, RejectsBadFiles) {
    std::string error;
    EXPECT_FALSE(ReferenceFont::open({}, 0, &error));
    EXPECT_FALSE(error.empty());
    const std::vector<std::uint8_t> junk(64, 0x5a);
    EXPECT_FALSE(ReferenceFont::open(junk, 0, &error));
    std::vector<std::uint8_t> truncated(dejavu_sans().begin(), dejavu_sans().begin() + 4096);
    EXPECT_FALSE(ReferenceFont::open(truncated, 0, &error));
    EXPECT_FALSE(ReferenceFont::open(dejavu_sans(), 1, &error));
    EXPECT_FALSE(ReferenceFont::open(dejavu_sans(), -1, &error));
    const ReferenceFont font = open_dejavu();
    EXPECT_FALSE(font.outline(-1));
    EXPECT_FALSE(font.outline(font.glyph_count()));
    EXPECT_EQ(font.advance_units(font.glyph_count()), 0);
    EXPECT_EQ(font.glyph_index(0x110000), 0);
}

TEST(ReferenceGlyph, LetterOCoverageEqualsItsOutlineArea) {
    const ReferenceFont font = open_dejavu();
    const int glyph = font.glyph_index(U'o');
    const double size = 24.0, scale = size / font.units_per_em();
    const double origin_x = 3.37, baseline = 22.61;
    const auto outline = font.outline(glyph);
    ASSERT_TRUE(outline);
    ASSERT_EQ(outline->size(), 2u);  // outer and counter
    const auto polygons = flatten_outline(*outline, {scale, origin_x, baseline});
    const double polygon_area = std::abs(signed_area(polygons));
    const double curve_area = std::abs(outline_signed_area(*outline)) * scale * scale;

    const CoverageGrid g =
        reference_glyph_coverage(font, glyph, size, origin_x, baseline, 3 * 24, 30, 1.0 / 3.0, 1.0);
    ASSERT_EQ(g.coverage.size(), 72u * 30u);
    const double covered = total(g) / 3.0;  // cells are 1/3 px^2
    EXPECT_NEAR(covered, polygon_area, 1e-9 * polygon_area);
    // Flattening: each chord lies within the tolerance of its arc, and the
    // area between them is at most 2/3 * tolerance * chord length.
    EXPECT_LE(std::abs(curve_area - polygon_area),
              2.0 / 3.0 * flatten_tolerance_px * outline_length_px(polygons));
    EXPECT_NE(curve_area, polygon_area);
    EXPECT_GT(polygon_area, 50.0);  // sanity: an 'o' at 24 px is a sizeable blob

    // Per cell: the two contours don't overlap, so the coverage is the signed
    // sum of each contour clipped to the cell.
    double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
    for (const Contour& c : polygons)
        for (const Point& p : c) {
            x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
            y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
        }
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 72; ++i) {
            const Contour cell = rect(i / 3.0, j, (i + 1) / 3.0, j + 1.0);
            double want = 0.0;
            if ((i + 1) / 3.0 > x_lo && i / 3.0 < x_hi && j + 1.0 > y_lo && j < y_hi)
                for (const Contour& c : polygons) {
                    const std::vector<Contour> one{clip_convex(c, cell)};
                    want += signed_area(one);
                }
            EXPECT_NEAR(g.at(i, j), std::abs(want) * 3.0, 1e-9) << i << "," << j;
        }
}

TEST(ReferenceGlyph, OverlappingComponentsAreCoveredOnce) {
    // DejaVu Sans builds U+00C7 from C and a cedilla that overlap: summing
    // signed areas would count the overlap twice.
    const ReferenceFont font = open_dejavu();
    const double size = 16.0, scale = size / font.units_per_em();
    const auto outline = font.outline(font.glyph_index(U'\u00C7'));
    ASSERT_TRUE(outline);
    const auto polygons = flatten_outline(*outline, {scale, 1.3, 14.6});
    const CoverageGrid g = rasterize_nonzero(polygons, 42, 20, 1.0 / 3.0, 1.0);
    const double covered = total(g) / 3.0;
    EXPECT_LT(covered, std::abs(signed_area(polygons)) - 0.05);
    const auto sampled = sampled_coverage(polygons, 42, 20, 1.0 / 3.0, 64);
    expect_grids_near(g.coverage, sampled, 0.02);  // 64 x 64 samples per cell
    EXPECT_NEAR(covered, std::accumulate(sampled.begin(), sampled.end(), 0.0) / 3.0, 0.01);
}

// ---- Layout -----------------------------------------------------------------------

TEST(ReferenceLayout, AdvancesAndKerningAreUnrounded) {
    const ReferenceFont font = open_dejavu();
    const double size = 15.3, scale = size / font.units_per_em();
    const auto plain = layout_reference_line(font, U"AVAT", size, 1.25, false);
    const auto kerned = layout_reference_line(font, U"AVAT", size, 1.25, true);
    ASSERT_EQ(plain.size(), 4u);
    const int a = font.glyph_index(U'A'), v = font.glyph_index(U'V');
    EXPECT_EQ(plain[0].origin_x, 1.25);
    EXPECT_DOUBLE_EQ(plain[1].origin_x, 1.25 + font.advance_units(a) * scale);
    const int kern = font.kerning_units(a, v);
    EXPECT_LT(kern, 0);  // DejaVu Sans kerns "AV"
    EXPECT_DOUBLE_EQ(kerned[1].origin_x, 1.25 + (font.advance_units(a) + kern) * scale);
    EXPECT_TRUE(layout_reference_line(font, U"", size, 0, true).empty());
}

// ---- LCD filter, sRGB, blending -------------------------------------------------------

TEST(LcdFilter, ImpulseSumAndFullRun) {
    std::vector<double> impulse(11, 0.0);
    impulse[5] = 1.0;
    const auto out = lcd_filter_rows(impulse, 11);
    for (int k = -2; k <= 2; ++k)
        EXPECT_EQ(out[static_cast<std::size_t>(5 + k)], lcd_filter_weights[static_cast<std::size_t>(k + 2)]);
    EXPECT_NEAR(std::accumulate(out.begin(), out.end(), 0.0), 1.0, 1e-15);

    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> rows(60, 0.0);  // two rows of 30
    for (std::size_t i : {4u, 5u, 9u, 20u, 25u, 34u, 40u, 55u})
        rows[i] = u(rng);  // >= 2 from each row's ends
    const auto f = lcd_filter_rows(rows, 30);
    EXPECT_NEAR(std::accumulate(f.begin(), f.end(), 0.0), std::accumulate(rows.begin(), rows.end(), 0.0),
                1e-14);
    EXPECT_EQ(f[29], 0.0);  // nothing leaks across rows
    EXPECT_EQ(f[30], 0.0);

    const std::vector<double> full(12, 1.0);
    const auto g = lcd_filter_rows(full, 12);
    for (std::size_t i = 2; i < 10; ++i) EXPECT_NEAR(g[i], 1.0, 1e-15);
    EXPECT_NEAR(g[0], (86 + 77 + 8) / 256.0, 1e-15);  // zeros beyond the row
    EXPECT_NEAR(g[1], (77 + 86 + 77 + 8) / 256.0, 1e-15);
    EXPECT_TRUE(lcd_filter_rows(full, 5).empty());
    EXPECT_TRUE(lcd_filter_rows(full, 0).empty());
}

TEST(Srgb, RoundTripAndKnownValues) {
    for (int code = 0; code < 256; ++code) {
        const double v = code / 255.0;
        EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 1e-12) << code;
    }
    EXPECT_EQ(srgb_to_linear(0.0), 0.0);
    EXPECT_NEAR(srgb_to_linear(1.0), 1.0, 1e-15);
    EXPECT_NEAR(srgb_to_linear(0.5), 0.21404114048223255, 1e-15);
    EXPECT_NEAR(srgb_to_linear(0.04045), 0.04045 / 12.92, 1e-17);
    EXPECT_NEAR(linear_to_srgb(0.0031308), 0.0031308 * 12.92, 1e-17);
    // The two pieces meet (to the standard's 1e-7 precision) at the threshold.
    EXPECT_NEAR(std::pow((0.04045 + 0.055) / 1.055, 2.4), 0.04045 / 12.92, 1e-8);
    // Not a 2.2 gamma.
    EXPECT_GT(std::abs(srgb_to_linear(0.2) - std::pow(0.2, 2.2)), 1e-3);
}

TEST(Blend, ZeroAndFullCoverage) {
    const ReferenceColor fg{0.2, 0.6, 0.9, 0.75}, bg{0.95, 0.4, 0.1, 0.5};
    const auto none = blend_pixel(fg, bg, ReferenceBlend::perceptual, {0, 0, 0});
    EXPECT_EQ(none[0], 0.95 * 0.5);  // premultiplied background, exactly
    EXPECT_EQ(none[1], 0.4 * 0.5);
    EXPECT_EQ(none[2], 0.1 * 0.5);
    EXPECT_EQ(none[3], 0.5);
    const ReferenceColor opaque_bg{0.95, 0.4, 0.1, 1.0};
    const auto none_linear = blend_pixel(fg, opaque_bg, ReferenceBlend::linear_light, {0, 0, 0});
    EXPECT_NEAR(none_linear[0], 0.95, 1e-14);
    EXPECT_NEAR(none_linear[1], 0.4, 1e-14);
    EXPECT_NEAR(none_linear[2], 0.1, 1e-14);
    EXPECT_EQ(none_linear[3], 1.0);

    const auto full = blend_pixel(fg, bg, ReferenceBlend::perceptual, {1, 1, 1});
    EXPECT_NEAR(full[0], 0.2 * 0.75 + 0.95 * 0.5 * 0.25, 1e-15);
    EXPECT_NEAR(full[3], 0.75 + 0.5 * 0.25, 1e-15);
    const ReferenceColor solid{0.2, 0.6, 0.9, 1.0};
    const auto cover = blend_pixel(solid, bg, ReferenceBlend::perceptual, {1, 1, 1});
    EXPECT_EQ(cover[0], 0.2);
    EXPECT_EQ(cover[3], 1.0);
    const auto full_linear = blend_pixel(fg, opaque_bg, ReferenceBlend::linear_light, {1, 1, 1});
    EXPECT_NEAR(full_linear[1], linear_to_srgb(srgb_to_linear(0.6) * 0.75 + srgb_to_linear(0.4) * 0.25),
                1e-15);

    // Per channel: each channel sees only its own coverage; alpha the mean.
    const auto split = blend_pixel({0, 0, 0, 1}, {1, 1, 1, 1}, ReferenceBlend::perceptual, {1.0, 0.5, 0.0});
    EXPECT_EQ(split[0], 0.0);
    EXPECT_EQ(split[1], 0.5);
    EXPECT_EQ(split[2], 1.0);
    EXPECT_EQ(split[3], 1.0);
}

// ---- Whole renderer -------------------------------------------------------------------

TEST(ReferenceRender, BlankTextIsTheBackground) {
    ReferenceTextOptions o;
    o.size_px = 16;
    o.baseline_y = 12;
    o.background = {0.3, 0.5, 0.7, 1.0};
    for (std::u32string_view text : {std::u32string_view(U""), std::u32string_view(U"   ")}) {
        const ReferenceImage img = render_reference_text(dejavu_sans(), 0, text, o, 10, 16);
        ASSERT_EQ(img.rgba.size(), 10u * 16u * 4u);
        for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
            EXPECT_EQ(img.rgba[i], 0.3);
            EXPECT_EQ(img.rgba[i + 1], 0.5);
            EXPECT_EQ(img.rgba[i + 2], 0.7);
            EXPECT_EQ(img.rgba[i + 3], 1.0);
        }
    }
}

TEST(ReferenceRender, RejectsBadInput) {
    ReferenceTextOptions good;
    good.baseline_y = 12;
    const auto rejected = [&](const ReferenceTextOptions& o, int w = 10, int h = 16) {
        std::string error;
        const ReferenceImage img = render_reference_text(dejavu_sans(), 0, U"Ag", o, w, h, &error);
        return img.width == 0 && img.height == 0 && img.rgba.empty() && !error.empty();
    };
    EXPECT_FALSE(rejected(good));
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    for (double bad : {nan, inf, -1.0, 0.0, 1e6}) {
        ReferenceTextOptions o = good;
        o.size_px = bad;
        EXPECT_TRUE(rejected(o)) << bad;
    }
    for (double bad : {nan, inf, -inf}) {
        ReferenceTextOptions o = good;
        o.pen_x = bad;
        EXPECT_TRUE(rejected(o));
        o = good;
        o.baseline_y = bad;
        EXPECT_TRUE(rejected(o));
        o = good;
        o.foreground.g = bad;
        EXPECT_TRUE(rejected(o));
        o = good;
        o.background.a = bad;
        EXPECT_TRUE(rejected(o));
    }
    ReferenceTextOptions o = good;
    o.foreground.r = 1.5;
    EXPECT_TRUE(rejected(o));
    EXPECT_TRUE(rejected(good, 0, 16));
    EXPECT_TRUE(rejected(good, 10, -2));
    EXPECT_TRUE(rejected(good, 1 << 20, 16));
    std::string error;
    const std::vector<std::uint8_t> junk(100, 1);
    EXPECT_TRUE(render_reference_text(junk, 0, U"A", good, 4, 4, &error).rgba.empty());
    EXPECT_NE(error.find("font"), std::string::npos);
}

TEST(ReferenceRender, InkEqualsGlyphArea) {
    // Black on white, perceptual: 1 - out_k is the filtered coverage, and the
    // filter preserves the sum away from the image's edges, so the total ink
    // is the glyph's area in subpixel cells.
    const ReferenceFont font = open_dejavu();
    ReferenceTextOptions o;
    o.size_px = 24;
    o.pen_x = 4.41;
    o.baseline_y = 21.3;
    const ReferenceImage img = render_reference_text(font, U"o", o, 24, 28);
    ASSERT_EQ(img.rgba.size(), 24u * 28u * 4u);
    double ink = 0.0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
        for (std::size_t k = 0; k < 3; ++k) ink += 1.0 - img.rgba[i + k];
    const auto polygons = flatten_outline(*font.outline(font.glyph_index(U'o')),
                                          {o.size_px / font.units_per_em(), o.pen_x, o.baseline_y});
    EXPECT_NEAR(ink / 3.0, std::abs(signed_area(polygons)), 1e-9 * ink);
}

TEST(ReferenceRender, ThirdPixelShiftMovesOneSubpixel) {
    const ReferenceFont font = open_dejavu();
    ReferenceTextOptions o;
    o.size_px = 13;
    o.pen_x = 2.1;
    o.baseline_y = 11.7;
    for (ReferenceFilter filter : {ReferenceFilter::none, ReferenceFilter::default_weights}) {
        o.filter = filter;
        ReferenceTextOptions shifted = o;
        shifted.pen_x += 1.0 / 3.0;
        const ReferenceImage a = render_reference_text(font, U"ae", o, 20, 15);
        const ReferenceImage b = render_reference_text(font, U"ae", shifted, 20, 15);
        ASSERT_EQ(a.rgba.size(), b.rgba.size());
        // Colour channel of subpixel s: pixel s / 3, channel s % 3.
        const auto sub = [](const ReferenceImage& img, int row, int s) {
            return img.rgba[(static_cast<std::size_t>(row) * 20 + static_cast<std::size_t>(s / 3)) * 4 +
                            static_cast<std::size_t>(s % 3)];
        };
        for (int row = 0; row < 15; ++row)
            for (int s = 0; s + 1 < 60; ++s)
                EXPECT_NEAR(sub(b, row, s + 1), sub(a, row, s), 1e-12) << row << "," << s;
    }
}

TEST(ReferenceRender, GrayscaleUsesOneCoveragePerPixel) {
    ReferenceTextOptions o;
    o.size_px = 16;
    o.pen_x = 1.6;
    o.baseline_y = 13;
    o.subpixel = false;
    o.foreground = {0.1, 0.3, 0.8, 1.0};
    o.background = {1, 1, 0.9, 1};
    o.blend = ReferenceBlend::linear_light;
    const ReferenceImage img = render_reference_text(dejavu_sans(), 0, U"Wg", o, 30, 18);
    ASSERT_FALSE(img.rgba.empty());
    bool inked = false;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
        // Same coverage in each channel: (out - bg) / (fg - bg) agrees in linear light.
        const double cr = (srgb_to_linear(img.rgba[i]) - 1.0) / (srgb_to_linear(0.1) - 1.0);
        const double cb = (srgb_to_linear(img.rgba[i + 2]) - srgb_to_linear(0.9)) /
                          (srgb_to_linear(0.8) - srgb_to_linear(0.9));
        EXPECT_NEAR(cr, cb, 1e-9);
        inked = inked || cr > 0.5;
    }
    EXPECT_TRUE(inked);
}

TEST(ReferenceRender, ExactGrayscaleIsEachPixelsCoveredArea) {
    // Unfiltered and one coverage per pixel: the mean of a pixel's three
    // exact thirds is the exact area of the pixel, as a grid of whole pixels
    // covers it.
    const ReferenceFont font = open_dejavu();
    ReferenceTextOptions o;
    o.size_px = 15;
    o.pen_x = 2.37;
    o.baseline_y = 13;
    o.subpixel = false;
    o.filter = ReferenceFilter::none;
    const ReferenceImage img = render_reference_text(font, U"e", o, 14, 17);
    ASSERT_EQ(img.rgba.size(), 14u * 17u * 4u);
    const CoverageGrid pixels = reference_glyph_coverage(font, font.glyph_index(U'e'), o.size_px, o.pen_x,
                                                         o.baseline_y, 14, 17, 1.0, 1.0);
    ASSERT_EQ(pixels.coverage.size(), 14u * 17u);
    double ink = 0;
    for (std::size_t p = 0; p < pixels.coverage.size(); ++p) {
        for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(1.0 - img.rgba[4 * p + k], pixels.coverage[p], 1e-12) << p;
        ink += pixels.coverage[p];
    }
    EXPECT_GT(ink, 10.0);
}

TEST(ReferenceRender, BgrShowsTheSameSubpixelsInReverse) {
    // Black on white, perceptual: channel k is 1 - coverage of its subpixel,
    // so BGR's red is RGB's blue, exactly.
    const ReferenceFont font = open_dejavu();
    ReferenceTextOptions o;
    o.size_px = 14;
    o.pen_x = 3.2;
    o.baseline_y = 12;
    ReferenceTextOptions bgr = o;
    bgr.order = ReferenceSubpixelOrder::bgr;
    const ReferenceImage a = render_reference_text(font, U"Aw", o, 24, 16);
    const ReferenceImage b = render_reference_text(font, U"Aw", bgr, 24, 16);
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    ASSERT_FALSE(a.rgba.empty());
    bool coloured = false;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
        EXPECT_EQ(b.rgba[i], a.rgba[i + 2]);
        EXPECT_EQ(b.rgba[i + 1], a.rgba[i + 1]);
        EXPECT_EQ(b.rgba[i + 2], a.rgba[i]);
        coloured = coloured || std::abs(a.rgba[i] - a.rgba[i + 2]) > 0.1;
    }
    EXPECT_TRUE(coloured);  // the two orders do differ
}

TEST(ReferenceRender, VerticalOrdersStackTheSubpixelsAndShiftByThirdRows) {
    const ReferenceFont font = open_dejavu();
    for (ReferenceFilter filter : {ReferenceFilter::none, ReferenceFilter::default_weights}) {
        ReferenceTextOptions o;
        o.size_px = 13;
        o.pen_x = 2.0;
        o.baseline_y = 11.2;
        o.order = ReferenceSubpixelOrder::vrgb;
        o.filter = filter;
        ReferenceTextOptions lower = o;
        lower.baseline_y += 1.0 / 3.0;
        const ReferenceImage a = render_reference_text(font, U"ae", o, 16, 16);
        const ReferenceImage b = render_reference_text(font, U"ae", lower, 16, 16);
        ASSERT_EQ(a.rgba.size(), b.rgba.size());
        // Subpixel s of column x: row s / 3, channel s % 3 (red on top).
        const auto sub = [](const ReferenceImage& img, int x, int s) {
            return img.rgba[(static_cast<std::size_t>(s / 3) * 16 + static_cast<std::size_t>(x)) * 4 +
                            static_cast<std::size_t>(s % 3)];
        };
        for (int x = 0; x < 16; ++x)
            for (int s = 0; s + 1 < 48; ++s) EXPECT_NEAR(sub(b, x, s + 1), sub(a, x, s), 1e-12) << x << "," << s;
        // The ink is the glyph's area, in thirds of a pixel.
        const ReferenceImage o_img = render_reference_text(font, U"o", o, 16, 16);
        ASSERT_FALSE(o_img.rgba.empty());
        double ink = 0;
        for (std::size_t i = 0; i < o_img.rgba.size(); i += 4)
            for (std::size_t k = 0; k < 3; ++k) ink += 1.0 - o_img.rgba[i + k];
        const double area = std::abs(signed_area(flatten_outline(
            *font.outline(font.glyph_index(U'o')), {o.size_px / font.units_per_em(), o.pen_x, o.baseline_y})));
        EXPECT_NEAR(ink / 3.0, area, 1e-9 * ink);
        // VBGR is VRGB with each pixel's channels reversed.
        ReferenceTextOptions v = o;
        v.order = ReferenceSubpixelOrder::vbgr;
        const ReferenceImage r = render_reference_text(font, U"ae", v, 16, 16);
        ASSERT_EQ(r.rgba.size(), a.rgba.size());
        for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
            EXPECT_EQ(r.rgba[i], a.rgba[i + 2]);
            EXPECT_EQ(r.rgba[i + 2], a.rgba[i]);
        }
    }
    ReferenceTextOptions bad;
    bad.baseline_y = 12;
    bad.order = static_cast<ReferenceSubpixelOrder>(9);
    std::string error;
    EXPECT_TRUE(render_reference_text(font, U"A", bad, 10, 16, &error).rgba.empty());
    EXPECT_NE(error.find("subpixel order"), std::string::npos);
}

TEST(ReferenceRender, FortyCharacterLineIsFast) {
    const std::u32string text = U"The quick brown fox jumps over lazy dogs!";
    ASSERT_GE(text.size(), 40u);
    ReferenceTextOptions o;
    o.size_px = 16;
    o.pen_x = 0.37;
    o.baseline_y = 14;
    const std::vector<std::uint8_t>& bytes = dejavu_sans();  // read the file before timing
    const auto start = std::chrono::steady_clock::now();
    const ReferenceImage img = render_reference_text(bytes, 0, text, o, 340, 20);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(img.rgba.empty());
    RecordProperty("render_seconds", std::to_string(seconds));  // recorded, not asserted: ctest's timeout guards hangs
    const auto stats = compare_with_reference(img, quantize_rgba8(img), o);
    ASSERT_TRUE(stats);
    EXPECT_GT(stats->pixels, 500u);
    EXPECT_LE(stats->max_abs, 0.5 + 1e-9);  // 8-bit rounding is all that is left
}

// ---- Error statistics --------------------------------------------------------------

TEST(ErrorStats, IdenticalImagesHaveZeroErrorAndInfinitePsnr) {
    ReferenceTextOptions o;  // black on opaque white
    ReferenceImage ref{3, 2, {}};
    std::vector<std::uint8_t> img;
    for (int p = 0; p < 6; ++p)
        for (int k = 0; k < 4; ++k) {
            const int level = k == 3 ? 255 : (p * 37 + k * 11) % 256;
            ref.rgba.push_back(level / 255.0);
            img.push_back(static_cast<std::uint8_t>(level));
        }
    const auto stats = compare_with_reference(ref, img, o);
    ASSERT_TRUE(stats);
    EXPECT_EQ(stats->mean_abs, 0.0);
    EXPECT_EQ(stats->max_abs, 0.0);
    EXPECT_EQ(stats->psnr_db, std::numeric_limits<double>::infinity());
    EXPECT_EQ(stats->pixels, 6u);  // none is pure white

    // Only the pixels the text touches count: make one a background pixel.
    std::fill(ref.rgba.begin(), ref.rgba.begin() + 4, 1.0);
    std::fill(img.begin(), img.begin() + 4, std::uint8_t{255});
    img[4] = static_cast<std::uint8_t>(img[4] + 3);  // pixel 1, red: 3 levels off
    const auto off = compare_with_reference(ref, img, o);
    ASSERT_TRUE(off);
    EXPECT_EQ(off->pixels, 5u);
    EXPECT_NEAR(off->max_abs, 3.0, 1e-9);
    EXPECT_NEAR(off->mean_abs, 3.0 / 15.0, 1e-9);
    EXPECT_NEAR(off->psnr_db, 10 * std::log10(255.0 * 255.0 / (9.0 / 15.0)), 1e-9);

    // A stray mark where the reference is background counts too.
    img[0] = 200;
    EXPECT_EQ(compare_with_reference(ref, img, o)->pixels, 6u);

    EXPECT_FALSE(compare_with_reference(ref, std::span(img).first(8), o));
    const ReferenceImage blank{2, 2, std::vector<double>(16, 1.0)};
    const auto none = compare_with_reference(blank, std::vector<std::uint8_t>(16, 255), o);
    ASSERT_TRUE(none);
    EXPECT_EQ(none->pixels, 0u);
    EXPECT_EQ(none->psnr_db, std::numeric_limits<double>::infinity());
}

}  // namespace
