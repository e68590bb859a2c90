// Hit testing against the boxes of the last painted frame: children over
// parents, later siblings over earlier, own layers over everything, clips and
// scroll offsets applied, hidden and pass-through nodes skipped.
#include <gtest/gtest.h>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/hit_test.hpp>
#include <lucid/ui/ui.hpp>

using namespace lucid;
using namespace lucid::ui;

namespace {

struct UiHitTest : ::testing::Test {
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    Ui ui;

    void SetUp() override { ASSERT_TRUE(ui.set_viewport(400, 300).ok()); }

    NodeId box(NodeId parent, float x, float y, float w, float h) {
        NodeTree& t = ui.tree();
        NodeId n = t.create().value();
        EXPECT_TRUE(t.append_child(parent, n).ok());
        EXPECT_TRUE(t.set_width(n, Size::px(w)).ok());
        EXPECT_TRUE(t.set_height(n, Size::px(h)).ok());
        EXPECT_TRUE(t.set_anchor(n, Anchor::top_left, x, y).ok());
        return n;
    }
    void frame() { ASSERT_TRUE(ui.frame(list, cache).ok()); }
    NodeId at(double x, double y) { return hit_test(ui.tree(), x, y); }
};

}  // namespace

TEST_F(UiHitTest, NothingBeforeTheFirstFrameAndNothingOnTheBareRoot) {
    const NodeId a = box(ui.tree().root(), 10, 10, 50, 50);
    EXPECT_EQ(at(20, 20), NodeId{});
    frame();
    EXPECT_EQ(at(20, 20), a);
    EXPECT_EQ(at(200, 200), NodeId{});  // only the root is there
}

TEST_F(UiHitTest, BoxesAreHalfOpenAndLaterSiblingsAndChildrenWin) {
    NodeTree& t = ui.tree();
    const NodeId a = box(t.root(), 10, 10, 100, 100);
    const NodeId b = box(t.root(), 60, 60, 100, 100);
    const NodeId child = box(a, 5, 5, 20, 20);  // at (15, 15) absolute
    frame();
    EXPECT_EQ(at(10, 10), a);
    EXPECT_EQ(at(109.99, 30), a);
    EXPECT_EQ(at(110, 30), NodeId{});   // right edge excluded
    EXPECT_EQ(at(70, 70), b);           // b is drawn after a
    EXPECT_EQ(at(15, 15), child);
    EXPECT_EQ(at(34.99, 34.99), child);
    EXPECT_EQ(at(35, 35), a);
    EXPECT_TRUE(is_in_subtree(t, child, a));
    EXPECT_FALSE(is_in_subtree(t, a, child));
    EXPECT_FALSE(is_in_subtree(t, b, a));
}

TEST_F(UiHitTest, HiddenAndPassThroughNodesAreSkipped) {
    NodeTree& t = ui.tree();
    const NodeId a = box(t.root(), 0, 0, 100, 100);
    const NodeId over = box(t.root(), 0, 0, 100, 100);
    frame();
    EXPECT_EQ(at(50, 50), over);
    ASSERT_TRUE(t.set_hit_testable(over, false).ok());
    EXPECT_EQ(at(50, 50), a);
    ASSERT_TRUE(t.set_hit_testable(over, true).ok());
    ASSERT_TRUE(t.set_visible(over, false).ok());
    frame();
    EXPECT_EQ(at(50, 50), a);
}

TEST_F(UiHitTest, ClipsCutHitsAndScrollMovesChildren) {
    NodeTree& t = ui.tree();
    const NodeId view = box(t.root(), 100, 100, 50, 50);
    ASSERT_TRUE(t.set_clip_children(view, true).ok());
    const NodeId content = box(view, 0, 0, 50, 500);
    const NodeId row = box(content, 0, 200, 50, 10);  // below the view until scrolled
    frame();
    EXPECT_EQ(at(120, 120), content);
    EXPECT_EQ(at(120, 305), NodeId{});   // row is there, but clipped away
    ASSERT_TRUE(t.set_scroll(view, 0, 180).ok());
    frame();
    EXPECT_EQ(at(120, 125), row);        // 100 + 200 - 180 = 120 .. 130
    EXPECT_EQ(ui.tree().get(row)->abs_y, 120.0);
}

TEST_F(UiHitTest, OwnLayersWinOverLaterContentAndEscapeClips) {
    NodeTree& t = ui.tree();
    const NodeId view = box(t.root(), 0, 0, 100, 100);
    ASSERT_TRUE(t.set_clip_children(view, true).ok());
    const NodeId popup = box(view, 50, 50, 200, 100);  // overflows the clip
    ASSERT_TRUE(t.set_layer(popup, Layer::popup).ok());
    const NodeId later = box(t.root(), 60, 60, 100, 100);  // content drawn after the popup's parent
    frame();
    EXPECT_EQ(at(70, 70), popup);
    EXPECT_EQ(at(200, 120), popup);  // outside the view's clip, still hit
    ASSERT_TRUE(t.set_layer(popup, Layer::content).ok());
    frame();
    EXPECT_EQ(at(70, 70), later);
    EXPECT_EQ(at(150, 120), later);
    EXPECT_EQ(at(200, 120), NodeId{});  // the popup is clipped by the view again
}
