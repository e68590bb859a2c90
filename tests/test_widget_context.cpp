// The widget base and its Context: themes and overrides reach widgets, the
// content scale reaches the DrawList, widgets clean up their nodes and
// handlers, and an idle frame does nothing.
#include <gtest/gtest.h>

#include "support/widget_harness.hpp"
#include <lucid/ui/theme.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/widget.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::Widget;

namespace {

// The smallest widget: a focusable box in the control colours.
struct Swatch : Widget {
    int styled = 0;
    Swatch(widgets::Context& ctx, NodeId parent) : Widget(ctx, parent) {
        (void)tree().set_width(node(), Size::px(40));
        (void)tree().set_height(node(), Size::px(20));
        apply_style();
    }
    void apply_style() override {
        ++styled;
        style_control_box(node());
    }
    bool focusable() const override { return enabled(); }
};

}  // namespace

TEST(UiTheme, EveryColourRoleHasANameThatMapsBack) {
    for (std::size_t i = 0; i < color_role_count; ++i) {
        const auto role = static_cast<ColorRole>(i);
        ASSERT_FALSE(color_role_name(role).empty()) << i;
        EXPECT_EQ(color_role_from_name(color_role_name(role)), role);
    }
    EXPECT_FALSE(color_role_from_name("no_such_role"));
}

TEST(UiTheme, TheOverlayThemeIsTranslucentAndCodeTextIsBolder) {
    EXPECT_LT(Theme::overlay().color(ColorRole::panel).a, 255);
    EXPECT_EQ(Theme::light().color(ColorRole::panel).a, 255);
    EXPECT_EQ(Theme::dark().color(ColorRole::text).a, 255);
    EXPECT_GT(Theme::dark().font(FontRoleName::code).coverage_adjust, 0.0f);
    EXPECT_EQ(Theme::dark().font(FontRoleName::code).font, code_font_chain);
    EXPECT_EQ(Theme::dark().font(FontRoleName::body).coverage_adjust, 0.0f);
}

TEST(WidgetContext, ThemesOverridesAndStatesRestyleWithoutLayout) {
    test::WidgetHarness h;
    auto& s = h.ctx.make<Swatch>(h.ctx.root());
    h.frame();
    const Node* n = h.ctx.tree().get(s.node());
    EXPECT_EQ(n->box.fill, Theme::dark().color(ColorRole::control));
    h.ctx.set_theme(Theme::light());
    h.frame();
    EXPECT_EQ(n->box.fill, Theme::light().color(ColorRole::control));
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);  // colours only
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 1u);
    s.override_color(ColorRole::control, Rgba8{1, 2, 3, 255});
    h.frame();
    EXPECT_EQ(n->box.fill, (Rgba8{1, 2, 3, 255}));
    s.clear_overrides();
    const auto [x, y] = h.center(s.node());
    h.move(x, y);
    EXPECT_TRUE(s.hovered());
    EXPECT_EQ(n->box.fill, Theme::light().color(ColorRole::control_hover));
    h.click(x, y);
    EXPECT_TRUE(s.focused());
    EXPECT_EQ(n->box.border, Theme::light().color(ColorRole::focus_ring));
    s.set_enabled(false);
    EXPECT_FALSE(s.focused());
}

TEST(WidgetContext, AnIdleFrameDoesNothing) {
    test::WidgetHarness h;
    for (int i = 0; i < 20; ++i) h.ctx.make<Swatch>(h.ctx.root());
    EXPECT_TRUE(h.frame());
    EXPECT_FALSE(h.frame());
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 0u);
}

TEST(WidgetContext, ResizeAndContentScaleReachLayoutAndTheDrawList) {
    test::WidgetHarness h(300, 200);
    auto& s = h.ctx.make<Swatch>(h.ctx.root());
    h.frame();
    EXPECT_EQ(h.ctx.tree().rect(h.ctx.root())->width, 300.0f);
    h.ctx.handle(Resize{500, 400});
    h.ctx.handle(ContentScale{1.5f});
    h.frame();
    EXPECT_EQ(h.ctx.tree().rect(h.ctx.root())->width, 500.0f);
    EXPECT_EQ(h.list.scale(), 1.5f);
    EXPECT_EQ(h.list.layer_instances(Layer::content)[0].width, 60.0f);  // 40 logical units at 1.5x
    h.ctx.handle(ContentScale{std::numeric_limits<float>::quiet_NaN()});
    EXPECT_EQ(h.ctx.content_scale(), 1.5f);
    (void)s;
}

TEST(WidgetContext, TheTextTargetRepaintsTheTextForItsStripesOrGrayscale) {
    test::WidgetHarness h;
    h.ctx.make<widgets::Label>(h.ctx.root(), "Target");
    h.frame();
    const auto glyph_flags = [&] {
        std::vector<std::uint8_t> flags;
        for (const Instance& i : h.list.layer_instances(Layer::content))
            if (i.kind == static_cast<std::uint8_t>(InstanceKind::glyph)) flags.push_back(i.flags);
        return flags;
    };
    ASSERT_EQ(glyph_flags().size(), 6u);
    for (std::uint8_t f : glyph_flags()) EXPECT_EQ(f, 0);
    // A transparent HUD texture: nothing else changed, yet the text repaints, grey.
    h.ctx.set_text_target({SubpixelOrder::rgb, false});
    EXPECT_TRUE(h.frame());
    EXPECT_EQ(h.list.text_target(), (TextTarget{SubpixelOrder::rgb, false}));
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    for (std::uint8_t f : glyph_flags()) EXPECT_EQ(f, flag_grayscale);
    // A rotated monitor: stacked rasters, blue on top.
    h.ctx.set_text_target({SubpixelOrder::vbgr});
    EXPECT_TRUE(h.frame());
    for (std::uint8_t f : glyph_flags()) EXPECT_EQ(f, flag_stacked | flag_blue_first);
    EXPECT_FALSE(h.frame());  // and then idle again
}

TEST(WidgetContext, DestroyingAWidgetRemovesItsNodesAndHandler) {
    test::WidgetHarness h;
    auto& s = h.ctx.make<Swatch>(h.ctx.root());
    const NodeId node = s.node();
    h.frame();
    h.click(h.center(node).first, h.center(node).second);
    EXPECT_EQ(h.ctx.input().focused(), node);
    h.ctx.destroy(s);
    EXPECT_FALSE(h.ctx.tree().valid(node));
    EXPECT_EQ(h.ctx.input().focused(), NodeId{});
    h.frame();
    EXPECT_EQ(h.list.size(), 0u);
}
