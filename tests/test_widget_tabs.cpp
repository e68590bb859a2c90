// Tabs: only the selected page is visible, presses on titles switch, arrow
// keys switch while the strip has focus (and only then), the strip alone
// takes focus, switching repaints only what changed, bad indices, pixels.
#include <gtest/gtest.h>

#include "support/widget_gl.hpp"
#include <lucid/widgets/collapsing_section.hpp>
#include <lucid/widgets/combo_box.hpp>
#include <lucid/widgets/list_view.hpp>
#include <lucid/widgets/tabs.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::Tabs;

namespace {

struct Scene {
    test::WidgetHarness h;
    Tabs* tabs = nullptr;
    std::vector<NodeId> pages;
    std::vector<NodeId> fillers;
    std::vector<std::size_t> changes;

    Scene() {
        NodeTree& t = h.ctx.tree();
        (void)t.set_padding(h.ctx.root(), {10, 10, 0, 0});
        tabs = &h.ctx.make<Tabs>(h.ctx.root());
        (void)t.set_width(tabs->node(), Size::px(360));
        (void)t.set_height(tabs->node(), Size::px(220));
        const Rgba8 colours[3] = {{200, 60, 60, 255}, {60, 200, 60, 255}, {60, 60, 200, 255}};
        const char* titles[3] = {"General", "Rendering", "Log"};
        for (int i = 0; i < 3; ++i) {
            pages.push_back(tabs->add_tab(titles[i]));
            NodeId f = t.create().value();
            (void)t.append_child(pages.back(), f);
            (void)t.set_height(f, Size::px(60));
            (void)t.set_fill(f, colours[i]);
            fillers.push_back(f);
        }
        tabs->on_change = [this](std::size_t i) { changes.push_back(i); };
        h.frame();
    }
    bool shown(NodeId n) { return h.ctx.tree().get(n)->layout.visible; }
};

}  // namespace

TEST(Tabs, OnlyTheSelectedPageIsVisible) {
    Scene s;
    EXPECT_EQ(s.tabs->tab_count(), 3u);
    EXPECT_EQ(s.tabs->selected(), 0u);
    EXPECT_TRUE(s.shown(s.pages[0]));
    EXPECT_FALSE(s.shown(s.pages[1]));
    EXPECT_FALSE(s.shown(s.pages[2]));
    // The page fills the area under the strip and its rule.
    const NodeRect strip = s.h.box(s.tabs->strip()), page = s.h.box(s.pages[0]);
    EXPECT_EQ(page.y, strip.y + strip.height + s.h.ctx.theme().border_width);
    EXPECT_EQ(page.y + page.height, 10 + 220);
    EXPECT_EQ(page.width, 360);
    EXPECT_EQ(s.h.box(s.fillers[0]).width, 360 - 2 * 1.5f * s.h.ctx.theme().padding);
}

TEST(Tabs, APressOnATitleSwitchesPages) {
    Scene s;
    s.h.click(s.tabs->tab_node(2));
    EXPECT_EQ(s.tabs->selected(), 2u);
    EXPECT_EQ(s.changes, std::vector<std::size_t>{2});
    EXPECT_FALSE(s.shown(s.pages[0]));
    EXPECT_TRUE(s.shown(s.pages[2]));
    EXPECT_EQ(s.h.ctx.input().focused(), s.tabs->strip());
    s.h.click(s.tabs->tab_node(2));  // already selected
    EXPECT_EQ(s.changes.size(), 1u);
    s.h.frame();
    EXPECT_EQ(s.h.box(s.fillers[2]).y, s.h.box(s.pages[2]).y + 1.5f * s.h.ctx.theme().padding);
}

TEST(Tabs, ArrowKeysSwitchWhileTheStripHasFocus) {
    Scene s;
    ASSERT_TRUE(s.h.ctx.input().focus(s.tabs->strip()));
    s.h.key(Key::right);
    s.h.key(Key::right);
    EXPECT_EQ(s.tabs->selected(), 2u);
    s.h.key(Key::right);  // wraps
    EXPECT_EQ(s.tabs->selected(), 0u);
    s.h.key(Key::left);
    EXPECT_EQ(s.tabs->selected(), 2u);
    s.h.key(Key::home);
    EXPECT_EQ(s.tabs->selected(), 0u);
    s.h.key(Key::end);
    EXPECT_EQ(s.changes, (std::vector<std::size_t>{1, 2, 0, 2, 0, 2}));
    s.h.ctx.input().clear_focus();
    s.h.key(Key::left);  // no focus: nothing
    EXPECT_EQ(s.tabs->selected(), 2u);
}

TEST(Tabs, APressInAPageDoesNotFocusTheStrip) {
    Scene s;
    s.h.click(s.fillers[0]);
    EXPECT_NE(s.h.ctx.input().focused(), s.tabs->strip());
    s.h.key(Key::tab);  // Tab reaches the strip
    EXPECT_EQ(s.h.ctx.input().focused(), s.tabs->strip());
}

TEST(Tabs, TabMovesFocusThroughTheStripAndTheVisiblePageOnly) {
    Scene s;
    using namespace lucid::widgets;
    auto& section = s.h.ctx.make<CollapsingSection>(s.pages[0], "Options");
    auto& list = s.h.ctx.make<ListView>(section.body());
    auto& combo = s.h.ctx.make<ComboBox>(s.pages[0], std::vector<std::string>{"a", "b"});
    auto& hidden = s.h.ctx.make<ComboBox>(s.pages[1], std::vector<std::string>{"c"});
    s.h.frame();
    const std::vector<NodeId> order{s.tabs->strip(), section.header(), list.node(), combo.node(), s.tabs->strip()};
    for (NodeId expected : order) {
        s.h.key(Key::tab);
        EXPECT_EQ(s.h.ctx.input().focused(), expected);
    }
    s.h.key(Key::tab, mod_shift);
    EXPECT_EQ(s.h.ctx.input().focused(), combo.node());
    // Switching to the second page: its combo box is reachable, the first page's are not.
    ASSERT_TRUE(s.tabs->select(1));
    s.h.ctx.input().clear_focus();
    s.h.key(Key::tab);
    s.h.key(Key::tab);
    EXPECT_EQ(s.h.ctx.input().focused(), hidden.node());
}

TEST(Tabs, SwitchingRepaintsTheTitlesAndTheNewPageOnly) {
    Scene s;
    NodeTree& t = s.h.ctx.tree();
    const std::uint64_t log_title = t.get(s.tabs->tab_node(2))->paint_count;
    const std::uint64_t old_filler = t.get(s.fillers[0])->paint_count;
    std::vector<NodeId> kids;
    ASSERT_TRUE(t.children(s.tabs->tab_node(2), kids));
    ASSERT_TRUE(t.children(kids[0], kids));  // the label box's text
    const std::uint64_t log_text = t.get(kids[0])->paint_count;
    ASSERT_TRUE(s.tabs->select(1));
    s.h.frame();
    // The new page and its filler appear; the two titles and underlines that
    // changed repaint, and nothing else: boxes that the layout pass measures
    // loose and then restores to their old size are not repainted.
    EXPECT_EQ(s.h.ctx.ui().stats().paint_calls, 6u);
    EXPECT_EQ(t.get(s.tabs->tab_node(2))->paint_count, log_title);
    EXPECT_EQ(t.get(kids[0])->paint_count, log_text);
    EXPECT_EQ(t.get(s.fillers[0])->paint_count, old_filler);
    EXPECT_FALSE(s.h.frame());
}

// A page taller than the Tabs gives way; the strip keeps its height.
TEST(Tabs, AnOverflowingPageDoesNotSqueezeTheStrip) {
    Scene s;
    const float strip_height = s.h.box(s.tabs->strip()).height;
    ASSERT_GT(strip_height, 0);
    ASSERT_TRUE(s.h.ctx.tree().set_height(s.fillers[0], Size::px(2000)).ok());
    s.h.frame();
    EXPECT_EQ(s.h.box(s.tabs->strip()).height, strip_height);
    EXPECT_LE(s.h.box(s.pages[0]).y + s.h.box(s.pages[0]).height,
              s.h.box(s.tabs->node()).y + s.h.box(s.tabs->node()).height + 0.5f);
}

TEST(Tabs, BadIndicesAreRefused) {
    Scene s;
    auto bad = s.tabs->select(3);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("does not exist"), std::string::npos);
    EXPECT_EQ(s.tabs->selected(), 0u);
    EXPECT_FALSE(s.tabs->set_title(5, "x"));
    EXPECT_EQ(s.tabs->page(5), NodeId{});
}

class TabsGl : public test::WidgetGlTest {};

TEST_F(TabsGl, TheSelectedTabIsUnderlinedAndOnlyItsPageIsDrawn) {
    Scene s;
    ASSERT_TRUE(s.tabs->select(1));
    const test::WidgetImage img = render_widgets(s.h, 380, 240, "tabs");
    const Rgba8 accent = s.h.ctx.theme().color(ColorRole::accent);
    const NodeRect t1 = s.h.box(s.tabs->tab_node(1)), t0 = s.h.box(s.tabs->tab_node(0));
    const int under_y = static_cast<int>(t1.y + t1.height - 1);
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(t1.x + t1.width / 2), under_y), accent), 1);
    EXPECT_GT(test::color_distance(img.at(static_cast<int>(t0.x + t0.width / 2), under_y), accent), 60);
    const NodeRect f = s.h.box(s.fillers[1]);
    EXPECT_EQ(img.at(static_cast<int>(f.x + 20), static_cast<int>(f.y + 20)), (Rgba8{60, 200, 60, 255}));
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            ASSERT_NE(img.at(x, y), (Rgba8{200, 60, 60, 255})) << x << "," << y;  // page 0 is hidden
        }
    }
}
