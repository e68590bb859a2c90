#include <lucid/text/glyph_atlas.hpp>

#include <gtest/gtest.h>

#include "support/atlas_read_back.hpp"

#include <vector>

using namespace lucid;

namespace {

std::vector<std::uint8_t> solid(int w, int h, std::uint8_t v) {
    return std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, v);
}

// A bitmap whose every byte depends on its position and on `seed`.
std::vector<std::uint8_t> pattern(int w, int h, int seed) {
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(1 + (i * 7 + seed * 31) % 250);
    return rgb;
}

using test::read_back;

std::uint64_t area(const AtlasRect& r) { return std::uint64_t{r.width} * r.height; }

}  // namespace

TEST(GlyphAtlas, FirstUploadIsTheWholeImage) {
    GlyphAtlas atlas(64, 32, 64);
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->resized);
    EXPECT_EQ(d->rect.width, 64);
    EXPECT_EQ(d->rect.height, 32);
    ASSERT_EQ(d->rects.size(), 1u);
    EXPECT_EQ(d->rects[0].width, 64);
    EXPECT_FALSE(atlas.take_dirty());
}

TEST(GlyphAtlas, EntriesAreSeparatedByAGapAndCopiedExactly) {
    GlyphAtlas atlas(64, 32, 64);
    (void)atlas.take_dirty();
    auto a = atlas.insert(5, 4, solid(5, 4, 200));
    auto b = atlas.insert(3, 4, solid(3, 4, 100));
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->rect.x, 0);
    EXPECT_EQ(b->rect.x, 6);  // one texel gap
    const auto px = atlas.pixels();
    EXPECT_EQ(px[(0 * 64 + 4) * 3], 200);
    EXPECT_EQ(px[(0 * 64 + 5) * 3], 0);    // the gap stays empty
    EXPECT_EQ(px[(3 * 64 + 8) * 3 + 2], 100);
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_FALSE(d->resized);
    EXPECT_EQ(d->rect.x, 0);
    EXPECT_EQ(d->rect.width, 9);  // both entries, not the whole atlas
    EXPECT_EQ(d->rect.height, 4);
    ASSERT_EQ(d->rects.size(), 1u);  // neighbours on one shelf share a rectangle
    EXPECT_EQ(d->rects[0].width, 9);
    EXPECT_FALSE(atlas.take_dirty());
}

TEST(GlyphAtlas, GrowsThenReportsFullClearly) {
    GlyphAtlas atlas(32, 16, 32);
    int inserted = 0;
    Result<AtlasAllocation> r = AtlasAllocation{};
    while ((r = atlas.insert(30, 7, solid(30, 7, 1)))) ++inserted;
    EXPECT_EQ(inserted, 4);  // two 8-texel shelves per 16 rows, grown once to 32
    EXPECT_EQ(atlas.height(), 32);
    EXPECT_EQ(r.error().code, ErrorCode::atlas_full);
    EXPECT_EQ(r.error().message,
              "glyph atlas is full: no room for a 30x7 glyph in 32x32 texels holding 4 glyphs, and it cannot grow "
              "(largest side 32)");
    // Nothing was corrupted: earlier entries are intact.
    EXPECT_EQ(atlas.pixels()[0], 1);
    EXPECT_EQ(atlas.entry_count(), 4u);
}

TEST(GlyphAtlas, GrowingTallerKeepsEveryEntryInPlace) {
    GlyphAtlas atlas(64, 16, 256);
    std::vector<AtlasAllocation> entries;
    for (int i = 0; i < 12; ++i) {
        auto r = atlas.insert(20, 9, pattern(20, 9, i));
        ASSERT_TRUE(r);
        entries.push_back(*r);
        if (i == 0) (void)atlas.take_dirty();
    }
    EXPECT_EQ(atlas.width(), 64);
    EXPECT_EQ(atlas.height(), 64);  // 16 -> 32 -> 64: four 10-row shelves of three
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->resized);
    EXPECT_EQ(d->rect.height, 64);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(read_back(atlas, entries[i].rect), pattern(20, 9, i)) << i;
}

TEST(GlyphAtlas, AnEntryWiderThanThePageWidensIt) {
    GlyphAtlas atlas(64, 32, 256);
    auto small = atlas.insert(10, 6, pattern(10, 6, 1));
    ASSERT_TRUE(small);
    (void)atlas.take_dirty();
    auto wide = atlas.insert(150, 20, pattern(150, 20, 2));
    ASSERT_TRUE(wide);
    EXPECT_EQ(atlas.width(), 256);  // 64 -> 128 -> 256 for 150 + the gap
    EXPECT_EQ(atlas.height(), 32);
    EXPECT_EQ(small->rect.x, 0);
    EXPECT_EQ(read_back(atlas, small->rect), pattern(10, 6, 1));  // rows were re-laid, the entry kept its place
    EXPECT_EQ(read_back(atlas, wide->rect), pattern(150, 20, 2));
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->resized);
    EXPECT_EQ(d->rect.width, 256);
}

TEST(GlyphAtlas, DirtyRectanglesOfDistantShelvesStayApart) {
    GlyphAtlas atlas(256, 128, 128);
    ASSERT_TRUE(atlas.insert(8, 40, solid(8, 40, 1)));      // a tall shelf at the top
    ASSERT_TRUE(atlas.insert(8, 20, solid(8, 20, 2)));      // a middle one
    (void)atlas.take_dirty();
    auto low = atlas.insert(8, 8, solid(8, 8, 3));          // a short shelf further down
    auto tall = atlas.insert(8, 40, solid(8, 40, 4));       // back on the tall shelf
    ASSERT_TRUE(low && tall);
    EXPECT_EQ(tall->rect.x, 9);
    EXPECT_EQ(tall->rect.y, 0);
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    ASSERT_EQ(d->rects.size(), 2u);
    EXPECT_EQ(d->rects[0].y, low->rect.y);
    EXPECT_EQ(area(d->rects[0]), area(low->rect));
    EXPECT_EQ(d->rects[1].x, 9);
    EXPECT_EQ(area(d->rects[1]), area(tall->rect));
    EXPECT_EQ(d->rect.y, 0);  // the bounding box
    EXPECT_EQ(d->rect.height, low->rect.y + 8);
    EXPECT_EQ(d->rect.width, 17);
}

TEST(GlyphAtlas, DirtyRectanglesMergeWhenTheListIsFull) {
    GlyphAtlas atlas(256, 256, 256);
    atlas.set_max_dirty_rects(3);
    for (int i = 1; i < 6; ++i) {  // six shelves, each with a different start of its free space
        ASSERT_TRUE(atlas.insert(30 * i - 1, 4 + 12 * i, solid(30 * i - 1, 4 + 12 * i, 9)));
    }
    (void)atlas.take_dirty();
    std::vector<AtlasRect> inserted;
    for (int i = 0; i < 6; ++i) {  // one entry per shelf, on a diagonal: merging costs texels
        auto r = atlas.insert(10, 4 + 12 * i, solid(10, 4 + 12 * i, 9));
        ASSERT_TRUE(r);
        EXPECT_EQ(r->rect.x, 30 * i);
        inserted.push_back(r->rect);
    }
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_EQ(d->rects.size(), 3u);
    for (const AtlasRect& e : inserted) {  // every changed texel is covered
        bool covered = false;
        for (const AtlasRect& r : d->rects) {
            covered |= e.x >= r.x && e.y >= r.y && e.x + e.width <= r.x + r.width && e.y + e.height <= r.y + r.height;
        }
        EXPECT_TRUE(covered) << e.y;
    }
    atlas.set_max_dirty_rects(1);  // a single union
    ASSERT_TRUE(atlas.insert(10, 4, solid(10, 4, 9)));
    ASSERT_TRUE(atlas.insert(10, 64, solid(10, 64, 9)));
    d = atlas.take_dirty();
    ASSERT_TRUE(d);
    ASSERT_EQ(d->rects.size(), 1u);
    EXPECT_EQ(area(d->rects[0]), area(d->rect));
}

TEST(GlyphAtlas, RemovedEntriesMakeRoomAgain) {
    GlyphAtlas atlas(32, 32, 32);
    auto a = atlas.insert(30, 15, solid(30, 15, 1));
    auto b = atlas.insert(30, 15, solid(30, 15, 2));
    ASSERT_TRUE(a && b);
    auto full = atlas.insert(30, 15, solid(30, 15, 3));
    ASSERT_FALSE(full);
    EXPECT_EQ(full.error().code, ErrorCode::atlas_full);
    EXPECT_TRUE(atlas.remove(a->id));
    EXPECT_FALSE(atlas.remove(a->id));
    EXPECT_EQ(atlas.entry_count(), 1u);
    auto c = atlas.insert(30, 15, solid(30, 15, 3));
    ASSERT_TRUE(c);
    EXPECT_EQ(c->rect.y, a->rect.y);
    EXPECT_EQ(read_back(atlas, b->rect), solid(30, 15, 2));
}

TEST(GlyphAtlas, RejectsEntriesLargerThanTheLargestPage) {
    GlyphAtlas atlas(32, 16, 32);
    auto wide = atlas.insert(40, 4, solid(40, 4, 1));
    ASSERT_FALSE(wide);
    EXPECT_EQ(wide.error().code, ErrorCode::glyph_too_large);
    EXPECT_EQ(wide.error().message,
              "glyph bitmap of 40x4 texels does not fit the largest atlas page of 32x32 texels (with its 1-texel gap)");
    auto tall = atlas.insert(4, 32, solid(4, 32, 1));  // 32 + the gap
    EXPECT_EQ(tall.error().code, ErrorCode::glyph_too_large);
    EXPECT_EQ(atlas.height(), 16);  // refused before growing anything
    auto wrong = atlas.insert(4, 4, solid(3, 4, 1));
    EXPECT_EQ(wrong.error().code, ErrorCode::invalid_argument);
}

TEST(GlyphAtlas, OccupancyCountsEntryTexels) {
    GlyphAtlas atlas(32, 16, 16);
    auto r = atlas.insert(8, 8, solid(8, 8, 1));
    ASSERT_TRUE(r);
    EXPECT_DOUBLE_EQ(atlas.occupancy(), 64.0 / (32 * 16));
    atlas.remove(r->id);
    EXPECT_DOUBLE_EQ(atlas.occupancy(), 0.0);
}
