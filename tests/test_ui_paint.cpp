// ui/paint and Ui::frame: only dirty nodes repaint, unchanged frames touch
// nothing, and same-size repaints update their instances in place.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include <cstring>

#include <lucid/gfx/draw_list.hpp>
#include "support/allocation_counter.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/glyph_atlas.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/ui.hpp>

namespace lucid::ui {
namespace {

bool same_instances(const std::vector<Instance>& a, const std::vector<Instance>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Instance)) == 0;
}

// Slots a label of 5 glyphs reserves in the list (lucid/ui/paint.hpp): 1/8 + 2 spare.
constexpr std::size_t hello_slots = 5 + 5 / 8 + 2;

bool is_empty_slot(const Instance& i) { return i.width == 0 && i.height == 0; }

std::size_t drawn(std::span<const Instance> instances) {
    return static_cast<std::size_t>(std::count_if(instances.begin(), instances.end(),
                                                  [](const Instance& i) { return !is_empty_slot(i); }));
}

std::vector<Instance> without_empty_slots(std::vector<Instance> v) {
    std::erase_if(v, is_empty_slot);
    return v;
}

struct UiPaint : ::testing::Test {
    Font font = test::load_font(test::dejavu_sans());
    FontFallback fonts = FontFallback::create({&font}).value();
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    Ui ui;
    NodeId panel, labels[3], badge;

    NodeId add(NodeId parent) {
        NodeId n = ui.tree().create().value();
        EXPECT_TRUE(ui.tree().append_child(parent, n).ok());
        return n;
    }

    // root > panel (fixed 300x200, blue, column) > 3 labels; root > badge (red 20x20)
    void SetUp() override {
        NodeTree& t = ui.tree();
        ui.set_fonts(&fonts);
        ASSERT_TRUE(ui.set_viewport(800, 600).ok());
        panel = add(t.root());
        ASSERT_TRUE(t.set_width(panel, Size::px(300)).ok());
        ASSERT_TRUE(t.set_height(panel, Size::px(200)).ok());
        ASSERT_TRUE(t.set_direction(panel, Direction::column).ok());
        ASSERT_TRUE(t.set_padding(panel, Edges::all(8)).ok());
        ASSERT_TRUE(t.set_fill(panel, Rgba8{0, 0, 255, 255}).ok());
        for (NodeId& l : labels) {
            l = add(panel);
            ASSERT_TRUE(t.set_text(l, "Hello").ok());
        }
        badge = add(t.root());
        ASSERT_TRUE(t.set_width(badge, Size::px(20)).ok());
        ASSERT_TRUE(t.set_height(badge, Size::px(20)).ok());
        ASSERT_TRUE(t.set_fill(badge, Rgba8{255, 0, 0, 255}).ok());
        frame(true);
        first_frame = ui.stats();
        list.mark_uploaded();
    }
    FrameStats first_frame;

    void frame(bool expect_changed) {
        cache.begin_frame();
        auto changed = ui.frame(list, cache);
        ASSERT_TRUE(changed.ok()) << changed.error().message;
        EXPECT_EQ(*changed, expect_changed);
    }

    // SetUp's tree built afresh in `other` with these label texts, after a
    // leading node of `lead_width` x 5 px when lead_width > 0: the reference
    // a changed tree's instances must equal.
    void build_fresh(Ui& other, std::array<const char*, 3> texts, float lead_width = 0) {
        other.set_fonts(&fonts);
        ASSERT_TRUE(other.set_viewport(800, 600).ok());
        NodeTree& t = other.tree();
        auto node = [&](NodeId parent) {
            NodeId n = t.create().value();
            EXPECT_TRUE(t.append_child(parent, n).ok());
            return n;
        };
        if (lead_width > 0) {
            NodeId l = node(t.root());
            ASSERT_TRUE(t.set_width(l, Size::px(lead_width)).ok());
            ASSERT_TRUE(t.set_height(l, Size::px(5)).ok());
        }
        NodeId p = node(t.root());
        ASSERT_TRUE(t.set_width(p, Size::px(300)).ok());
        ASSERT_TRUE(t.set_height(p, Size::px(200)).ok());
        ASSERT_TRUE(t.set_direction(p, Direction::column).ok());
        ASSERT_TRUE(t.set_padding(p, Edges::all(8)).ok());
        ASSERT_TRUE(t.set_fill(p, Rgba8{0, 0, 255, 255}).ok());
        for (const char* text : texts) ASSERT_TRUE(t.set_text(node(p), text).ok());
        NodeId b = node(t.root());
        ASSERT_TRUE(t.set_width(b, Size::px(20)).ok());
        ASSERT_TRUE(t.set_height(b, Size::px(20)).ok());
        ASSERT_TRUE(t.set_fill(b, Rgba8{255, 0, 0, 255}).ok());
    }
};

TEST_F(UiPaint, FirstFrameBuildsTheListInTreeOrder) {
    EXPECT_TRUE(first_frame.rebuilt);
    EXPECT_EQ(first_frame.layout_calls, 6u);  // root, panel, 3 labels, badge
    EXPECT_EQ(first_frame.paint_calls, 6u);
    const auto content = list.layer_instances(Layer::content);
    ASSERT_EQ(content.size(), 1u + 3 * hello_slots + 1);  // panel, 3 x "Hello" (+ spare slots), badge
    EXPECT_EQ(content[0].x, 0);
    EXPECT_EQ(content[0].width, 300);
    EXPECT_EQ(content[0].color, pack_rgba8(Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(content[1].kind, static_cast<std::uint8_t>(InstanceKind::glyph));
    EXPECT_EQ(content.back().x, 300);  // the badge follows the panel in the root row
    EXPECT_EQ(content.back().color, pack_rgba8(Rgba8{255, 0, 0, 255}));
}

TEST_F(UiPaint, ANewListGetsTheCachesWithoutRepainting) {
    DrawList other;
    cache.begin_frame();
    ASSERT_TRUE(ui.frame(other, cache).value());
    EXPECT_TRUE(ui.stats().rebuilt);
    EXPECT_EQ(ui.stats().paint_calls, 0u);
    EXPECT_TRUE(same_instances(other.flattened(), list.flattened()));
}

TEST_F(UiPaint, ANewScaleRepaintsEverything) {
    list.set_scale(2, false);
    frame(true);
    EXPECT_EQ(ui.stats().layout_calls, 0u);
    EXPECT_EQ(ui.stats().paint_calls, 6u);
    EXPECT_TRUE(ui.stats().rebuilt);
    EXPECT_EQ(list.layer_instances(Layer::content)[0].width, 600);
}

TEST_F(UiPaint, NothingChangedMeansNoWorkAndAnUntouchedList) {
    const std::vector<Instance> before = list.flattened();
    frame(false);
    EXPECT_EQ(ui.stats().layout_calls, 0u);
    EXPECT_EQ(ui.stats().paint_calls, 0u);
    EXPECT_FALSE(ui.stats().rebuilt);
    EXPECT_TRUE(list.dirty_ranges(Layer::content).empty());
    EXPECT_FALSE(list.clips_dirty());
    EXPECT_TRUE(same_instances(before, list.flattened()));
    // Setting properties to the values they have is no change either.
    ASSERT_TRUE(ui.tree().set_fill(badge, Rgba8{255, 0, 0, 255}).ok());
    ASSERT_TRUE(ui.tree().set_text(labels[0], "Hello").ok());
    frame(false);
}

TEST_F(UiPaint, AColourChangeRepaintsThatNodeInPlaceWithoutLayout) {
    const std::size_t badge_index = list.layer_instances(Layer::content).size() - 1;
    ASSERT_TRUE(ui.tree().set_fill(badge, Rgba8{0, 255, 0, 255}).ok());
    frame(true);
    EXPECT_EQ(ui.stats().layout_calls, 0u);
    EXPECT_EQ(ui.stats().paint_calls, 1u);
    EXPECT_FALSE(ui.stats().rebuilt);
    EXPECT_EQ(ui.stats().instances_updated, 1u);
    const auto dirty = list.dirty_ranges(Layer::content);
    ASSERT_EQ(dirty.size(), 1u);
    EXPECT_EQ(dirty[0].first, badge_index);
    EXPECT_EQ(dirty[0].count, 1u);
    EXPECT_EQ(list.layer_instances(Layer::content)[badge_index].color, pack_rgba8(Rgba8{0, 255, 0, 255}));
}

TEST_F(UiPaint, ATextColourChangeRepaintsOnlyThatLabel) {
    ASSERT_TRUE(ui.tree().set_text_color(labels[2], Rgba8{9, 9, 9, 255}).ok());
    frame(true);
    EXPECT_EQ(ui.stats().layout_calls, 0u);
    EXPECT_EQ(ui.stats().paint_calls, 1u);
    EXPECT_EQ(ui.stats().instances_updated, hello_slots);
    const auto dirty = list.dirty_ranges(Layer::content);
    ASSERT_EQ(dirty.size(), 1u);
    EXPECT_EQ(dirty[0].first, 1u + 2 * hello_slots);
    EXPECT_EQ(dirty[0].count, hello_slots);
}

TEST_F(UiPaint, ChangingALabelsTextRelaysOutToItsBoundaryAndRepaintsThatLabel) {
    const auto panel_layouts = ui.tree().get(panel)->layout_count;
    const auto root_layouts = ui.tree().get(ui.tree().root())->layout_count;
    ASSERT_TRUE(ui.tree().set_text(labels[1], "Jello").ok());  // as many glyphs
    frame(true);
    EXPECT_EQ(ui.stats().layout_calls, 2u);  // panel + label
    EXPECT_EQ(ui.tree().get(panel)->layout_count, panel_layouts + 1);
    EXPECT_EQ(ui.tree().get(ui.tree().root())->layout_count, root_layouts);
    EXPECT_EQ(ui.stats().paint_calls, 1u);
    EXPECT_EQ(ui.tree().get(labels[1])->paint_count, 2u);
    EXPECT_EQ(ui.tree().get(labels[0])->paint_count, 1u);
    EXPECT_EQ(ui.tree().get(panel)->paint_count, 1u);
    EXPECT_FALSE(ui.stats().rebuilt);
    EXPECT_EQ(list.dirty_ranges(Layer::content)[0].first, 1u + hello_slots);

    // Fewer glyphs fit the label's slots: patched in place, the rest emptied.
    list.mark_uploaded();
    ASSERT_TRUE(ui.tree().set_text(labels[1], "Hi").ok());
    frame(true);
    EXPECT_EQ(ui.stats().paint_calls, 1u);
    EXPECT_FALSE(ui.stats().rebuilt);
    EXPECT_EQ(list.layer_instances(Layer::content).size(), 1u + 3 * hello_slots + 1);
    EXPECT_EQ(drawn(list.layer_instances(Layer::content)), 1u + 5 + 2 + 5 + 1);

    // More glyphs than its slots: the list is rebuilt from the caches, still
    // repainting only that label.
    ASSERT_TRUE(ui.tree().set_text(labels[1], "Hello, wide").ok());
    frame(true);
    EXPECT_EQ(ui.stats().paint_calls, 1u);
    EXPECT_TRUE(ui.stats().rebuilt);
    EXPECT_EQ(drawn(list.layer_instances(Layer::content)), 1u + 5 + 10 + 5 + 1);  // the space has no glyph
    frame(false);
}

TEST_F(UiPaint, ARebuildEqualsAFreshPaint) {
    ASSERT_TRUE(ui.tree().set_text(labels[0], "Hey").ok());
    frame(true);
    Ui other;
    // The same tree built from scratch paints the same instances.
    build_fresh(other, {"Hey", "Hello", "Hello"});
    DrawList fresh;
    ASSERT_TRUE(other.frame(fresh, cache).value());
    EXPECT_TRUE(same_instances(without_empty_slots(fresh.flattened()), without_empty_slots(list.flattened())));
}

TEST_F(UiPaint, StructureChangesRebuildAndMovedSiblingsAreTranslated) {
    NodeId first = ui.tree().create().value();
    ASSERT_TRUE(ui.tree().set_width(first, Size::px(50)).ok());
    ASSERT_TRUE(ui.tree().set_height(first, Size::px(50)).ok());
    ASSERT_TRUE(ui.tree().insert_child(ui.tree().root(), 0, first).ok());
    frame(true);
    EXPECT_TRUE(ui.stats().rebuilt);
    // The new node paints; the panel subtree and badge it pushed right are
    // translated.
    EXPECT_EQ(ui.stats().paint_calls, 1u);
    EXPECT_EQ(ui.stats().translated, 4u + 1);
    EXPECT_EQ(list.layer_instances(Layer::content)[0].x, 50);  // the panel; `first` has no fill
    ASSERT_TRUE(ui.tree().destroy(first).ok());
    frame(true);
    EXPECT_EQ(list.layer_instances(Layer::content)[0].x, 0);
}

// A layout that only moves nodes translates their instances; what it draws
// equals a fresh paint of the same tree, at whole and fractional moves
// (where a glyph's subpixel shift changes, its node is painted instead).
TEST_F(UiPaint, ALayoutMoveTranslatesAndEqualsAFreshPaint) {
    NodeId lead = ui.tree().create().value();
    ASSERT_TRUE(ui.tree().insert_child(ui.tree().root(), 0, lead).ok());
    for (float width : {16.0f, 10.25f, 7.5f, 33.0f}) {
        SCOPED_TRACE(width);
        ASSERT_TRUE(ui.tree().set_width(lead, Size::px(width)).ok());
        ASSERT_TRUE(ui.tree().set_height(lead, Size::px(5)).ok());
        frame(true);
        EXPECT_GE(ui.stats().translated + ui.stats().paint_calls, 5u);  // the panel, its 3 labels, the badge
        Ui other;
        build_fresh(other, {"Hello", "Hello", "Hello"}, width);
        DrawList fresh;
        ASSERT_TRUE(other.frame(fresh, cache).value());
        EXPECT_TRUE(same_instances(without_empty_slots(fresh.flattened()), without_empty_slots(list.flattened())));
    }
    // A whole-pixel move repaints nothing.
    ASSERT_TRUE(ui.tree().set_width(lead, Size::px(40)).ok());
    frame(true);
    EXPECT_EQ(ui.stats().paint_calls, 1u);  // the lead itself (new size)
    EXPECT_EQ(ui.stats().translated, 5u);
}

TEST_F(UiPaint, TheDocumentOriginMovesPaintNotLayout) {
    ui.tree().set_origin(0.5, 100);
    frame(true);
    EXPECT_EQ(ui.stats().layout_calls, 0u);
    EXPECT_EQ(list.layer_instances(Layer::content)[0].x, 0.5f);
    EXPECT_EQ(list.layer_instances(Layer::content)[0].y, 100.0f);
}

TEST_F(UiPaint, SteadyStateFramesDoNotAllocate) {
    const char* texts[2] = {"Hello", "Hi"};  // alternately patched in place and rebuilt
    auto step = [&](int i) {
        ASSERT_TRUE(ui.tree().set_fill(badge, Rgba8{static_cast<std::uint8_t>(i), 0, 0, 255}).ok());
        ASSERT_TRUE(ui.tree().set_text(labels[1], texts[i % 2]).ok());
        cache.begin_frame();
        ASSERT_TRUE(ui.frame(list, cache).ok());
        list.mark_uploaded();
    };
    for (int i = 0; i < 4; ++i) step(i);  // warm up every vector
    const std::size_t before = test::heap_allocations();
    for (int i = 4; i < 20; ++i) step(i);
    EXPECT_EQ(test::heap_allocations(), before);
}

}  // namespace
}  // namespace lucid::ui
