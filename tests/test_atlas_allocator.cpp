#include <lucid/text/atlas_allocator.hpp>

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace lucid;

namespace {

// Marks the texels each allocation reserves (its rect plus the gap) so that
// any overlap, or anything outside the area, is caught the moment it happens.
class Coverage {
public:
    Coverage(int width, int height) : width_(width), height_(height), owner_(std::size_t(width) * height, 0) {}

    void grow(int width, int height) {
        std::vector<int> grown(std::size_t(width) * height, 0);
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x) grown[std::size_t(y) * width + x] = owner_[std::size_t(y) * width_ + x];
        owner_.swap(grown);
        width_ = width;
        height_ = height;
    }
    // Returns false at the first texel outside the area or already taken.
    bool claim(const AtlasRect& r, int gap, int who) {
        if (r.x + r.width + gap > width_ || r.y + r.height + gap > height_) return false;
        for (int y = r.y; y < r.y + r.height + gap; ++y)
            for (int x = r.x; x < r.x + r.width + gap; ++x) {
                int& o = owner_[std::size_t(y) * width_ + x];
                if (o != 0) return false;
                o = who;
            }
        return true;
    }
    void release(const AtlasRect& r, int gap) {
        for (int y = r.y; y < r.y + r.height + gap; ++y)
            for (int x = r.x; x < r.x + r.width + gap; ++x) owner_[std::size_t(y) * width_ + x] = 0;
    }

private:
    int width_, height_;
    std::vector<int> owner_;
};

}  // namespace

TEST(AtlasAllocator, PlacesEntriesOfOneHeightSideBySideWithTheGap) {
    AtlasAllocator a(64, 32, 1);
    auto first = a.allocate(5, 4);
    auto second = a.allocate(3, 4);
    ASSERT_TRUE(first && second);
    EXPECT_EQ(first->rect.x, 0);
    EXPECT_EQ(first->rect.y, 0);
    EXPECT_EQ(first->rect.width, 5);
    EXPECT_EQ(first->rect.height, 4);
    EXPECT_EQ(second->rect.x, 6);  // 5 + the gap
    EXPECT_EQ(second->rect.y, 0);
    EXPECT_EQ(a.allocation_count(), 2u);
    EXPECT_EQ(a.allocated_texels(), 5u * 4 + 3u * 4);
    EXPECT_EQ(a.shelf_count(), 1u);
}

TEST(AtlasAllocator, RefusesEmptyAndOversizedRequests) {
    AtlasAllocator a(32, 16, 1);
    EXPECT_FALSE(a.allocate(0, 4));
    EXPECT_FALSE(a.allocate(4, -1));
    EXPECT_FALSE(a.allocate(32, 4));  // 32 + the gap is wider than the area
    EXPECT_FALSE(a.allocate(4, 16));
    EXPECT_TRUE(a.allocate(31, 15));
    EXPECT_EQ(a.allocation_count(), 1u);
}

TEST(AtlasAllocator, FreedNeighboursMergeIntoOneSlot) {
    AtlasAllocator a(64, 9, 1);  // room for exactly one shelf of 8 + 1 rows
    auto left = a.allocate(20, 8), middle = a.allocate(20, 8), right = a.allocate(20, 8);
    ASSERT_TRUE(left && middle && right);
    EXPECT_EQ(right->rect.x, 42);
    EXPECT_FALSE(a.allocate(41, 8));
    ASSERT_TRUE(a.deallocate(left->id));
    EXPECT_FALSE(a.allocate(41, 8));  // 21 free texels are not enough
    ASSERT_TRUE(a.deallocate(middle->id));
    auto wide = a.allocate(41, 8);    // the two freed slots are one now
    ASSERT_TRUE(wide);
    EXPECT_EQ(wide->rect.x, 0);
}

TEST(AtlasAllocator, EmptyShelvesMergeAndAreRecutAtAnotherHeight) {
    AtlasAllocator a(32, 32, 1);
    std::vector<AtlasAllocation> rows;
    for (int i = 0; i < 4; ++i) {
        auto r = a.allocate(31, 7);  // one full-width entry per 8-row shelf
        ASSERT_TRUE(r);
        EXPECT_EQ(r->rect.y, 8 * i);
        rows.push_back(*r);
    }
    EXPECT_EQ(a.shelf_count(), 4u);
    EXPECT_FALSE(a.allocate(10, 15));
    ASSERT_TRUE(a.deallocate(rows[1].id));
    ASSERT_TRUE(a.deallocate(rows[2].id));
    EXPECT_EQ(a.shelf_count(), 2u);  // empty shelves are removed...
    auto tall = a.allocate(10, 15);  // ...and their 16 rows hold a 16-row shelf
    ASSERT_TRUE(tall);
    EXPECT_EQ(tall->rect.y, 8);
    ASSERT_TRUE(a.deallocate(tall->id));
    ASSERT_TRUE(a.deallocate(rows[0].id));
    ASSERT_TRUE(a.deallocate(rows[3].id));
    EXPECT_EQ(a.shelf_count(), 0u);
    auto whole = a.allocate(31, 31);
    ASSERT_TRUE(whole);
    EXPECT_EQ(whole->rect.y, 0);
}

TEST(AtlasAllocator, GrowingKeepsAllocationsAndAddsRoom) {
    AtlasAllocator a(32, 16, 1);
    auto first = a.allocate(30, 7);
    ASSERT_TRUE(first);
    ASSERT_TRUE(a.allocate(30, 7));
    EXPECT_FALSE(a.allocate(30, 7));
    a.grow(64, 16);  // wider: a new column on the right
    auto beside = a.allocate(30, 7);
    ASSERT_TRUE(beside);
    EXPECT_EQ(beside->rect.x, 32);
    EXPECT_EQ(beside->rect.y, 0);
    EXPECT_EQ(a.column_count(), 2u);
    EXPECT_FALSE(a.has_column_for(40));  // both columns are 32 wide now
    a.grow(64, 32);  // taller: new rows below, in every column
    auto below = a.allocate(30, 15);
    ASSERT_TRUE(below);
    EXPECT_EQ(below->rect.x, 0);
    EXPECT_EQ(below->rect.y, 16);
    EXPECT_EQ(a.width(), 64);
    EXPECT_EQ(a.height(), 32);
    ASSERT_TRUE(a.deallocate(first->id));  // the old handle still works
}

TEST(AtlasAllocator, ColumnsAreCutAtTheColumnWidthOrAsWideAsTheItem) {
    AtlasAllocator a(1024, 64, 1, 256);
    auto small = a.allocate(10, 10);
    auto wide = a.allocate(400, 10);  // wider than a column: a column of its own
    auto next = a.allocate(10, 20);   // another height class: still the first column
    ASSERT_TRUE(small && wide && next);
    EXPECT_EQ(small->rect.x, 0);
    EXPECT_EQ(wide->rect.x, 256);
    EXPECT_EQ(next->rect.x, 0);
    EXPECT_EQ(next->rect.y, 11);
    EXPECT_EQ(a.column_count(), 2u);
    EXPECT_TRUE(a.has_column_for(366));   // the rest, 1024 - 657 texels, is one free column
    EXPECT_FALSE(a.has_column_for(401));  // the widest is the 401-texel one (with the gap)
    ASSERT_TRUE(a.deallocate(wide->id));  // its column merges back into the free rest
    EXPECT_EQ(a.column_count(), 1u);
    EXPECT_TRUE(a.has_column_for(767));
    auto wider = a.allocate(700, 60);
    ASSERT_TRUE(wider);
    EXPECT_EQ(wider->rect.x, 256);
}

TEST(AtlasAllocator, RefusesStaleHandles) {
    AtlasAllocator a(64, 32, 1);
    auto r = a.allocate(8, 8);
    ASSERT_TRUE(r);
    ASSERT_TRUE(a.deallocate(r->id));
    EXPECT_FALSE(a.deallocate(r->id));
    auto again = a.allocate(8, 8);  // may reuse the same slot
    ASSERT_TRUE(again);
    EXPECT_FALSE(a.deallocate(r->id));
    EXPECT_EQ(a.allocation_count(), 1u);
    EXPECT_FALSE(a.deallocate(AtlasAllocId{}));
    EXPECT_TRUE(a.deallocate(again->id));
}

// A fixed-seed workload of glyph-like sizes, frees and one growth: every
// live allocation stays inside the area and apart from every other by the
// gap, the counters stay exact, and freeing everything restores one
// allocatable area.
TEST(AtlasAllocator, RandomizedWorkloadNeverOverlapsAndFreesCompletely) {
    constexpr int gap = 1;
    int width = 1024, height = 256;  // four 256-texel columns, then eight
    AtlasAllocator a(width, height, gap);
    Coverage cover(width, height);
    std::mt19937 rng(20240611);
    struct Live { AtlasAllocation alloc; int who; };
    std::vector<Live> live;
    std::uint64_t texels = 0;
    int next_who = 1, failures = 0;
    for (int op = 0; op < 30000; ++op) {
        if (op == 15000) {
            width = 2048, height = 384;
            a.grow(width, height);
            cover.grow(width, height);
        }
        const bool free_one = !live.empty() && rng() % 100 < 45;
        if (free_one) {
            const std::size_t i = rng() % live.size();
            ASSERT_TRUE(a.deallocate(live[i].alloc.id));
            cover.release(live[i].alloc.rect, gap);
            texels -= std::uint64_t{live[i].alloc.rect.width} * live[i].alloc.rect.height;
            live[i] = live.back();
            live.pop_back();
        } else {
            const int h = 3 + static_cast<int>(rng() % 6) * 5 + static_cast<int>(rng() % 3);  // clustered heights
            const int w = rng() % 50 == 0 ? 200 + static_cast<int>(rng() % 200)  // now and then wider than a column
                                          : 1 + static_cast<int>(rng() % 40);
            auto r = a.allocate(w, h);
            if (!r) {
                ++failures;
                continue;
            }
            ASSERT_EQ(r->rect.width, w);
            ASSERT_EQ(r->rect.height, h);
            ASSERT_TRUE(cover.claim(r->rect, gap, next_who)) << "op " << op << " at " << r->rect.x << "," << r->rect.y;
            live.push_back({*r, next_who++});
            texels += std::uint64_t(w) * h;
        }
        ASSERT_EQ(a.allocation_count(), live.size());
        ASSERT_EQ(a.allocated_texels(), texels);
    }
    EXPECT_GT(live.size(), 100u);  // the area was really under pressure
    EXPECT_GT(failures, 0);
    for (const Live& l : live) ASSERT_TRUE(a.deallocate(l.alloc.id));
    EXPECT_EQ(a.allocation_count(), 0u);
    EXPECT_EQ(a.allocated_texels(), 0u);
    EXPECT_EQ(a.shelf_count(), 0u);
    auto whole = a.allocate(width - gap, height - gap);
    ASSERT_TRUE(whole);
    EXPECT_EQ(whole->rect.x, 0);
    EXPECT_EQ(whole->rect.y, 0);
}

TEST(AtlasAllocator, ShelfHeightsAreQuantizedUpward) {
    for (int h = 1; h <= 2048; ++h) {
        const int q = AtlasAllocator::shelf_height_for(h);
        ASSERT_GE(q, h);
        ASSERT_LE(q, h + h / 8 + 1) << h;  // at most ~1/8 wasted above an entry
        ASSERT_GE(AtlasAllocator::shelf_height_for(h + 1), q);  // monotone
    }
}
