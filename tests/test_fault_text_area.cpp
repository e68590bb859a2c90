// Issue #17: a text of 10 MB in a text area. The editing model (TextEdit:
// type, delete, select-all, undo, redo) is checked at 10 MB. The TextArea
// widget around it lays out and repaints its whole text on every keystroke
// (bench/bench_faults.cpp, BM_TextArea*: about 0.65 us of CPU per byte of
// text, some 6.6 s per keystroke at 10 MB; docs/RELIABILITY.md), so the
// widget's own test runs the same sequence through its events and frames
// at 256 KB, which keeps this file within seconds. Under AddressSanitizer
// (GCC's __SANITIZE_ADDRESS__) the sizes are 1 MB and 64 KB. No time is
// asserted: only the texts, carets, selections and layouts.
#include <gtest/gtest.h>

#include <string>

#include <lucid/widgets/text_area.hpp>

#include "support/prose.hpp"
#include "support/widget_harness.hpp"

namespace lucid {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t model_bytes = 1u << 20;
constexpr std::size_t widget_bytes = 64u << 10;
#else
constexpr std::size_t model_bytes = 10u << 20;
constexpr std::size_t widget_bytes = 256u << 10;
#endif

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
        if (c) ASSERT_TRUE(edit.type(c).value());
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

TEST(FaultTextArea, TheWidgetLoadsEditsSelectsAllUndoesAndRedoesThroughItsEvents) {
    const std::size_t text_bytes = widget_bytes;
    test::WidgetHarness h;
    const std::string original = prose(text_bytes);
    auto& area = h.ctx.make<widgets::TextArea>(h.ctx.root(), original);
    ASSERT_TRUE(area.set_size(ui::Size::px(700), ui::Size::px(500)));
    ASSERT_TRUE(h.frame());
    ASSERT_EQ(area.text().size(), text_bytes);
    EXPECT_EQ(area.text(), original);
    EXPECT_GT(area.layout().lines.size(), text_bytes / 80);  // wrapped into its lines

    h.click(area.node());  // focus
    const std::size_t mid = text_bytes / 2;
    std::size_t at = mid;
    while (original[at] == ' ' || original[at] == '\n') ++at;  // inside a word: a plain boundary
    ASSERT_TRUE(area.select(at, at));
    h.frame();

    h.type("x");
    h.frame();
    ASSERT_EQ(area.text().size(), text_bytes + 1);
    EXPECT_EQ(area.text()[at], 'x');
    EXPECT_EQ(area.caret(), at + 1);
    EXPECT_EQ(area.text().compare(0, at, original, 0, at), 0);
    EXPECT_EQ(area.text().compare(at + 1, std::string::npos, original, at), 0);
    // The caret stays in view: the viewport scrolled to the middle of the text.
    EXPECT_GT(area.scroll_y(), 0.0f);
    EXPECT_EQ(area.layout().lines.size(), h.ctx.tree().get(area.text_node())->text_layout.lines.size());

    h.key(ui::Key::backspace);
    h.frame();
    EXPECT_EQ(area.text(), original);
    EXPECT_EQ(area.caret(), at);

    h.key(ui::Key::a, ui::mod_control);
    h.frame();
    EXPECT_EQ(area.selected_text().size(), text_bytes);
    h.type("y");  // replaces all of it
    h.frame();
    EXPECT_EQ(area.text(), "y");
    EXPECT_EQ(area.layout().lines.size(), 1u);

    h.key(ui::Key::z, ui::mod_control);  // all of it comes back
    h.frame();
    EXPECT_EQ(area.text(), original);
    EXPECT_EQ(area.selected_text().size(), text_bytes);
    h.key(ui::Key::z, static_cast<ui::Modifiers>(ui::mod_control | ui::mod_shift));  // redo
    h.frame();
    EXPECT_EQ(area.text(), "y");
    h.key(ui::Key::z, ui::mod_control);
    h.frame();
    EXPECT_EQ(area.text(), original);
}

}  // namespace
}  // namespace lucid
