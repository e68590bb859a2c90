// Text halos as atlas entries (lucid/text/glyph_halo.hpp): the entry is the
// halo sampled at its texel centres, exactly zero past its margin, cached
// like a glyph; drawn with a shift, it is interpolated across the shift,
// and that interpolation's error against the halo evaluated at each pixel
// (what the shader computed before) is measured here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <lucid/gfx/shading_model.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/glyph_halo.hpp>
#include <lucid/text/glyph_raster.hpp>
#include "support/test_fonts.hpp"

namespace lucid {
namespace {

constexpr GlyphHalo outline_1{HaloShape::outline, 1.0f};
constexpr GlyphHalo outline_125{HaloShape::outline, 1.25f};
constexpr GlyphHalo outline_3{HaloShape::outline, 3.0f};
constexpr GlyphHalo soft_2{HaloShape::soft, 2.0f};
constexpr GlyphHalo soft_8{HaloShape::soft, 8.0f};

class GlyphHalos : public ::testing::Test {
protected:
    Font font_ = test::load_font(test::dejavu_sans());

    GlyphBitmap glyph(char32_t c, double size = 22.0) {
        auto g = rasterize_glyph(font_, font_.glyph_for(c), size);
        EXPECT_TRUE(g);
        return g ? std::move(g).value() : GlyphBitmap{};
    }

    static float subpixel(const GlyphBitmap& b, int x, int y, int k) {  // 0 outside
        if (x < 0 || y < 0 || x >= b.width || y >= b.height) return 0.0f;
        return b.rgb[(static_cast<std::size_t>(y) * b.width + x) * 3 + k] / 255.0f;
    }
};

TEST_F(GlyphHalos, TheEntryIsTheGlyphsBoxGrownByItsMargin) {
    const GlyphBitmap g = glyph(U'R');
    ASSERT_FALSE(g.empty());
    for (const GlyphHalo& h : {outline_1, outline_125, outline_3, soft_2, soft_8}) {
        const int m = glyph_halo_margin(h);
        EXPECT_EQ(m, static_cast<int>(std::ceil((h.shape == HaloShape::soft ? 1.5f * h.radius : h.radius) + 0.5f)));
        const GlyphBitmap halo = make_glyph_halo(g, h);
        EXPECT_EQ(halo.width, g.width + 2 * m + 1);
        EXPECT_EQ(halo.height, g.height + 2 * m);
        EXPECT_EQ(halo.left, g.left - m);
        EXPECT_EQ(halo.top, g.top - m);
        ASSERT_EQ(halo.rgb.size(), static_cast<std::size_t>(halo.width) * halo.height * 3);
    }
    EXPECT_TRUE(make_glyph_halo(glyph(U' '), outline_1).empty());
    EXPECT_TRUE(make_glyph_halo(g, {}).empty());
    EXPECT_EQ(glyph_halo_work(g.width, g.height, {}), 0u);
    // Three samples a texel, one unit a tap.
    EXPECT_EQ(glyph_halo_work(g.width, g.height, outline_1),
              3 * static_cast<std::uint64_t>(g.width + 5) * (g.height + 4) * 13);
    EXPECT_EQ(glyph_halo_work(g.width, g.height, outline_3),
              3 * static_cast<std::uint64_t>(g.width + 9) * (g.height + 8) * 25);
}

// Each texel holds the exact halo at its three subpixel centres, to 8 bits;
// past the entry the exact halo is zero, so the atlas's zero outside an
// entry is exact too, and so is the last column, so a shift of up to a
// pixel loses nothing.
TEST_F(GlyphHalos, TexelsAreTheExactHaloAtTheirSubpixelsAndZeroPastTheMargin) {
    for (const char32_t c : {U'R', U'g', U'.', U'W'}) {
        const GlyphBitmap g = glyph(c);
        for (const GlyphHalo& h : {outline_1, outline_125, outline_3, soft_2, soft_8}) {
            const int m = glyph_halo_margin(h);
            const GlyphBitmap halo = make_glyph_halo(g, h);
            for (int y = -1; y <= halo.height; ++y) {
                for (int x = -1; x <= halo.width; ++x) {
                    for (int k = 0; k < 3; ++k) {
                        const float exact = glyph_halo_at(g, static_cast<float>(x - m) + (k + 0.5f) / 3.0f,
                                                          static_cast<float>(y - m) + 0.5f, h);
                        const bool inside = x >= 0 && y >= 0 && x < halo.width && y < halo.height;
                        if (!inside || x == halo.width - 1) {
                            ASSERT_EQ(exact, 0.0f) << "outside the entry at " << x << "," << y;
                        } else {
                            ASSERT_NEAR(subpixel(halo, x, y, k), std::clamp(exact, 0.0f, 1.0f), 0.5f / 255.0f + 1e-6f);
                        }
                    }
                }
            }
        }
    }
}

// The halo's error, drawn from its entry (three samples a pixel, the shift
// resampled between thirds of a pixel, as ui.frag draws it) and evaluated
// per pixel as the shader did before entries (one sample at the pixel's
// centre), against the halo averaged across the pixel (12 samples): shifts
// 0 to 0.95 in twentieths, four glyphs at 16 px, the HUD's radii and beyond.
// The figures are printed (docs/ARCHITECTURE.md quotes them); the bounds are those
// measured, rounded up, and the entries are never the less accurate.
TEST_F(GlyphHalos, EntriesAreCloserToTheHaloAcrossEachPixelThanOneSampleAtItsCentre) {
    struct Case {
        GlyphHalo halo;
        float max_error;  // of the entry, in coverage (1 = full)
    } cases[] = {{outline_1, 0.035f}, {outline_125, 0.04f}, {outline_3, 0.04f}, {soft_2, 0.015f}, {soft_8, 0.01f}};
    for (const Case& k : cases) {
        double worst_entry = 0, worst_centre = 0, sum_entry = 0, sum_centre = 0;
        std::size_t n = 0;
        for (const char32_t c : {U'R', U'g', U'.', U'W'}) {
            const GlyphBitmap g = glyph(c, 16.0);
            const int m = glyph_halo_margin(k.halo);
            const GlyphBitmap halo = make_glyph_halo(g, k.halo);
            const auto exact = [&](float qx, float qy) { return std::clamp(glyph_halo_at(g, qx, qy, k.halo), 0.0f, 1.0f); };
            for (int s = 0; s < 20; ++s) {
                const float shift = static_cast<float>(s) / 20.0f;
                for (int y = 0; y < halo.height; ++y) {
                    const float qy = static_cast<float>(y - m) + 0.5f;
                    for (int x = 0; x < halo.width; ++x) {
                        const auto texel = [&](int tx) {
                            return shading::Vec3{subpixel(halo, tx, y, 0), subpixel(halo, tx, y, 1), subpixel(halo, tx, y, 2)};
                        };
                        const shading::Vec3 cov =
                            shading::shifted_coverage(texel(x - 2), texel(x - 1), texel(x), texel(x + 1), shift,
                                                      ShiftKernel::linear);  // as DrawList draws halos
                        const float drawn = (cov[0] + cov[1] + cov[2]) / 3.0f;
                        const float left = static_cast<float>(x - m) - shift;
                        float across = 0;
                        for (int i = 0; i < 12; ++i) across += exact(left + (i + 0.5f) / 12.0f, qy);
                        across /= 12.0f;
                        const float centre = exact(left + 0.5f, qy);
                        worst_entry = std::max(worst_entry, static_cast<double>(std::fabs(drawn - across)));
                        worst_centre = std::max(worst_centre, static_cast<double>(std::fabs(centre - across)));
                        sum_entry += std::fabs(drawn - across);
                        sum_centre += std::fabs(centre - across);
                        ++n;
                    }
                }
            }
        }
        std::printf("halo %s %.2f px: entry max %.4f (%.1f/255) mean %.5f; centre sample max %.4f (%.1f/255) mean %.5f; %zu pixels\n",
                    k.halo.shape == HaloShape::soft ? "soft" : "outline", k.halo.radius, worst_entry, worst_entry * 255,
                    sum_entry / static_cast<double>(n), worst_centre, worst_centre * 255,
                    sum_centre / static_cast<double>(n), n);
        EXPECT_LE(worst_entry, k.max_error) << k.halo.radius;
        EXPECT_LE(worst_entry, worst_centre) << k.halo.radius;
        EXPECT_LE(sum_entry, sum_centre) << k.halo.radius;
    }
}

TEST_F(GlyphHalos, TheCacheKeepsOneEntryPerHaloBesideTheGlyphs) {
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    const GlyphId r = font_.glyph_for(U'R');
    auto plain = cache.get_or_insert(font_, r, 22.0);
    ASSERT_TRUE(plain);
    auto ringed = cache.get_or_insert(font_, r, 22.0, {}, {}, outline_125);
    ASSERT_TRUE(ringed) << ringed.error().message;
    auto soft = cache.get_or_insert(font_, r, 22.0, {}, {}, soft_2);
    ASSERT_TRUE(soft);
    EXPECT_EQ(cache.size(), 3u);
    EXPECT_EQ(cache.stats().halos, 2u);
    EXPECT_NE(ringed->rect.x * 100000 + ringed->rect.y, plain->rect.x * 100000 + plain->rect.y);
    const int m = glyph_halo_margin(outline_125);
    EXPECT_EQ(ringed->rect.width, plain->rect.width + 2 * m + 1);
    EXPECT_EQ(ringed->rect.height, plain->rect.height + 2 * m);
    EXPECT_EQ(ringed->left, plain->left - m);
    EXPECT_EQ(ringed->top, plain->top - m);
    // The entry's texels are make_glyph_halo of the glyph's.
    auto bitmap = rasterize_glyph(font_, r, 22.0);
    ASSERT_TRUE(bitmap);
    const GlyphBitmap expected = make_glyph_halo(*bitmap, outline_125);
    for (int y = 0; y < expected.height; ++y) {
        for (int x = 0; x < expected.width; ++x) {
            const std::size_t at = (static_cast<std::size_t>(ringed->rect.y + y) * atlas.width() + ringed->rect.x + x) * 3;
            ASSERT_EQ(atlas.pixels()[at], expected.rgb[(static_cast<std::size_t>(y) * expected.width + x) * 3]);
        }
    }
    // Looked up again: a hit. Radii within 1/128 px share the entry.
    const auto misses = cache.stats().misses;
    auto again = cache.get_or_insert(font_, r, 22.0, {}, {}, {HaloShape::outline, 1.252f});
    ASSERT_TRUE(again);
    EXPECT_EQ(again->rect.x, ringed->rect.x);
    EXPECT_EQ(again->rect.y, ringed->rect.y);
    EXPECT_EQ(cache.stats().misses, misses);
    EXPECT_EQ(cache.stats().halos, 2u);
    // A blank glyph has a blank halo, made without reading anything.
    auto space = cache.get_or_insert(font_, font_.glyph_for(U' '), 22.0, {}, {}, outline_3);
    ASSERT_TRUE(space);
    EXPECT_TRUE(space->empty());
}

TEST_F(GlyphHalos, BadRadiiAreRejectedByName) {
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    const GlyphId r = font_.glyph_for(U'R');
    for (const float radius : {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(),
                               std::numeric_limits<float>::infinity(), max_glyph_halo_px * 1.01f}) {
        auto bad = cache.get_or_insert(font_, r, 22.0, {}, {}, {HaloShape::outline, radius});
        ASSERT_FALSE(bad) << radius;
        EXPECT_EQ(bad.error().code, ErrorCode::invalid_argument);
        EXPECT_NE(bad.error().message.find("halo radius"), std::string::npos) << bad.error().message;
    }
    EXPECT_EQ(cache.size(), 0u);
}

// A halo counts against the frame's raster budget: past it, the halo waits
// for the next frame (its glyph is drawn now), and then it is made.
TEST_F(GlyphHalos, AHaloPastTheFramesBudgetIsMadeInTheNextFrame) {
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    const GlyphId r = font_.glyph_for(U'R'), w = font_.glyph_for(U'W');
    cache.begin_frame();
    auto glyph = cache.get_or_insert(font_, r, 48.0);
    ASSERT_TRUE(glyph);
    // Room for the halo in a frame, but not after the glyph's own raster.
    const std::uint64_t halo_work = glyph_halo_work(glyph->rect.width, glyph->rect.height, soft_8);
    cache.set_raster_budget(halo_work + cache.frame_work() - 1);
    auto later = cache.get_or_insert(font_, r, 48.0, {}, {}, soft_8);
    ASSERT_TRUE(later);
    EXPECT_TRUE(later->deferred);
    EXPECT_TRUE(later->empty());
    cache.set_raster_budget(default_raster_budget);
    cache.begin_frame();
    auto made = cache.get_or_insert(font_, r, 48.0, {}, {}, soft_8);
    ASSERT_TRUE(made);
    EXPECT_FALSE(made->deferred);
    EXPECT_FALSE(made->empty());
    EXPECT_EQ(cache.stats().halos, 1u);
    // A halo that alone costs more than a whole frame's budget is skipped,
    // with the font's one warning, and the glyph is drawn without it.
    cache.set_raster_budget(glyph_raster_overhead_work * 4);
    cache.begin_frame();
    auto glyph_w = cache.get_or_insert(font_, w, 10.0);
    ASSERT_TRUE(glyph_w);
    ASSERT_FALSE(glyph_w->empty());
    cache.begin_frame();
    auto skipped = cache.get_or_insert(font_, w, 10.0, {}, {}, soft_8);
    ASSERT_TRUE(skipped);
    EXPECT_TRUE(skipped->empty());
    EXPECT_FALSE(skipped->deferred);
    bool warned = false;
    for (const std::string& warning : font_.warnings()) warned |= warning.find("shadow") != std::string::npos;
    EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace lucid
