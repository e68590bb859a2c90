// ui/layout: constraints in, exact sizes and positions out, and proof (by
// counting performLayout runs) that only dirty subtrees are laid out.
#include <gtest/gtest.h>

#include <limits>

#include "support/test_fonts.hpp"
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/text_layout.hpp>
#include <lucid/ui/layout.hpp>
#include <lucid/ui/node_tree.hpp>
#include <lucid/ui/ui.hpp>

namespace lucid::ui {
namespace {

NodeId add(NodeTree& t, NodeId parent, float w = -1, float h = -1) {
    NodeId n = t.create().value();
    EXPECT_TRUE(t.append_child(parent, n).ok());
    if (w >= 0) {
        EXPECT_TRUE(t.set_width(n, Size::px(w)).ok());
    }
    if (h >= 0) {
        EXPECT_TRUE(t.set_height(n, Size::px(h)).ok());
    }
    return n;
}

NodeRect rect(const NodeTree& t, NodeId n) { return t.rect(n).value(); }

void run(NodeTree& t, float w = 800, float h = 600, FontFallback* fonts = nullptr) {
    LayoutPass pass;
    auto ok = pass.run(t, fonts, w, h);
    ASSERT_TRUE(ok.ok()) << ok.error().message;
}

TEST(UiLayout, RootTakesTheViewport) {
    NodeTree t;
    run(t, 640, 480);
    EXPECT_EQ(rect(t, t.root()), (NodeRect{0, 0, 640, 480}));
}

TEST(UiLayout, RowWithPaddingAndGapFitsItsContent) {
    NodeTree t;
    NodeId box = add(t, t.root());
    ASSERT_TRUE(t.set_padding(box, Edges::all(10)).ok());
    ASSERT_TRUE(t.set_gap(box, 5).ok());
    NodeId a = add(t, box, 100, 50), b = add(t, box, 60, 30);
    run(t);
    EXPECT_EQ(rect(t, box), (NodeRect{0, 0, 185, 70}));
    EXPECT_EQ(rect(t, a), (NodeRect{10, 10, 100, 50}));
    EXPECT_EQ(rect(t, b), (NodeRect{115, 10, 60, 30}));
}

TEST(UiLayout, ColumnWithPaddingGapAndMargins) {
    NodeTree t;
    NodeId box = add(t, t.root());
    ASSERT_TRUE(t.set_direction(box, Direction::column).ok());
    ASSERT_TRUE(t.set_padding(box, Edges{1, 2, 3, 4}).ok());
    ASSERT_TRUE(t.set_gap(box, 5).ok());
    NodeId a = add(t, box, 100, 50), b = add(t, box, 60, 30);
    ASSERT_TRUE(t.set_margin(b, Edges{7, 8, 0, 0}).ok());
    run(t);
    EXPECT_EQ(rect(t, box), (NodeRect{0, 0, 104, 2 + 50 + 5 + 8 + 30 + 4}));
    EXPECT_EQ(rect(t, a), (NodeRect{1, 2, 100, 50}));
    EXPECT_EQ(rect(t, b), (NodeRect{8, 65, 60, 30}));
}

TEST(UiLayout, GrowSharesLeftoverSpaceByFactor) {
    NodeTree t;  // the root is an 800 px row
    NodeId a = add(t, t.root(), 100, 10), b = add(t, t.root()), c = add(t, t.root());
    ASSERT_TRUE(t.set_grow(b, 1).ok());
    ASSERT_TRUE(t.set_grow(c, 3).ok());
    run(t);
    EXPECT_EQ(rect(t, a), (NodeRect{0, 0, 100, 10}));
    EXPECT_EQ(rect(t, b), (NodeRect{100, 0, 175, 0}));
    EXPECT_EQ(rect(t, c), (NodeRect{275, 0, 525, 0}));
}

TEST(UiLayout, ShrinkTakesOverflowBackByFactorTimesSizeNotBelowMin) {
    NodeTree t;
    NodeId a = add(t, t.root(), 200, 10), b = add(t, t.root(), 200, 10);
    run(t, 300, 100);
    EXPECT_EQ(rect(t, a), (NodeRect{0, 0, 150, 10}));
    EXPECT_EQ(rect(t, b), (NodeRect{150, 0, 150, 10}));

    ASSERT_TRUE(t.set_shrink(a, 0).ok());
    run(t, 300, 100);
    EXPECT_EQ(rect(t, a).width, 200);
    EXPECT_EQ(rect(t, b), (NodeRect{200, 0, 100, 10}));

    ASSERT_TRUE(t.set_min_size(b, 120, 0).ok());
    run(t, 300, 100);
    EXPECT_EQ(rect(t, b), (NodeRect{200, 0, 120, 10}));  // overflows the root by 20
}

struct Aligned : ::testing::Test {
    NodeTree t;
    NodeId box, kids[3];
    void SetUp() override {
        box = add(t, t.root(), 400, 100);
        for (NodeId& k : kids) k = add(t, box, 50, 20);
    }
};

TEST_F(Aligned, MainAxisStartCenterEndSpaceBetween) {
    const float expect[4][3] = {{0, 50, 100}, {125, 175, 225}, {250, 300, 350}, {0, 175, 350}};
    const MainAlign aligns[4] = {MainAlign::start, MainAlign::center, MainAlign::end, MainAlign::space_between};
    for (int i = 0; i < 4; ++i) {
        ASSERT_TRUE(t.set_main_align(box, aligns[i]).ok());
        run(t);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(rect(t, kids[k]).x, expect[i][k]) << i << " " << k;
    }
}

TEST_F(Aligned, CrossAxisStartCenterEndStretch) {
    ASSERT_TRUE(t.set_cross_align(box, CrossAlign::center).ok());
    run(t);
    EXPECT_EQ(rect(t, kids[0]).y, 40);
    ASSERT_TRUE(t.set_cross_align(box, CrossAlign::end).ok());
    run(t);
    EXPECT_EQ(rect(t, kids[0]).y, 80);
    // Stretch sizes fit-height children only; a fixed height stays.
    ASSERT_TRUE(t.set_height(kids[1], Size::fit()).ok());
    ASSERT_TRUE(t.set_margin(kids[1], Edges{0, 5, 0, 5}).ok());
    ASSERT_TRUE(t.set_cross_align(box, CrossAlign::stretch).ok());
    run(t);
    EXPECT_EQ(rect(t, kids[0]), (NodeRect{0, 0, 50, 20}));
    EXPECT_EQ(rect(t, kids[1]), (NodeRect{50, 5, 50, 90}));
}

TEST(UiLayout, MinAndMaxClampEveryMode) {
    NodeTree t;
    NodeId empty = add(t, t.root());
    ASSERT_TRUE(t.set_min_size(empty, 50, 40).ok());
    NodeId wide = add(t, t.root(), 500, 10);
    ASSERT_TRUE(t.set_max_size(wide, 300, 5).ok());
    ASSERT_TRUE(t.set_shrink(wide, 0).ok());
    run(t);
    EXPECT_EQ(rect(t, empty), (NodeRect{0, 0, 50, 40}));
    EXPECT_EQ(rect(t, wide), (NodeRect{50, 0, 300, 5}));
}

TEST(UiLayout, PercentOfTheParentsContentBox) {
    NodeTree t;
    NodeId box = add(t, t.root(), 420, 220);
    ASSERT_TRUE(t.set_padding(box, Edges::all(10)).ok());
    NodeId half = add(t, box);
    ASSERT_TRUE(t.set_width(half, Size::percent(50)).ok());
    ASSERT_TRUE(t.set_height(half, Size::percent(25)).ok());
    // In a fit-content parent a percent has no base yet: it acts as fit.
    NodeId fit = add(t, t.root());
    NodeId lost = add(t, fit);
    ASSERT_TRUE(t.set_width(lost, Size::percent(50)).ok());
    run(t);
    EXPECT_EQ(rect(t, half), (NodeRect{10, 10, 200, 50}));
    EXPECT_EQ(rect(t, lost).width, 0);
}

TEST(UiLayout, FitContentIncludesMarginsAndNests) {
    NodeTree t;
    NodeId outer = add(t, t.root());
    ASSERT_TRUE(t.set_padding(outer, Edges::all(2)).ok());
    NodeId inner = add(t, outer);
    ASSERT_TRUE(t.set_margin(inner, Edges::all(5)).ok());
    NodeId leaf = add(t, inner, 30, 40);
    run(t);
    EXPECT_EQ(rect(t, leaf), (NodeRect{0, 0, 30, 40}));
    EXPECT_EQ(rect(t, inner), (NodeRect{7, 7, 30, 40}));
    EXPECT_EQ(rect(t, outer), (NodeRect{0, 0, 44, 54}));
}

TEST(UiLayout, WrapBreaksIntoLinesGapApart) {
    NodeTree t;
    NodeId box = add(t, t.root(), 250);
    ASSERT_TRUE(t.set_wrap(box, true).ok());
    ASSERT_TRUE(t.set_gap(box, 10).ok());
    NodeId k[5];
    for (NodeId& n : k) n = add(t, box, 100, 20);
    run(t);
    EXPECT_EQ(rect(t, box), (NodeRect{0, 0, 250, 80}));
    const float xy[5][2] = {{0, 0}, {110, 0}, {0, 30}, {110, 30}, {0, 60}};
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(rect(t, k[i]), (NodeRect{xy[i][0], xy[i][1], 100, 20})) << i;
    }
}

TEST(UiLayout, WrappedLinesAlignAndGrowEachOnTheirOwn) {
    NodeTree t;
    NodeId box = add(t, t.root(), 250);
    ASSERT_TRUE(t.set_wrap(box, true).ok());
    ASSERT_TRUE(t.set_main_align(box, MainAlign::end).ok());
    NodeId a = add(t, box, 100, 20), b = add(t, box, 100, 20), c = add(t, box, 100, 10);
    run(t);
    EXPECT_EQ(rect(t, a).x, 50);
    EXPECT_EQ(rect(t, b).x, 150);
    EXPECT_EQ(rect(t, c), (NodeRect{150, 20, 100, 10}));
    ASSERT_TRUE(t.set_grow(c, 1).ok());
    run(t);
    EXPECT_EQ(rect(t, c), (NodeRect{0, 20, 250, 10}));
}

TEST(UiLayout, AnchorsPlaceChildrenAtCornersOutOfTheFlow) {
    NodeTree t;
    NodeId hud = add(t, t.root(), 400, 300);
    NodeId flow = add(t, hud, 10, 10);
    const Anchor anchors[5] = {Anchor::top_left, Anchor::top_right, Anchor::bottom_left, Anchor::bottom_right,
                               Anchor::center};
    const float xy[5][2] = {{10, 5}, {340, 5}, {10, 275}, {340, 275}, {185, 145}};
    NodeId n[5];
    for (int i = 0; i < 5; ++i) {
        n[i] = add(t, hud, 50, 20);
        ASSERT_TRUE(t.set_anchor(n[i], anchors[i], 10, 5).ok());
    }
    run(t);
    EXPECT_EQ(rect(t, flow), (NodeRect{0, 0, 10, 10}));  // anchored siblings take no room
    for (int i = 0; i < 5; ++i) EXPECT_EQ(rect(t, n[i]), (NodeRect{xy[i][0], xy[i][1], 50, 20})) << i;
}

TEST(UiLayout, RejectsABadViewportAndTextWithoutFonts) {
    NodeTree t;
    LayoutPass pass;
    EXPECT_EQ(pass.run(t, nullptr, std::numeric_limits<float>::quiet_NaN(), 1).error().code,
              ErrorCode::invalid_argument);
    EXPECT_EQ(pass.run(t, nullptr, -1, 1).error().code, ErrorCode::invalid_argument);
    NodeId label = add(t, t.root());
    ASSERT_TRUE(t.set_text(label, "hi").ok());
    EXPECT_EQ(pass.run(t, nullptr, 100, 100).error().code, ErrorCode::invalid_argument);
}

struct TextLayoutFixture : ::testing::Test {
    Font font = test::load_font(test::dejavu_sans());
    FontFallback fonts = FontFallback::create({&font}).value();
};

TEST_F(TextLayoutFixture, TextSizesFitContentAndWrapsAtTheContentWidth) {
    NodeTree t;
    NodeId label = add(t, t.root());
    ASSERT_TRUE(t.set_text(label, "Hello").ok());
    ASSERT_TRUE(t.set_font_size(label, 20).ok());
    ASSERT_TRUE(t.set_padding(label, Edges::all(3)).ok());
    NodeId column = add(t, t.root(), 100);
    ASSERT_TRUE(t.set_direction(column, Direction::column).ok());
    NodeId para = add(t, column);
    const char* long_text = "one two three four five six";
    ASSERT_TRUE(t.set_text(para, long_text).ok());
    run(t, 800, 600, &fonts);

    const TextSize hello = measure_text(fonts, "Hello", 20).value();
    EXPECT_EQ(rect(t, label).width, static_cast<float>(hello.width) + 6);
    EXPECT_EQ(rect(t, label).height, static_cast<float>(hello.height) + 6);

    TextLayoutOptions options;
    options.max_width = 100;
    const TextSize wrapped = measure_text(fonts, long_text, 16, options).value();
    ASSERT_GT(wrapped.lines, 1u);
    EXPECT_EQ(rect(t, para).width, static_cast<float>(wrapped.width));
    EXPECT_EQ(rect(t, para).height, static_cast<float>(wrapped.height));
    EXPECT_EQ(rect(t, column).height, rect(t, para).height);
}

TEST_F(TextLayoutFixture, ShrinkingARowWrapsItsText) {
    NodeTree t;
    NodeId row = add(t, t.root(), 120);
    NodeId para = add(t, row);
    ASSERT_TRUE(t.set_text(para, "one two three four five six").ok());
    run(t, 800, 600, &fonts);
    EXPECT_EQ(rect(t, para).width, 120);
    TextLayoutOptions options;
    options.max_width = 120;
    EXPECT_EQ(rect(t, para).height, static_cast<float>(measure_text(fonts, "one two three four five six", 16,
                                                                    options).value().height));
}

// root > [panel (fixed: a boundary) > column of 3 labels], sibling
TEST_F(TextLayoutFixture, ChangingALabelRelaysOutUpToItsBoundaryOnly) {
    NodeTree t;
    NodeId panel = add(t, t.root(), 300, 200);
    ASSERT_TRUE(t.set_direction(panel, Direction::column).ok());
    NodeId labels[3];
    for (NodeId& l : labels) {
        l = add(t, panel);
        ASSERT_TRUE(t.set_text(l, "label").ok());
    }
    NodeId sibling = add(t, t.root(), 10, 10);
    LayoutPass pass;
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.layout_calls, 6u);  // root, panel, 3 labels, sibling

    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.layout_calls, 0u);  // nothing dirty

    const auto before = t.get(t.root())->layout_count;
    ASSERT_TRUE(t.set_text(labels[1], "a longer label").ok());
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.layout_calls, 2u);  // the panel and the label
    EXPECT_EQ(t.get(t.root())->layout_count, before);
    EXPECT_EQ(t.get(labels[0])->layout_count, 1u);
    EXPECT_EQ(t.get(labels[1])->layout_count, 2u);
    EXPECT_EQ(t.get(labels[2])->layout_count, 1u);
    EXPECT_EQ(t.get(sibling)->layout_count, 1u);

    ASSERT_TRUE(t.set_fill(labels[1], Rgba8{255, 0, 0, 255}).ok());
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.layout_calls, 0u);  // colour is paint only

    // A new viewport changes the constraints of the root's children, but not
    // those of the labels inside the fixed panel.
    ASSERT_TRUE(pass.run(t, &fonts, 640, 480).ok());
    EXPECT_EQ(pass.stats.layout_calls, 3u);  // root, panel, sibling
    EXPECT_EQ(t.get(labels[0])->layout_count, 1u);
}

// A text asked again with the same fonts, size and options keeps its layout
// (a parent measures a child loose, then at its final size); anything that
// could change the lines lays it out anew.
TEST_F(TextLayoutFixture, TextIsLaidOutAgainOnlyWhenItsInputsChange) {
    NodeTree t;
    NodeId panel = add(t, t.root(), 300);
    ASSERT_TRUE(t.set_direction(panel, Direction::column).ok());
    NodeId label = add(t, panel);
    ASSERT_TRUE(t.set_text(label, "one two three four five six seven").ok());
    LayoutPass pass;
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.text_layouts, 1u);
    const TextLayout first = t.get(label)->text_layout;

    // The panel's width changes and comes back: the label is laid out
    // again (its constraints changed), its text only when its width did.
    ASSERT_TRUE(t.set_height(panel, Size::px(100)).ok());
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_GE(pass.stats.layout_calls, 1u);
    EXPECT_EQ(pass.stats.text_layouts, 0u);
    ASSERT_TRUE(t.set_width(panel, Size::px(60)).ok());
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.text_layouts, 1u);
    EXPECT_GT(t.get(label)->text_layout.lines.size(), first.lines.size());  // narrower: more lines
    ASSERT_TRUE(t.set_width(panel, Size::px(300)).ok());
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.text_layouts, 1u);
    EXPECT_EQ(t.get(label)->text_layout.lines.size(), first.lines.size());
    EXPECT_EQ(t.get(label)->text_layout.width, first.width);

    ASSERT_TRUE(t.set_text(label, "other words").ok());
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.text_layouts, 1u);
    ASSERT_TRUE(t.set_font_size(label, 20).ok());
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.text_layouts, 1u);
    TextOptions options = t.get(label)->layout.text;
    options.align = TextAlign::right;
    ASSERT_TRUE(t.set_text_options(label, options).ok());
    ASSERT_TRUE(pass.run(t, &fonts, 800, 600).ok());
    EXPECT_EQ(pass.stats.text_layouts, 1u);
}

TEST_F(TextLayoutFixture, NewFontRolesLayTheTextOutAnew) {
    Ui ui;
    ui.set_fonts(&fonts);
    ASSERT_TRUE(ui.set_viewport(800, 600).ok());
    NodeTree& t = ui.tree();
    NodeId label = add(t, t.root());
    ASSERT_TRUE(t.set_text(label, "iiii").ok());
    ASSERT_TRUE(ui.layout().ok());
    const double sans_width = t.get(label)->text_layout.width;
    Font mono = test::load_font(test::dejavu("DejaVuSansMono.ttf"));
    FontFallback other = FontFallback::create({&mono}).value();
    ui.set_fonts(&other);
    ASSERT_TRUE(ui.layout().ok());
    EXPECT_EQ(t.get(label)->text_layout.width, measure_text(other, "iiii", 16).value().width);
    EXPECT_NE(t.get(label)->text_layout.width, sans_width);  // a monospace i is wider
}

TEST(UiLayout, FarFromTheOriginTheSubtreeLaysOutTheSameAndComposesInDouble) {
    auto build = [](NodeTree& t, double origin) {
        t.set_origin(origin, origin);
        NodeId box = add(t, t.root());
        EXPECT_TRUE(t.set_padding(box, Edges{0.25f, 0.5f, 0, 0}).ok());
        NodeId a = add(t, box, 10.125f, 3);
        NodeId b = add(t, box, 7.0625f, 3);
        EXPECT_TRUE(t.set_margin(b, Edges{0.375f, 0, 0, 0}).ok());
        NodeId leaf = add(t, b, 1, 1);
        EXPECT_TRUE(t.set_margin(leaf, Edges{0.0625f, 0.125f, 0, 0}).ok());
        (void)a;
        return leaf;
    };
    NodeTree near, far;
    NodeId near_leaf = build(near, 0), far_leaf = build(far, 1e9);
    run(near);
    run(far);
    for (std::size_t i = 0; i < near.nodes().size(); ++i) EXPECT_EQ(near.nodes()[i].rect, far.nodes()[i].rect);
    auto p0 = near.absolute_position(near_leaf).value();
    auto p1 = far.absolute_position(far_leaf).value();
    EXPECT_EQ(p0.first, 0.25 + 10.125 + 0.375 + 0.0625);
    EXPECT_EQ(p1.first - 1e9, p0.first);  // exact: composed in double
    EXPECT_EQ(p1.second - 1e9, p0.second);
    EXPECT_EQ(p0.second, 0.5 + 0.125);
}

}  // namespace
}  // namespace lucid::ui
