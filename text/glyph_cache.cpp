#include "text/glyph_cache.hpp"

#include <cmath>

namespace lucid {

std::size_t GlyphCache::KeyHash::operator()(const Key& k) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (std::uint64_t v : {std::uint64_t{k.font_id}, std::uint64_t{k.size_steps},
                            std::uint64_t{k.glyph}, std::uint64_t{k.mode_and_flatness}}) {
        h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
}

Result<CachedGlyph> GlyphCache::get_or_insert(const Font& font, GlyphId glyph, double size_px,
                                              const RasterSettings& settings) {
    if (auto size_ok = check_font_size(size_px); !size_ok) return size_ok.error();
    const auto size_steps = static_cast<std::uint32_t>(std::lround(size_px * glyph_size_steps_per_px));
    const auto flatness = static_cast<std::uint32_t>(std::lround(
        std::fmin(std::fmax(settings.curve_flatness_px, 0.0), 10.0) * 1024.0));
    const Key key{font.id(), size_steps, glyph,
                  static_cast<std::uint32_t>(settings.mode) | (flatness << 8)};
    if (auto it = entries_.find(key); it != entries_.end()) {
        ++stats_.hits;
        return it->second;
    }
    ++stats_.misses;
    const double quantized_size = static_cast<double>(size_steps) / glyph_size_steps_per_px;
    auto bitmap = rasterize_glyph(font, glyph, quantized_size, settings);
    if (!bitmap) return bitmap.error();
    CachedGlyph entry;
    entry.left = bitmap->left;
    entry.top = bitmap->top;
    if (!bitmap->empty()) {
        auto rect = atlas_.insert(bitmap->width, bitmap->height, bitmap->rgb);
        if (!rect) return rect.error();
        entry.rect = *rect;
    }
    entries_.emplace(key, entry);
    return entry;
}

}  // namespace lucid
