#include <lucid/text/font_fallback.hpp>

#include <algorithm>
#include <string>

namespace lucid {

Result<FontFallback> FontFallback::create(std::vector<const Font*> fonts, FallbackSource* source) {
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
    return FontFallback(std::move(fonts), source);
}

FontFallback::FontFallback(std::vector<const Font*> fonts, FallbackSource* source)
    : fonts_(std::move(fonts)), source_(source) {}

void FontFallback::set_source(FallbackSource* source) {
    source_ = source;
    pages_.clear();
}

FallbackGlyph FontFallback::find(char32_t code_point) const {
    for (std::size_t i = 0; i < fonts_.size(); ++i) {
        if (const GlyphId glyph = fonts_[i]->glyph_for(code_point); glyph != 0) {
            return {static_cast<std::uint8_t>(i), glyph, fonts_[i]->advance_units(glyph)};
        }
    }
    return {0, 0, fonts_[0]->advance_units(0)};
}

FallbackGlyph FontFallback::from_source(char32_t code_point, FallbackGlyph missing) {
    if (fonts_.size() >= max_fallback_fonts) return missing;
    const Font* font = source_->font_for(code_point);
    // A font of the chain lacks the code point (find() looked), and so does
    // a source's font without it in its cmap: neither may take a place.
    if (font == nullptr || std::find(fonts_.begin(), fonts_.end(), font) != fonts_.end()) return missing;
    const GlyphId glyph = font->glyph_for(code_point);
    if (glyph == 0) return missing;
    fonts_.push_back(font);
    return {static_cast<std::uint8_t>(fonts_.size() - 1), glyph, font->advance_units(glyph)};
}

FallbackGlyph FontFallback::resolve_slow(char32_t code_point) {
    FallbackGlyph found = find(code_point);
    if (code_point > 0x10FFFF) return found;  // not a code point: nothing to cache
    if (found.glyph == 0 && source_ != nullptr) found = from_source(code_point, found);
    const std::size_t page = code_point >> 8;
    if (page >= pages_.size()) pages_.resize(page + 1);
    if (!pages_[page]) pages_[page] = std::make_unique<Page>();
    (*pages_[page])[code_point & 0xFF] = {found.glyph, static_cast<std::uint16_t>(found.advance_units),
                                          found.font, true};
    return found;
}

}  // namespace lucid
