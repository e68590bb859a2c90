// The bidi levels layout uses (text/bidi_levels.hpp, ICU's ubidi) against
// the Unicode Bidi Character Test (BidiCharacterTest.txt of the Unicode
// Character Database, Debian's unicode-data): every one of its ~91,000
// cases, all three paragraph directions, levels and visual order (rules
// P2 to L2). Characters the test marks 'x' (removed by rule X9) are skipped,
// as the file says.
//
// ICU 72 (Debian 12) differs from the file on 31 cases, all in the
// sections on the algorithm's Unicode 8.0 changes, listed below by line of
// BidiCharacterTest-15.0.0.txt: explicit overrides and embeddings tightly
// flanking isolates or brackets (21 lines, each with U+202A-202E), a
// non-spacing mark after a bracket pair (N0 with marks: 9 lines), and 64
// nested brackets, past ICU's bracket stack. Every other case must match;
// a listed case that starts matching (a newer ICU) is reported too, so the
// list stays true.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <lucid/text/utf8.hpp>

#include "text/bidi_levels.hpp"

namespace lucid {
namespace {

constexpr int icu_known_deviations[] = {59, 60, 61, 62, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76,
                                        77, 78, 79, 80, 83, 84, 85, 86, 87, 88, 102, 108, 113, 120, 164};

bool is_known_deviation(int line) {
    return std::find(std::begin(icu_known_deviations), std::end(icu_known_deviations), line) !=
           std::end(icu_known_deviations);
}

struct BidiCase {
    std::vector<char32_t> code_points;
    BaseDirection direction = BaseDirection::automatic;
    int paragraph_level = 0;
    std::vector<int> levels;            // -1 for 'x'
    std::vector<std::uint32_t> order;   // indices of the non-'x' characters, left to right
    int line = 0;
};

std::vector<std::string> split(const std::string& s, char by) {
    std::vector<std::string> out;
    std::string part;
    std::istringstream in(s);
    while (std::getline(in, part, by)) out.push_back(part);
    return out;
}

std::vector<BidiCase> read_cases() {
    std::ifstream in(LUCID_BIDI_CHARACTER_TEST);
    std::vector<BidiCase> cases;
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        if (text.empty() || text[0] == '#') continue;
        const auto fields = split(text, ';');
        if (fields.size() != 5) continue;
        BidiCase c;
        c.line = line;
        std::istringstream cps(fields[0]);
        for (std::string hex; cps >> hex;) c.code_points.push_back(static_cast<char32_t>(std::stoul(hex, nullptr, 16)));
        const int direction = std::stoi(fields[1]);
        c.direction = direction == 0 ? BaseDirection::ltr : direction == 1 ? BaseDirection::rtl : BaseDirection::automatic;
        c.paragraph_level = std::stoi(fields[2]);
        std::istringstream levels(fields[3]);
        for (std::string l; levels >> l;) c.levels.push_back(l == "x" ? -1 : std::stoi(l));
        std::istringstream order(fields[4]);
        for (std::string o; order >> o;) c.order.push_back(static_cast<std::uint32_t>(std::stoul(o)));
        cases.push_back(std::move(c));
    }
    return cases;
}

TEST(BidiConformance, EveryCaseOfTheUnicodeBidiCharacterTest) {
    const auto cases = read_cases();
    ASSERT_GT(cases.size(), 90000u) << "could not read " << LUCID_BIDI_CHARACTER_TEST;
    std::size_t level_failures = 0, order_failures = 0, checked = 0, known_seen = 0;
    std::vector<std::uint8_t> levels, kept_levels;
    std::vector<std::uint32_t> order;
    for (const BidiCase& c : cases) {
        std::string text;
        std::vector<std::size_t> starts;
        for (const char32_t cp : c.code_points) {
            starts.push_back(text.size());
            append_utf8(text, cp);
        }
        const int paragraph_level = bidi_levels(text, levels, c.direction);
        bool levels_ok = paragraph_level == c.paragraph_level;
        std::vector<std::uint32_t> kept;  // indices of the characters not removed by X9
        kept_levels.clear();
        for (std::size_t i = 0; i < c.code_points.size(); ++i) {
            if (c.levels[i] < 0) continue;
            levels_ok &= levels[starts[i]] == c.levels[i];
            kept.push_back(static_cast<std::uint32_t>(i));
            kept_levels.push_back(levels[starts[i]]);
        }
        visual_order(kept_levels, order);
        std::vector<std::uint32_t> visual;
        for (const std::uint32_t v : order) visual.push_back(kept[v]);
        const bool known = is_known_deviation(c.line);
        if (known) {
            ++known_seen;
            EXPECT_FALSE(levels_ok && visual == c.order) << "line " << c.line << " now conforms: drop it from the list";
            continue;
        }
        ++checked;
        if (!levels_ok && ++level_failures <= 5) ADD_FAILURE() << "levels differ on line " << c.line;
        if (visual != c.order && ++order_failures <= 5) ADD_FAILURE() << "visual order differs on line " << c.line;
    }
    EXPECT_EQ(known_seen, std::size(icu_known_deviations));
    EXPECT_EQ(level_failures, 0u) << "of " << checked << " cases";
    EXPECT_EQ(order_failures, 0u) << "of " << checked << " cases";
    std::printf("%zu cases conform; %zu known ICU deviations skipped\n", checked, known_seen);
}

TEST(BidiLevels, InvalidUtf8IsOneNeutralReplacementCharacterPerSubpart) {
    std::vector<std::uint8_t> levels;
    // Hebrew alef, a stray continuation byte, Hebrew bet: all right-to-left.
    EXPECT_EQ(bidi_levels("\xD7\x90\x80\xD7\x91", levels), 1);
    EXPECT_EQ(levels, (std::vector<std::uint8_t>{1, 1, 1, 1, 1}));
}

TEST(BidiLevels, EmptyTextTakesTheGivenDirection) {
    std::vector<std::uint8_t> levels;
    EXPECT_EQ(bidi_levels("", levels), 0);
    EXPECT_EQ(bidi_levels("", levels, BaseDirection::rtl), 1);
    EXPECT_TRUE(levels.empty());
}

TEST(BidiLevels, VisualOrderReversesFromTheHighestLevelDown) {
    std::vector<std::uint32_t> order;
    visual_order({0, 1, 1, 2, 2, 1, 0}, order);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 5, 3, 4, 2, 1, 6}));
}

}  // namespace
}  // namespace lucid
