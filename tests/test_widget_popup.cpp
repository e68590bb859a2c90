// Popup: opens below its anchor on the popup layer, flips above and shifts
// left to stay in the viewport, takes focus and gives it back, and is
// dismissed by a press outside (which reaches nothing else) or by Escape.
#include <gtest/gtest.h>

#include "support/widget_gl.hpp"
#include <lucid/widgets/popup.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::Popup;

namespace {

// A popup with a fixed-size box inside, counting its dismissals.
struct Box : Popup {
    int dismissals = 0;
    NodeId inner;
    explicit Box(widgets::Context& ctx) : Popup(ctx) {
        inner = add_node(node());
        (void)tree().set_width(inner, Size::px(150));
        (void)tree().set_height(inner, Size::px(100));
        (void)tree().set_fill(inner, {30, 200, 90, 255});
    }
    void dismissed() override { ++dismissals; }
};

// A focusable anchor that counts presses.
struct Opener : widgets::Widget {
    int presses = 0;
    Opener(widgets::Context& ctx, NodeId parent, float x, float y) : Widget(ctx, parent) {
        (void)tree().set_width(node(), Size::px(80));
        (void)tree().set_height(node(), Size::px(20));
        (void)tree().set_anchor(node(), ui::Anchor::top_left, x, y);
        (void)tree().set_fill(node(), {90, 90, 200, 255});
    }
    bool focusable() const override { return true; }
    bool on_pointer_button(const PointerButtonEvent& e) override {
        presses += e.pressed ? 1 : 0;
        return true;
    }
};

struct Scene {
    test::WidgetHarness h{400, 300};
    Opener* anchor = nullptr;
    Box* popup = nullptr;
    explicit Scene(float x = 40, float y = 30) {
        anchor = &h.ctx.make<Opener>(h.ctx.root(), x, y);
        popup = &h.ctx.make<Box>();
        h.frame();
        EXPECT_TRUE(h.ctx.input().focus(anchor->node()));
    }
};

}  // namespace

TEST(Popup, ItOpensBelowItsAnchorWithFocusAndGivesFocusBack) {
    Scene s;
    s.popup->open_below(s.anchor->node());
    EXPECT_TRUE(s.popup->is_open());
    EXPECT_EQ(s.h.ctx.input().focused(), s.popup->node());
    s.h.frame();
    const NodeRect box = s.h.box(s.popup->node());
    EXPECT_EQ(box.x, 40);
    EXPECT_EQ(box.y, 50);
    EXPECT_EQ(s.h.ctx.tree().get(s.popup->node())->effective_layer, Layer::popup);
    s.popup->close();
    EXPECT_FALSE(s.popup->is_open());
    EXPECT_EQ(s.popup->dismissals, 0);  // closed by its owner, not dismissed
    EXPECT_EQ(s.h.ctx.input().focused(), s.anchor->node());
    EXPECT_FALSE(s.h.ctx.input().popup_open());
}

TEST(Popup, NearTheEdgesItFlipsAboveAndShiftsLeft) {
    Scene s(350, 250);
    s.popup->open_below(s.anchor->node());
    s.h.frame();
    const NodeRect box = s.h.box(s.popup->node());
    EXPECT_EQ(box.y + box.height, 250);  // above the anchor
    EXPECT_EQ(box.x + box.width, 400);   // inside the viewport
}

TEST(Popup, APressOutsideDismissesItAndReachesNothingElse) {
    Scene s;
    s.popup->open_below(s.anchor->node());
    s.h.frame();
    s.h.click(s.anchor->node());  // outside the popup, on the anchor
    EXPECT_FALSE(s.popup->is_open());
    EXPECT_EQ(s.popup->dismissals, 1);
    EXPECT_EQ(s.anchor->presses, 0);
    EXPECT_EQ(s.h.ctx.input().focused(), s.anchor->node());
    s.h.click(s.anchor->node());  // closed: the press arrives
    EXPECT_EQ(s.anchor->presses, 1);
}

TEST(Popup, EscapeDismissesIt) {
    Scene s;
    s.popup->open_below(s.anchor->node());
    s.h.key(Key::escape);
    EXPECT_FALSE(s.popup->is_open());
    EXPECT_EQ(s.popup->dismissals, 1);
    s.h.frame();
    EXPECT_FALSE(s.h.ctx.tree().get(s.popup->node())->layout.visible);
}

class PopupGl : public test::WidgetGlTest {};

TEST_F(PopupGl, ItDrawsAboveContentThatComesLaterInTheTree) {
    Scene s;
    NodeTree& t = s.h.ctx.tree();
    const NodeId late = t.create().value();  // after the popup in tree order
    (void)t.append_child(s.h.ctx.root(), late);
    (void)t.set_anchor(late, ui::Anchor::top_left, 0, 0);
    (void)t.set_width(late, Size::px(400));
    (void)t.set_height(late, Size::px(300));
    (void)t.set_fill(late, {200, 30, 30, 255});
    s.popup->open_below(s.anchor->node());
    const test::WidgetImage img = render_widgets(s.h, 400, 300, "popup");
    const NodeRect inner = s.h.box(s.popup->inner);
    EXPECT_EQ(img.at(static_cast<int>(inner.x + 75), static_cast<int>(inner.y + 50)), (Rgba8{30, 200, 90, 255}));
    EXPECT_EQ(img.at(350, 20), (Rgba8{200, 30, 30, 255}));
}
