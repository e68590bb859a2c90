// ScrollArea: ranges from layout, wheel, thumb drag and track paging,
// scroll_into_view, clamping when the content shrinks, both axes, scrolling
// without layout, and clipped content that never draws outside the area.
#include <gtest/gtest.h>

#include <cmath>

#include "support/widget_gl.hpp"
#include <lucid/ui/hit_test.hpp>
#include <lucid/widgets/scroll_area.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::ScrollArea;
using lucid::widgets::ScrollAxes;

namespace {

constexpr float area_w = 200, area_h = 100, block_h = 40;

// An area at (20, 30) of area_w x area_h holding `count` blocks block_h tall.
struct Scene {
    test::WidgetHarness h;
    ScrollArea* area = nullptr;
    std::vector<NodeId> blocks;

    explicit Scene(int count = 10, ScrollAxes axes = ScrollAxes::vertical, float block_w = 0) {
        NodeTree& t = h.ctx.tree();
        (void)t.set_padding(h.ctx.root(), {20, 30, 0, 0});
        area = &h.ctx.make<ScrollArea>(h.ctx.root(), axes);
        (void)t.set_width(area->node(), Size::px(area_w));
        (void)t.set_height(area->node(), Size::px(area_h));
        for (int i = 0; i < count; ++i) add_block(block_w);
    }
    NodeId add_block(float width) {
        NodeTree& t = h.ctx.tree();
        NodeId b = t.create().value();
        (void)t.append_child(area->content(), b);
        (void)t.set_height(b, Size::px(block_h));
        if (width > 0) (void)t.set_width(b, Size::px(width));
        const auto shade = static_cast<std::uint8_t>(100 + 10 * blocks.size());
        (void)t.set_fill(b, {shade, 40, 40, 255});
        blocks.push_back(b);
        return b;
    }
    std::pair<float, float> thumb_center() { return h.center(area->vertical_bar().thumb()); }
};

}  // namespace

TEST(ScrollArea, RangesComeFromTheFirstLayout) {
    Scene s;
    EXPECT_FALSE(s.area->ranges_known());
    EXPECT_EQ(s.area->max_scroll_y(), 0);
    s.h.frame();
    ASSERT_TRUE(s.area->ranges_known());
    EXPECT_EQ(s.area->max_scroll_y(), 10 * block_h - area_h);
    EXPECT_EQ(s.area->max_scroll_x(), 0);
    // The vertical bar appeared and took its width from the viewport; the
    // content fits the viewport's width.
    const float bar = s.h.ctx.theme().scrollbar_width;
    EXPECT_TRUE(s.h.ctx.tree().get(s.area->vertical_bar().node())->layout.visible);
    EXPECT_EQ(s.h.box(s.area->viewport()).width, area_w - bar);
    EXPECT_EQ(s.h.box(s.area->content()).width, area_w - bar);
    EXPECT_EQ(s.h.box(s.area->viewport()).height, area_h);
    EXPECT_EQ(s.h.box(s.area->vertical_bar().node()).x, 20 + area_w - bar);
}

TEST(ScrollArea, ContentThatFitsShowsNoBar) {
    Scene s(2);
    s.h.frame();
    EXPECT_EQ(s.area->max_scroll_y(), 0);
    EXPECT_FALSE(s.h.ctx.tree().get(s.area->vertical_bar().node())->layout.visible);
    EXPECT_EQ(s.h.box(s.area->content()).width, area_w);
    EXPECT_EQ(s.h.box(s.area->content()).height, area_h);  // small content fills the viewport
}

TEST(ScrollArea, WheelScrollsByTheStepAndStopsAtTheEnds) {
    Scene s;
    s.h.frame();
    const float step = s.area->wheel_step();
    s.h.scroll(100, 60, -1);  // down one step
    EXPECT_EQ(s.area->scroll_y(), step);
    s.h.frame();
    EXPECT_EQ(s.h.box(s.blocks[0]).y, 30 - step);  // the content moved up
    for (int i = 0; i < 20; ++i) s.h.scroll(100, 60, -1);
    EXPECT_EQ(s.area->scroll_y(), 300);
    s.h.scroll(100, 60, 3);
    EXPECT_EQ(s.area->scroll_y(), 300 - 3 * step);
}

TEST(ScrollArea, ScrollingLaysNothingOutAndRepaintsOnlyWhatMoved) {
    Scene s;
    s.h.frame();
    s.h.scroll(100, 60, -1);
    s.h.frame();
    EXPECT_EQ(s.h.ctx.ui().stats().layout_calls, 0u);
    // The holder, the content, its 10 blocks, and the thumb.
    EXPECT_EQ(s.h.ctx.ui().stats().paint_calls, 13u);
    EXPECT_FALSE(s.h.frame());  // and then nothing
    EXPECT_EQ(s.h.ctx.ui().stats().paint_calls, 0u);
}

TEST(ScrollArea, AnOffsetAskedBeforeLayoutIsClampedAfterIt) {
    Scene s;
    ASSERT_TRUE(s.area->scroll_to(0, 1000));
    EXPECT_EQ(s.area->scroll_y(), 1000);  // the range is not known yet
    s.h.frame();
    EXPECT_EQ(s.area->scroll_y(), 300);
    EXPECT_EQ(s.area->vertical_bar().position(), 300);
    EXPECT_EQ(s.h.box(s.blocks[9]).y + block_h, 30 + area_h);  // the last block ends at the bottom
}

TEST(ScrollArea, DraggingTheThumbScrollsByItsShareOfTheTrack) {
    Scene s;
    s.h.frame();
    // Track 100 px, thumb 100 * 100 / 400 = 25 px: 75 px of travel for 300 px.
    const NodeRect thumb = s.h.box(s.area->vertical_bar().thumb());
    const float inset = (s.h.ctx.theme().scrollbar_width - thumb.width) / 2;
    EXPECT_EQ(thumb.height, 25 - 2 * inset);
    const auto [x, y] = s.thumb_center();
    s.h.drag(x, y, x, y + 15);
    EXPECT_EQ(s.area->scroll_y(), 60);
    s.h.frame();
    EXPECT_EQ(s.h.box(s.area->vertical_bar().thumb()).y, thumb.y + 15);
    // Captured: the drag keeps working outside the bar.
    const auto [x2, y2] = s.thumb_center();
    s.h.drag(x2, y2, x2 + 300, y2 + 500);
    EXPECT_EQ(s.area->scroll_y(), 300);
    EXPECT_FALSE(s.area->vertical_bar().dragging());
}

TEST(ScrollArea, PressingTheTrackPagesByTheViewport) {
    Scene s;
    s.h.frame();
    const NodeRect bar = s.h.box(s.area->vertical_bar().node());
    s.h.click(bar.x + bar.width / 2, bar.y + bar.height - 2);  // below the thumb
    EXPECT_EQ(s.area->scroll_y(), area_h);
    s.h.frame();
    s.h.click(bar.x + bar.width / 2, bar.y + 2);  // above it
    EXPECT_EQ(s.area->scroll_y(), 0);
}

TEST(ScrollArea, ScrollIntoViewMovesAsLittleAsNeeded) {
    Scene s;
    s.h.frame();
    ASSERT_TRUE(s.area->scroll_into_view(s.blocks[7]));  // 280..320
    EXPECT_EQ(s.area->scroll_y(), 320 - area_h);
    ASSERT_TRUE(s.area->scroll_into_view(s.blocks[6]));  // 240..280: already visible
    EXPECT_EQ(s.area->scroll_y(), 320 - area_h);
    ASSERT_TRUE(s.area->scroll_into_view(s.blocks[1]));  // 40..80
    EXPECT_EQ(s.area->scroll_y(), 40);
}

TEST(ScrollArea, ScrollIntoViewOfANewChildWaitsForItsLayout) {
    Scene s;
    s.h.frame();
    const NodeId late = s.add_block(0);  // 400..440, not laid out yet
    ASSERT_TRUE(s.area->scroll_into_view(late));
    s.h.frame();
    EXPECT_EQ(s.area->scroll_y(), 440 - area_h);
    EXPECT_EQ(s.h.box(late).y + block_h, 30 + area_h);
}

TEST(ScrollArea, ShrinkingContentClampsTheOffsetAndHidesTheBar) {
    Scene s;
    s.h.frame();
    ASSERT_TRUE(s.area->scroll_to(0, 300));
    for (int i = 9; i >= 2; --i) ASSERT_TRUE(s.h.ctx.tree().destroy(s.blocks[i]));
    s.h.frame();
    EXPECT_EQ(s.area->max_scroll_y(), 0);
    EXPECT_EQ(s.area->scroll_y(), 0);
    EXPECT_FALSE(s.h.ctx.tree().get(s.area->vertical_bar().node())->layout.visible);
    EXPECT_EQ(s.h.box(s.blocks[0]).y, 30);
}

TEST(ScrollArea, BothAxesScrollWideAndTallContent) {
    Scene s(10, ScrollAxes::both, 500);
    s.h.frame();
    const float bar = s.h.ctx.theme().scrollbar_width;
    EXPECT_EQ(s.area->max_scroll_x(), 500 - (area_w - bar));
    EXPECT_EQ(s.area->max_scroll_y(), 400 - (area_h - bar));
    EXPECT_EQ(s.h.box(s.blocks[0]).width, 500);  // natural width, not the viewport's
    ASSERT_TRUE(s.area->scroll_to(1e6f, 1e6f));
    s.h.frame();
    EXPECT_EQ(s.h.box(s.blocks[9]).x + 500, 20 + area_w - bar);
    EXPECT_EQ(s.h.box(s.blocks[9]).y + block_h, 30 + area_h - bar);
    const NodeRect hbar = s.h.box(s.area->horizontal_bar().node());
    EXPECT_EQ(hbar.width, area_w - bar);
    EXPECT_EQ(hbar.y, 30 + area_h - bar);
}

TEST(ScrollArea, HorizontalOnlyTurnsTheWheelSideways) {
    Scene s(1, ScrollAxes::horizontal, 600);
    s.h.frame();
    EXPECT_EQ(s.area->max_scroll_y(), 0);
    s.h.scroll(100, 60, -1);
    EXPECT_EQ(s.area->scroll_x(), s.area->wheel_step());
}

TEST(ScrollArea, ANestedAreaAtItsEndLetsTheOuterOneScroll) {
    Scene s(0);
    NodeTree& t = s.h.ctx.tree();
    auto& inner = s.h.ctx.make<ScrollArea>(s.area->content());
    (void)t.set_height(inner.node(), Size::px(50));
    NodeId tall = t.create().value();
    (void)t.append_child(inner.content(), tall);
    (void)t.set_width(tall, Size::px(100));
    (void)t.set_height(tall, Size::px(80));
    for (int i = 0; i < 4; ++i) s.add_block(0);
    s.h.frame();
    EXPECT_EQ(s.area->max_scroll_y(), 50 + 4 * block_h - area_h);
    const auto [x, y] = s.h.center(inner.viewport());
    s.h.scroll(x, y, -1);  // the inner one takes it
    EXPECT_EQ(inner.scroll_y(), 30);
    EXPECT_EQ(s.area->scroll_y(), 0);
    s.h.scroll(x, y, -1);  // the inner one is at its end
    EXPECT_EQ(inner.scroll_y(), 30);
    EXPECT_EQ(s.area->scroll_y(), s.area->wheel_step());
}

TEST(ScrollArea, ScrolledAwayContentIsNotHit) {
    Scene s;
    s.h.frame();
    ASSERT_TRUE(s.area->scroll_to(0, 100));
    s.h.frame();
    EXPECT_EQ(hit_test(s.h.ctx.tree(), 50, 31), s.blocks[2]);
    EXPECT_NE(hit_test(s.h.ctx.tree(), 50, 29), s.blocks[1]);  // above the area: clipped
}

TEST(ScrollArea, BadArgumentsAreRefusedAndChangeNothing) {
    Scene s;
    s.h.frame();
    ASSERT_TRUE(s.area->scroll_to(0, 50));
    EXPECT_FALSE(s.area->scroll_to(std::nanf(""), 0));
    EXPECT_FALSE(s.area->scroll_by(0, INFINITY));
    EXPECT_EQ(s.area->scroll_y(), 50);
    auto bad = s.area->scroll_into_view(s.h.ctx.root());
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("not inside"), std::string::npos);
    EXPECT_FALSE(s.area->scroll_into_view(NodeId{}));
    EXPECT_FALSE(s.area->set_wheel_step(0));
    EXPECT_FALSE(s.area->vertical_bar().set_range(-1, 10));
    EXPECT_FALSE(s.area->vertical_bar().set_position(std::nan("")));
}

class ScrollAreaGl : public test::WidgetGlTest {};

TEST_F(ScrollAreaGl, ClippedContentNeverDrawsOutsideTheArea) {
    Scene s;
    const Rgba8 red{230, 20, 20, 255};
    for (NodeId b : s.blocks) ASSERT_TRUE(s.h.ctx.tree().set_fill(b, red));
    s.h.frame();
    ASSERT_TRUE(s.area->scroll_to(0, 130));  // blocks cut at both edges
    const test::WidgetImage img = render_widgets(s.h, 260, 180, "scroll_area");
    int red_inside = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const bool is_red = test::color_distance(img.at(x, y), red) <= 1;
            const bool inside = x >= 20 && x < 20 + area_w && y >= 30 && y < 30 + area_h;
            if (is_red) ++red_inside;
            ASSERT_TRUE(!is_red || inside) << "red at " << x << "," << y;
        }
    }
    EXPECT_GT(red_inside, 150 * 90);
    // The thumb is drawn in the scrollbar colour, a third of the way down.
    const NodeRect thumb = s.h.box(s.area->vertical_bar().thumb());
    EXPECT_NEAR(thumb.y, 30 + 130.0f * 75 / 300 + (s.h.ctx.theme().scrollbar_width - thumb.width) / 2, 0.01);
    const Rgba8 expected = s.h.ctx.theme().color(ColorRole::scrollbar);
    const Rgba8 under = s.h.ctx.theme().color(ColorRole::field);
    const Rgba8 seen = img.at(static_cast<int>(thumb.x + thumb.width / 2), static_cast<int>(thumb.y + thumb.height / 2));
    // Straight alpha over the track: expected * a + under * (1 - a).
    const float a = expected.a / 255.0f;
    EXPECT_NEAR(seen.r, expected.r * a + under.r * (1 - a), 2);
    EXPECT_NEAR(seen.g, expected.g * a + under.g * (1 - a), 2);
}

TEST(ScrollArea, ADisabledAreaIgnoresTheWheelAndItsBars) {
    Scene s;
    s.area->set_enabled(false);
    s.h.frame();
    s.h.scroll(100, 60, -1);
    EXPECT_EQ(s.area->scroll_y(), 0);
    const auto [x, y] = s.thumb_center();
    s.h.drag(x, y, x, y + 30);
    EXPECT_EQ(s.area->scroll_y(), 0);
}
