// ui/node_tree: handles, structure, property validation and dirty marking.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <lucid/ui/layout.hpp>
#include <lucid/ui/node_tree.hpp>

namespace lucid::ui {
namespace {

NodeId add(NodeTree& t, NodeId parent) {
    NodeId n = t.create().value();
    EXPECT_TRUE(t.append_child(parent, n).ok());
    return n;
}

std::vector<NodeId> kids(const NodeTree& t, NodeId n) {
    std::vector<NodeId> out;
    EXPECT_TRUE(t.children(n, out).ok());
    return out;
}

TEST(UiTree, AppendInsertRemoveKeepOrder) {
    NodeTree t;
    NodeId a = add(t, t.root()), b = add(t, t.root());
    NodeId c = t.create().value();
    ASSERT_TRUE(t.insert_child(t.root(), 1, c).ok());
    EXPECT_EQ(kids(t, t.root()), (std::vector<NodeId>{a, c, b}));
    EXPECT_EQ(t.parent(c).value(), t.root());
    ASSERT_TRUE(t.remove_child(t.root(), a).ok());
    EXPECT_EQ(kids(t, t.root()), (std::vector<NodeId>{c, b}));
    EXPECT_EQ(t.parent(a).value(), NodeId{});
    EXPECT_TRUE(t.valid(a));  // removed, not destroyed
    ASSERT_TRUE(t.insert_child(t.root(), 0, a).ok());
    EXPECT_EQ(kids(t, t.root()), (std::vector<NodeId>{a, c, b}));
}

TEST(UiTree, DestroyedHandlesAreStaleEvenWhenTheSlotIsReused) {
    NodeTree t;
    NodeId panel = add(t, t.root());
    NodeId child = add(t, panel);
    NodeId grandchild = add(t, child);
    ASSERT_TRUE(t.destroy(panel).ok());
    for (NodeId n : {panel, child, grandchild}) {
        EXPECT_FALSE(t.valid(n));
        EXPECT_EQ(t.get(n), nullptr);
        auto s = t.set_fill(n, Rgba8{1, 2, 3, 4});
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().code, ErrorCode::invalid_argument);
        EXPECT_FALSE(t.rect(n).ok());
        EXPECT_FALSE(t.append_child(t.root(), n).ok());
    }
    EXPECT_TRUE(kids(t, t.root()).empty());
    NodeId fresh = t.create().value();  // reuses one of the freed slots
    EXPECT_TRUE(fresh.index == panel.index || fresh.index == child.index || fresh.index == grandchild.index);
    EXPECT_TRUE(t.valid(fresh));
    EXPECT_FALSE(t.valid(panel));
    EXPECT_FALSE(t.valid(child));
    EXPECT_FALSE(t.valid(grandchild));
    EXPECT_FALSE(t.valid(NodeId{}));
    EXPECT_FALSE(t.valid(NodeId{999, 0}));
}

TEST(UiTree, RejectsCyclesDoubleParentsAndTheRootAsChild) {
    NodeTree t;
    NodeId a = add(t, t.root());
    NodeId b = add(t, a);
    EXPECT_EQ(t.append_child(b, a).error().code, ErrorCode::invalid_argument);  // already has a parent
    ASSERT_TRUE(t.remove_child(t.root(), a).ok());
    EXPECT_EQ(t.append_child(b, a).error().code, ErrorCode::invalid_argument);  // its own descendant
    EXPECT_EQ(t.append_child(a, a).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.append_child(a, t.root()).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.destroy(t.root()).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.remove_child(b, a).error().code, ErrorCode::invalid_argument);  // not its child
}

TEST(UiTree, RejectsNanAndNegativeProperties) {
    NodeTree t;
    NodeId n = add(t, t.root());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(t.set_width(n, Size::px(nan)).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_height(n, Size::px(-1)).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_width(n, Size::percent(inf)).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_min_size(n, -1, 0).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_max_size(n, nan, 0).error().code, ErrorCode::invalid_argument);
    EXPECT_TRUE(t.set_max_size(n, inf, inf).ok());
    EXPECT_EQ(t.set_padding(n, Edges{0, -2, 0, 0}).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_margin(n, Edges::all(nan)).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_gap(n, -3).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_grow(n, nan).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_shrink(n, -1).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_anchor(n, Anchor::center, inf, 0).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_font_size(n, 0).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_border(n, nan, {}).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_radii(n, CornerRadii::all(-1)).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.get(n)->layout.width, Size::fit());  // nothing was applied
}

// A laid-out tree: root > panel (fixed 200x100, a relayout boundary) > label.
struct Clean {
    NodeTree t;
    NodeId panel, label;
    LayoutPass pass;
    Clean() {
        panel = add(t, t.root());
        EXPECT_TRUE(t.set_width(panel, Size::px(200)).ok());
        EXPECT_TRUE(t.set_height(panel, Size::px(100)).ok());
        label = add(t, panel);
        EXPECT_TRUE(t.set_width(label, Size::px(10)).ok());
        EXPECT_TRUE(pass.run(t, nullptr, 800, 600).ok());
        t.clear_paint_flags();
        for (Node& n : t.nodes()) n.needs_paint = false;
    }
};

TEST(UiTree, SameValueMarksNothing) {
    Clean c;
    ASSERT_TRUE(c.t.set_width(c.label, Size::px(10)).ok());
    ASSERT_TRUE(c.t.set_padding(c.label, Edges{}).ok());
    ASSERT_TRUE(c.t.set_fill(c.label, Rgba8{0, 0, 0, 0}).ok());
    ASSERT_TRUE(c.t.set_text(c.label, "").ok());
    EXPECT_FALSE(c.t.needs_layout());
    EXPECT_FALSE(c.t.needs_paint());
    EXPECT_FALSE(c.t.get(c.label)->needs_layout);
    EXPECT_FALSE(c.t.get(c.label)->needs_paint);
}

TEST(UiTree, PaintPropertiesMarkPaintOnly) {
    Clean c;
    ASSERT_TRUE(c.t.set_fill(c.label, Rgba8{255, 0, 0, 255}).ok());
    ASSERT_TRUE(c.t.set_text_color(c.label, Rgba8{0, 255, 0, 255}).ok());
    ASSERT_TRUE(c.t.set_radii(c.label, CornerRadii::all(3)).ok());
    ASSERT_TRUE(c.t.set_border(c.label, 1, Rgba8{0, 0, 255, 255}).ok());
    EXPECT_FALSE(c.t.needs_layout());
    EXPECT_TRUE(c.t.needs_paint());
    EXPECT_TRUE(c.t.get(c.label)->needs_paint);
    EXPECT_FALSE(c.t.get(c.panel)->needs_paint);
}

TEST(UiTree, LayoutDirtinessClimbsToTheNearestBoundaryOnce) {
    Clean c;
    ASSERT_TRUE(c.t.set_text(c.label, "x").ok());
    EXPECT_TRUE(c.t.get(c.label)->needs_layout);
    EXPECT_TRUE(c.t.get(c.panel)->needs_layout);
    EXPECT_FALSE(c.t.get(c.t.root())->needs_layout);  // the boundary stops the climb
    EXPECT_EQ(c.t.layout_roots(), (std::vector<std::uint32_t>{c.panel.index}));
    ASSERT_TRUE(c.t.set_text(c.label, "xy").ok());  // already dirty: returns early
    ASSERT_TRUE(c.t.set_gap(c.label, 4).ok());
    EXPECT_EQ(c.t.layout_roots().size(), 1u);
}

TEST(UiTree, ChangingABoundarysOwnSizeDirtiesItsParent) {
    Clean c;
    ASSERT_TRUE(c.t.set_width(c.panel, Size::px(300)).ok());
    EXPECT_TRUE(c.t.get(c.panel)->needs_layout);
    EXPECT_TRUE(c.t.get(c.t.root())->needs_layout);
}

}  // namespace
}  // namespace lucid::ui
