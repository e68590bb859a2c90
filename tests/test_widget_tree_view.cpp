// TreeView: flattening, triangles and indentation, expand/collapse by click
// and by Left/Right, selection that follows a collapse, select() opening the
// ancestors, virtualization of a large open tree, bad ids, and pixels.
#include <gtest/gtest.h>

#include "support/widget_gl.hpp"
#include <lucid/widgets/tree_view.hpp>

using namespace lucid;
using namespace lucid::ui;
using lucid::widgets::TreeView;
using Item = TreeView::ItemId;

namespace {

struct Scene {
    test::WidgetHarness h;
    TreeView* view = nullptr;
    Item scene, camera, lights, key, fill, mesh;
    std::vector<std::pair<Item, bool>> toggles;
    std::vector<Item> selects;

    Scene() {
        (void)h.ctx.tree().set_padding(h.ctx.root(), {10, 10, 0, 0});
        view = &h.ctx.make<TreeView>(h.ctx.root());
        (void)h.ctx.tree().set_width(view->node(), Size::px(260));
        (void)h.ctx.tree().set_height(view->node(), Size::px(200));
        scene = view->add_item(TreeView::no_item, "Scene").value();
        camera = view->add_item(scene, "Camera").value();
        lights = view->add_item(scene, "Lights").value();
        key = view->add_item(lights, "Key light").value();
        fill = view->add_item(lights, "Fill light").value();
        mesh = view->add_item(scene, "Mesh").value();
        view->on_toggle = [this](Item i, bool e) { toggles.push_back({i, e}); };
        view->on_select = [this](Item i) { selects.push_back(i); };
        h.frame();
    }
    std::string row_text(std::size_t row) {
        const std::size_t k = row - view->list().first_visible_row();
        return h.ctx.tree().get(view->list().slot_text(k))->text;
    }
    NodeRect row_box(std::size_t row) { return h.box(view->list().slot_node(row - view->list().first_visible_row())); }
    NodeId triangle(std::size_t slot) {
        std::vector<NodeId> kids;
        (void)h.ctx.tree().children(view->list().slot_node(slot), kids);
        return kids.at(0);
    }
    NodeRect triangle_box(std::size_t slot) { return h.box(triangle(slot)); }
};

}  // namespace

TEST(TreeView, OnlyTopLevelItemsShowUntilTheirParentsOpen) {
    Scene s;
    EXPECT_EQ(s.view->row_count(), 1u);
    EXPECT_EQ(s.row_text(0), "Scene");
    ASSERT_TRUE(s.view->set_expanded(s.scene, true));
    s.h.frame();
    ASSERT_EQ(s.view->row_count(), 4u);
    EXPECT_EQ(s.row_text(1), "Camera");
    EXPECT_EQ(s.row_text(2), "Lights");
    EXPECT_EQ(s.row_text(3), "Mesh");
    EXPECT_FALSE(s.view->row_of(s.key));
    EXPECT_TRUE(s.toggles.empty());  // set_expanded is the program's, not the user's
}

TEST(TreeView, ChildrenAreIndentedByOneStepPerLevel) {
    Scene s;
    ASSERT_TRUE(s.view->select(s.key));  // opens Scene and Lights
    s.h.frame();
    ASSERT_EQ(s.view->row_count(), 6u);
    EXPECT_EQ(s.row_text(3), "Key light");
    const float x0 = s.h.box(s.view->list().slot_text(0)).x;
    const float x1 = s.h.box(s.view->list().slot_text(1)).x;
    const float x3 = s.h.box(s.view->list().slot_text(3)).x;
    const ui::Theme& t = s.h.ctx.theme();
    const float step = t.font(FontRoleName::body).size_px + t.gap;
    EXPECT_FLOAT_EQ(x1 - x0, step);
    EXPECT_FLOAT_EQ(x3 - x0, 2 * step);
    // Items with children carry a triangle; leaves do not.
    EXPECT_EQ(s.h.ctx.tree().get(s.triangle(0))->text, "\u25BE");
    EXPECT_EQ(s.h.ctx.tree().get(s.triangle(1))->text, "");
    EXPECT_EQ(s.h.ctx.tree().get(s.triangle(2))->text, "\u25BE");
}

TEST(TreeView, ClickingATriangleTogglesWithoutSelecting) {
    Scene s;
    const NodeRect tri = s.triangle_box(0);
    s.h.click(tri.x + tri.width / 2, tri.y + tri.height / 2);
    EXPECT_TRUE(s.view->expanded(s.scene));
    ASSERT_EQ(s.toggles.size(), 1u);
    EXPECT_EQ(s.toggles[0], std::make_pair(s.scene, true));
    EXPECT_FALSE(s.view->selected());
    s.h.frame();
    EXPECT_EQ(s.view->row_count(), 4u);
    // Clicking the text selects instead.
    const NodeRect row = s.row_box(2);
    s.h.click(row.x + row.width - 30, row.y + row.height / 2);
    EXPECT_EQ(s.view->selected(), s.lights);
    EXPECT_EQ(s.selects, std::vector<Item>{s.lights});
    s.h.click(tri.x + tri.width / 2, tri.y + tri.height / 2);  // collapse Scene
    EXPECT_FALSE(s.view->expanded(s.scene));
    EXPECT_EQ(s.view->selected(), s.scene);  // the selection went up with it
}

TEST(TreeView, LeftAndRightCollapseExpandAndStepThroughLevels) {
    Scene s;
    ASSERT_TRUE(s.h.ctx.input().focus(s.view->list().node()));
    s.h.key(Key::down);
    EXPECT_EQ(s.view->selected(), s.scene);
    s.h.key(Key::right);  // expand
    EXPECT_TRUE(s.view->expanded(s.scene));
    s.h.key(Key::right);  // into the first child
    EXPECT_EQ(s.view->selected(), s.camera);
    s.h.key(Key::right);  // a leaf: nothing
    EXPECT_EQ(s.view->selected(), s.camera);
    s.h.key(Key::down);
    EXPECT_EQ(s.view->selected(), s.lights);
    s.h.key(Key::right);
    s.h.key(Key::down);
    EXPECT_EQ(s.view->selected(), s.key);
    s.h.key(Key::left);  // out to the parent
    EXPECT_EQ(s.view->selected(), s.lights);
    s.h.key(Key::left);  // collapse it
    EXPECT_FALSE(s.view->expanded(s.lights));
    s.h.key(Key::left);  // out to Scene
    EXPECT_EQ(s.view->selected(), s.scene);
    s.h.key(Key::left);  // collapse Scene
    EXPECT_FALSE(s.view->expanded(s.scene));
    EXPECT_EQ(s.view->row_count(), 1u);
    const std::vector<std::pair<Item, bool>> expected{
        {s.scene, true}, {s.lights, true}, {s.lights, false}, {s.scene, false}};
    EXPECT_EQ(s.toggles, expected);
}

TEST(TreeView, ALargeOpenTreeKeepsOnlyTheVisibleRows) {
    Scene s;
    for (int i = 0; i < 100000; ++i) ASSERT_TRUE(s.view->add_item(s.mesh, "vertex group " + std::to_string(i)));
    ASSERT_TRUE(s.view->select(static_cast<Item>(s.view->item_count() - 1)));
    s.h.frame();
    EXPECT_EQ(s.view->row_count(), 100004u);  // Scene, Camera, Lights (closed), Mesh and its children
    EXPECT_LE(s.view->list().slot_count(), 10u);
    EXPECT_EQ(s.view->list().selected(), 100003u);
    const std::size_t last = 100003 - s.view->list().first_visible_row();
    EXPECT_EQ(s.h.ctx.tree().get(s.view->list().slot_text(last))->text, "vertex group 99999");
}

TEST(TreeView, BadItemsAreRefused) {
    Scene s;
    auto bad = s.view->add_item(12345, "x");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("no such item"), std::string::npos);
    EXPECT_FALSE(s.view->select(999));
    EXPECT_FALSE(s.view->set_expanded(999, true));
    EXPECT_FALSE(s.view->set_text(999, "x"));
    EXPECT_EQ(s.view->item_count(), 6u);
    s.view->clear();
    s.h.frame();
    EXPECT_EQ(s.view->row_count(), 0u);
    EXPECT_FALSE(s.view->selected());
}

class TreeViewGl : public test::WidgetGlTest {};

TEST_F(TreeViewGl, TrianglesAndIndentedTextAreDrawn) {
    Scene s;
    ASSERT_TRUE(s.view->select(s.fill));
    const test::WidgetImage img = render_widgets(s.h, 290, 230, "tree_view");
    const Rgba8 field = s.h.ctx.theme().color(ColorRole::field);
    // The leftmost ink of a row's text, in the row's box.
    auto ink_left = [&](std::size_t row) {
        const NodeRect r = s.row_box(row);
        for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.width); ++x) {
            for (int y = static_cast<int>(r.y) + 2; y < static_cast<int>(r.y + r.height) - 2; ++y) {
                if (test::color_distance(img.at(x, y), field) > 60) return x;
            }
        }
        return -1;
    };
    // Row 0 (Scene) starts with its triangle; row 1 (Camera, a leaf) has none,
    // so its ink starts at its text, one step in plus the triangle's column.
    const float step = s.h.ctx.theme().font(FontRoleName::body).size_px + s.h.ctx.theme().gap;
    const int scene_ink = ink_left(0), camera_ink = ink_left(1), key_ink = ink_left(3);
    const NodeRect tri = s.triangle_box(0);
    EXPECT_GE(scene_ink, static_cast<int>(tri.x));
    EXPECT_LT(scene_ink, static_cast<int>(tri.x + tri.width));
    EXPECT_GE(camera_ink, static_cast<int>(s.h.box(s.view->list().slot_text(1)).x));
    EXPECT_GT(key_ink, camera_ink + step - 4);
    // The selected row (Fill light, row 4) is in the selection colour.
    const NodeRect sel = s.row_box(4);
    EXPECT_LE(test::color_distance(img.at(static_cast<int>(sel.x + sel.width - 10), static_cast<int>(sel.y + 12)),
                                   s.h.ctx.theme().color(ColorRole::selection)),
              1);
}

TEST(TreeView, ADisabledTreeIgnoresClicksAndIdleFramesDoNothing) {
    Scene s;
    EXPECT_FALSE(s.h.frame());
    s.view->set_enabled(false);
    s.h.frame();
    const NodeRect tri = s.triangle_box(0);
    s.h.click(tri.x + tri.width / 2, tri.y + tri.height / 2);
    EXPECT_FALSE(s.view->expanded(s.scene));
    EXPECT_FALSE(s.view->list().focusable());
}
