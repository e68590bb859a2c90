// The glyph cache: (font, size, glyph, raster mode) -> atlas entry and
// placement box. A hit is one hash lookup and allocates nothing.
#pragma once

#include <cstdint>
#include <unordered_map>

#include "text/glyph_atlas.hpp"
#include "text/glyph_raster.hpp"

namespace lucid {

// Sizes are quantized to 1/64 px for the key (as FreeType's 26.6), so
// sizes closer than that share one entry.
inline constexpr int glyph_size_steps_per_px = 64;

struct CachedGlyph {
    AtlasRect rect;   // where the RGB bitmap lives; width 0 for empty glyphs
    int left = 0;     // bitmap box relative to the glyph origin (see GlyphBitmap)
    int top = 0;
    bool empty() const { return rect.width == 0; }
};

struct GlyphCacheStats {
    std::uint64_t hits = 0, misses = 0;
};

class GlyphCache {
public:
    explicit GlyphCache(GlyphAtlas& atlas) : atlas_(atlas) {}

    Result<CachedGlyph> get_or_insert(const Font& font, GlyphId glyph, double size_px,
                                      const RasterSettings& settings = {});

    GlyphAtlas& atlas() { return atlas_; }
    const GlyphCacheStats& stats() const { return stats_; }

private:
    struct Key {
        std::uint32_t font_id;
        std::uint32_t size_steps;
        GlyphId glyph;
        std::uint32_t mode_and_flatness;  // RasterMode in the low byte, flatness in 1/1024 px above
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };

    GlyphAtlas& atlas_;
    std::unordered_map<Key, CachedGlyph, KeyHash> entries_;
    GlyphCacheStats stats_;
};

}  // namespace lucid
