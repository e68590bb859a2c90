// text/glyph_outline: stb_truetype's vertex lists in half font units with
// the implied on-curve points exact. For every glyph of several TrueType
// fonts: the same vertices as stbtt_GetGlyphShape (types, order, and every
// coordinate within stb's half-unit rounding), and, against the exact
// reference reader (tests/reference, coordinates in double), no difference
// at all. Then the raster: closer to the exact outline's coverage than stb's.
#include <gtest/gtest.h>

#include "text/stb_truetype.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "reference/exact_coverage.hpp"
#include "reference/exact_outline.hpp"
#include "support/test_fonts.hpp"
#include "text/glyph_outline.hpp"
#include <lucid/text/glyph_raster.hpp>

using namespace lucid;

namespace {

std::vector<std::uint8_t> read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in.good()) << "missing font " << path;
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Shape {
    const stbtt_fontinfo* info;
    stbtt_vertex* v = nullptr;
    int n = 0;
    Shape(const stbtt_fontinfo& i, int glyph) : info(&i) { n = stbtt_GetGlyphShape(&i, glyph, &v); }
    ~Shape() { stbtt_FreeShape(info, v); }
};

}  // namespace

class GlyphOutlineFont : public ::testing::TestWithParam<const char*> {};

TEST_P(GlyphOutlineFont, EveryGlyphIsStbsOutlineWithExactImpliedPoints) {
    const std::string path = GetParam();
    const Font font = test::load_font(path);
    const std::vector<std::uint8_t> bytes = read_file(path);
    std::string error;
    auto reference = reference::ReferenceFont::open(bytes, 0, &error);
    ASSERT_TRUE(reference) << error;
    std::size_t handled = 0, not_handled = 0, segments = 0, halves = 0, wrong = 0;
    double worst = 0;
    for (GlyphId glyph = 0; glyph < font.glyph_count(); ++glyph) {
        if (font.glyph_is_damaged(glyph)) continue;
        const auto half = half_unit_outline(font, glyph);
        if (!half) {
            ++not_handled;
            continue;
        }
        ++handled;
        const Shape stb(font.stb_info(), static_cast<int>(glyph));
        ASSERT_EQ(half->size(), static_cast<std::size_t>(std::max(stb.n, 0))) << "glyph " << glyph;
        const auto outline = reference->outline(static_cast<int>(glyph));
        ASSERT_TRUE(outline) << glyph;
        std::vector<reference::OutlineSegment> exact;
        for (const auto& contour : *outline) exact.insert(exact.end(), contour.begin(), contour.end());
        std::size_t k = 0;
        for (int i = 0; i < stb.n; ++i) {
            const stbtt_vertex &h = (*half)[static_cast<std::size_t>(i)], &s = stb.v[i];
            ASSERT_EQ(h.type, s.type) << "glyph " << glyph << " vertex " << i;
            // stb floors the halves: its value is the half-unit one, halved and floored.
            EXPECT_EQ(h.x >> 1, s.x) << "glyph " << glyph << " vertex " << i;
            EXPECT_EQ(h.y >> 1, s.y) << "glyph " << glyph << " vertex " << i;
            halves += (h.x & 1) + (h.y & 1);
            if (h.type == STBTT_vmove) {
                // The reference drops one-point contours (a move, a line onto itself).
                if (i + 1 < stb.n && (i + 2 >= stb.n || stb.v[i + 2].type == STBTT_vmove) && stb.v[i + 1].x == s.x &&
                    stb.v[i + 1].y == s.y)
                    ++i;
                continue;
            }
            ASSERT_LT(k, exact.size()) << "glyph " << glyph;
            const reference::OutlineSegment& e = exact[k++];
            double d = std::max(std::abs(e.p1.x - 0.5 * h.x), std::abs(e.p1.y - 0.5 * h.y));
            if (h.type == STBTT_vcurve) d = std::max({d, std::abs(e.c0.x - 0.5 * h.cx), std::abs(e.c0.y - 0.5 * h.cy)});
            worst = std::max(worst, d);
            wrong += d > 0;
            ++segments;
        }
        EXPECT_EQ(k, exact.size()) << "glyph " << glyph;
    }
    RecordProperty("glyphs_handled", std::to_string(handled));
    RecordProperty("glyphs_left_to_stb", std::to_string(not_handled));
    RecordProperty("half_units_restored", std::to_string(halves));
    EXPECT_GT(handled, 9 * (handled + not_handled) / 10);  // all but scaled composites
    EXPECT_GT(halves, 100u);  // the rounding this exists to undo was there
    EXPECT_EQ(wrong, 0u) << "worst " << worst << " units over " << segments << " segments";
}

INSTANTIATE_TEST_SUITE_P(Fonts, GlyphOutlineFont,
                         ::testing::Values(LUCID_DEJAVU_DIR "/DejaVuSans.ttf", LUCID_DEJAVU_DIR "/DejaVuSerif-Bold.ttf",
                                           LUCID_DEJAVU_DIR "/DejaVuSansMono.ttf",
                                           LUCID_LIBERATION_DIR "/LiberationSans-Regular.ttf",
                                           LUCID_LIBERATION_DIR "/LiberationSerif-Italic.ttf"));

TEST(GlyphOutline, AGlyphWithoutAnOutlineIsEmptyAndABadIdIsNotHandled) {
    const Font font = test::load_font(test::dejavu_sans());
    const auto space = half_unit_outline(font, font.glyph_for(U' '));
    ASSERT_TRUE(space);
    EXPECT_TRUE(space->empty());
    EXPECT_FALSE(half_unit_outline(font, font.glyph_count()));
}

TEST(GlyphOutline, CffOutlinesAreLeftToStb) {
    const std::string path = "/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "install fonts-urw-base35 for a CFF font";
    const Font font = test::load_font(path);
    EXPECT_FALSE(half_unit_outline(font, font.glyph_for(U'O')));
}

// The raster that the exact outline buys: printable ASCII of DejaVu Sans at
// 48 px, 3x coverage without the filter, against the exact outline's
// coverage per subpixel. With half units what is left is stb's float
// rasterizer and flattening at 0.001 px: measured at most 0.97 levels, mean
// 0.07 (CPU code: no GL involved). Rasterizing stb's own
// whole-unit vertices instead: at most 10.75.
TEST(GlyphOutline, TheRasterIsWithinALevelOfTheExactOutline) {
    const Font font = test::load_font(test::dejavu_sans());
    const std::vector<std::uint8_t> bytes = read_file(test::dejavu_sans());
    auto reference = reference::ReferenceFont::open(bytes, 0);
    ASSERT_TRUE(reference);
    constexpr double size = 48;
    const RasterSettings settings{RasterMode::lcd_unfiltered, 0.001};
    double worst = 0, sum = 0;
    std::size_t samples = 0;
    for (char32_t c = U'!'; c <= U'~'; ++c) {
        const GlyphId glyph = font.glyph_for(c);
        auto bitmap = rasterize_glyph(font, glyph, size, settings);
        ASSERT_TRUE(bitmap) << bitmap.error().message;
        const auto outline = reference->outline(static_cast<int>(glyph));
        ASSERT_TRUE(outline);
        const reference::Placement at{size / reference->units_per_em(), -static_cast<double>(bitmap->left),
                                      -static_cast<double>(bitmap->top)};
        const reference::CoverageGrid exact = reference::rasterize_nonzero(
            reference::flatten_outline(*outline, at), 3 * bitmap->width, bitmap->height, 1.0 / 3.0, 1.0);
        ASSERT_EQ(exact.coverage.size(), bitmap->rgb.size());
        for (std::size_t i = 0; i < exact.coverage.size(); ++i) {
            const double e = std::clamp(exact.coverage[i], 0.0, 1.0) * 255.0;
            if (e < 1e-6 && bitmap->rgb[i] == 0) continue;
            const double d = std::abs(e - bitmap->rgb[i]);
            worst = std::max(worst, d);
            sum += d;
            ++samples;
        }
    }
    ASSERT_GT(samples, 10000u);
    RecordProperty("worst_levels", std::to_string(worst));
    RecordProperty("mean_levels", std::to_string(sum / static_cast<double>(samples)));
    EXPECT_LE(worst, 2.0);
    EXPECT_LE(sum / static_cast<double>(samples), 0.15);
}
