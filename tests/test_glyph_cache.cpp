#include <lucid/text/glyph_cache.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/atlas_read_back.hpp"
#include "support/test_fonts.hpp"


using namespace lucid;

namespace {

// One glyph under different flatness values: distinct keys whose bitmaps
// all have the same box, so a freed entry makes room for exactly one other.
RasterSettings variant(int i) {
    RasterSettings s;
    s.curve_flatness_px = 0.05 + 0.01 * i;
    return s;
}

using test::read_back;

class GlyphCacheTest : public ::testing::Test {
protected:
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId o = font.glyph_for(U'o');

    // How many variants of 'o' at 16 px one 64x64 atlas holds.
    int capacity() {
        GlyphAtlas atlas(64, 64, 64);
        GlyphCache cache(atlas);
        int n = 0;
        while (cache.get_or_insert(font, o, 16, variant(n))) ++n;
        return n;
    }
};

}  // namespace

TEST_F(GlyphCacheTest, AHitAllocatesNothing) {
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    std::vector<GlyphId> glyphs;
    for (char32_t c : std::u32string(U"The quick brown fox, 0123456789")) glyphs.push_back(font.glyph_for(c));
    const std::size_t at_start = lucid::test::heap_allocations();
    for (GlyphId g : glyphs) ASSERT_TRUE(cache.get_or_insert(font, g, 14.5));
    EXPECT_GT(lucid::test::heap_allocations() - at_start, 0u);  // misses do allocate: the counter works

    const std::size_t before = lucid::test::heap_allocations();
    bool all_ok = true;
    for (int frame = 0; frame < 10; ++frame) {
        cache.begin_frame();
        for (GlyphId g : glyphs) all_ok &= cache.get_or_insert(font, g, 14.5).ok();
    }
    const std::size_t allocated = lucid::test::heap_allocations() - before;
    EXPECT_TRUE(all_ok);
    EXPECT_EQ(allocated, 0u);
    EXPECT_EQ(cache.stats().misses, cache.size());  // nothing missed after the first pass
}

TEST_F(GlyphCacheTest, SizesShareAnEntryWithin1_64Px) {
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    ASSERT_TRUE(cache.get_or_insert(font, o, 12.0));
    ASSERT_TRUE(cache.get_or_insert(font, o, 12.0 + 0.4 / 64));
    EXPECT_EQ(cache.stats().hits, 1u);
    ASSERT_TRUE(cache.get_or_insert(font, o, 12.0 + 1.0 / 64));
    RasterSettings gray;
    gray.mode = RasterMode::pixel;
    ASSERT_TRUE(cache.get_or_insert(font, o, 12.0, gray));
    EXPECT_EQ(cache.stats().misses, 3u);
    EXPECT_EQ(cache.size(), 3u);
}

TEST_F(GlyphCacheTest, EvictsTheLeastRecentlyUsedGlyphFirst) {
    const int n = capacity();
    ASSERT_GE(n, 4);
    GlyphAtlas atlas(64, 64, 64);
    GlyphCache cache(atlas);
    for (int i = 0; i < n; ++i) {  // one new glyph per frame fills the atlas
        cache.begin_frame();
        ASSERT_TRUE(cache.get_or_insert(font, o, 16, variant(i)));
    }
    cache.begin_frame();
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, variant(0)));  // the oldest is used again
    cache.begin_frame();
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, variant(n)));  // needs room
    EXPECT_EQ(cache.stats().evictions, 1u);
    EXPECT_EQ(cache.size(), static_cast<std::size_t>(n));

    cache.begin_frame();
    const auto misses = cache.stats().misses;
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, variant(0)));
    EXPECT_EQ(cache.stats().misses, misses);      // kept: it was used more recently than variant 1
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, variant(1)));
    EXPECT_EQ(cache.stats().misses, misses + 1);  // variant 1 was the one evicted...
    EXPECT_EQ(cache.stats().evictions, 2u);       // ...and coming back evicted variant 2
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, variant(3)));
    EXPECT_EQ(cache.stats().misses, misses + 1);
}

TEST_F(GlyphCacheTest, NeverEvictsAGlyphUsedInTheCurrentFrame) {
    const int n = capacity();
    const int first_frame = n / 2;
    GlyphAtlas atlas(64, 64, 64);
    GlyphCache cache(atlas);
    cache.begin_frame();
    for (int i = 0; i < first_frame; ++i) ASSERT_TRUE(cache.get_or_insert(font, o, 16, variant(i)));

    cache.begin_frame();
    std::vector<std::pair<int, CachedGlyph>> in_use;
    for (int i = 0; i < 2; ++i) in_use.emplace_back(i, *cache.get_or_insert(font, o, 16, variant(i)));
    Result<CachedGlyph> r = CachedGlyph{};
    int next = first_frame;
    while ((r = cache.get_or_insert(font, o, 16, variant(next)))) in_use.emplace_back(next++, *r);
    ASSERT_EQ(r.error().code, ErrorCode::atlas_full);
    EXPECT_EQ(in_use.size(), static_cast<std::size_t>(n));  // the whole atlas is this frame's
    EXPECT_EQ(cache.stats().evictions, static_cast<std::uint64_t>(first_frame - 2));  // every unused glyph went
    const std::string& message = r.error().message;
    EXPECT_EQ(message.find("glyph atlas is full: no room for a "), 0u) << message;
    EXPECT_NE(message.find(" glyph in 64x64 texels holding " + std::to_string(n) +
                           " glyphs, and it cannot grow (largest side 64); all of them were used in frame 2, so "
                           "none can be evicted"),
              std::string::npos) << message;

    // Every glyph handed out this frame is still there, intact, at its rect.
    const auto hits = cache.stats().hits;
    for (const auto& [i, glyph] : in_use) {
        auto again = cache.get_or_insert(font, o, 16, variant(i));
        ASSERT_TRUE(again);
        EXPECT_EQ(again->rect.x, glyph.rect.x);
        EXPECT_EQ(again->rect.y, glyph.rect.y);
        auto bitmap = rasterize_glyph(font, o, 16, variant(i));
        ASSERT_TRUE(bitmap);
        EXPECT_EQ(read_back(atlas, glyph.rect), bitmap->rgb) << i;
    }
    EXPECT_EQ(cache.stats().hits, hits + n);

    cache.begin_frame();  // next frame: the old glyphs may go
    EXPECT_TRUE(cache.get_or_insert(font, o, 16, variant(next)));
}

// Hits are served by per-face tables (16 at most) over the entries. With
// more faces than tables, evictions under way and offsets the tables do not
// hold, every lookup must still hand out its own glyph's bitmap.
TEST_F(GlyphCacheTest, EveryLookupFindsItsOwnGlyphWithMoreFacesThanTablesAndEvictions) {
    GlyphAtlas atlas(128, 128, 128);  // far too small for all: evictions are certain
    GlyphCache cache(atlas);
    const GlyphId glyphs[] = {o, font.glyph_for(U'A'), font.glyph_for(U'g'), font.glyph_for(U'W')};
    constexpr int faces = 24;
    std::uint32_t seed = 12345;
    const auto next = [&seed](std::uint32_t n) {
        seed = seed * 1664525u + 1013904223u;
        return (seed >> 8) % n;
    };
    std::uint64_t checked = 0;
    for (int step = 0; step < 600; ++step) {
        if (step % 3 == 0) cache.begin_frame();
        const double size = 10 + 0.5 * static_cast<double>(next(faces));
        const GlyphId g = glyphs[next(4)];
        const ShiftVariant shift{static_cast<int>(next(2)), 2};  // index 1: an offset no table holds
        auto got = cache.get_or_insert(font, g, size, {}, shift);
        ASSERT_TRUE(got) << got.error().message;
        auto bitmap = rasterize_glyph(font, g, size, {}, shift_variant_offset_px(shift));
        ASSERT_TRUE(bitmap);
        ASSERT_EQ(got->rect.width, bitmap->width) << step;
        ASSERT_EQ(got->rect.height, bitmap->height) << step;
        EXPECT_EQ(got->left, bitmap->left) << step;
        EXPECT_EQ(got->top, bitmap->top) << step;
        ASSERT_EQ(read_back(atlas, got->rect), bitmap->rgb) << step;
        ++checked;
    }
    EXPECT_EQ(checked, 600u);
    EXPECT_GT(cache.stats().evictions, 50u);
    EXPECT_GT(cache.stats().hits, 50u);
    EXPECT_EQ(cache.stats().hits + cache.stats().misses, 600u);
}

TEST_F(GlyphCacheTest, WithoutFramesNothingIsEvicted) {
    const int n = capacity();
    GlyphAtlas atlas(64, 64, 64);
    GlyphCache cache(atlas);
    for (int i = 0; i < n; ++i) ASSERT_TRUE(cache.get_or_insert(font, o, 16, variant(i)));
    auto r = cache.get_or_insert(font, o, 16, variant(n));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::atlas_full);
    EXPECT_EQ(cache.stats().evictions, 0u);
}

// The path of a glyph larger than the page: the atlas doubles its height,
// and its width when no column can become wide enough, until the glyph
// fits, up to the maximum side; everything cached before keeps its place.
TEST_F(GlyphCacheTest, A1024PxGlyphGrowsTheAtlasToFit) {
    GlyphAtlas atlas(1024, 256, 4096);
    GlyphCache cache(atlas);
    auto small = cache.get_or_insert(font, o, 16);
    ASSERT_TRUE(small);
    const auto small_pixels = read_back(atlas, small->rect);
    // 949x747, 890x899, then 1067x747 and 1669x775 bitmaps: wider than the page.
    for (char32_t c : {U'W', U'@', U'\u0416', U'\u2031'}) {
        const GlyphId g = font.glyph_for(c);
        auto huge = cache.get_or_insert(font, g, 1024);
        ASSERT_TRUE(huge) << huge.error().message;
        ASSERT_FALSE(huge->empty());
        auto bitmap = rasterize_glyph(font, g, 1024);
        ASSERT_TRUE(bitmap);
        EXPECT_EQ(huge->rect.width, bitmap->width);
        EXPECT_EQ(huge->rect.height, bitmap->height);
        EXPECT_EQ(read_back(atlas, huge->rect), bitmap->rgb);
    }
    EXPECT_GE(atlas.width(), 2048);  // the 949-texel W already needs more than 1024 - 256
    EXPECT_LE(atlas.width(), 4096);
    EXPECT_GE(atlas.height(), 1024);
    EXPECT_EQ(read_back(atlas, small->rect), small_pixels);
    ASSERT_TRUE(cache.get_or_insert(font, o, 16));
    EXPECT_EQ(cache.stats().hits, 1u);
}

// No page can hold it, nor the 1024 px missing-glyph box: the glyph is
// skipped (an empty entry, cached), the font says so once, and the text
// around it still draws (tests/test_hostile_glyphs.cpp draws the box).
TEST_F(GlyphCacheTest, AGlyphLargerThanTheLargestPageIsSkippedWithAWarning) {
    GlyphAtlas atlas(256, 256, 512);
    GlyphCache cache(atlas);
    auto r = cache.get_or_insert(font, font.glyph_for(U'W'), 1024);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_TRUE(r->empty());
    ASSERT_EQ(font.warnings().size(), 1u);
    EXPECT_NE(font.warnings()[0].find("does not fit the largest atlas page of 512x512 texels"), std::string::npos)
        << font.warnings()[0];
    EXPECT_NE(font.warnings()[0].find("skipped"), std::string::npos) << font.warnings()[0];
    EXPECT_EQ(cache.size(), 1u);
    EXPECT_TRUE(cache.get_or_insert(font, font.glyph_for(U'W'), 1024));  // a hit: not rasterized again
    EXPECT_EQ(cache.stats().hits, 1u);
    EXPECT_TRUE(cache.get_or_insert(font, o, 16));  // the cache still works
    EXPECT_EQ(font.warnings().size(), 1u);
}
