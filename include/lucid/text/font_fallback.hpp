// FontFallback: an ordered chain of fonts, primary first. A code point maps
// to the first font whose cmap has it; when none has it, to the primary
// font's .notdef (glyph 0).
//
// resolve() caches its answers (code point -> font, glyph, advance) in pages
// of 256 code points made on first use, because a cmap walk costs ~25 ns and
// layout asks for every character. That makes it non-const: a FontFallback
// is not thread safe; give each thread its own. The fonts must outlive it.
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <lucid/text/font.hpp>

namespace lucid {

// More fonts than this in one chain are rejected (font indices are 8 bits).
inline constexpr std::size_t max_fallback_fonts = 32;

struct FallbackGlyph {
    std::uint8_t font = 0;         // index into the chain; 0 for .notdef
    GlyphId glyph = 0;             // 0: no font of the chain has the code point
    std::int32_t advance_units = 0;  // hmtx advance, in that font's units
};

class LUCID_API FontFallback {
public:
    // `fonts`: 1 to max_fallback_fonts non-null fonts, primary first.
    static Result<FontFallback> create(std::vector<const Font*> fonts);

    std::size_t size() const { return fonts_.size(); }
    const Font& font(std::size_t index) const { return *fonts_[index]; }
    const Font& primary() const { return *fonts_[0]; }

    // The fallback rule itself, uncached (const, thread safe).
    FallbackGlyph find(char32_t code_point) const;

    // The same answer as find(), from the cache after the first call.
    FallbackGlyph resolve(char32_t code_point) {
        const std::size_t page = code_point >> 8;
        if (page < pages_.size() && pages_[page]) {
            const Slot& slot = (*pages_[page])[code_point & 0xFF];
            if (slot.known) return {slot.font, slot.glyph, slot.advance_units};
        }
        return resolve_slow(code_point);
    }

private:
    struct Slot {                      // 8 bytes
        GlyphId glyph = 0;
        std::uint16_t advance_units = 0;  // hmtx advances are 16-bit
        std::uint8_t font = 0;
        bool known = false;
    };
    using Page = std::array<Slot, 256>;

    explicit FontFallback(std::vector<const Font*> fonts);
    FallbackGlyph resolve_slow(char32_t code_point);

    std::vector<const Font*> fonts_;
    std::vector<std::unique_ptr<Page>> pages_;  // code point >> 8 -> its page, made on first use
};

}  // namespace lucid
