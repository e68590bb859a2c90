// CollapsingSection: the header toggles the body by click and by keys, the
// body is indented under the title, closing removes its space, presses in the
// body leave the header alone, and the triangle and body are drawn.
#include <gtest/gtest.h>

#include "support/widget_gl.hpp"
#include <lucid/widgets/collapsing_section.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::CollapsingSection;

namespace {

struct Scene {
    test::WidgetHarness h;
    CollapsingSection* section = nullptr;
    NodeId filler, after;
    std::vector<bool> toggles;

    explicit Scene(bool open = true) {
        NodeTree& t = h.ctx.tree();
        (void)t.set_direction(h.ctx.root(), Direction::column);
        (void)t.set_padding(h.ctx.root(), {10, 10, 0, 0});
        section = &h.ctx.make<CollapsingSection>(h.ctx.root(), "Transform", open);
        (void)t.set_width(section->node(), Size::px(240));
        filler = t.create().value();
        (void)t.append_child(section->body(), filler);
        (void)t.set_height(filler, Size::px(50));
        (void)t.set_fill(filler, {60, 160, 220, 255});
        after = t.create().value();  // what follows the section
        (void)t.append_child(h.ctx.root(), after);
        (void)t.set_width(after, Size::px(100));
        (void)t.set_height(after, Size::px(10));
        section->on_toggle = [this](bool o) { toggles.push_back(o); };
        h.frame();
    }
};

}  // namespace

TEST(CollapsingSection, TheBodyIsIndentedUnderTheTitle) {
    Scene s;
    const ui::Theme& th = s.h.ctx.theme();
    const NodeRect header = s.h.box(s.section->header()), body = s.h.box(s.filler);
    EXPECT_EQ(header.height, th.control_height);
    EXPECT_EQ(body.x, 10 + th.padding + th.font(FontRoleName::body).size_px + th.gap);
    EXPECT_EQ(body.y, header.y + header.height + th.gap / 2);
    EXPECT_EQ(s.h.box(s.after).y, body.y + 50 + th.gap);
}

TEST(CollapsingSection, AClickOnTheHeaderTogglesAndClosingFreesTheSpace) {
    Scene s;
    s.h.click(s.section->header());
    EXPECT_FALSE(s.section->is_open());
    EXPECT_EQ(s.toggles, std::vector<bool>{false});
    s.h.frame();
    const NodeRect header = s.h.box(s.section->header());
    EXPECT_EQ(s.h.box(s.after).y, header.y + header.height);
    s.h.click(s.section->header());
    EXPECT_TRUE(s.section->is_open());
    EXPECT_EQ(s.toggles, (std::vector<bool>{false, true}));
}

TEST(CollapsingSection, KeysToggleWhileTheHeaderHasFocus) {
    Scene s(false);
    ASSERT_TRUE(s.h.ctx.input().focus(s.section->header()));
    s.h.key(Key::right);
    EXPECT_TRUE(s.section->is_open());
    s.h.key(Key::right);  // open already
    s.h.key(Key::enter);
    EXPECT_FALSE(s.section->is_open());
    s.h.key(Key::space);
    s.h.key(Key::left);
    EXPECT_EQ(s.toggles, (std::vector<bool>{true, false, true, false}));
}

TEST(CollapsingSection, APressInTheBodyNeitherTogglesNorFocusesTheHeader) {
    Scene s;
    s.h.click(s.filler);
    EXPECT_TRUE(s.section->is_open());
    EXPECT_NE(s.h.ctx.input().focused(), s.section->header());
    s.section->set_open(false);  // the program's change: no callback
    EXPECT_TRUE(s.toggles.empty());
    s.section->set_enabled(false);
    s.h.frame();
    s.h.click(s.section->header());
    EXPECT_FALSE(s.section->is_open());
}

class CollapsingSectionGl : public test::WidgetGlTest {};

TEST_F(CollapsingSectionGl, TheTriangleTitleAndBodyAreDrawn) {
    Scene s;
    const test::WidgetImage img = render_widgets(s.h, 280, 120, "collapsing_section");
    const NodeRect f = s.h.box(s.filler);
    EXPECT_EQ(img.at(static_cast<int>(f.x + 10), static_cast<int>(f.y + 10)), (Rgba8{60, 160, 220, 255}));
    // Ink left of the body's indent (the triangle) and right of it (the title).
    const NodeRect header = s.h.box(s.section->header());
    const Rgba8 bg = s.h.ctx.theme().color(ColorRole::window);
    int triangle = 0, title = 0;
    for (int y = static_cast<int>(header.y); y < static_cast<int>(header.y + header.height); ++y) {
        for (int x = static_cast<int>(header.x); x < static_cast<int>(header.x + header.width); ++x) {
            if (test::color_distance(img.at(x, y), bg) > 50) ++(x < f.x ? triangle : title);
        }
    }
    EXPECT_GT(triangle, 10);
    EXPECT_GT(title, 60);
}
