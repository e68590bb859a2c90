// Panel: padding, gap and direction from the theme, and its colour, opaque
// in the dark theme and translucent over what is behind it in the overlay one.
#include <gtest/gtest.h>

#include "support/widget_gl.hpp"
#include <lucid/widgets/panel.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::Panel;

namespace {

NodeId block(NodeTree& t, NodeId parent, float w, float h) {
    NodeId b = t.create().value();
    (void)t.append_child(parent, b);
    (void)t.set_width(b, Size::px(w));
    (void)t.set_height(b, Size::px(h));
    return b;
}

}  // namespace

TEST(Panel, ChildrenArePaddedAndSpacedByTheTheme) {
    test::WidgetHarness h;
    auto& panel = h.ctx.make<Panel>(h.ctx.root());
    NodeTree& t = h.ctx.tree();
    const NodeId a = block(t, panel.content(), 50, 20), b = block(t, panel.content(), 70, 30);
    h.frame();
    const ui::Theme& th = h.ctx.theme();
    const float pad = 1.5f * th.padding;
    EXPECT_EQ(h.box(a).x, pad);
    EXPECT_EQ(h.box(a).y, pad);
    EXPECT_EQ(h.box(b).y, pad + 20 + th.gap);
    EXPECT_EQ(h.box(panel.node()).width, 70 + 2 * pad);
    EXPECT_EQ(h.box(panel.node()).height, 50 + th.gap + 2 * pad);
    const Node* n = t.get(panel.node());
    EXPECT_EQ(n->box.fill, th.color(ColorRole::panel));
    EXPECT_EQ(n->box.border, th.color(ColorRole::panel_border));
    auto& row = h.ctx.make<Panel>(h.ctx.root(), Direction::row);
    const NodeId c = block(t, row.content(), 10, 10), d = block(t, row.content(), 10, 10);
    h.frame();
    EXPECT_EQ(h.box(d).x - h.box(c).x, 10 + th.gap);
}

class PanelGl : public test::WidgetGlTest {};

TEST_F(PanelGl, TheOverlayPanelIsTranslucent) {
    test::WidgetHarness h;
    h.ctx.set_theme(ui::Theme::overlay());
    NodeTree& t = h.ctx.tree();
    const NodeId backdrop = block(t, h.ctx.root(), 200, 120);
    (void)t.set_fill(backdrop, {240, 200, 40, 255});
    (void)t.set_anchor(backdrop, Anchor::top_left, 0, 0);
    auto& panel = h.ctx.make<Panel>(h.ctx.root());
    (void)t.set_anchor(panel.node(), Anchor::top_left, 20, 20);
    block(t, panel.content(), 120, 60);
    const test::WidgetImage img = render_widgets(h, 200, 120, "panel");
    const Rgba8 p = h.ctx.theme().color(ColorRole::panel);
    const Rgba8 seen = img.at(60, 60);
    const float a = p.a / 255.0f;
    EXPECT_NEAR(seen.r, p.r * a + 240 * (1 - a), 2);
    EXPECT_NEAR(seen.g, p.g * a + 200 * (1 - a), 2);
    EXPECT_NEAR(seen.b, p.b * a + 40 * (1 - a), 2);
    EXPECT_EQ(img.at(5, 5), (Rgba8{240, 200, 40, 255}));  // outside the panel
}
