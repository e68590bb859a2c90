// The texels of one glyph-atlas entry as they are in the atlas image now.
#pragma once

#include <cstdint>
#include <vector>

#include <lucid/text/glyph_atlas.hpp>

namespace lucid::test {

inline std::vector<std::uint8_t> read_back(const GlyphAtlas& atlas, const AtlasRect& r) {
    std::vector<std::uint8_t> out;
    const auto px = atlas.pixels();
    for (int y = r.y; y < r.y + r.height; ++y) {
        const auto row = px.begin() + (static_cast<std::ptrdiff_t>(y) * atlas.width() + r.x) * 3;
        out.insert(out.end(), row, row + r.width * 3);
    }
    return out;
}

}  // namespace lucid::test
