// ListView: virtualization (node count bounded, rows rebound on scroll, the
// same work per frame for 100 and 100,000 rows), selection by click and
// keys, activation, the scrollbar, refresh, bad arguments, and pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/widget_gl.hpp"
#include <lucid/widgets/list_view.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::ListModel;
using lucid::widgets::ListRow;
using lucid::widgets::ListView;

namespace {

constexpr float list_w = 300, list_h = 200;

ListModel rows(std::size_t* count) {
    return {[count] { return *count; },
            [](std::size_t i, ListRow& out) { out.text = "Row " + std::to_string(i); }};
}

struct Scene {
    test::WidgetHarness h;
    std::size_t count;
    ListView* list = nullptr;
    std::size_t selects = 0, last_select = 0, activations = 0;

    explicit Scene(std::size_t n) : count(n) {
        (void)h.ctx.tree().set_padding(h.ctx.root(), {10, 10, 0, 0});
        list = &h.ctx.make<ListView>(h.ctx.root(), rows(&count));
        (void)h.ctx.tree().set_width(list->node(), Size::px(list_w));
        (void)h.ctx.tree().set_height(list->node(), Size::px(list_h));
        list->on_select = [this](std::size_t r) {
            ++selects;
            last_select = r;
        };
        list->on_activate = [this](std::size_t) { ++activations; };
        h.frame();
    }
    std::string slot_text(std::size_t k) { return h.ctx.tree().get(list->slot_text(k))->text; }
    std::size_t alive_nodes() {
        std::size_t n = 0;
        for (const Node& node : h.ctx.tree().nodes()) n += node.alive ? 1 : 0;
        return n;
    }
    // The centre of model row r, which must be on screen.
    std::pair<float, float> row_center(std::size_t r) {
        const NodeRect vp = h.box(list->viewport());
        const double y = vp.y + (r + 0.5) * list->row_height() - list->scroll();
        return {vp.x + 50, static_cast<float>(y)};
    }
};

}  // namespace

TEST(ListView, OnlyTheVisibleRowsPlusOneExist) {
    Scene small(100), big(100000);
    const float viewport = list_h - 2 * small.h.ctx.theme().border_width;
    const auto expected = static_cast<std::size_t>(std::ceil(viewport / small.list->row_height())) + 1;
    EXPECT_EQ(small.list->slot_count(), expected);
    EXPECT_EQ(big.list->slot_count(), expected);
    EXPECT_EQ(big.alive_nodes(), small.alive_nodes());
    EXPECT_EQ(big.slot_text(0), "Row 0");
    EXPECT_EQ(big.slot_text(expected - 1), "Row " + std::to_string(expected - 1));
    EXPECT_EQ(big.list->max_scroll(), 100000.0 * big.list->row_height() - viewport);
    // Every slot keeps the row height, the last one overflowing the viewport.
    const NodeRect vp = big.h.box(big.list->viewport());
    for (std::size_t k = 0; k < expected; ++k) {
        const NodeRect slot = big.h.box(big.list->slot_node(k));
        EXPECT_EQ(slot.height, big.list->row_height());
        EXPECT_EQ(slot.y, vp.y + k * big.list->row_height());
        EXPECT_EQ(slot.width, vp.width);
    }
}

TEST(ListView, FewRowsMakeFewSlots) {
    Scene s(3);
    EXPECT_EQ(s.list->slot_count(), 3u);
    EXPECT_FALSE(s.h.ctx.tree().get(s.list->scrollbar().node())->layout.visible);
    s.count = 50;
    s.list->refresh();
    s.h.frame();
    EXPECT_GT(s.list->slot_count(), 3u);
    EXPECT_EQ(s.slot_text(5), "Row 5");
    EXPECT_TRUE(s.h.ctx.tree().get(s.list->scrollbar().node())->layout.visible);
}

// A wheel moves the rows under a pointer that stays put: the highlight moves
// to the row now under the pointer, not along with the row it was on.
TEST(ListView, TheHoverHighlightFollowsThePointerThroughAWheelScroll) {
    Scene s(1000);
    const Rgba8 hover = s.h.ctx.theme().color(ColorRole::control_hover);
    const auto [x, y] = s.row_center(2);
    s.h.move(x, y);
    s.h.frame();
    ASSERT_EQ(s.h.ctx.tree().get(s.list->slot_node(2))->box.fill, hover);
    s.h.scroll(x, y, -1);  // three rows: row 5 is under the pointer now, in slot 2
    s.h.frame();
    ASSERT_EQ(s.list->first_visible_row(), 3u);
    for (std::size_t k = 0; k < s.list->slot_count(); ++k) {
        EXPECT_EQ(s.h.ctx.tree().get(s.list->slot_node(k))->box.fill == hover, k == 2) << "slot " << k;
    }
}

TEST(ListView, ScrollingRebindsTheSameSlots) {
    Scene s(100000);
    const NodeId first_slot = s.list->slot_node(0);
    const auto [x, y] = s.h.center(s.list->viewport());
    s.h.scroll(x, y, -1);  // three rows
    s.h.frame();
    EXPECT_EQ(s.list->scroll(), 3 * s.list->row_height());
    EXPECT_EQ(s.list->first_visible_row(), 3u);
    EXPECT_EQ(s.list->slot_node(0), first_slot);
    EXPECT_EQ(s.slot_text(0), "Row 3");
    // Half a row: the slots keep their rows, the viewport moves by the remainder.
    ASSERT_TRUE(s.list->set_scroll(3.5 * s.list->row_height()));
    s.h.frame();
    EXPECT_EQ(s.slot_text(0), "Row 3");
    EXPECT_EQ(s.h.box(s.list->slot_node(0)).y, s.h.box(s.list->viewport()).y - s.list->row_height() / 2);
    // Far away.
    ASSERT_TRUE(s.list->set_scroll(76543.0 * s.list->row_height()));
    s.h.frame();
    EXPECT_EQ(s.slot_text(0), "Row 76543");
    EXPECT_EQ(s.slot_text(1), "Row 76544");
}

TEST(ListView, AScrollStepCostsTheSameForOneHundredAndOneHundredThousandRows) {
    Scene small(100), big(100000);
    std::uint32_t paints[2], layouts[2];
    Scene* scenes[2] = {&small, &big};
    for (int i = 0; i < 2; ++i) {
        Scene& s = *scenes[i];
        const auto [x, y] = s.h.center(s.list->viewport());
        s.h.scroll(x, y, -1);
        s.h.frame();
        paints[i] = s.h.ctx.ui().stats().paint_calls;
        layouts[i] = s.h.ctx.ui().stats().layout_calls;
        EXPECT_FALSE(s.h.frame());  // an idle frame after it does nothing
    }
    EXPECT_EQ(paints[0], paints[1]);
    EXPECT_EQ(layouts[0], layouts[1]);
    // Bounded by the slots: a row, its triangle and its text each, plus the thumb.
    EXPECT_LE(paints[1], 3 * big.list->slot_count() + 1);
    // A slot lays out its row and its text twice (measured, then grown to the row).
    EXPECT_LE(layouts[1], 3 * big.list->slot_count());
    // Within a row: no layout at all.
    ASSERT_TRUE(big.list->set_scroll(big.list->scroll() + 5));
    big.h.frame();
    EXPECT_EQ(big.h.ctx.ui().stats().layout_calls, 0u);
    EXPECT_LE(big.h.ctx.ui().stats().paint_calls, 3 * big.list->slot_count() + 1);
}

TEST(ListView, AClickSelectsTheRowUnderThePointer) {
    Scene s(100);
    const auto [x, y] = s.row_center(4);
    s.h.click(x, y);
    EXPECT_EQ(s.list->selected(), 4u);
    EXPECT_EQ(s.selects, 1u);
    EXPECT_EQ(s.last_select, 4u);
    EXPECT_EQ(s.h.ctx.input().focused(), s.list->node());
    s.h.frame();
    EXPECT_EQ(s.h.ctx.tree().get(s.list->slot_node(4))->box.fill, s.h.ctx.theme().color(ColorRole::selection));
    EXPECT_EQ(s.h.ctx.tree().get(s.list->slot_node(3))->box.fill.a, 0);
    s.h.click(x, y);  // the same row again: no new selection
    EXPECT_EQ(s.selects, 1u);
}

TEST(ListView, KeysMoveTheSelectionAndKeepItVisible) {
    Scene s(100000);
    ASSERT_TRUE(s.h.ctx.input().focus(s.list->node()));
    s.h.key(Key::down);
    EXPECT_EQ(s.list->selected(), 0u);
    s.h.key(Key::down);
    s.h.key(Key::down);
    EXPECT_EQ(s.list->selected(), 2u);
    s.h.key(Key::up);
    EXPECT_EQ(s.list->selected(), 1u);
    const std::size_t page = 8;  // 198 px / 24 px rows: 8 whole rows on screen
    s.h.key(Key::page_down);
    EXPECT_EQ(s.list->selected(), 1u + page);
    // Row 9 ends at 240 px: the view scrolled just enough to show it.
    EXPECT_EQ(s.list->scroll(), 10 * s.list->row_height() - (list_h - 2));
    s.h.key(Key::page_up);
    EXPECT_EQ(s.list->selected(), 1u);
    s.h.key(Key::end);
    EXPECT_EQ(s.list->selected(), 99999u);
    EXPECT_EQ(s.list->scroll(), s.list->max_scroll());
    s.h.frame();
    const std::size_t last_slot = 99999 - s.list->first_visible_row();
    EXPECT_EQ(s.slot_text(last_slot), "Row 99999");
    s.h.key(Key::down);  // at the end already
    EXPECT_EQ(s.list->selected(), 99999u);
    s.h.key(Key::home);
    EXPECT_EQ(s.list->selected(), 0u);
    EXPECT_EQ(s.list->scroll(), 0);
    s.h.key(Key::enter);
    EXPECT_EQ(s.activations, 1u);
    EXPECT_EQ(s.selects, 8u);  // every change, none for the key at the end
}

TEST(ListView, TheScrollbarDragsThroughAHundredThousandRows) {
    Scene s(100000);
    const NodeRect bar = s.h.box(s.list->scrollbar().node());
    const auto [x, y] = s.h.center(s.list->scrollbar().thumb());
    s.h.drag(x, y, x, bar.y + bar.height + 50);
    EXPECT_EQ(s.list->scroll(), s.list->max_scroll());
    s.h.frame();
    EXPECT_EQ(s.slot_text(0), "Row " + std::to_string(s.list->first_visible_row()));
}

TEST(ListView, RefreshClampsTheSelectionAndTheOffset) {
    Scene s(1000);
    ASSERT_TRUE(s.list->select(900));
    s.h.frame();
    s.count = 20;
    s.list->refresh();
    s.h.frame();
    EXPECT_FALSE(s.list->selected());
    EXPECT_EQ(s.list->scroll(), s.list->max_scroll());
    EXPECT_EQ(s.slot_text(0), "Row " + std::to_string(s.list->first_visible_row()));
    s.count = 0;
    s.list->refresh();
    s.h.frame();
    EXPECT_EQ(s.list->scroll(), 0);
    s.h.key(Key::down);  // nothing to select
    EXPECT_FALSE(s.list->selected());
}

TEST(ListView, BadArgumentsAreRefusedAndChangeNothing) {
    Scene s(10);
    ASSERT_TRUE(s.list->select(3));
    auto past = s.list->select(10);
    ASSERT_FALSE(past);
    EXPECT_NE(past.error().message.find("past the last row"), std::string::npos);
    EXPECT_EQ(s.list->selected(), 3u);
    EXPECT_FALSE(s.list->set_row_height(std::nanf("")));
    EXPECT_FALSE(s.list->set_row_height(0));
    EXPECT_FALSE(s.list->set_scroll(INFINITY));
    EXPECT_FALSE(s.list->scroll_to_row(10));
    EXPECT_EQ(s.list->row_height(), s.h.ctx.theme().control_height);
}

TEST(ListView, ADisabledListIgnoresInput) {
    Scene s(10);
    s.list->set_enabled(false);
    const auto [x, y] = s.row_center(2);
    s.h.click(x, y);
    EXPECT_FALSE(s.list->selected());
    EXPECT_FALSE(s.list->focusable());
}

class ListViewGl : public test::WidgetGlTest {};

TEST_F(ListViewGl, TheSelectedRowIsDrawnInTheSelectionColourAndTextIsDrawnInRows) {
    Scene s(100000);
    ASSERT_TRUE(s.list->select(2));
    const test::WidgetImage img = render_widgets(s.h, 340, 240, "list_view");
    const Rgba8 selection = s.h.ctx.theme().color(ColorRole::selection);
    const Rgba8 field = s.h.ctx.theme().color(ColorRole::field);
    const NodeRect row2 = s.h.box(s.list->slot_node(2));
    // Right of the text, inside the row: the selection colour.
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(row2.x + row2.width - 20), static_cast<int>(row2.y + 12)),
                                   selection),
              1);
    // Row 1 is not selected: the field colour there.
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(row2.x + row2.width - 20), static_cast<int>(row2.y - 12)),
                                   field),
              1);
    // Each visible row's text left ink in its text box.
    for (std::size_t k = 0; k < 8; ++k) {
        const NodeRect text = s.h.box(s.list->slot_text(k));
        int ink = 0;
        for (int y = static_cast<int>(text.y); y < static_cast<int>(text.y + text.height); ++y) {
            for (int x = static_cast<int>(text.x); x < static_cast<int>(text.x + 60); ++x) {
                const Rgba8 bg = k == 2 ? selection : field;
                ink += test::color_distance(img.at(x, y), bg) > 60 ? 1 : 0;
            }
        }
        EXPECT_GT(ink, 20) << "row " << k;
    }
    // Nothing of the list below its box.
    for (int x = 0; x < img.width; ++x) {
        EXPECT_LE(test::color_distance(img.at(x, 10 + static_cast<int>(list_h) + 2),
                                       s.h.ctx.theme().color(ColorRole::window)),
                  0);
    }
}
