#include <lucid/text/font_fallback.hpp>

#include <string>

namespace lucid {

Result<FontFallback> FontFallback::create(std::vector<const Font*> fonts) {
    if (fonts.empty()) {
        return make_error(ErrorCode::invalid_argument, "a font fallback chain needs at least one font");
    }
    if (fonts.size() > max_fallback_fonts) {
        return make_error(ErrorCode::invalid_argument,
                          "a font fallback chain holds at most " + std::to_string(max_fallback_fonts) +
                              " fonts, not " + std::to_string(fonts.size()));
    }
    for (std::size_t i = 0; i < fonts.size(); ++i) {
        if (fonts[i] == nullptr) {
            return make_error(ErrorCode::invalid_argument,
                              "font " + std::to_string(i) + " of the fallback chain is null");
        }
    }
    return FontFallback(std::move(fonts));
}

FontFallback::FontFallback(std::vector<const Font*> fonts) : fonts_(std::move(fonts)) {}

FallbackGlyph FontFallback::find(char32_t code_point) const {
    for (std::size_t i = 0; i < fonts_.size(); ++i) {
        if (const GlyphId glyph = fonts_[i]->glyph_for(code_point); glyph != 0) {
            return {static_cast<std::uint8_t>(i), glyph, fonts_[i]->advance_units(glyph)};
        }
    }
    return {0, 0, fonts_[0]->advance_units(0)};
}

FallbackGlyph FontFallback::resolve_slow(char32_t code_point) {
    const FallbackGlyph found = find(code_point);
    if (code_point > 0x10FFFF) return found;  // not a code point: nothing to cache
    const std::size_t page = code_point >> 8;
    if (page >= pages_.size()) pages_.resize(page + 1);
    if (!pages_[page]) pages_[page] = std::make_unique<Page>();
    (*pages_[page])[code_point & 0xFF] = {found.glyph, static_cast<std::uint16_t>(found.advance_units),
                                          found.font, true};
    return found;
}

}  // namespace lucid
