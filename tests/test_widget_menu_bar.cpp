// MenuBar: opening by a press, switching menus by hovering the bar, items
// activated by a click, by press-drag-release and by keys (separators and
// disabled items skipped), Escape and outside presses closing, bad indices,
// and the open menu drawn over the content with its shortcut labels.
#include <gtest/gtest.h>

#include <cmath>

#include "support/widget_gl.hpp"
#include <lucid/widgets/menu_bar.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::MenuBar;

namespace {

struct Scene {
    test::WidgetHarness h;
    MenuBar* bar = nullptr;
    NodeId content;
    std::vector<std::string> activated;

    Scene() {
        NodeTree& t = h.ctx.tree();
        (void)t.set_direction(h.ctx.root(), Direction::column);
        (void)t.set_cross_align(h.ctx.root(), CrossAlign::stretch);
        bar = &h.ctx.make<MenuBar>(h.ctx.root());
        content = t.create().value();
        (void)t.append_child(h.ctx.root(), content);
        (void)t.set_grow(content, 1);
        (void)t.set_fill(content, {40, 120, 60, 255});
        auto log = [this](std::string what) { return [this, what] { activated.push_back(what); }; };
        const std::size_t file = bar->add_menu("File");
        (void)bar->add_item(file, "New", "Ctrl+N", log("new"));
        (void)bar->add_item(file, "Open…", "Ctrl+O", log("open"));
        (void)bar->add_separator(file);
        (void)bar->add_item(file, "Quit", "Ctrl+Q", log("quit"));
        const std::size_t edit = bar->add_menu("Edit");
        (void)bar->add_item(edit, "Undo", "Ctrl+Z", log("undo"));
        (void)bar->add_item(edit, "Redo", "Ctrl+Y", log("redo"));
        (void)bar->add_item(edit, "Cut", "Ctrl+X", log("cut"));
        (void)bar->set_item_enabled(edit, 1, false);
        (void)bar->add_menu("View");
        h.frame();
    }
    bool shown(NodeId n) { return h.ctx.tree().get(n)->layout.visible; }
};

}  // namespace

TEST(MenuBar, APressOnATitleOpensItsMenuBelowIt) {
    Scene s;
    EXPECT_FALSE(s.h.frame());  // idle: nothing to do
    EXPECT_FALSE(s.bar->open_menu());
    s.h.click(s.bar->title_node(0));
    ASSERT_EQ(s.bar->open_menu(), 0u);
    EXPECT_TRUE(s.h.ctx.input().popup_open());
    EXPECT_FALSE(s.bar->highlighted_item());
    s.h.frame();
    const NodeRect title = s.h.box(s.bar->title_node(0)), menu = s.h.box(s.bar->popup_node(0));
    EXPECT_EQ(menu.x, title.x);
    EXPECT_EQ(menu.y, title.y + title.height);
    EXPECT_EQ(s.h.ctx.tree().get(s.bar->popup_node(0))->effective_layer, Layer::popup);
    // Titles sit side by side in the bar.
    EXPECT_GT(s.h.box(s.bar->title_node(1)).x, title.x + title.width - 0.5f);
}

TEST(MenuBar, F10OpensTheFirstMenuForTheKeyboardAndClosesIt) {
    Scene s;
    s.h.key(Key::f10);
    ASSERT_EQ(s.bar->open_menu(), 0u);
    EXPECT_EQ(s.bar->highlighted_item(), 0u);  // Enter works at once
    s.h.key(Key::down);
    EXPECT_EQ(s.bar->highlighted_item(), 1u);
    s.h.key(Key::f10);  // the open menu has focus, does not take F10: the bar closes it
    EXPECT_FALSE(s.bar->open_menu());
    s.h.key(Key::f10);
    s.h.key(Key::enter);
    EXPECT_EQ(s.activated, std::vector<std::string>{"new"});
    EXPECT_FALSE(s.bar->open_menu());
}

TEST(MenuBar, ShortcutLabelsAreBoundAndActivateEnabledItemsOnly) {
    Scene s;
    s.h.key(Key::q, mod_control);
    s.h.key(Key::x, mod_control);
    s.h.key(Key::y, mod_control);   // Redo is disabled
    s.h.key(Key::q);                // without Ctrl: not the chord
    s.h.key(Key::q, mod_control | mod_shift);
    EXPECT_EQ(s.activated, (std::vector<std::string>{"quit", "cut"}));
    EXPECT_TRUE(s.h.ctx.input().has_shortcut(Key::o, mod_control));
    (void)s.bar->set_item_enabled(1, 1, true);
    s.h.key(Key::y, mod_control);
    EXPECT_EQ(s.activated.back(), "redo");
    // A shortcut while a menu is open activates its item and closes the menu.
    s.h.click(s.bar->title_node(2));
    ASSERT_TRUE(s.bar->open_menu());
    s.h.key(Key::n, mod_control);
    EXPECT_EQ(s.activated.back(), "new");
    EXPECT_FALSE(s.bar->open_menu());
}

TEST(MenuBar, ItsShortcutsGoWithIt) {
    test::WidgetHarness h;
    auto* bar = &h.ctx.make<MenuBar>(h.ctx.root());
    (void)bar->add_item(bar->add_menu("File"), "Quit", "Ctrl+Q", [] {});
    (void)bar->add_item(0, "Symbol", "\u2318Q", [] {});  // not a chord: a label only
    EXPECT_TRUE(h.ctx.input().has_shortcut(Key::q, mod_control));
    EXPECT_TRUE(h.ctx.input().has_shortcut(Key::f10, mod_none));
    h.ctx.destroy(*bar);
    EXPECT_FALSE(h.ctx.input().has_shortcut(Key::q, mod_control));
    EXPECT_FALSE(h.ctx.input().has_shortcut(Key::f10, mod_none));
    h.key(Key::f10);  // nothing left to call
}

TEST(MenuBar, HoveringAnotherTitleWhileOpenSwitchesMenus) {
    Scene s;
    s.h.click(s.bar->title_node(0));
    const auto [x, y] = s.h.center(s.bar->title_node(1));
    s.h.move(x, y);
    EXPECT_EQ(s.bar->open_menu(), 1u);
    EXPECT_FALSE(s.shown(s.bar->popup_node(0)));
    EXPECT_TRUE(s.shown(s.bar->popup_node(1)));
    s.h.frame();
    EXPECT_NEAR(s.h.box(s.bar->popup_node(1)).x, s.h.box(s.bar->title_node(1)).x, 0.5);  // whole pixels
    // Without an open menu, hovering only highlights the title.
    s.h.key(Key::escape);
    EXPECT_FALSE(s.bar->open_menu());
    const auto [x2, y2] = s.h.center(s.bar->title_node(0));
    s.h.move(x2, y2);
    EXPECT_FALSE(s.bar->open_menu());
}

TEST(MenuBar, ClickingAnItemActivatesItAndCloses) {
    Scene s;
    s.h.click(s.bar->title_node(1));
    s.h.frame();
    const auto [x, y] = s.h.center(s.bar->item_node(1, 0));
    s.h.move(x, y);
    EXPECT_EQ(s.bar->highlighted_item(), 0u);
    s.h.click(x, y);
    EXPECT_EQ(s.activated, std::vector<std::string>{"undo"});
    EXPECT_FALSE(s.bar->open_menu());
    EXPECT_FALSE(s.h.ctx.input().popup_open());
}

TEST(MenuBar, DisabledItemsAndSeparatorsDoNothing) {
    Scene s;
    s.h.click(s.bar->title_node(1));
    s.h.frame();
    s.h.click(s.bar->item_node(1, 1));  // Redo is disabled
    EXPECT_TRUE(s.activated.empty());
    EXPECT_EQ(s.bar->open_menu(), 1u);
    s.h.key(Key::escape);
    s.h.click(s.bar->title_node(0));
    s.h.frame();
    s.h.click(s.bar->item_node(0, 2));  // the separator
    EXPECT_TRUE(s.activated.empty());
    EXPECT_EQ(s.bar->open_menu(), 0u);
}

TEST(MenuBar, PressDragReleaseActivatesTheItemUnderTheRelease) {
    Scene s;
    const auto [tx, ty] = s.h.center(s.bar->title_node(0));
    s.h.press(tx, ty);
    s.h.frame();
    const auto [x, y] = s.h.center(s.bar->item_node(0, 3));
    s.h.move(x, y);
    EXPECT_EQ(s.bar->highlighted_item(), 3u);
    s.h.release(x, y);
    EXPECT_EQ(s.activated, std::vector<std::string>{"quit"});
    EXPECT_FALSE(s.bar->open_menu());
}

TEST(MenuBar, KeysMoveOverSeparatorsAndDisabledItemsAndAcrossMenus) {
    Scene s;
    s.h.click(s.bar->title_node(0));
    s.h.key(Key::down);
    EXPECT_EQ(s.bar->highlighted_item(), 0u);
    s.h.key(Key::down);
    s.h.key(Key::down);  // over the separator
    EXPECT_EQ(s.bar->highlighted_item(), 3u);
    s.h.key(Key::down);  // wraps
    EXPECT_EQ(s.bar->highlighted_item(), 0u);
    s.h.key(Key::up);
    EXPECT_EQ(s.bar->highlighted_item(), 3u);
    s.h.key(Key::right);  // Edit, its first item
    EXPECT_EQ(s.bar->open_menu(), 1u);
    EXPECT_EQ(s.bar->highlighted_item(), 0u);
    s.h.key(Key::down);  // over disabled Redo
    EXPECT_EQ(s.bar->highlighted_item(), 2u);
    s.h.key(Key::enter);
    EXPECT_EQ(s.activated, std::vector<std::string>{"cut"});
    EXPECT_FALSE(s.bar->open_menu());
    ASSERT_TRUE(s.bar->open(0));
    s.h.key(Key::left);  // wraps to View, which is empty
    EXPECT_EQ(s.bar->open_menu(), 2u);
    EXPECT_FALSE(s.bar->highlighted_item());
    s.h.key(Key::escape);
    EXPECT_FALSE(s.bar->open_menu());
    EXPECT_FALSE(s.h.ctx.input().popup_open());
}

TEST(MenuBar, APressOutsideClosesWithoutActivating) {
    Scene s;
    s.h.click(s.bar->title_node(0));
    s.h.frame();
    s.h.click(600, 400);
    EXPECT_FALSE(s.bar->open_menu());
    EXPECT_TRUE(s.activated.empty());
    s.h.frame();
    EXPECT_FALSE(s.shown(s.bar->popup_node(0)));
    // A press on the open menu's own title closes it too.
    s.h.click(s.bar->title_node(0));
    EXPECT_EQ(s.bar->open_menu(), 0u);
    s.h.frame();
    s.h.click(s.bar->title_node(0));
    EXPECT_FALSE(s.bar->open_menu());
}

TEST(MenuBar, BadIndicesAreRefused) {
    Scene s;
    auto bad = s.bar->add_item(7, "x");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("no such menu"), std::string::npos);
    EXPECT_FALSE(s.bar->add_separator(3));
    EXPECT_FALSE(s.bar->open(3));
    EXPECT_FALSE(s.bar->set_item_enabled(0, 2, false));  // a separator
    EXPECT_FALSE(s.bar->set_item_enabled(0, 9, false));
    EXPECT_EQ(s.bar->item_node(0, 9), NodeId{});
    EXPECT_FALSE(s.bar->open_menu());
}

class MenuBarGl : public test::WidgetGlTest {};

TEST_F(MenuBarGl, TheOpenMenuCoversTheContentWithItsLabelsAndSeparator) {
    Scene s;
    s.h.click(s.bar->title_node(0));
    s.h.frame();
    const auto [x, y] = s.h.center(s.bar->item_node(0, 1));
    s.h.move(x, y);
    const test::WidgetImage img = render_widgets(s.h, 400, 240, "menu_bar");
    const ui::Theme& th = s.h.ctx.theme();
    const NodeRect menu = s.h.box(s.bar->popup_node(0));
    const NodeRect open_row = s.h.box(s.bar->item_node(0, 1));
    const NodeRect sep = s.h.box(s.bar->item_node(0, 2));
    // The highlighted row, at its right end (past its shortcut's padding).
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(open_row.x + open_row.width - 3),
                                          static_cast<int>(open_row.y + open_row.height / 2)),
                                   th.color(ColorRole::selection)),
              1);
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(sep.x + sep.width / 2), static_cast<int>(std::lround(sep.y))),
                                   th.color(ColorRole::separator)),
              1);
    // Shortcut labels are drawn in the right part of the menu, texts in the left.
    const NodeRect new_row = s.h.box(s.bar->item_node(0, 0));
    int left_ink = 0, right_ink = 0;
    const Rgba8 popup = th.color(ColorRole::popup);
    for (int yy = static_cast<int>(new_row.y) + 3; yy < static_cast<int>(new_row.y + new_row.height) - 3; ++yy) {
        for (int xx = static_cast<int>(menu.x) + 2; xx < static_cast<int>(menu.x + menu.width) - 2; ++xx) {
            if (test::color_distance(img.at(xx, yy), popup) > 40) ++(xx < menu.x + menu.width / 2 ? left_ink : right_ink);
        }
    }
    EXPECT_GT(left_ink, 20);
    EXPECT_GT(right_ink, 20);
    // The content beside the menu is untouched.
    EXPECT_EQ(img.at(static_cast<int>(menu.x + menu.width + 30), static_cast<int>(menu.y + 20)), (Rgba8{40, 120, 60, 255}));
}
