// Bidi embedding levels of a paragraph by the Unicode Bidirectional
// Algorithm (rules P2 to I2, through ICU's ubidi). Private to text/.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace lucid {

// Levels of `paragraph` (one paragraph: no line breaks inside), one per
// byte: every byte of a code point has the code point's level (an invalid
// sequence is U+FFFD, as layout reads it). Rule L1 applies at the end of
// the paragraph only (a line's end is the caller's). Returns the paragraph
// level (0 or 1). ICU failing (out of memory) leaves every level at 0: the
// text stays readable, left to right.
enum class BaseDirection : std::uint8_t {
    automatic,  // the first strong character's (P2, P3), left-to-right when there is none
    ltr,
    rtl,
};
std::uint8_t bidi_levels(std::string_view paragraph, std::vector<std::uint8_t>& levels,
                         BaseDirection base = BaseDirection::automatic);

// The visual order of items whose levels are `levels` (rule L2: from the
// highest level down to the lowest odd one, each maximal run at that level
// or above is reversed): `order[v]` is the logical index of the v-th item
// from the left.
void visual_order(const std::vector<std::uint8_t>& levels, std::vector<std::uint32_t>& order);

}  // namespace lucid
