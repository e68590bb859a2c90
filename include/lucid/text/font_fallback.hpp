// FontFallback: an ordered chain of fonts, primary first. A code point maps
// to the first font whose cmap has it; when none has it, to the primary
// font's .notdef (glyph 0).
//
// A chain may also have a FallbackSource (e.g. a FontCollection's): asked
// for a font when none of the chain has a code point, its answer is
// appended to the chain, so the chain grows while text is resolved (up to
// max_fallback_fonts; indices already given out never change).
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

// Fonts a chain may grow with: an installed font for a code point no font
// of the chain has. The fonts it gives must outlive the chains it serves.
class LUCID_API FallbackSource {
public:
    virtual ~FallbackSource() = default;
    // A font whose cmap has `code_point`, or nullptr when it knows none.
    virtual const Font* font_for(char32_t code_point) = 0;
};

struct FallbackGlyph {
    std::uint8_t font = 0;         // index into the chain; 0 for .notdef
    GlyphId glyph = 0;             // 0: no font of the chain has the code point
    std::int32_t advance_units = 0;  // hmtx advance, in that font's units
};

class LUCID_API FontFallback {
public:
    // `fonts`: 1 to max_fallback_fonts non-null fonts, primary first.
    // `source` (optional, must outlive the chain): see set_source().
    static Result<FontFallback> create(std::vector<const Font*> fonts, FallbackSource* source = nullptr);

    // The source resolve() asks for code points no font of the chain has;
    // nullptr for none. Setting it forgets the cached answers (a .notdef
    // may now have a font); the fonts it added stay in the chain.
    void set_source(FallbackSource* source);
    FallbackSource* source() const { return source_; }

    std::size_t size() const { return fonts_.size(); }
    const Font& font(std::size_t index) const { return *fonts_[index]; }
    const Font& primary() const { return *fonts_[0]; }

    // The fallback rule over the chain as it is, uncached (const, thread
    // safe); it never asks the source.
    FallbackGlyph find(char32_t code_point) const;

    // find()'s answer, or when it is .notdef the source's font, appended to
    // the chain; from the cache after the first call.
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

    FontFallback(std::vector<const Font*> fonts, FallbackSource* source);
    FallbackGlyph resolve_slow(char32_t code_point);
    FallbackGlyph from_source(char32_t code_point, FallbackGlyph missing);

    std::vector<const Font*> fonts_;
    FallbackSource* source_ = nullptr;
    std::vector<std::unique_ptr<Page>> pages_;  // code point >> 8 -> its page, made on first use
};

}  // namespace lucid
