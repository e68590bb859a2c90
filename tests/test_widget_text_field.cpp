// TextField through the event API: click, type, select with the mouse and
// the keyboard, copy/paste, undo/redo, Enter, validation, the placeholder,
// horizontal scrolling that keeps the caret visible, non-ASCII editing by
// cluster, dirty tracking of caret moves, and pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/text_field.hpp>

namespace lucid {
namespace {

using test::WidgetHarness;
using widgets::TextField;

const ui::Node& node_of(WidgetHarness& h, ui::NodeId id) { return *h.ctx.tree().get(id); }

// Absolute x of the caret stop before byte `index`, as the last frame drew it.
float stop_x(WidgetHarness& h, const TextField& f, std::size_t index) {
    const ui::Node& v = node_of(h, f.viewport());
    return static_cast<float>(v.abs_x - f.scroll_x() + f.caret_rect_of(Caret{index}).x);
}
float middle_y(WidgetHarness& h, const TextField& f) {
    const ui::Node& v = node_of(h, f.viewport());
    return static_cast<float>(v.abs_y + v.rect.height / 2);
}

TEST(WidgetTextField, ClickPlacesTheCaretAndTypingInserts) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "hello world");
    std::vector<std::string> changes;
    field.on_change = [&](std::string_view t) { changes.emplace_back(t); };
    h.frame();
    h.click(stop_x(h, field, 5), middle_y(h, field));
    EXPECT_EQ(h.ctx.input().focused(), field.node());
    EXPECT_EQ(field.caret(), 5u);
    EXPECT_EQ(h.platform.cursor(), ui::Cursor::text);
    h.type(",");
    EXPECT_EQ(field.text(), "hello, world");
    EXPECT_EQ(field.caret(), 6u);
    ASSERT_EQ(changes.size(), 1u);
    EXPECT_EQ(changes[0], "hello, world");
    // The caret node sits at the caret, in the viewport's coordinates.
    h.frame();
    const ui::Node& caret = node_of(h, field.caret_node());
    EXPECT_TRUE(caret.layout.visible);
    EXPECT_FLOAT_EQ(caret.rect.x, static_cast<float>(field.caret_rect_of(Caret{6}).x));
    EXPECT_FLOAT_EQ(caret.rect.height, field.line_height());
    EXPECT_GE(caret.rect.width, 1.0f);
    EXPECT_LE(caret.rect.width, 2.0f);
}

TEST(WidgetTextField, KeyboardMovesAndSelects) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "one two three");
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.key(ui::Key::home);
    EXPECT_EQ(field.caret(), 0u);
    h.key(ui::Key::right, ui::mod_control);
    EXPECT_EQ(field.caret(), 3u);
    h.key(ui::Key::right, ui::mod_control | ui::mod_shift);
    EXPECT_EQ(field.selected_text(), " two");
    h.key(ui::Key::left, ui::mod_shift);
    EXPECT_EQ(field.selected_text(), " tw");
    h.key(ui::Key::end, ui::mod_shift);
    EXPECT_EQ(field.selected_text(), " two three");
    h.key(ui::Key::left);  // collapses to the start
    EXPECT_EQ(field.caret(), 3u);
    EXPECT_EQ(field.selected_text(), "");
    h.key(ui::Key::a, ui::mod_control);
    EXPECT_EQ(field.selected_text(), "one two three");
    h.type("x");
    EXPECT_EQ(field.text(), "x");
    // Up and Down are not the field's: they bubble to its container.
    h.key(ui::Key::up);
    EXPECT_EQ(field.caret(), 1u);
}

TEST(WidgetTextField, MouseDragSelectsWithCaptureAndDoubleClickSelectsAWord) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "alpha beta gamma");
    h.frame();
    const float y = middle_y(h, field);
    h.drag(stop_x(h, field, 6), y, stop_x(h, field, 10), y);
    EXPECT_EQ(field.selected_text(), "beta");
    EXPECT_EQ(field.anchor(), 6u);
    h.frame();
    ASSERT_EQ(field.highlight().shown(), 1u);
    const ui::Node& rect = node_of(h, field.highlight().nodes()[0]);
    EXPECT_FLOAT_EQ(static_cast<float>(rect.abs_x), stop_x(h, field, 6));
    EXPECT_FLOAT_EQ(rect.rect.width, stop_x(h, field, 10) - stop_x(h, field, 6));
    // The drag keeps going outside the field (pointer capture): past its left edge, the start.
    const ui::Node& root = node_of(h, field.node());
    h.press(stop_x(h, field, 10), y);
    h.move(static_cast<float>(root.abs_x) - 50, y + 40);
    h.release(static_cast<float>(root.abs_x) - 50, y + 40);
    EXPECT_EQ(field.selected_text(), "alpha beta");
    EXPECT_EQ(field.caret(), 0u);
    // Double click: the word under the pointer, even on the right half of its last letter.
    const float x = stop_x(h, field, 15) * 0.2f + stop_x(h, field, 16) * 0.8f;
    h.click(x, y);
    h.ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::left, true, ui::mod_none, 2});
    h.release(x, y);
    EXPECT_EQ(field.selected_text(), "gamma");
    // Shift+click extends from the anchor.
    h.click(stop_x(h, field, 6), y, ui::mod_shift);
    EXPECT_EQ(field.selected_text(), "beta ");
    // Triple click: everything.
    h.ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::left, true, ui::mod_none, 3});
    h.release(x, y);
    EXPECT_EQ(field.selected_text(), "alpha beta gamma");
}

TEST(WidgetTextField, CopyCutPasteThroughThePlatform) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "copy this");
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    ASSERT_TRUE(field.select(5, 9));
    h.key(ui::Key::c, ui::mod_control);
    EXPECT_EQ(h.platform.clipboard_text(), "this");
    h.key(ui::Key::home);
    h.key(ui::Key::v, ui::mod_control);
    EXPECT_EQ(field.text(), "thiscopy this");
    EXPECT_EQ(field.caret(), 4u);
    h.key(ui::Key::left, ui::mod_shift | ui::mod_control);
    h.key(ui::Key::x, ui::mod_control);
    EXPECT_EQ(field.text(), "copy this");
    EXPECT_EQ(h.platform.clipboard_text(), "this");
    // The classic keys, and a multi-line clipboard flattened to one line.
    h.platform.set_clipboard_text("a\nb");
    h.key(ui::Key::end);
    h.key(ui::Key::insert, ui::mod_shift);
    EXPECT_EQ(field.text(), "copy thisa b");
    field.select_all();
    h.key(ui::Key::insert, ui::mod_control);
    EXPECT_EQ(h.platform.clipboard_text(), "copy thisa b");
    h.key(ui::Key::delete_key, ui::mod_shift);
    EXPECT_EQ(field.text(), "");
}

TEST(WidgetTextField, UndoAndRedoByKeys) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root());
    int changes = 0;
    field.on_change = [&](std::string_view) { ++changes; };
    h.frame();
    h.click(h.center(field.node()).first, h.center(field.node()).second);
    h.type("hello");
    h.key(ui::Key::backspace);
    h.key(ui::Key::backspace);
    EXPECT_EQ(field.text(), "hel");
    h.key(ui::Key::z, ui::mod_control);
    EXPECT_EQ(field.text(), "hello");
    h.key(ui::Key::z, ui::mod_control);
    EXPECT_EQ(field.text(), "");
    h.key(ui::Key::y, ui::mod_control);
    EXPECT_EQ(field.text(), "hello");
    h.key(ui::Key::z, ui::mod_control | ui::mod_shift);
    EXPECT_EQ(field.text(), "hel");
    EXPECT_EQ(field.caret(), 3u);
    h.key(ui::Key::z, ui::mod_control | ui::mod_shift);  // nothing left to redo
    EXPECT_EQ(changes, 5 + 2 + 4);
    // Ctrl+Backspace deletes a word.
    h.type(" there");
    h.key(ui::Key::backspace, ui::mod_control);
    EXPECT_EQ(field.text(), "hel ");
}

TEST(WidgetTextField, EnterSubmits) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "query");
    std::string submitted;
    field.on_submit = [&](std::string_view t) { submitted = t; };
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.key(ui::Key::enter);
    EXPECT_EQ(submitted, "query");
    EXPECT_EQ(field.text(), "query");
}

TEST(WidgetTextField, TabLeavesTheField) {
    WidgetHarness h;
    TextField& a = h.ctx.make<TextField>(h.ctx.root(), "a");
    TextField& b = h.ctx.make<TextField>(h.ctx.root(), "b");
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(a.node()));
    h.key(ui::Key::tab);
    EXPECT_EQ(h.ctx.input().focused(), b.node());
    h.ctx.handle(ui::TextInput{U'\t'});  // a control character is not typed
    EXPECT_EQ(b.text(), "b");
    h.key(ui::Key::tab, ui::mod_shift);
    EXPECT_EQ(h.ctx.input().focused(), a.node());
}

TEST(WidgetTextField, ValidationRefusesEditsAndShowsIt) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root());
    field.set_validator([](std::string_view proposed) -> Status {
        for (char c : proposed) {
            if (c < '0' || c > '9') return make_error(ErrorCode::invalid_argument, "digits only");
        }
        return Ok{};
    });
    std::vector<std::string> rejected;
    field.on_reject = [&](const Error& e) { rejected.push_back(e.message); };
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.type("12a");
    EXPECT_EQ(field.text(), "12");
    ASSERT_EQ(rejected.size(), 1u);
    EXPECT_EQ(rejected[0], "digits only");
    ASSERT_TRUE(field.rejection().has_value());
    h.frame();
    EXPECT_EQ(node_of(h, field.node()).box.border, h.ctx.theme().color(ui::ColorRole::error));
    h.type("3");
    EXPECT_EQ(field.text(), "123");
    EXPECT_FALSE(field.rejection().has_value());
    h.frame();
    EXPECT_EQ(node_of(h, field.node()).box.border, h.ctx.theme().color(ui::ColorRole::focus_ring));
    h.platform.set_clipboard_text("4x");
    h.key(ui::Key::v, ui::mod_control);
    EXPECT_EQ(field.text(), "123");
    EXPECT_EQ(rejected.size(), 2u);
}

TEST(WidgetTextField, PlaceholderShowsWhileEmpty) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "", "Search…");
    h.frame();
    const auto placeholder = [&] { return node_of(h, field.placeholder_node()); };
    EXPECT_TRUE(placeholder().layout.visible);
    EXPECT_EQ(placeholder().text, "Search…");
    EXPECT_EQ(placeholder().box.text_color, h.ctx.theme().color(ui::ColorRole::text_muted));
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.type("x");
    h.frame();
    EXPECT_FALSE(placeholder().layout.visible);
    h.key(ui::Key::backspace);
    h.frame();
    EXPECT_TRUE(placeholder().layout.visible);
    EXPECT_EQ(field.caret(), 0u);
}

TEST(WidgetTextField, ScrollingKeepsTheCaretVisible) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root());
    ASSERT_TRUE(field.set_width(ui::Size::px(80)));
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.type("a rather long line that cannot fit");
    h.frame();
    const ui::Node& v = node_of(h, field.viewport());
    const float view = v.rect.width;
    const double end_x = field.caret_rect_of(Caret{field.text().size()}).x;
    const float caret_w = node_of(h, field.caret_node()).rect.width;
    ASSERT_GT(end_x, view);
    // At the end: scrolled just far enough that the caret's right edge is the view's.
    EXPECT_FLOAT_EQ(field.scroll_x(), static_cast<float>(end_x) + caret_w - view);
    EXPECT_FLOAT_EQ(v.box.scroll_x, field.scroll_x());
    const auto caret_visible = [&] {
        const ui::Node& c = node_of(h, field.caret_node());
        return c.abs_x >= v.abs_x && c.abs_x + c.rect.width <= v.abs_x + v.rect.width + 1e-3;
    };
    EXPECT_TRUE(caret_visible());
    // The viewport clips: the text node is wider than it and starts left of it.
    EXPECT_TRUE(v.box.clip_children);
    EXPECT_LT(node_of(h, field.text_node()).abs_x, v.abs_x);
    h.key(ui::Key::home);
    h.frame();
    EXPECT_EQ(field.scroll_x(), 0.0f);
    EXPECT_TRUE(caret_visible());
    // Moving right inside the view does not scroll; leaving it does, by as little as needed.
    for (int i = 0; i < 5; ++i) h.key(ui::Key::right);
    EXPECT_EQ(field.scroll_x(), 0.0f);
    for (int i = 0; i < 20; ++i) {
        h.key(ui::Key::right);
        h.frame();
        EXPECT_TRUE(caret_visible()) << "after " << i + 6 << " steps";
    }
    EXPECT_GT(field.scroll_x(), 0.0f);
    // Deleting to a text that fits scrolls back.
    h.key(ui::Key::a, ui::mod_control);
    h.type("ok");
    EXPECT_EQ(field.scroll_x(), 0.0f);
}

TEST(WidgetTextField, EditsNonAsciiTextByCluster) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root());
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.type("caf\xC3\xA9 e\xCC\x81t\xC3\xA9 \xE6\x97\xA5\xE6\x9C\xAC");  // café e+◌́té 日本
    // c0 a1 f2 é3 ' '5 e+◌́6 t9 é10 ' '12 日13 本16, 19 bytes
    EXPECT_EQ(field.text().size(), 19u);
    h.key(ui::Key::backspace);  // 本
    EXPECT_EQ(field.caret(), 16u);
    h.key(ui::Key::left, ui::mod_control);  // to 日
    EXPECT_EQ(field.caret(), 13u);
    h.key(ui::Key::left);  // the space
    h.key(ui::Key::left);  // é (2 bytes)
    h.key(ui::Key::left);  // t
    h.key(ui::Key::left);  // e + U+0301, one step
    EXPECT_EQ(field.caret(), 6u);
    h.key(ui::Key::delete_key);
    EXPECT_EQ(field.text(), "caf\xC3\xA9 t\xC3\xA9 \xE6\x97\xA5");
    h.frame();
    // The caret is drawn where the layout puts that stop.
    EXPECT_FLOAT_EQ(node_of(h, field.caret_node()).rect.x, static_cast<float>(field.caret_rect_of(Caret{6}).x));
    // The model's layout is the one drawn: same glyphs as the text node's.
    const TextLayout& drawn = node_of(h, field.text_node()).text_layout;
    ASSERT_EQ(drawn.glyphs.size(), field.view_layout().glyphs.size());
    for (std::size_t i = 0; i < drawn.glyphs.size(); ++i) {
        EXPECT_EQ(drawn.glyphs[i].x, field.view_layout().glyphs[i].x);
        EXPECT_EQ(drawn.glyphs[i].cluster, field.view_layout().glyphs[i].cluster);
    }
}

TEST(WidgetTextField, CaretMoveRepaintsTheCaretOnly) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "steady text");
    TextField& other = h.ctx.make<TextField>(h.ctx.root(), "other");
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.frame();
    EXPECT_FALSE(h.frame());  // idle: nothing to do (the caret does not blink)
    const std::uint64_t text_paints = node_of(h, field.text_node()).paint_count;
    const std::uint64_t other_paints = node_of(h, other.text_node()).paint_count;
    h.key(ui::Key::left);
    EXPECT_TRUE(h.frame());
    // The caret node only moved: translated, nothing repaints.
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().translated, 1u);
    EXPECT_FALSE(h.ctx.ui().stats().rebuilt);
    EXPECT_EQ(node_of(h, field.text_node()).paint_count, text_paints);
    EXPECT_EQ(node_of(h, other.text_node()).paint_count, other_paints);
    h.key(ui::Key::home);  // from 10 to 0
    EXPECT_TRUE(h.frame());
    h.key(ui::Key::home);  // at the start already: nothing changes
    EXPECT_FALSE(h.frame());
}

TEST(WidgetTextField, DisabledFieldIgnoresInput) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "frozen");
    field.set_enabled(false);
    h.frame();
    EXPECT_FALSE(field.focusable());
    h.click(stop_x(h, field, 2), middle_y(h, field));
    EXPECT_EQ(h.ctx.input().focused(), ui::NodeId{});
    h.type("x");
    EXPECT_EQ(field.text(), "frozen");
    EXPECT_EQ(node_of(h, field.text_node()).box.text_color, h.ctx.theme().color(ui::ColorRole::text_disabled));
    EXPECT_FALSE(node_of(h, field.caret_node()).layout.visible);
}

TEST(WidgetTextField, SetTextValidatesUtf8) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "kept");
    auto bad = field.set_text("bad\xC0");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().code, ErrorCode::invalid_utf8);
    EXPECT_EQ(field.text(), "kept");
    EXPECT_FALSE(field.set_width(ui::Size::px(-5)));
    EXPECT_FALSE(field.set_width(ui::Size::px(std::nanf(""))));
}

TEST(WidgetTextField, SettingTheSameTextKeepsTheHistory) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root());
    std::string bound;  // an application mirroring the field into its model and back
    field.on_change = [&](std::string_view t) {
        bound = t;
        ASSERT_TRUE(field.set_text(bound));
    };
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.type("abc");
    EXPECT_EQ(field.caret(), 3u);
    h.key(ui::Key::z, ui::mod_control);
    EXPECT_EQ(field.text(), "");
    EXPECT_EQ(bound, "");
}

TEST(WidgetTextField, ThemeSwitchRestyles) {
    WidgetHarness h;
    TextField& field = h.ctx.make<TextField>(h.ctx.root(), "text", "hint");
    h.frame();
    h.ctx.set_theme(ui::Theme::light());
    h.frame();
    const ui::Theme light = ui::Theme::light();
    EXPECT_EQ(node_of(h, field.node()).box.fill, light.color(ui::ColorRole::field));
    EXPECT_EQ(node_of(h, field.text_node()).box.text_color, light.color(ui::ColorRole::text));
    EXPECT_EQ(node_of(h, field.caret_node()).box.fill, light.color(ui::ColorRole::caret));
    field.override_color(ui::ColorRole::field, Rgba8{1, 2, 3, 255});
    EXPECT_EQ(node_of(h, field.node()).box.fill, (Rgba8{1, 2, 3, 255}));
    // The code role: another font, so a new line height and layout.
    field.set_font(ui::FontRoleName::code);
    h.frame();
    EXPECT_EQ(node_of(h, field.text_node()).layout.text.font, ui::code_font_chain);
    EXPECT_EQ(field.view_layout().glyphs.size(), node_of(h, field.text_node()).text_layout.glyphs.size());
    EXPECT_EQ(field.view_layout().width, node_of(h, field.text_node()).text_layout.width);
}

class WidgetTextFieldGl : public test::WidgetGlTest {};

TEST_F(WidgetTextFieldGl, CaretSelectionAndPlaceholderPixels) {
    WidgetHarness h(260, 80);
    const ui::NodeId column = h.ctx.tree().create().value();
    ASSERT_TRUE(h.ctx.tree().append_child(h.ctx.root(), column));
    ASSERT_TRUE(h.ctx.tree().set_direction(column, ui::Direction::column));
    ASSERT_TRUE(h.ctx.tree().set_padding(column, ui::Edges::all(8)));
    ASSERT_TRUE(h.ctx.tree().set_gap(column, 8));
    TextField& field = h.ctx.make<TextField>(column, "Edit me, please");
    TextField& empty = h.ctx.make<TextField>(column, "", "Placeholder");
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    ASSERT_TRUE(field.select(5, 7));  // "me"
    const test::WidgetImage image = render_widgets(h, 260, 80, "widget_text_field");

    const ui::Theme& th = h.ctx.theme();
    const ui::Node& rect = node_of(h, field.highlight().nodes()[0]);
    // Top row of the selection rect: above the ink, pure selection colour.
    EXPECT_LE(test::color_distance(image.at(static_cast<int>(std::ceil(rect.abs_x)) + 1,
                                           static_cast<int>(std::ceil(rect.abs_y))),
                                   th.color(ui::ColorRole::selection)),
              1);
    // The caret, at the end of the text with the field's fill around it:
    // each row of it covers exactly its width (1 px) of caret colour, which
    // may be split across two columns (rects are not snapped to pixels).
    h.key(ui::Key::end);
    h.type("  ");  // away from the glyphs' ink
    const test::WidgetImage caret_image = render_widgets(h, 260, 80, "widget_text_field_caret");
    const ui::Node& caret = node_of(h, field.caret_node());
    ASSERT_TRUE(caret.layout.visible);
    const Rgba8 fill = th.color(ui::ColorRole::field), ink = th.color(ui::ColorRole::caret);
    for (int y = static_cast<int>(std::ceil(caret.abs_y)); y < static_cast<int>(caret.abs_y + caret.rect.height); ++y) {
        double covered = 0;
        for (int x = static_cast<int>(caret.abs_x) - 1; x <= static_cast<int>(caret.abs_x) + 2; ++x) {
            covered += double(caret_image.at(x, y).g - fill.g) / double(ink.g - fill.g);
        }
        EXPECT_NEAR(covered, caret.rect.width, 0.03) << "row " << y;
    }
    // Field fill inside the box, away from text; focus ring colour on the border.
    const ui::Node& box = node_of(h, field.node());
    const int bx = static_cast<int>(box.abs_x + box.rect.width) - 5, by = static_cast<int>(box.abs_y + 4);
    EXPECT_LE(test::color_distance(image.at(bx, by), th.color(ui::ColorRole::field)), 1);
    // The placeholder is drawn, in the muted colour: some pixel near it.
    const ui::Node& ph = node_of(h, empty.placeholder_node());
    int best = 255;
    for (int y = static_cast<int>(ph.abs_y); y < static_cast<int>(ph.abs_y + ph.rect.height); ++y) {
        for (int x = static_cast<int>(ph.abs_x); x < static_cast<int>(ph.abs_x + ph.rect.width); ++x) {
            best = std::min(best, test::color_distance(image.at(x, y), th.color(ui::ColorRole::text_muted)));
        }
    }
    EXPECT_LE(best, 16);
    // The unfocused field draws no caret.
    EXPECT_FALSE(node_of(h, empty.caret_node()).layout.visible);
}

TEST_F(WidgetTextFieldGl, ScrolledTextNeverDrawsOutsideTheViewport) {
    WidgetHarness h(200, 40);
    TextField& field = h.ctx.make<TextField>(h.ctx.root());
    ASSERT_TRUE(field.set_width(ui::Size::px(100)));
    h.frame();
    ASSERT_TRUE(h.ctx.input().focus(field.node()));
    h.type("WWWWWWWWWWWWWWWWWWWWWWWWWWWW");
    const test::WidgetImage image = render_widgets(h, 200, 40, "widget_text_field_scrolled");
    ASSERT_GT(field.scroll_x(), 0.0f);
    const ui::Node& v = node_of(h, field.viewport());
    const ui::Node& box = node_of(h, field.node());
    const Rgba8 fill = h.ctx.theme().color(ui::ColorRole::field);
    const Rgba8 window = h.ctx.theme().color(ui::ColorRole::window);
    // Inside the padding, left and right of the viewport: field colour only.
    for (int y = static_cast<int>(v.abs_y); y < static_cast<int>(v.abs_y + v.rect.height); ++y) {
        for (int x = static_cast<int>(box.abs_x) + 3; x < static_cast<int>(v.abs_x) - 1; ++x) {
            EXPECT_LE(test::color_distance(image.at(x, y), fill), 1) << x << "," << y;
        }
        for (int x = static_cast<int>(v.abs_x + v.rect.width) + 1; x < static_cast<int>(box.abs_x + box.rect.width) - 3; ++x) {
            EXPECT_LE(test::color_distance(image.at(x, y), fill), 1) << x << "," << y;
        }
        // Right of the field: the window, no text.
        for (int x = static_cast<int>(box.abs_x + box.rect.width) + 1; x < 200; ++x) {
            EXPECT_LE(test::color_distance(image.at(x, y), window), 1) << x << "," << y;
        }
    }
}

}  // namespace
}  // namespace lucid
