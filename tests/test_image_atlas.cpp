#include <lucid/gfx/image_atlas.hpp>

#include <gtest/gtest.h>

#include <vector>

using namespace lucid;

namespace {
std::vector<std::uint8_t> solid(int w, int h, std::uint8_t v) {
    return std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4, v);
}
}  // namespace

TEST(ImageAtlas, CopiesImagesInAndReportsTheDirtyRegion) {
    ImageAtlas atlas(64, 64, 256);
    (void)atlas.take_dirty();  // the first upload is the whole image
    auto a = atlas.insert(8, 6, solid(8, 6, 7));
    ASSERT_TRUE(a);
    const auto px = atlas.pixels();
    EXPECT_EQ(px[(static_cast<std::size_t>(a->rect.y) * atlas.width() + a->rect.x) * 4], 7);
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_FALSE(d->resized);
    EXPECT_EQ(d->rect.width, 8);
    EXPECT_EQ(d->rect.height, 6);
    EXPECT_FALSE(atlas.take_dirty());
}

TEST(ImageAtlas, GrowsWiderForWideImagesAndKeepsEarlierPixels) {
    ImageAtlas atlas(64, 64, 512);
    auto small = atlas.insert(10, 10, solid(10, 10, 99));
    ASSERT_TRUE(small);
    auto wide = atlas.insert(300, 20, solid(300, 20, 5));
    ASSERT_TRUE(wide) << wide.error().message;
    EXPECT_GE(atlas.width(), 301);
    EXPECT_EQ(atlas.pixels()[(static_cast<std::size_t>(small->rect.y) * atlas.width() + small->rect.x) * 4], 99);
    auto d = atlas.take_dirty();
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->resized);
}

TEST(ImageAtlas, RejectsBadSizesAndReportsFull) {
    ImageAtlas atlas(32, 32, 64);
    EXPECT_EQ(atlas.insert(0, 4, {}).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(atlas.insert(4, 4, solid(3, 4, 1)).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(atlas.insert(100, 4, solid(100, 4, 1)).error().code, ErrorCode::glyph_too_large);
    Result<ImageEntry> r = ImageEntry{};
    int n = 0;
    while ((r = atlas.insert(30, 30, solid(30, 30, 1))) && n < 100) ++n;
    EXPECT_EQ(n, 4);
    EXPECT_EQ(r.error().code, ErrorCode::atlas_full);
}

// Removing entries frees their space: inserting and removing the same
// images again and again never grows the atlas (the inspector's thumbnails
// on every reopen of a file grew it to its largest size before).
TEST(ImageAtlas, RemovedEntriesMakeRoomAndTheAtlasStopsGrowing) {
    ImageAtlas atlas(64, 64, 4096);
    const ImageEntry icon = atlas.insert(8, 8, solid(8, 8, 9)).value();
    for (int round = 0; round < 200; ++round) {
        std::vector<ImageEntry> thumbnails;
        for (int i = 0; i < 3; ++i) thumbnails.push_back(atlas.insert(20, 20, solid(20, 20, 1)).value());
        EXPECT_EQ(atlas.entry_count(), 4u);
        for (const ImageEntry& e : thumbnails) EXPECT_TRUE(atlas.remove(e));
        EXPECT_FALSE(atlas.remove(thumbnails[0]));  // freed already: refused, nothing changes
    }
    EXPECT_EQ(atlas.width(), 64);
    EXPECT_EQ(atlas.height(), 64);
    EXPECT_EQ(atlas.entry_count(), 1u);
    // The icon was never touched: its texels are still there.
    const auto px = atlas.pixels();
    EXPECT_EQ(px[(static_cast<std::size_t>(icon.rect.y) * 64 + icon.rect.x) * 4], 9);
    EXPECT_FALSE(atlas.remove(ImageEntry{}));  // never inserted
}
