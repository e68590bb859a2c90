// widgets/image_view: an atlas entry at its own or a given size, tinted;
// bad sizes and empty entries are refused; hovering repaints nothing; the
// pixels show the tinted image, at half alpha when disabled.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <lucid/gfx/image_atlas.hpp>
#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/image_view.hpp>

namespace lucid::widgets {
namespace {

// An opaque white w x h icon.
ImageEntry white_icon(ImageAtlas& atlas, int w, int h) {
    const std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w * h * 4), 255);
    auto entry = atlas.insert(w, h, pixels);
    EXPECT_TRUE(entry) << entry.error().message;
    return entry ? *entry : ImageEntry{};
}

TEST(ImageView, TakesTheEntrysSizeOrAGivenOne) {
    test::WidgetHarness h;
    ImageAtlas atlas;
    const ImageEntry icon = white_icon(atlas, 12, 10);
    ImageView& view = h.ctx.make<ImageView>(h.ctx.root(), icon);
    h.frame();
    EXPECT_EQ(h.box(view.node()).width, 12);
    EXPECT_EQ(h.box(view.node()).height, 10);
    ASSERT_TRUE(view.set_size(24, 20).ok());
    h.frame();
    EXPECT_EQ(h.box(view.node()).width, 24);
    const ui::Node* n = h.ctx.tree().get(view.node());
    EXPECT_TRUE(n->box.has_image);
    EXPECT_EQ(n->box.image.rect.width, 12);
}

TEST(ImageView, RefusesBadInput) {
    test::WidgetHarness h;
    ImageAtlas atlas;
    ImageView& view = h.ctx.make<ImageView>(h.ctx.root(), white_icon(atlas, 4, 4));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(view.set_size(nan, 4).ok());
    EXPECT_FALSE(view.set_size(4, -1).ok());
    EXPECT_FALSE(view.set_size(std::numeric_limits<float>::infinity(), 4).ok());
    const Status empty = view.set_image(ImageEntry{});
    ASSERT_FALSE(empty.ok());
    EXPECT_EQ(empty.error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(view.image().rect.width, 4);
    h.frame();
    EXPECT_EQ(h.box(view.node()).width, 4);
}

TEST(ImageView, AnEmptyEntryDrawsNothingAndFailsNoFrame) {
    test::WidgetHarness h;
    ImageView& view = h.ctx.make<ImageView>(h.ctx.root(), ImageEntry{});
    h.frame();  // the harness checks the frame succeeded
    EXPECT_FALSE(h.ctx.tree().get(view.node())->box.has_image);
}

TEST(ImageView, HoverRepaintsNothing) {
    test::WidgetHarness h;
    ImageAtlas atlas;
    ImageView& view = h.ctx.make<ImageView>(h.ctx.root(), white_icon(atlas, 16, 16));
    h.frame();
    const auto [x, y] = h.center(view.node());
    h.move(x, y);
    EXPECT_TRUE(view.hovered());
    EXPECT_FALSE(h.frame());
}

struct ImageViewPixels : test::WidgetGlTest {};

TEST_F(ImageViewPixels, TintedAndHalfAlphaWhenDisabled) {
    test::WidgetHarness h(80, 40);
    ASSERT_TRUE(h.ctx.tree().set_padding(h.ctx.root(), ui::Edges::all(8)).ok());
    ASSERT_TRUE(h.ctx.tree().set_gap(h.ctx.root(), 8).ok());
    ImageAtlas atlas;
    const ImageEntry icon = white_icon(atlas, 16, 16);
    const Rgba8 tint = h.ctx.theme().color(ui::ColorRole::accent);
    ImageView& on = h.ctx.make<ImageView>(h.ctx.root(), icon, tint);
    ImageView& off = h.ctx.make<ImageView>(h.ctx.root(), icon, tint);
    off.set_enabled(false);
    h.frame();
    const Rgba8 window = h.ctx.theme().color(ui::ColorRole::window);
    const test::WidgetImage img{80, 40, render(h.list, h.atlas, 80, 40, window, BlendSpace::perceptual, &atlas)};
    const auto [ax, ay] = h.center(on.node());
    const auto [bx, by] = h.center(off.node());
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(ax), static_cast<int>(ay)), tint), 1);
    // Half alpha (127 of 255) over the window, blended in perceptual sRGB.
    auto half = [&](std::uint8_t t, std::uint8_t w) {
        return static_cast<std::uint8_t>(std::lround((t * 127 + w * (255 - 127)) / 255.0));
    };
    const Rgba8 expected{half(tint.r, window.r), half(tint.g, window.g), half(tint.b, window.b), 255};
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(bx), static_cast<int>(by)), expected), 1);
}

}  // namespace
}  // namespace lucid::widgets
