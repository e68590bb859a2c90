// Issue #6, stability at the extremes: hostile input. NaN, infinite,
// negative and absurd numbers for sizes, positions, widths, radii and blur
// are rejected with invalid_argument and a message naming what is wrong (or
// clamped where the API says so); colour text that is not hex is rejected;
// empty text draws nothing; a million glyphs lay out and become a DrawList.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include <lucid/gfx/draw_list.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/glyph_raster.hpp>
#include <lucid/text/text_layout.hpp>

namespace lucid {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr float nanf = std::numeric_limits<float>::quiet_NaN();
constexpr float inff = std::numeric_limits<float>::infinity();

// invalid_argument, with `names` in the message.
template <typename T>
::testing::AssertionResult rejected(const Result<T>& r, std::string_view names) {
    if (r) return ::testing::AssertionFailure() << "accepted";
    const Error& e = r.error();
    if (e.code != ErrorCode::invalid_argument) {
        return ::testing::AssertionFailure() << error_code_name(e.code) << ": " << e.message;
    }
    if (e.message.find(names) == std::string::npos) {
        return ::testing::AssertionFailure() << "'" << e.message << "' does not name " << names;
    }
    return ::testing::AssertionSuccess() << e.message;
}

class ExtremesInput : public ::testing::Test {
protected:
    const Font font_ = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas_;
    GlyphCache cache_{atlas_};
    DrawList list_;
    Result<FontFallback> fonts_ = FontFallback::create({&font_});
    Result<LineLayout> line_ = layout_line(font_, 16, U"Hxy");
};

// ---- font sizes ------------------------------------------------------------

const double bad_sizes[] = {nan, inf, -inf, -16, 0, std::numeric_limits<double>::denorm_min(), 0.2499, 1024.001,
                            1e6, std::numeric_limits<double>::max()};

TEST_F(ExtremesInput, EveryEntryPointRejectsABadFontSizeNamingIt) {
    TextLayout out;
    for (double size : bad_sizes) {
        SCOPED_TRACE(size);
        EXPECT_TRUE(rejected(check_font_size(size), "font size"));
        EXPECT_TRUE(rejected(layout_line(font_, size, U"Hxy"), "font size"));
        EXPECT_TRUE(rejected(layout_text(*fonts_, "Hxy", size), "font size"));
        EXPECT_TRUE(rejected(layout_text(out, *fonts_, "Hxy", size), "font size"));
        EXPECT_TRUE(out.lines.empty());  // cleared on error
        EXPECT_TRUE(rejected(measure_text(*fonts_, "Hxy", size), "font size"));
        EXPECT_TRUE(rejected(rasterize_glyph(font_, font_.glyph_for(U'H'), size), "font size"));
        EXPECT_TRUE(rejected(cache_.get_or_insert(font_, font_.glyph_for(U'H'), size), "font size"));
        EXPECT_TRUE(rejected(list_.add_text(cache_, font_, size, *line_, 0, 20, {}), "font size"));
        auto layout = layout_text(*fonts_, "Hxy", 16);
        EXPECT_TRUE(rejected(list_.add_text_layout(cache_, *fonts_, size, *layout, 0, 0, {}), "font size"));
    }
    EXPECT_EQ(list_.size(), 0u);
    EXPECT_EQ(cache_.size(), 0u);
}

TEST_F(ExtremesInput, TheSizeLimitsThemselvesAreAccepted) {
    EXPECT_TRUE(check_font_size(min_font_size_px));
    EXPECT_TRUE(check_font_size(max_font_size_px));
    EXPECT_TRUE(layout_line(font_, min_font_size_px, U"H"));
    EXPECT_TRUE(list_.add_text(cache_, font_, max_font_size_px, *layout_line(font_, max_font_size_px, U"H"), 0, 0, {}));
}

TEST_F(ExtremesInput, ASizeThatTheScaleTakesPastTheLimitIsRejected) {
    // Text is rasterized at size * scale: 1024 px at 2x is a 2048 px glyph.
    list_.set_scale(2.0f, false);
    auto big = layout_line(font_, max_font_size_px, U"H");
    ASSERT_TRUE(big);
    EXPECT_TRUE(rejected(list_.add_text(cache_, font_, max_font_size_px, *big, 0, 0, {}), "font size 2048 px"));
    EXPECT_EQ(list_.size(), 0u);
}

TEST_F(ExtremesInput, ANonFiniteOrNonPositiveScaleFallsBackToOne) {
    // DrawList::set_scale keeps the list usable rather than failing later.
    for (float s : {nanf, inff, -inff, -2.0f, 0.0f}) {
        list_.set_scale(s, false);
        EXPECT_EQ(list_.scale(), 1.0f) << s;
    }
}

// ---- positions -------------------------------------------------------------

TEST_F(ExtremesInput, NonFiniteTextOriginsAreRejectedNamingTheOrigin) {
    auto layout = layout_text(*fonts_, "Hxy", 16);
    ASSERT_TRUE(layout);
    for (double v : {nan, inf, -inf}) {
        SCOPED_TRACE(v);
        EXPECT_TRUE(rejected(list_.add_text(cache_, font_, 16, *line_, v, 20, {}), "text origin"));
        EXPECT_TRUE(rejected(list_.add_text(cache_, font_, 16, *line_, 0, v, {}), "text origin"));
        EXPECT_TRUE(rejected(list_.add_text_layout(cache_, *fonts_, 16, *layout, v, 0, {}), "text origin"));
        EXPECT_TRUE(rejected(list_.add_text_layout(cache_, *fonts_, 16, *layout, 0, v, {}), "text origin"));
    }
    EXPECT_EQ(list_.size(), 0u);
}

TEST_F(ExtremesInput, FiniteOriginsThatOverflowWithTheScaleAreSkippedNotDrawnAtInfinity) {
    // 1e308 * 4 is infinite: the glyph lies on no target, so it is dropped
    // (as beyond 2^24 px), never stored as an inf or NaN coordinate.
    list_.set_scale(4.0f, false);
    EXPECT_TRUE(list_.add_text(cache_, font_, 16, *line_, 1e308, 20, {}));
    EXPECT_TRUE(list_.add_text(cache_, font_, 16, *line_, -1e308, 20, {}));
    EXPECT_TRUE(list_.add_text(cache_, font_, 16, *line_, 0, 1e308, {}));
    EXPECT_EQ(list_.size(), 0u);
}

TEST_F(ExtremesInput, RectanglesWithNonFiniteNegativeOrFarCoordinatesAreRejectedNamingThem) {
    for (double v : {nan, inf, -inf}) {
        SCOPED_TRACE(v);
        EXPECT_TRUE(rejected(list_.add_rect(v, 0, 10, 10, Rgba8{}), "rectangle coordinates"));
        EXPECT_TRUE(rejected(list_.add_rect(0, v, 10, 10, Rgba8{}), "rectangle coordinates"));
        EXPECT_TRUE(rejected(list_.add_rect(0, 0, v, 10, Rgba8{}), "rectangle"));
        EXPECT_TRUE(rejected(list_.add_rect(0, 0, 10, v, Rgba8{}), "rectangle"));
        EXPECT_TRUE(rejected(list_.add_shadow(v, 0, 10, 10, {}), "shadow"));
        EXPECT_TRUE(rejected(list_.push_clip(0, v, 10, 10), "clip coordinates"));
    }
    EXPECT_TRUE(rejected(list_.add_rect(0, 0, -1, 10, Rgba8{}), "rectangle size"));
    EXPECT_TRUE(rejected(list_.add_rect(0, 0, 10, -1e-300, Rgba8{}), "rectangle size"));
    EXPECT_TRUE(rejected(list_.push_clip(0, 0, -5, 10), "clip size"));
    // Finite but past where a float holds whole pixels (2^24).
    EXPECT_TRUE(rejected(list_.add_rect(1e9, 0, 10, 10, Rgba8{}), "beyond"));
    EXPECT_TRUE(rejected(list_.add_rect(0, 0, 1e30, 10, Rgba8{}), "beyond"));
    EXPECT_TRUE(rejected(list_.add_rect(0, -1e300, 10, 10, Rgba8{}), "beyond"));
    EXPECT_TRUE(rejected(list_.push_clip(0, 0, 1e30, 1e30), "beyond"));
    EXPECT_TRUE(list_.add_rect(0, 0, 0, 0, Rgba8{}));  // empty is fine: it covers nothing
    EXPECT_EQ(list_.size(), 1u);
    EXPECT_EQ(list_.clips().size(), 1u);  // only "no clip"
}

// ---- widths: radii, borders, blur ---------------------------------------------

TEST_F(ExtremesInput, CornerRadiiOutsideZeroTo4095AreRejectedNamingThem) {
    for (float r : {nanf, inff, -inff, -0.5f, 4095.5f, 1e30f}) {
        SCOPED_TRACE(r);
        RectStyle style;
        style.radii = CornerRadii::all(r);
        EXPECT_TRUE(rejected(list_.add_rect(0, 0, 10, 10, style), "corner radii"));
        style.radii = {0, 0, r, 0};  // any one corner
        EXPECT_TRUE(rejected(list_.add_rect(0, 0, 10, 10, style), "corner radii"));
        ShadowStyle shadow;
        shadow.radii = CornerRadii::all(r);
        EXPECT_TRUE(rejected(list_.add_shadow(0, 0, 10, 10, shadow), "corner radii"));
        EXPECT_TRUE(rejected(list_.push_clip(0, 0, 10, 10, CornerRadii::all(r)), "corner radii"));
    }
    RectStyle limit;
    limit.radii = CornerRadii::all(max_corner_radius_px);
    EXPECT_TRUE(list_.add_rect(0, 0, 10, 10, limit));  // larger than the rect: the shader clamps to half its size
}

TEST_F(ExtremesInput, BorderWidthsThatAreNotFiniteOrNegativeAreRejectedNamingThem) {
    for (float w : {nanf, inff, -inff, -1.0f}) {
        RectStyle style;
        style.border_width = w;
        EXPECT_TRUE(rejected(list_.add_rect(0, 0, 10, 10, style), "border width")) << w;
    }
}

TEST_F(ExtremesInput, ShadowBlurOutsideZeroTo256AndNonFiniteShadowValuesAreRejected) {
    for (float b : {nanf, inff, -1.0f, 256.5f, 1e30f}) {
        ShadowStyle s;
        s.blur = b;
        EXPECT_TRUE(rejected(list_.add_shadow(0, 0, 10, 10, s), "shadow blur")) << b;
    }
    for (float v : {nanf, inff, -inff}) {
        ShadowStyle spread, dx, dy;
        spread.spread = v;
        dx.offset_x = v;
        dy.offset_y = v;
        EXPECT_TRUE(rejected(list_.add_shadow(0, 0, 10, 10, spread), "finite")) << v;
        EXPECT_TRUE(rejected(list_.add_shadow(0, 0, 10, 10, dx), "finite")) << v;
        EXPECT_TRUE(rejected(list_.add_shadow(0, 0, 10, 10, dy), "finite")) << v;
    }
    ShadowStyle limit;
    limit.blur = max_shadow_blur_px;
    EXPECT_TRUE(list_.add_shadow(0, 0, 10, 10, limit));
    EXPECT_EQ(list_.size(), 1u);
}

TEST_F(ExtremesInput, CoverageAdjustmentsOutsideTheirRangesAreRejectedNamingThem) {
    TextStyle s;
    for (float k : {nanf, inff, -inff}) {
        s.coverage_adjust = k;
        EXPECT_TRUE(rejected(check_text_style(s), "coverage adjustment must be finite")) << k;
    }
    for (float k : {-10.001f, 10.001f, 1e30f}) {
        s.coverage_adjust = k;
        EXPECT_TRUE(rejected(check_text_style(s), "linear coverage adjustment")) << k;
        EXPECT_TRUE(rejected(list_.add_text(cache_, font_, 16, *line_, 0, 20, s), "linear coverage adjustment")) << k;
    }
    s.curve = CoverageCurve::pow;
    for (float e : {-1.0f, 0.0f, 0.0999f, 10.001f, 1e30f}) {
        s.coverage_adjust = e;
        EXPECT_TRUE(rejected(check_text_style(s), "pow coverage exponent")) << e;
    }
    EXPECT_EQ(list_.size(), 0u);
}

TEST_F(ExtremesInput, CurveFlatnessOutsideZeroToTenIsRejectedNamingIt) {
    for (double f : {nan, inf, -1.0, 0.0, 10.001}) {
        TextStyle s;
        s.raster.curve_flatness_px = f;
        EXPECT_TRUE(rejected(list_.add_text(cache_, font_, 16, *line_, 0, 20, s), "curve flatness")) << f;
    }
}

// ---- wrap width, line height, tabs ---------------------------------------------

TEST_F(ExtremesInput, BadWrapWidthsLineHeightsAndTabWidthsAreRejectedNamingThem) {
    TextLayout out;
    const auto check = [&](const TextLayoutOptions& o, const char* names) {
        EXPECT_TRUE(rejected(check_text_layout_options(o), names));
        EXPECT_TRUE(rejected(layout_text(*fonts_, "Hxy Hxy", 16, o), names));
        EXPECT_TRUE(rejected(layout_text(out, *fonts_, "Hxy Hxy", 16, o), names));
        EXPECT_TRUE(out.lines.empty() && out.glyphs.empty());
        EXPECT_TRUE(rejected(measure_text(*fonts_, "Hxy Hxy", 16, o), names));
    };
    for (double v : {nan, inf, -inf, -1.0, -1e-300}) {
        SCOPED_TRACE(v);
        TextLayoutOptions width, height, tab, tab_spaces;
        width.max_width = v;
        height.line_height = v;
        tab.tab = {v, TabUnit::px};
        tab_spaces.tab = {v, TabUnit::spaces};
        check(width, "max width");
        check(height, "line height");
        check(tab, "tab width");
        check(tab_spaces, "tab width");
    }
    TextLayoutOptions zero_tab;
    zero_tab.tab.value = 0;
    check(zero_tab, "tab width");
}

TEST_F(ExtremesInput, AZeroWrapWidthPutsEachClusterOnItsOwnLine) {
    // No cluster fits in 0 px; the first of a line always stays (and overflows).
    TextLayoutOptions o;
    o.max_width = 0;
    auto layout = layout_text(*fonts_, "abc", 16, o);
    ASSERT_TRUE(layout);
    ASSERT_EQ(layout->lines.size(), 3u);
    for (const TextLine& l : layout->lines) EXPECT_EQ(l.glyph_count, 1u);
}

TEST_F(ExtremesInput, LineHeightsAndTabWidthsAbove2To24AreRejectedNamingThem) {
    // Without a bound, a line height of DBL_MAX put every line after the
    // first at y = inf, and two tabs of DBL_MAX px a glyph at x = inf.
    for (double v : {max_layout_step * 2, 1e300, std::numeric_limits<double>::max()}) {
        SCOPED_TRACE(v);
        TextLayoutOptions tall, tabs, tab_spaces;
        tall.line_height = v;
        tabs.tab = {v, TabUnit::px};
        tab_spaces.tab = {v, TabUnit::spaces};
        EXPECT_TRUE(rejected(layout_text(*fonts_, "a\nb", 16, tall), "line height"));
        EXPECT_TRUE(rejected(measure_text(*fonts_, "a\nb", 16, tall), "line height"));
        EXPECT_TRUE(rejected(layout_text(*fonts_, "a\tb", 16, tabs), "tab width"));
        EXPECT_TRUE(rejected(layout_text(*fonts_, "a\tb", 16, tab_spaces), "tab width"));
    }
}

TEST_F(ExtremesInput, TheLargestAcceptedWidthsHeightsAndTabsKeepEveryPositionFinite) {
    TextLayoutOptions wide;  // max_width has no upper bound: it is a limit, never summed
    wide.max_width = std::numeric_limits<double>::max();
    wide.align = TextAlign::center;
    TextLayoutOptions tall;
    tall.line_height = max_layout_step;
    TextLayoutOptions tabs;
    tabs.tab = {max_layout_step, TabUnit::px};
    TextLayoutOptions tab_spaces;
    tab_spaces.tab = {max_layout_step, TabUnit::spaces};
    const std::string_view text = "a\tb\tc\nd\te\n\t\tf";
    for (const TextLayoutOptions& o : {wide, tall, tabs, tab_spaces}) {
        auto layout = layout_text(*fonts_, text, 16, o);
        ASSERT_TRUE(layout) << layout.error().message;
        EXPECT_TRUE(std::isfinite(layout->width));
        EXPECT_TRUE(std::isfinite(layout->height));
        for (const TextLine& l : layout->lines) {
            EXPECT_TRUE(std::isfinite(l.x) && std::isfinite(l.top) && std::isfinite(l.baseline) &&
                        std::isfinite(l.width) && std::isfinite(l.hang));
        }
        for (const TextGlyph& g : layout->glyphs) {
            EXPECT_TRUE(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.advance));
        }
        auto size = measure_text(*fonts_, text, 16, o);
        ASSERT_TRUE(size);
        EXPECT_TRUE(std::isfinite(size->width) && std::isfinite(size->height));
        // Far positions are dropped when drawn, never stored as inf or NaN.
        DrawList list;
        EXPECT_TRUE(list.add_text_layout(cache_, *fonts_, 16, *layout, 0, 0, {}));
        for (const Instance& i : list.flattened()) EXPECT_TRUE(std::isfinite(i.x) && std::isfinite(i.y));
    }
}

// ---- glyph ids and font indices from outside -----------------------------------

TEST_F(ExtremesInput, GlyphIdsAndFontIndicesThatDoNotExistAreRejectedNamingThem) {
    EXPECT_TRUE(rejected(rasterize_glyph(font_, font_.glyph_count(), 16), "glyph id"));
    EXPECT_TRUE(rejected(rasterize_glyph(font_, 0xFFFFFFFFu, 16), "glyph id"));
    LineLayout forged;
    forged.glyphs = {{font_.glyph_for(U'H'), 0}, {0xFFFFFFFFu, 10}};
    EXPECT_TRUE(rejected(list_.add_text(cache_, font_, 16, forged, 0, 20, {}), "glyph id"));
    TextLayout layout = *layout_text(*fonts_, "Hx", 16);
    layout.glyphs[1].font = 7;  // the chain has one font
    EXPECT_TRUE(rejected(list_.add_text_layout(cache_, *fonts_, 16, layout, 0, 0, {}), "font"));
}

// ---- colours ---------------------------------------------------------------------

TEST_F(ExtremesInput, HexColoursThatAreNotHexAreRejectedNamingTheColour) {
    const std::string garbage[] = {
        "", "#", "##ff0000", "0xff0000", "ff0000 ", " ff0000", "ff 000", "+f0000", "-10000", "ff00g0", "ffff0000ff",
        "ff00\xc3\xa9",                 // six bytes, two of them UTF-8 for é
        std::string("ff\0000000", 8),  // an embedded NUL
        "\xff\xff\xff\xff\xff\xff", "nan", "inf", "1e+10", std::string(1 << 16, 'f'),
    };
    for (const std::string& text : garbage) {
        auto c = parse_hex_color(text);
        EXPECT_TRUE(rejected(c, "colour")) << text.size() << " bytes";
    }
    // Every accepted colour round-trips, with or without '#', any case.
    EXPECT_EQ(*parse_hex_color("#00000000"), (Rgba8{0, 0, 0, 0}));
    EXPECT_EQ(*parse_hex_color("FFffFF"), (Rgba8{255, 255, 255, 255}));
}

// ---- empty text -------------------------------------------------------------------

TEST_F(ExtremesInput, EmptyTextLaysOutToNothing) {
    auto line = layout_line(font_, 16, U"");
    ASSERT_TRUE(line);
    EXPECT_TRUE(line->glyphs.empty());
    EXPECT_EQ(line->advance, 0.0);
    auto layout = layout_text(*fonts_, "", 16);
    ASSERT_TRUE(layout);
    ASSERT_EQ(layout->lines.size(), 1u);  // one empty line, for the caret
    EXPECT_TRUE(layout->glyphs.empty());
    EXPECT_EQ(layout->width, 0.0);
    EXPECT_EQ(layout->height, layout->line_height);
    auto size = measure_text(*fonts_, "", 16);
    ASSERT_TRUE(size);
    EXPECT_EQ(size->lines, 1u);
    EXPECT_EQ(size->width, 0.0);
    EXPECT_TRUE(list_.add_text(cache_, font_, 16, *line, 0, 20, {}));
    EXPECT_TRUE(list_.add_text_layout(cache_, *fonts_, 16, *layout, 0, 0, {}));
    EXPECT_EQ(list_.size(), 0u);
}

TEST_F(ExtremesInput, WhitespaceOnlyTextAddsNoInstances) {
    auto layout = layout_text(*fonts_, "  \t \n\r\n \xe2\x80\xa8 ", 16);
    ASSERT_TRUE(layout);
    EXPECT_EQ(layout->lines.size(), 4u);
    EXPECT_EQ(layout->glyphs.size(), 6u);  // the spaces and the tab: laid out, with no outline
    EXPECT_TRUE(list_.add_text_layout(cache_, *fonts_, 16, *layout, 0, 0, {}));
    // layout_line knows no tabs (a tab there is the font's .notdef): spaces only.
    EXPECT_TRUE(list_.add_text(cache_, font_, 16, *layout_line(font_, 16, U"    "), 0, 20, {}));
    EXPECT_EQ(list_.size(), 0u);
}

// ---- GL: empty frames, bad targets -----------------------------------------------

class ExtremesInputGl : public test::GlTest {};

TEST_F(ExtremesInputGl, AnEmptyDrawListRendersNothingWithoutError) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    ASSERT_TRUE(list.add_text(cache, font, 16, *layout_line(font, 16, U""), 0, 20, {}));
    const Rgba8 paper{250, 250, 245, 255};
    const auto pixels = render(list, atlas, 16, 16, paper);
    for (std::size_t i = 0; i < pixels.size(); i += 4) {
        ASSERT_EQ(pixels[i], paper.r);
        ASSERT_EQ(pixels[i + 1], paper.g);
        ASSERT_EQ(pixels[i + 2], paper.b);
        ASSERT_EQ(pixels[i + 3], paper.a);
    }
    EXPECT_EQ(renderer_->last_frame().instances, 0u);
    EXPECT_EQ(renderer_->last_frame().draw_calls, 0u);
}

TEST_F(ExtremesInputGl, TargetsAndFramesOfNoOrTooManyPixelsAreRejectedNamingThem) {
    const int max_side = renderer_->capabilities().max_texture_size;
    for (auto [w, h] : {std::pair{0, 1}, {1, 0}, {-1, 5}, {5, -1}, {max_side + 1, 1}, {1, max_side + 1},
                        {std::numeric_limits<int>::max(), 1}, {std::numeric_limits<int>::min(), 1}}) {
        SCOPED_TRACE(testing::Message() << w << "x" << h);
        EXPECT_TRUE(rejected(RenderTarget::create(w, h, BlendSpace::perceptual), "render target"));
        if (w < 1 || h < 1) {
            GlyphAtlas atlas;
            DrawList list;
            EXPECT_TRUE(rejected(renderer_->render(list, atlas, {w, h}), "frame size"));
        }
    }
}

}  // namespace
}  // namespace lucid
