#include "text/glyph_atlas.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace lucid;

namespace {
std::vector<std::uint8_t> solid(int w, int h, std::uint8_t v) {
    return std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, v);
}
}  // namespace

TEST(GlyphAtlas, FirstUploadIsTheWholeImage) {
    GlyphAtlas atlas(64, 32, 64);
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->resized);
    EXPECT_EQ(d->rect.width, 64);
    EXPECT_EQ(d->rect.height, 32);
    EXPECT_FALSE(atlas.take_dirty());
}

TEST(GlyphAtlas, EntriesAreSeparatedByAGapAndCopiedExactly) {
    GlyphAtlas atlas(64, 32, 64);
    (void)atlas.take_dirty();
    auto a = atlas.insert(5, 4, solid(5, 4, 200));
    auto b = atlas.insert(3, 4, solid(3, 4, 100));
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->x, 0);
    EXPECT_EQ(b->x, 6);  // one texel gap
    const auto px = atlas.pixels();
    EXPECT_EQ(px[(0 * 64 + 4) * 3], 200);
    EXPECT_EQ(px[(0 * 64 + 5) * 3], 0);    // the gap stays empty
    EXPECT_EQ(px[(3 * 64 + 8) * 3 + 2], 100);
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_FALSE(d->resized);
    EXPECT_EQ(d->rect.x, 0);
    EXPECT_EQ(d->rect.width, 9);  // union of both entries, not the whole atlas
    EXPECT_EQ(d->rect.height, 4);
    EXPECT_FALSE(atlas.take_dirty());
}

TEST(GlyphAtlas, GrowsThenReportsFullClearly) {
    GlyphAtlas atlas(32, 16, 32);
    int inserted = 0;
    Result<AtlasRect> r = AtlasRect{};
    while ((r = atlas.insert(30, 7, solid(30, 7, 1)))) ++inserted;
    EXPECT_EQ(inserted, 4);  // two 8-texel shelves per 16 rows, grown once to 32
    EXPECT_EQ(atlas.height(), 32);
    EXPECT_EQ(r.error().code, ErrorCode::atlas_full);
    EXPECT_NE(r.error().message.find("full"), std::string::npos);
    // Nothing was corrupted: earlier entries are intact.
    EXPECT_EQ(atlas.pixels()[0], 1);
    EXPECT_EQ(atlas.entry_count(), 4u);
}

TEST(GlyphAtlas, RejectsEntriesLargerThanAnyPage) {
    GlyphAtlas atlas(32, 16, 32);
    auto r = atlas.insert(40, 4, solid(40, 4, 1));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::glyph_too_large);
    auto wrong = atlas.insert(4, 4, solid(3, 4, 1));
    EXPECT_EQ(wrong.error().code, ErrorCode::invalid_argument);
}

TEST(GlyphAtlas, OccupancyCountsEntryTexels) {
    GlyphAtlas atlas(32, 16, 16);
    ASSERT_TRUE(atlas.insert(8, 8, solid(8, 8, 1)));
    EXPECT_DOUBLE_EQ(atlas.occupancy(), 64.0 / (32 * 16));
}
