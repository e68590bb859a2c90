// text/column_clip: contours clamped to a band of columns keep their
// winding inside it; crossings are inserted where edges leave it.
#include "text/column_clip.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace lucid;

namespace {

bool same(const std::vector<OutlinePoint>& a, const std::vector<OutlinePoint>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
    return true;
}

}  // namespace

TEST(ColumnClip, AnEdgeAcrossTheBandIsCutWhereItCrossesEachSide) {
    // A triangle from x = -10 to 10 in the band [-5, 5]: each crossing at
    // its exact y, the parts outside moved onto the sides.
    std::vector<OutlinePoint> points = {{-10, 0}, {10, 10}, {10, -10}};
    std::vector<int> lengths = {3};
    clip_contours_to_columns(points, lengths, -5, 5);
    ASSERT_EQ(lengths, std::vector<int>{7});
    EXPECT_TRUE(same(points, {{5, -7.5f}, {-5, -2.5f}, {-5, 0}, {-5, 2.5f}, {5, 7.5f}, {5, 10}, {5, -10}}));
}

TEST(ColumnClip, ContoursInsideStayAndContoursOutsideFlattenOntoTheSides) {
    std::vector<OutlinePoint> points = {{0, 0}, {0, 2}, {2, 2},            // inside
                                        {-9, 0}, {-7, 30}, {-20, -30},     // left of the band
                                        {30, 1}, {40, 5}, {31, -4}, {50, 0}};  // right of it
    std::vector<int> lengths = {3, 3, 4};
    clip_contours_to_columns(points, lengths, -5, 5);
    ASSERT_EQ(lengths, (std::vector<int>{3, 3, 4}));
    EXPECT_TRUE(same(points, {{0, 0}, {0, 2}, {2, 2}, {-5, 0}, {-5, 30}, {-5, -30}, {5, 1}, {5, 5}, {5, -4}, {5, 0}}));
}

TEST(ColumnClip, AnEdgeEndingOnASideIsNotCutTwice) {
    std::vector<OutlinePoint> points = {{-5, 0}, {3, 4}, {-8, 4}};
    std::vector<int> lengths = {3};
    clip_contours_to_columns(points, lengths, -5, 5);
    // (-8, 4) -> (-5, 0) ends on the side: no crossing inserted; (3, 4) ->
    // (-8, 4) crosses it where its clamped end lands: one point, not two.
    EXPECT_TRUE(same(points, {{-5, 0}, {3, 4}, {-5, 4}}));
    EXPECT_EQ(lengths, std::vector<int>{3});
}
