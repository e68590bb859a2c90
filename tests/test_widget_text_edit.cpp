// The editing model alone: exact byte offsets after each operation, by
// cluster and by word, over ASCII, accented, decomposed, CJK and ZWJ text;
// undo/redo sequences and their coalescing; validation; the clipboard.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <lucid/text/text_layout.hpp>
#include <lucid/ui/platform.hpp>
#include <lucid/widgets/text_edit.hpp>

namespace lucid {
namespace {

using widgets::TextEdit;

// Byte counts of the test strings, spelled out so the offsets below read.
const std::string e_acute = "\xC3\xA9";             // U+00E9, 2 bytes
const std::string e_combining = "e\xCC\x81";        // e + U+0301, 3 bytes, one cluster
const std::string nichi = "\xE6\x97\xA5";           // U+65E5, 3 bytes
const std::string hon = "\xE6\x9C\xAC";             // U+672C, 3 bytes
const std::string woman_technologist = "\xF0\x9F\x91\xA9\xE2\x80\x8D\xF0\x9F\x92\xBB";  // 4 + ZWJ 3 + 4

void type_all(TextEdit& edit, std::u32string_view text) {
    for (char32_t c : text) ASSERT_TRUE(edit.type(c));
}

TEST(TextEditModel, TypingAppendsAtTheCaret) {
    TextEdit edit;
    type_all(edit, U"abc");
    EXPECT_EQ(edit.text(), "abc");
    EXPECT_EQ(edit.caret(), 3u);
    EXPECT_EQ(edit.anchor(), 3u);
    edit.move_left(false, false);
    ASSERT_TRUE(edit.type(U'X'));
    EXPECT_EQ(edit.text(), "abXc");
    EXPECT_EQ(edit.caret(), 3u);
}

// Found by fuzz_text_edit: U+2028 and U+2029 are not control characters,
// so they could be typed, and a single-line model held a line break.
TEST(TextEditModel, TypedLineSeparatorsAreSpacesOnASingleLine) {
    TextEdit single(false), multi(true);
    for (char32_t c : {U'\u2028', U'\u2029'}) {
        ASSERT_TRUE(single.type(c));
        ASSERT_TRUE(multi.type(c));
    }
    EXPECT_EQ(single.text(), "  ");
    EXPECT_EQ(multi.text(), "\u2028\u2029");
}

TEST(TextEditModel, CaretStepsOverWholeClusters) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text("a" + e_acute + e_combining + nichi + woman_technologist + "z"));
    // Boundaries: 0 a 1 é 3 e+◌́ 6 日 9 👩‍💻 20 z 21.
    EXPECT_EQ(edit.caret(), 21u);
    const std::size_t expected_left[] = {20, 9, 6, 3, 1, 0, 0};
    for (std::size_t want : expected_left) {
        edit.move_left(false, false);
        EXPECT_EQ(edit.caret(), want);
    }
    const std::size_t expected_right[] = {1, 3, 6, 9, 20, 21, 21};
    for (std::size_t want : expected_right) {
        edit.move_right(false, false);
        EXPECT_EQ(edit.caret(), want);
    }
}

TEST(TextEditModel, BackspaceAndDeleteRemoveOneCluster) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text(e_combining + nichi + hon + woman_technologist));
    ASSERT_EQ(edit.text().size(), 3u + 3 + 3 + 11);
    ASSERT_TRUE(edit.backspace(false));  // the whole ZWJ sequence
    EXPECT_EQ(edit.text(), e_combining + nichi + hon);
    EXPECT_EQ(edit.caret(), 9u);
    edit.move_to(0, false);
    ASSERT_TRUE(edit.delete_forward(false));  // e and its accent together
    EXPECT_EQ(edit.text(), nichi + hon);
    EXPECT_EQ(edit.caret(), 0u);
    EXPECT_FALSE(*edit.backspace(false));  // nothing before the caret
    edit.move_to(6, false);
    EXPECT_FALSE(*edit.delete_forward(false));  // nothing after it
}

TEST(TextEditModel, CrLfIsOneStep) {
    TextEdit edit(true);
    ASSERT_TRUE(edit.set_text("a\r\nb"));
    edit.move_left(false, false);
    EXPECT_EQ(edit.caret(), 3u);
    edit.move_left(false, false);
    EXPECT_EQ(edit.caret(), 1u);
    edit.move_right(false, false);
    ASSERT_TRUE(edit.backspace(false));
    EXPECT_EQ(edit.text(), "ab");
    EXPECT_EQ(edit.caret(), 1u);
}

TEST(TextEditModel, TypedCombiningMarkJoinsTheClusterBeforeIt) {
    TextEdit edit;
    type_all(edit, U"e\u0301");
    EXPECT_EQ(edit.text(), e_combining);
    EXPECT_EQ(edit.caret(), 3u);
    // A ZWJ typed between two clusters joins them: the caret goes to the end
    // of the sequence it made, not inside it.
    ASSERT_TRUE(edit.set_text("ab"));
    edit.move_to(1, false);
    ASSERT_TRUE(edit.type(U'\u200D'));
    EXPECT_EQ(edit.text(), "a\xE2\x80\x8D" "b");
    EXPECT_EQ(edit.caret(), 5u);
    EXPECT_TRUE(is_cluster_boundary(edit.text(), edit.caret()));
}

TEST(TextEditModel, WordMovementAndDeletion) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text("hello, world  foo"));
    // 0 hello 5 , 6 ' ' 7 world 12 '  ' 14 foo 17
    edit.move_left(true, false);
    EXPECT_EQ(edit.caret(), 14u);
    edit.move_left(true, false);
    EXPECT_EQ(edit.caret(), 7u);
    edit.move_left(true, false);
    EXPECT_EQ(edit.caret(), 0u);
    edit.move_right(true, false);
    EXPECT_EQ(edit.caret(), 5u);
    edit.move_right(true, false);
    EXPECT_EQ(edit.caret(), 12u);
    ASSERT_TRUE(edit.delete_forward(true));  // the spaces and "foo"
    EXPECT_EQ(edit.text(), "hello, world");
    ASSERT_TRUE(edit.backspace(true));
    EXPECT_EQ(edit.text(), "hello, ");
    EXPECT_EQ(edit.caret(), 7u);
    ASSERT_TRUE(edit.backspace(true));  // ", " then "hello"
    EXPECT_EQ(edit.text(), "");
}

TEST(TextEditModel, WordsInNonAsciiText) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text("caf" + e_acute + " " + nichi + hon));
    // 0 café 5 ' ' 6 日本 12
    edit.move_left(true, false);
    EXPECT_EQ(edit.caret(), 6u);
    edit.move_left(true, false);
    EXPECT_EQ(edit.caret(), 0u);
    edit.move_right(true, false);
    EXPECT_EQ(edit.caret(), 5u);
}

TEST(TextEditModel, ShiftSelectionAndCollapse) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text("abcdef"));
    edit.move_left(false, true);
    edit.move_left(false, true);
    EXPECT_EQ(edit.anchor(), 6u);
    EXPECT_EQ(edit.caret(), 4u);
    EXPECT_EQ(edit.selected_text(), "ef");
    edit.move_left(true, true);
    EXPECT_EQ(edit.caret(), 0u);
    EXPECT_EQ(edit.selected_text(), "abcdef");
    edit.move_right(false, false);  // collapses to the selection's right side
    EXPECT_EQ(edit.caret(), 6u);
    EXPECT_FALSE(edit.has_selection());
    ASSERT_TRUE(edit.select(1, 3));
    ASSERT_TRUE(edit.type(U'Z'));  // replaces the selection
    EXPECT_EQ(edit.text(), "aZdef");
    EXPECT_EQ(edit.caret(), 2u);
}

TEST(TextEditModel, SelectRejectsOffsetsOffClusterBoundaries) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text("a" + e_combining));
    auto inside = edit.select(0, 2);  // 2 is inside e + U+0301
    ASSERT_FALSE(inside);
    EXPECT_EQ(inside.error().code, ErrorCode::invalid_argument);
    EXPECT_NE(inside.error().message.find("inside a character or cluster"), std::string::npos);
    auto past = edit.select(9, 0);
    ASSERT_FALSE(past);
    EXPECT_NE(past.error().message.find("byte offset 9 is past the text (4 bytes)"), std::string::npos);
    EXPECT_EQ(edit.caret(), 4u);
    EXPECT_EQ(edit.anchor(), 4u);
    // move_to snaps instead: a pointer lands wherever it lands.
    edit.move_to(3, false);
    EXPECT_EQ(edit.caret(), 1u);
}

TEST(TextEditModel, SelectWordAt) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text("one  two, three"));
    // 0 one 3 '  ' 5 two 8 , 9 ' ' 10 three 15
    edit.select_word_at(6);
    EXPECT_EQ(edit.anchor(), 5u);
    EXPECT_EQ(edit.caret(), 8u);
    edit.select_word_at(3);
    EXPECT_EQ(edit.selected_text(), "  ");
    edit.select_word_at(8);
    EXPECT_EQ(edit.selected_text(), ",");
    edit.select_word_at(15);  // the end: the word before it
    EXPECT_EQ(edit.selected_text(), "three");
    edit.select_word_at(0);
    EXPECT_EQ(edit.selected_text(), "one");
}

TEST(TextEditModel, TypedRunIsOneUndoStep) {
    TextEdit edit;
    type_all(edit, U"hello");
    edit.move_left(false, false);  // ends the run
    edit.move_right(false, false);
    type_all(edit, U" world");
    EXPECT_EQ(edit.text(), "hello world");
    ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.text(), "hello");
    EXPECT_EQ(edit.caret(), 5u);
    ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.text(), "");
    EXPECT_EQ(edit.caret(), 0u);
    EXPECT_FALSE(edit.undo());
    ASSERT_TRUE(edit.redo());
    EXPECT_EQ(edit.text(), "hello");
    ASSERT_TRUE(edit.redo());
    EXPECT_EQ(edit.text(), "hello world");
    EXPECT_EQ(edit.caret(), 11u);
    EXPECT_FALSE(edit.redo());
}

TEST(TextEditModel, BackspaceRunIsOneUndoStepAndRestoresTheCaret) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text("abc" + nichi + hon));
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(edit.backspace(false));
    EXPECT_EQ(edit.text(), "ab");
    ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.text(), "abc" + nichi + hon);
    EXPECT_EQ(edit.caret(), 9u);
    // A run of Deletes, likewise.
    edit.move_to(0, false);
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(edit.delete_forward(false));
    EXPECT_EQ(edit.text(), hon);
    ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.text(), "abc" + nichi + hon);
    EXPECT_EQ(edit.caret(), 0u);
}

TEST(TextEditModel, UndoRestoresAReplacedSelection) {
    TextEdit edit;
    ASSERT_TRUE(edit.set_text("keep this"));
    ASSERT_TRUE(edit.select(9, 5));  // "this", caret at its start
    type_all(edit, U"that");
    EXPECT_EQ(edit.text(), "keep that");
    ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.text(), "keep this");
    EXPECT_EQ(edit.anchor(), 9u);
    EXPECT_EQ(edit.caret(), 5u);
    ASSERT_TRUE(edit.redo());
    EXPECT_EQ(edit.text(), "keep that");
    EXPECT_EQ(edit.caret(), 9u);
    EXPECT_FALSE(edit.has_selection());
}

TEST(TextEditModel, NewEditDropsTheRedoBranch) {
    TextEdit edit;
    type_all(edit, U"ab");
    ASSERT_TRUE(edit.undo());
    EXPECT_TRUE(edit.can_redo());
    ASSERT_TRUE(edit.type(U'c'));
    EXPECT_FALSE(edit.can_redo());
    EXPECT_EQ(edit.text(), "c");
    ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.text(), "");
    EXPECT_FALSE(edit.can_undo());
}

TEST(TextEditModel, SetTextClearsTheHistory) {
    TextEdit edit;
    type_all(edit, U"x");
    ASSERT_TRUE(edit.set_text("fresh"));
    EXPECT_FALSE(edit.can_undo());
    EXPECT_EQ(edit.caret(), 5u);
}

TEST(TextEditModel, HistoryKeepsTheLastStepsOnly) {
    TextEdit edit;
    for (std::size_t i = 0; i < TextEdit::history_limit + 5; ++i) {
        ASSERT_TRUE(edit.insert("x"));  // insert() never coalesces
    }
    std::size_t undone = 0;
    while (edit.undo()) ++undone;
    EXPECT_EQ(undone, TextEdit::history_limit);
    EXPECT_EQ(edit.text(), "xxxxx");
}

TEST(TextEditModel, ValidationRefusesAnEditAndChangesNothing) {
    TextEdit edit;
    edit.validate = [](std::string_view proposed) -> Status {
        for (char c : proposed) {
            if (c < '0' || c > '9') return make_error(ErrorCode::invalid_argument, "digits only");
        }
        return Ok{};
    };
    type_all(edit, U"12");
    auto refused = edit.type(U'x');
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().message, "digits only");
    EXPECT_EQ(edit.text(), "12");
    EXPECT_EQ(edit.caret(), 2u);
    ASSERT_TRUE(edit.type(U'3'));  // the run goes on: still one undo step
    ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.text(), "");
    EXPECT_FALSE(edit.undo());

    ui::MemoryPlatform platform;
    ASSERT_TRUE(edit.redo());
    platform.set_clipboard_text("4a");
    EXPECT_FALSE(edit.paste(platform));
    EXPECT_EQ(edit.text(), "123");
    // A refused cut keeps both the text and the clipboard.
    edit.validate = [](std::string_view proposed) -> Status {
        if (proposed.empty()) return make_error(ErrorCode::invalid_argument, "required");
        return Ok{};
    };
    edit.select_all();
    EXPECT_FALSE(edit.cut(platform));
    EXPECT_EQ(edit.text(), "123");
    EXPECT_EQ(platform.clipboard_text(), "4a");
}

TEST(TextEditModel, CopyCutPaste) {
    TextEdit edit;
    ui::MemoryPlatform platform;
    ASSERT_TRUE(edit.set_text("copy " + nichi + " me"));
    ASSERT_TRUE(edit.select(5, 8));
    edit.copy(platform);
    EXPECT_EQ(platform.clipboard_text(), nichi);
    ASSERT_TRUE(edit.cut(platform));
    EXPECT_EQ(edit.text(), "copy  me");
    EXPECT_EQ(edit.caret(), 5u);
    edit.move_to(edit.text().size(), false);
    ASSERT_TRUE(edit.paste(platform));
    EXPECT_EQ(edit.text(), "copy  me" + nichi);
    EXPECT_EQ(edit.caret(), 11u);
    // Copy without a selection leaves the clipboard as it was.
    platform.set_clipboard_text("kept");
    edit.copy(platform);
    EXPECT_EQ(platform.clipboard_text(), "kept");
    EXPECT_FALSE(*edit.cut(platform));
}

TEST(TextEditModel, InvalidUtf8IsRefusedByInsertAndRepairedByPaste) {
    TextEdit edit;
    auto refused = edit.insert("ok\xFFno");
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, ErrorCode::invalid_utf8);
    EXPECT_EQ(refused.error().message, "insert: the text is not valid UTF-8 (byte 2)");
    EXPECT_EQ(edit.text(), "");
    auto bad_set = edit.set_text("\xC3");
    ASSERT_FALSE(bad_set);
    EXPECT_EQ(bad_set.error().code, ErrorCode::invalid_utf8);

    ui::MemoryPlatform platform;
    platform.set_clipboard_text("a\xFF" "b\xE6\x97");  // a stray byte, and a truncated 日
    ASSERT_TRUE(edit.paste(platform));
    EXPECT_EQ(edit.text(), "a\xEF\xBF\xBD" "b\xEF\xBF\xBD");
    EXPECT_EQ(edit.caret(), 8u);
}

TEST(TextEditModel, SingleLineTurnsLineBreaksIntoSpaces) {
    TextEdit line;
    ui::MemoryPlatform platform;
    platform.set_clipboard_text("a\nb\r\nc\xE2\x80\xA8" "d");
    ASSERT_TRUE(line.paste(platform));
    EXPECT_EQ(line.text(), "a b c d");
    ASSERT_TRUE(line.set_text("x\ry"));
    EXPECT_EQ(line.text(), "x y");

    TextEdit area(true);
    ASSERT_TRUE(area.paste(platform));
    EXPECT_EQ(area.text(), "a\nb\r\nc\xE2\x80\xA8" "d");
}

TEST(TextEditModel, TypeRefusesControlCharacters) {
    TextEdit edit;
    auto bell = edit.type(U'\a');
    ASSERT_FALSE(bell);
    EXPECT_EQ(bell.error().message, "type: U+0007 is a control character, not text");
    auto surrogate = edit.type(static_cast<char32_t>(0xD800));
    ASSERT_FALSE(surrogate);
    EXPECT_EQ(surrogate.error().message, "type: U+D800 is not a Unicode scalar value");
    EXPECT_EQ(edit.text(), "");
    EXPECT_FALSE(edit.can_undo());
}

TEST(TextEditModel, RevisionCountsTextChangesOnly) {
    TextEdit edit;
    const std::uint64_t r0 = edit.revision();
    ASSERT_TRUE(edit.type(U'a'));
    edit.move_left(false, false);
    edit.select_all();
    EXPECT_EQ(edit.revision(), r0 + 1);
    ASSERT_TRUE(edit.undo());
    EXPECT_EQ(edit.revision(), r0 + 2);
}

// The raw-text cluster functions the model is built on (lucid/text/text_layout.hpp).
TEST(TextEditModel, ClusterBoundariesOfRawText) {
    const std::string text = "x" + e_combining + "\r\n" + woman_technologist + " ";
    // 0 x 1 e+◌́ 4 \r\n 6 👩‍💻 17 ' ' 18
    const std::size_t boundaries[] = {0, 1, 4, 6, 17, 18};
    std::size_t at = 0;
    for (std::size_t k = 1; k < std::size(boundaries); ++k) {
        at = next_cluster_boundary(text, at);
        EXPECT_EQ(at, boundaries[k]);
    }
    for (std::size_t k = std::size(boundaries) - 1; k > 0; --k) {
        EXPECT_EQ(previous_cluster_boundary(text, boundaries[k]), boundaries[k - 1]);
    }
    for (std::size_t i = 0; i <= text.size(); ++i) {
        const bool want = std::find(std::begin(boundaries), std::end(boundaries), i) != std::end(boundaries);
        EXPECT_EQ(is_cluster_boundary(text, i), want) << "byte " << i;
    }
    EXPECT_FALSE(is_cluster_boundary(text, text.size() + 1));
    EXPECT_EQ(next_cluster_boundary(text, 2), 4u);      // from inside a cluster
    EXPECT_EQ(previous_cluster_boundary(text, 9), 6u);
    EXPECT_EQ(line_break_at(text, 4), 2u);
    EXPECT_EQ(line_break_at(text, 5), 1u);  // a lone \n, read from its own byte
    EXPECT_EQ(line_break_at(text, 0), 0u);
}

}  // namespace
}  // namespace lucid
