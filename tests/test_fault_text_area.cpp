// Issue #17: a text of 10 MB in a text area, through the editing model
// (TextEdit: type, delete, select-all, undo, redo) and through the TextArea
// widget's events and frames. The widget must stay responsive: what an edit
// or a scroll costs is asserted as work, not time (bytes laid out again,
// the text node's share of the text and its glyph instances), and every
// line the widget keeps is checked against a fresh index of the text. The
// timings are bench/bench_faults.cpp's (docs/RELIABILITY.md). Under
// AddressSanitizer (GCC's __SANITIZE_ADDRESS__) the sizes are 1 MB.
#include <gtest/gtest.h>

#include <string>

#include <lucid/text/text_line_index.hpp>
#include <lucid/widgets/text_area.hpp>

#include "support/prose.hpp"
#include "support/widget_harness.hpp"

namespace lucid {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t model_bytes = 1u << 20;
#else
constexpr std::size_t model_bytes = 10u << 20;
#endif
constexpr std::size_t widget_bytes = model_bytes;

using test::prose;  // tests/support/prose.hpp

TEST(FaultTextArea, TheEditModelTypesDeletesSelectsAllAndUndoesAtTenMegabytes) {
    const std::string original = prose(model_bytes);
    widgets::TextEdit edit(true);
    ASSERT_TRUE(edit.set_text(original));
    ASSERT_EQ(edit.text().size(), model_bytes);
    std::size_t at = model_bytes / 2;
    while (original[at] == ' ' || original[at] == '\n') ++at;
    ASSERT_TRUE(edit.select(at, at));
    for (char32_t c : U"typed") {
        if (c) {
            ASSERT_TRUE(edit.type(c).value());
        }
    }
    EXPECT_EQ(edit.text().size(), model_bytes + 5);
    EXPECT_EQ(edit.text().substr(at, 5), "typed");
    EXPECT_EQ(edit.caret(), at + 5);
    for (int i = 0; i < 2; ++i) ASSERT_TRUE(edit.backspace(false).value());
    EXPECT_EQ(edit.text().substr(at, 4), "typ" + std::string(1, original[at]));
    ASSERT_TRUE(edit.delete_forward(true).value());  // the rest of the word after the caret
    EXPECT_LT(edit.text().size(), model_bytes + 3);
    edit.select_all();
    EXPECT_EQ(edit.selected_text().size(), edit.text().size());
    ASSERT_TRUE(edit.type(U'y').value());  // replaces everything
    EXPECT_EQ(edit.text(), "y");
    while (edit.can_undo()) ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.text(), original);  // every step back, to the 10 MB as loaded
    while (edit.can_redo()) ASSERT_TRUE(edit.redo());
    EXPECT_EQ(edit.text(), "y");
}

// The widget's lines against a fresh index of its text at its width.
void expect_lines_exact(test::WidgetHarness& h, const widgets::TextArea& area) {
    TextLineIndex fresh;
    ASSERT_TRUE(fresh.reset(h.ui_fonts, area.text(), area.lines().size_px(), area.lines().options()));
    EXPECT_EQ(area.lines().options().max_width, h.ctx.tree().get(area.viewport())->rect.width);
    EXPECT_TRUE(area.lines().lines() == fresh.lines());
}

// What the text node holds: the lines in view and a page around them, as
// the widget's own window has them, and never a large share of the text.
void expect_node_holds_the_view(test::WidgetHarness& h, const widgets::TextArea& area) {
    const ui::Node& text = *h.ctx.tree().get(area.text_node());
    const std::size_t first = area.view_first_line();
    ASSERT_LT(first, area.lines().size());
    EXPECT_EQ(text.text, std::string_view(area.text()).substr(area.view_begin(), text.text.size()));
    EXPECT_EQ(area.view_begin(), area.lines().line(first).begin);
    EXPECT_LT(text.text.size(), 16u << 10);
    EXPECT_EQ(text.text_layout.lines.size(), area.view_layout().lines.size());
    EXPECT_LT(text.instances.size(), 16000u);
    const std::size_t top = area.lines().line_at_y(area.scroll_y());
    const std::size_t bottom = area.lines().line_at_y(area.scroll_y() + area.view_height());
    EXPECT_LE(first, top);
    EXPECT_GE(first + area.view_layout().lines.size(), bottom + 1);
    EXPECT_FLOAT_EQ(text.rect.y, static_cast<float>(static_cast<double>(first) * area.lines().line_height()));
}

TEST(FaultTextArea, TheWidgetEditsTenMegabytesAtTheCostOfTheLinesInView) {
    const std::size_t text_bytes = widget_bytes;
    test::WidgetHarness h;
    const std::string original = prose(text_bytes);
    auto& area = h.ctx.make<widgets::TextArea>(h.ctx.root(), original);
    ASSERT_TRUE(area.set_size(ui::Size::px(700), ui::Size::px(500)));
    ASSERT_TRUE(h.frame());
    ASSERT_EQ(area.text().size(), text_bytes);
    EXPECT_EQ(area.text(), original);
    EXPECT_GT(area.lines().size(), text_bytes / 80);  // wrapped into its lines
    EXPECT_DOUBLE_EQ(area.content_height(), static_cast<double>(area.lines().size()) * area.line_height());
    expect_node_holds_the_view(h, area);

    h.click(area.node());  // focus
    const std::size_t mid = text_bytes / 2;
    std::size_t at = mid;
    while (original[at] == ' ' || original[at] == '\n') ++at;  // inside a word: a plain boundary
    ASSERT_TRUE(area.select(at, at));
    h.frame();
    // The caret stays in view: the viewport scrolled to the middle of the text.
    EXPECT_GT(area.scroll_y(), 0.0f);
    expect_node_holds_the_view(h, area);

    h.type("x");
    EXPECT_LT(area.lines().laid_out_bytes(), 4096u);  // the lines the keystroke touched, not the text
    h.frame();
    ASSERT_EQ(area.text().size(), text_bytes + 1);
    EXPECT_EQ(area.text()[at], 'x');
    EXPECT_EQ(area.caret(), at + 1);
    EXPECT_EQ(area.text().compare(0, at, original, 0, at), 0);
    EXPECT_EQ(area.text().compare(at + 1, std::string::npos, original, at), 0);
    expect_lines_exact(h, area);
    expect_node_holds_the_view(h, area);
    // The caret is drawn where a layout of the whole line puts it.
    const CaretRect caret = area.caret_rect_of(Caret{area.caret()});
    const ui::Node& caret_node = *h.ctx.tree().get(area.caret_node());
    EXPECT_FLOAT_EQ(caret_node.rect.y, static_cast<float>(caret.top));
    EXPECT_FLOAT_EQ(caret_node.rect.x, static_cast<float>(caret.x));

    h.key(ui::Key::enter);  // a line break in the middle: one paragraph becomes two
    EXPECT_LT(area.lines().laid_out_bytes(), 4096u);
    h.key(ui::Key::backspace);
    h.key(ui::Key::backspace);
    h.frame();
    EXPECT_EQ(area.text(), original);
    EXPECT_EQ(area.caret(), at);
    expect_lines_exact(h, area);

    h.key(ui::Key::page_down);
    h.key(ui::Key::page_down);
    h.frame();
    expect_node_holds_the_view(h, area);

    h.key(ui::Key::a, ui::mod_control);
    h.frame();
    EXPECT_EQ(area.selected_text().size(), text_bytes);
    EXPECT_LE(area.highlight().shown(), static_cast<std::size_t>(area.view_height() / area.line_height()) + 2);
    h.type("y");  // replaces all of it
    h.frame();
    EXPECT_EQ(area.text(), "y");
    EXPECT_EQ(area.lines().size(), 1u);

    h.key(ui::Key::z, ui::mod_control);  // all of it comes back
    h.frame();
    EXPECT_EQ(area.text(), original);
    EXPECT_EQ(area.selected_text().size(), text_bytes);
    expect_lines_exact(h, area);
    h.key(ui::Key::z, static_cast<ui::Modifiers>(ui::mod_control | ui::mod_shift));  // redo
    h.frame();
    EXPECT_EQ(area.text(), "y");
    h.key(ui::Key::z, ui::mod_control);
    h.frame();
    EXPECT_EQ(area.text(), original);

    // To the end and back: the node follows the view.
    h.key(ui::Key::end, ui::mod_control);
    h.frame();
    EXPECT_FLOAT_EQ(area.scroll_y(), static_cast<float>(area.content_height()) - area.view_height());
    expect_node_holds_the_view(h, area);
    EXPECT_EQ(h.ctx.tree().get(area.text_node())->text,
              std::string_view(original).substr(area.view_begin()));  // the window ends with the text
    h.key(ui::Key::home, ui::mod_control);
    h.frame();
    EXPECT_EQ(area.scroll_y(), 0.0f);
    EXPECT_EQ(area.view_first_line(), 0u);
    expect_node_holds_the_view(h, area);
}

}  // namespace
}  // namespace lucid
