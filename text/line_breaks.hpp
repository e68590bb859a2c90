// Line break opportunities by UAX #14 (ICU's line break iterator, with its
// dictionaries for Thai, Lao, Khmer, Burmese and CJK). Private to text/.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace lucid {

// Byte offsets in `paragraph` (no hard line breaks inside) before which a
// line may start, ascending, without 0, with paragraph.size() last. When
// ICU fails (out of memory) only the end is returned: lines then break
// between clusters as an over-long word does.
void line_break_opportunities(std::string_view paragraph, std::vector<std::uint32_t>& out);

}  // namespace lucid
