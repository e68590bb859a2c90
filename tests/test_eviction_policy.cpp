// GlyphCache's EvictionPolicy (issue #6): LRU drops the oldest glyphs one by
// one until the new one fits; flush_stale drops every glyph not used this
// frame at once. Both keep this frame's glyphs and their pixels.
#include <gtest/gtest.h>

#include <vector>

#include "support/atlas_read_back.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/glyph_cache.hpp>

namespace lucid {
namespace {

// One glyph under different flatness values: distinct keys with the same
// box, so each entry takes the same room.
RasterSettings key(int i) {
    RasterSettings s;
    s.curve_flatness_px = 0.05 + 0.01 * i;
    return s;
}

class EvictionPolicyTest : public ::testing::Test {
protected:
    // How many keys one 64x64 atlas holds.
    int capacity() {
        GlyphAtlas atlas(64, 64, 64);
        GlyphCache cache(atlas);
        int n = 0;
        while (cache.get_or_insert(font, o, 16, key(n))) ++n;
        return n;
    }
    // Fills the atlas with one new key per frame; returns the count.
    int fill(GlyphCache& cache) {
        const int n = capacity();
        for (int i = 0; i < n; ++i) {
            cache.begin_frame();
            EXPECT_TRUE(cache.get_or_insert(font, o, 16, key(i)));
        }
        return n;
    }
    const Font font = test::load_font(test::dejavu_sans());
    const GlyphId o = font.glyph_for(U'o');
};

TEST_F(EvictionPolicyTest, LruIsTheDefaultAndEvictsOnlyWhatTheNewGlyphNeeds) {
    GlyphAtlas atlas(64, 64, 64);
    GlyphCache cache(atlas);
    EXPECT_EQ(cache.eviction(), EvictionPolicy::lru);
    const int n = fill(cache);
    ASSERT_GE(n, 4);
    cache.begin_frame();
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, key(n)));
    EXPECT_EQ(cache.stats().evictions, 1u);
    EXPECT_EQ(cache.stats().flushes, 0u);
    EXPECT_EQ(cache.size(), static_cast<std::size_t>(n));
}

TEST_F(EvictionPolicyTest, FlushStaleEvictsEveryGlyphNotUsedThisFrameAtOnce) {
    GlyphAtlas atlas(64, 64, 64);
    GlyphCache cache(atlas, EvictionPolicy::flush_stale);
    const int n = fill(cache);
    ASSERT_GE(n, 4);
    cache.begin_frame();
    // Two glyphs of this frame, then one that needs room.
    const CachedGlyph kept0 = *cache.get_or_insert(font, o, 16, key(0));
    const CachedGlyph kept1 = *cache.get_or_insert(font, o, 16, key(n - 1));
    const auto kept0_pixels = test::read_back(atlas, kept0.rect);
    const auto kept1_pixels = test::read_back(atlas, kept1.rect);
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, key(n)));
    EXPECT_EQ(cache.stats().flushes, 1u);
    EXPECT_EQ(cache.stats().evictions, static_cast<std::uint64_t>(n - 2));
    EXPECT_EQ(cache.size(), 3u);
    EXPECT_EQ(atlas.entry_count(), 3u);
    // This frame's glyphs kept their rects and their pixels.
    const auto misses = cache.stats().misses;
    EXPECT_EQ(cache.get_or_insert(font, o, 16, key(0))->rect.x, kept0.rect.x);
    EXPECT_EQ(cache.get_or_insert(font, o, 16, key(n - 1))->rect.y, kept1.rect.y);
    EXPECT_EQ(cache.stats().misses, misses);
    EXPECT_EQ(test::read_back(atlas, kept0.rect), kept0_pixels);
    EXPECT_EQ(test::read_back(atlas, kept1.rect), kept1_pixels);
    // The flushed ones come back as misses, into the room the flush made: no second flush.
    for (int i = 1; i < n - 2; ++i) ASSERT_TRUE(cache.get_or_insert(font, o, 16, key(i)));
    EXPECT_EQ(cache.stats().misses, misses + static_cast<std::uint64_t>(n - 3));
    EXPECT_EQ(cache.stats().flushes, 1u);
}

TEST_F(EvictionPolicyTest, FlushStaleNeverDropsThisFramesGlyphs) {
    GlyphAtlas atlas(64, 64, 64);
    GlyphCache cache(atlas, EvictionPolicy::flush_stale);
    const int n = capacity();
    cache.begin_frame();
    for (int i = 0; i < n; ++i) ASSERT_TRUE(cache.get_or_insert(font, o, 16, key(i)));
    auto r = cache.get_or_insert(font, o, 16, key(n));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::atlas_full);
    EXPECT_NE(r.error().message.find("none can be evicted"), std::string::npos) << r.error().message;
    EXPECT_EQ(cache.stats().evictions, 0u);
    EXPECT_EQ(cache.stats().flushes, 0u);
    EXPECT_EQ(cache.size(), static_cast<std::size_t>(n));
}

TEST_F(EvictionPolicyTest, ThePolicyCanChangeBetweenEvictions) {
    GlyphAtlas atlas(64, 64, 64);
    GlyphCache cache(atlas);
    const int n = fill(cache);
    cache.set_eviction(EvictionPolicy::flush_stale);
    EXPECT_EQ(cache.eviction(), EvictionPolicy::flush_stale);
    cache.begin_frame();
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, key(n)));
    EXPECT_EQ(cache.stats().evictions, static_cast<std::uint64_t>(n));  // nothing was used in this frame before
    EXPECT_EQ(cache.size(), 1u);
    cache.set_eviction(EvictionPolicy::lru);
    for (int i = 0; i < n - 1; ++i) ASSERT_TRUE(cache.get_or_insert(font, o, 16, key(i)));  // refills, no eviction
    cache.begin_frame();
    ASSERT_TRUE(cache.get_or_insert(font, o, 16, key(n + 1)));
    EXPECT_EQ(cache.stats().evictions, static_cast<std::uint64_t>(n + 1));  // LRU again: one
}

}  // namespace
}  // namespace lucid
