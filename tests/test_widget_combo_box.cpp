// ComboBox: open, pick (pointer and keys), dismiss by an outside press and
// by Escape, keys while closed, long lists that scroll, flipping above near
// the bottom, bad arguments, and the popup drawn above other content.
#include <gtest/gtest.h>

#include "support/widget_gl.hpp"
#include <lucid/widgets/combo_box.hpp>
#include <lucid/widgets/list_view.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::ComboBox;

namespace {

std::vector<std::string> fruit() { return {"Apple", "Banana", "Cherry", "Damson"}; }

struct Scene {
    test::WidgetHarness h;
    ComboBox* combo = nullptr;
    NodeId below;  // a box where the list opens
    std::vector<std::size_t> changes;

    explicit Scene(std::vector<std::string> items = fruit(), float top = 20) {
        NodeTree& t = h.ctx.tree();
        (void)t.set_direction(h.ctx.root(), Direction::column);
        (void)t.set_padding(h.ctx.root(), {20, top, 0, 0});
        combo = &h.ctx.make<ComboBox>(h.ctx.root(), std::move(items));
        (void)t.set_width(combo->node(), Size::px(160));
        below = t.create().value();
        (void)t.append_child(h.ctx.root(), below);
        (void)t.set_width(below, Size::px(300));
        (void)t.set_height(below, Size::px(200));
        (void)t.set_fill(below, {220, 30, 30, 255});
        combo->on_change = [this](std::size_t i) { changes.push_back(i); };
        h.frame();
    }
    // The row showing item i in the open list (on screen after a frame).
    NodeId item_node(std::size_t i) { return combo->list().slot_node(i - combo->list().first_visible_row()); }
    void click_item(std::size_t i) {
        h.frame();
        h.click(item_node(i));
    }
};

}  // namespace

TEST(ComboBox, AClickOpensTheListBelowItOnThePopupLayer) {
    Scene s;
    EXPECT_FALSE(s.h.frame());  // idle: nothing to do
    EXPECT_EQ(s.combo->selected(), 0u);
    EXPECT_EQ(s.h.ctx.tree().get(s.combo->text_node())->text, "Apple");
    s.h.click(s.combo->node());
    ASSERT_TRUE(s.combo->is_open());
    EXPECT_TRUE(s.h.ctx.input().popup_open());
    EXPECT_EQ(s.combo->highlighted(), 0u);
    s.h.frame();
    const NodeRect box = s.h.box(s.combo->node()), list = s.h.box(s.combo->popup_node());
    EXPECT_EQ(list.x, box.x);
    EXPECT_EQ(list.y, box.y + box.height);
    EXPECT_EQ(list.width, box.width);
    EXPECT_EQ(s.h.ctx.tree().get(s.combo->popup_node())->effective_layer, Layer::popup);
    EXPECT_EQ(s.h.box(s.item_node(1)).height, s.h.ctx.theme().control_height);
}

TEST(ComboBox, ClickingAnItemPicksItAndClosesTheList) {
    Scene s;
    s.h.click(s.combo->node());
    s.click_item(2);
    EXPECT_FALSE(s.combo->is_open());
    EXPECT_FALSE(s.h.ctx.input().popup_open());
    EXPECT_EQ(s.combo->selected(), 2u);
    EXPECT_EQ(s.changes, std::vector<std::size_t>{2});
    EXPECT_EQ(s.h.ctx.tree().get(s.combo->text_node())->text, "Cherry");
    EXPECT_EQ(s.h.ctx.input().focused(), s.combo->node());  // focus came back
    s.h.click(s.combo->node());
    s.click_item(2);  // the same item: no change
    EXPECT_EQ(s.changes.size(), 1u);
}

TEST(ComboBox, HoveringHighlightsAndAnOutsidePressDismisses) {
    Scene s;
    s.h.click(s.combo->node());
    s.h.frame();
    const auto [x, y] = s.h.center(s.item_node(3));
    s.h.move(x, y);
    EXPECT_EQ(s.combo->highlighted(), 3u);
    s.h.click(500, 500);  // outside
    EXPECT_FALSE(s.combo->is_open());
    EXPECT_EQ(s.combo->selected(), 0u);
    EXPECT_TRUE(s.changes.empty());
    s.h.frame();
    EXPECT_FALSE(s.h.ctx.tree().get(s.combo->popup_node())->layout.visible);
}

TEST(ComboBox, EscapeClosesWithoutPicking) {
    Scene s;
    s.h.click(s.combo->node());
    s.h.key(Key::down);
    EXPECT_EQ(s.combo->highlighted(), 1u);
    s.h.key(Key::escape);
    EXPECT_FALSE(s.combo->is_open());
    EXPECT_EQ(s.combo->selected(), 0u);
    EXPECT_TRUE(s.changes.empty());
    EXPECT_EQ(s.h.ctx.input().focused(), s.combo->node());
}

TEST(ComboBox, KeysPickInTheOpenListAndChangeTheSelectionWhileClosed) {
    Scene s;
    ASSERT_TRUE(s.h.ctx.input().focus(s.combo->node()));
    s.h.key(Key::down);  // closed: the selection itself
    EXPECT_FALSE(s.combo->is_open());
    EXPECT_EQ(s.combo->selected(), 1u);
    s.h.key(Key::end);
    EXPECT_EQ(s.combo->selected(), 3u);
    s.h.key(Key::down);  // at the end: no change
    s.h.key(Key::up);
    EXPECT_EQ(s.changes, (std::vector<std::size_t>{1, 3, 2}));
    s.h.key(Key::down, mod_alt);  // opens
    ASSERT_TRUE(s.combo->is_open());
    s.h.key(Key::home);
    s.h.key(Key::down);
    s.h.key(Key::enter);
    EXPECT_FALSE(s.combo->is_open());
    EXPECT_EQ(s.combo->selected(), 1u);
    s.h.key(Key::space);
    EXPECT_TRUE(s.combo->is_open());
}

TEST(ComboBox, ALongListScrollsToKeepTheHighlightInView) {
    std::vector<std::string> many;
    for (int i = 0; i < 30; ++i) many.push_back("Item " + std::to_string(i));
    Scene s(many);
    s.h.click(s.combo->node());
    s.h.frame();
    const float item = s.h.ctx.theme().control_height;
    const NodeRect list = s.h.box(s.combo->popup_node());
    const float border = s.h.ctx.theme().border_width, pad = s.h.ctx.theme().padding / 2;
    EXPECT_NEAR(list.height, ComboBox::max_visible_items * item + 2 * border + 2 * pad, 0.01);
    s.h.key(Key::end);
    s.h.frame();
    const NodeRect last = s.h.box(s.item_node(29));
    EXPECT_NEAR(last.y + last.height, list.y + list.height - pad - border, 0.01);
    s.h.key(Key::enter);
    EXPECT_EQ(s.combo->selected(), 29u);
}

TEST(ComboBox, NearTheBottomTheListOpensAbove) {
    Scene s(fruit(), 540);
    s.h.click(s.combo->node());
    s.h.frame();
    const NodeRect box = s.h.box(s.combo->node()), list = s.h.box(s.combo->popup_node());
    EXPECT_EQ(list.y + list.height, box.y);
}

TEST(ComboBox, BadArgumentsAreRefused) {
    Scene s;
    auto bad = s.combo->select(4);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("past the last item"), std::string::npos);
    EXPECT_EQ(s.combo->selected(), 0u);
    s.combo->set_items({});
    EXPECT_FALSE(s.combo->selected());
    s.h.click(s.combo->node());
    EXPECT_FALSE(s.combo->is_open());  // nothing to show
    s.combo->set_items({"One", "Two"});
    EXPECT_EQ(s.combo->selected(), 0u);
    s.combo->set_enabled(false);
    s.h.click(s.combo->node());
    EXPECT_FALSE(s.combo->is_open());
}

class ComboBoxGl : public test::WidgetGlTest {};

TEST_F(ComboBoxGl, TheOpenListCoversWhatIsBelowIt) {
    Scene s;
    s.h.click(s.combo->node());
    s.h.frame();
    const auto [x, y] = s.h.center(s.item_node(2));
    s.h.move(x, y);
    const test::WidgetImage img = render_widgets(s.h, 360, 300, "combo_box");
    const NodeRect list = s.h.box(s.combo->popup_node());
    const Rgba8 popup = s.h.ctx.theme().color(ColorRole::popup);
    const Rgba8 selection = s.h.ctx.theme().color(ColorRole::selection);
    // Over the red box: the popup's colour right of the item texts.
    const int px = static_cast<int>(list.x + list.width - 12);
    EXPECT_LE(test::color_distance(img.at(px, static_cast<int>(s.h.center(s.item_node(0)).second)), popup), 1);
    EXPECT_LE(test::color_distance(img.at(px, static_cast<int>(y)), selection), 1);
    // Beside the list, the red box shows.
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(list.x + list.width + 40), static_cast<int>(y)),
                                   {220, 30, 30, 255}),
              1);
}
