// Paint with the properties widgets need: clipping children, scroll offsets
// (updated in place), own layers (popups above everything, unclipped),
// hidden subtrees, shadows and images; and the pixels they give.
#include <gtest/gtest.h>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/image_atlas.hpp>
#include "support/gl_fixture.hpp"
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/ui.hpp>

using namespace lucid;
using namespace lucid::ui;

namespace {

constexpr Rgba8 red{255, 0, 0, 255}, blue{0, 0, 255, 255}, green{0, 255, 0, 255};

struct UiPaintLayers : test::GlTest {
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    Ui ui;

    void SetUp() override {
        test::GlTest::SetUp();
        ASSERT_TRUE(ui.set_viewport(64, 64).ok());
    }
    NodeId box(NodeId parent, float x, float y, float w, float h, Rgba8 fill) {
        NodeTree& t = ui.tree();
        NodeId n = t.create().value();
        EXPECT_TRUE(t.append_child(parent, n).ok());
        EXPECT_TRUE(t.set_width(n, Size::px(w)).ok());
        EXPECT_TRUE(t.set_height(n, Size::px(h)).ok());
        EXPECT_TRUE(t.set_anchor(n, Anchor::top_left, x, y).ok());
        EXPECT_TRUE(t.set_fill(n, fill).ok());
        return n;
    }
    bool frame() {
        auto changed = ui.frame(list, cache);
        EXPECT_TRUE(changed) << changed.error().message;
        return changed && *changed;
    }
    std::vector<std::uint8_t> pixels() { return render(list, atlas, 64, 64, Rgba8{255, 255, 255, 255}); }
    static Rgba8 at(const std::vector<std::uint8_t>& p, int x, int y) {
        const std::size_t i = (static_cast<std::size_t>(y) * 64 + x) * 4;
        return {p[i], p[i + 1], p[i + 2], p[i + 3]};
    }
};

}  // namespace

TEST_F(UiPaintLayers, ClippedChildrenDrawOnlyInsideTheirClip) {
    NodeTree& t = ui.tree();
    const NodeId view = box(t.root(), 8, 8, 16, 16, blue);
    ASSERT_TRUE(t.set_clip_children(view, true).ok());
    box(view, 8, 8, 40, 40, red);  // overflows right and down
    frame();
    ASSERT_EQ(list.clips().size(), 2u);
    EXPECT_EQ(list.clips()[1].x0, 8.0f);
    EXPECT_EQ(list.clips()[1].x1, 24.0f);
    const auto content = list.layer_instances(Layer::content);
    ASSERT_EQ(content.size(), 2u);
    EXPECT_EQ(content[0].clip, 0u);  // the view itself is not clipped by its own clip
    EXPECT_EQ(content[1].clip, 1u);
    const auto p = pixels();
    EXPECT_EQ(at(p, 10, 10), blue);
    EXPECT_EQ(at(p, 20, 20), red);
    EXPECT_EQ(at(p, 30, 20), (Rgba8{255, 255, 255, 255}));  // the overflow is cut
    EXPECT_EQ(at(p, 20, 30), (Rgba8{255, 255, 255, 255}));
}

TEST_F(UiPaintLayers, ScrollingMovesChildrenInPlaceWithoutARebuild) {
    NodeTree& t = ui.tree();
    const NodeId view = box(t.root(), 0, 0, 32, 32, blue);
    ASSERT_TRUE(t.set_clip_children(view, true).ok());
    const NodeId row = box(view, 0, 40, 32, 8, red);
    frame();
    EXPECT_EQ(list.layer_instances(Layer::content)[1].y, 40.0f);
    ASSERT_TRUE(t.set_scroll(view, 0, 30).ok());
    EXPECT_TRUE(frame());
    EXPECT_FALSE(ui.stats().rebuilt);
    EXPECT_EQ(ui.stats().paint_calls, 1u);  // the row only; the view did not move
    EXPECT_EQ(ui.stats().instances_updated, 1u);
    EXPECT_EQ(list.layer_instances(Layer::content)[1].y, 10.0f);
    EXPECT_EQ(list.layer_instances(Layer::content)[1].clip, 1u);  // kept through the in-place update
    EXPECT_EQ(t.get(row)->abs_y, 10.0);
    const auto p = pixels();
    EXPECT_EQ(at(p, 4, 12), red);
    EXPECT_EQ(at(p, 4, 4), blue);
    // Nothing changed: no layout, no paint, the list untouched.
    EXPECT_FALSE(frame());
    EXPECT_EQ(ui.stats().paint_calls, 0u);
    EXPECT_EQ(ui.stats().layout_calls, 0u);
}

TEST_F(UiPaintLayers, OwnLayersDrawAboveLaterContentAndAreNotClipped) {
    NodeTree& t = ui.tree();
    const NodeId view = box(t.root(), 0, 0, 16, 16, blue);
    ASSERT_TRUE(t.set_clip_children(view, true).ok());
    const NodeId popup = box(view, 8, 8, 24, 24, green);  // 8..32, beyond the clip
    ASSERT_TRUE(t.set_layer(popup, Layer::popup).ok());
    box(t.root(), 4, 4, 40, 40, red);  // content added after: still under the popup
    frame();
    ASSERT_EQ(list.layer_instances(Layer::popup).size(), 1u);
    EXPECT_EQ(list.layer_instances(Layer::popup)[0].clip, 0u);
    EXPECT_EQ(list.layer_instances(Layer::content).size(), 2u);
    const auto p = pixels();
    EXPECT_EQ(at(p, 20, 20), green);
    EXPECT_EQ(at(p, 36, 36), red);
    EXPECT_EQ(at(p, 2, 2), blue);
}

TEST_F(UiPaintLayers, HiddenSubtreesLeaveTheListAndComeBack) {
    NodeTree& t = ui.tree();
    const NodeId parent = box(t.root(), 0, 0, 32, 32, blue);
    box(parent, 4, 4, 8, 8, red);
    frame();
    EXPECT_EQ(list.size(), 2u);
    ASSERT_TRUE(t.set_visible(parent, false).ok());
    EXPECT_TRUE(frame());
    EXPECT_EQ(list.size(), 0u);
    ASSERT_TRUE(t.set_visible(parent, true).ok());
    EXPECT_TRUE(frame());
    EXPECT_EQ(list.size(), 2u);
    EXPECT_EQ(at(pixels(), 6, 6), red);
}

TEST_F(UiPaintLayers, HiddenChildrenTakeNoSpaceInTheFlow) {
    NodeTree& t = ui.tree();
    const NodeId row = t.create().value();
    ASSERT_TRUE(t.append_child(t.root(), row).ok());
    NodeId items[3];
    for (NodeId& n : items) {
        n = t.create().value();
        ASSERT_TRUE(t.append_child(row, n).ok());
        ASSERT_TRUE(t.set_width(n, Size::px(10)).ok());
        ASSERT_TRUE(t.set_height(n, Size::px(10)).ok());
    }
    frame();
    EXPECT_EQ(t.rect(items[2])->x, 20.0f);
    ASSERT_TRUE(t.set_visible(items[1], false).ok());
    frame();
    EXPECT_EQ(t.rect(items[2])->x, 10.0f);
    EXPECT_EQ(t.rect(row)->width, 20.0f);
}

TEST_F(UiPaintLayers, ShadowsAndImagesAreEmittedUnderAndOverTheFill) {
    NodeTree& t = ui.tree();
    ImageAtlas images;
    const std::vector<std::uint8_t> rgba(4 * 4 * 4, 255);
    const ImageEntry icon = images.insert(4, 4, rgba).value();
    const NodeId n = box(t.root(), 8, 8, 16, 16, blue);
    ShadowStyle shadow;
    ASSERT_TRUE(t.set_shadow(n, &shadow).ok());
    ASSERT_TRUE(t.set_image(n, &icon).ok());
    frame();
    const auto content = list.layer_instances(Layer::content);
    ASSERT_EQ(content.size(), 3u);
    EXPECT_EQ(content[0].kind, static_cast<std::uint8_t>(InstanceKind::shadow));
    EXPECT_EQ(content[1].kind, static_cast<std::uint8_t>(InstanceKind::rect));
    EXPECT_EQ(content[2].kind, static_cast<std::uint8_t>(InstanceKind::image));
    ASSERT_TRUE(t.set_shadow(n, nullptr).ok());
    frame();
    const auto after = list.layer_instances(Layer::content);
    ASSERT_EQ(after.size(), 3u);  // patched in place: the shadow's slot is now empty
    EXPECT_EQ(after[0].kind, static_cast<std::uint8_t>(InstanceKind::rect));
    EXPECT_EQ(after[2].width, 0.0f);
    ShadowStyle bad;
    bad.blur = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(t.set_shadow(n, &bad).error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.set_scroll(n, std::numeric_limits<float>::infinity(), 0).error().code, ErrorCode::invalid_argument);
}
