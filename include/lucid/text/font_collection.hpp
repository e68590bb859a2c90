// FontCollection: the installed fonts, found through fontconfig. Fonts are
// asked for by family, weight and slant (find), the system's UI font
// (default_ui_font), or by a code point to cover (font_for), which makes
// the collection a FallbackSource: a chain built by fallback() grows with
// an installed font for each script its fonts lack.
//
// Fonts are loaded on first use, each file and face once, and are owned by
// the collection: they stay valid, at the same address, until it is
// destroyed, moves included. A font that fails to load (a corrupt file, a
// format Lucid does not read) is skipped for the next candidate.
//
// Answers are cached (fontconfig's matching costs milliseconds), so a
// collection is not thread safe, like FontFallback: give each thread its
// own, or guard it.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <memory>
#include <string>

#include <lucid/text/error.hpp>
#include <lucid/text/font.hpp>
#include <lucid/text/font_fallback.hpp>

namespace lucid {

enum class FontSlant : std::uint8_t { upright, italic, oblique };

struct FontQuery {
    // An installed family ("DejaVu Sans"), or a generic family fontconfig
    // maps to one: sans-serif, serif, monospace, system-ui, cursive,
    // fantasy, emoji, math.
    std::string family;
    int weight = 400;  // CSS weight, 1 to 1000: 400 regular, 700 bold
    FontSlant slant = FontSlant::upright;
};

class LUCID_API FontCollection {
public:
    // Loads the system's fontconfig configuration and font list (a
    // configuration of the collection's own: the process-wide one is left
    // alone).
    static Result<FontCollection> create();

    FontCollection(FontCollection&&) noexcept;
    FontCollection& operator=(FontCollection&&) noexcept;
    ~FontCollection();

    // The face of `query.family` nearest its weight and slant. An error
    // names the family when no installed font Lucid can read has it (a
    // fontconfig substitute of another family is not taken, but for the
    // generic families), or when the query is malformed.
    Result<const Font*> find(const FontQuery& query);

    // The system's UI font: fontconfig's choice for system-ui.
    Result<const Font*> default_ui_font();

    // An installed font whose cmap has `code_point` (fontconfig's preferred
    // one, or one found for an earlier code point); nullptr when none has
    // it, and for controls, joiners and variation selectors, which draw
    // nothing. Cached per code point.
    const Font* font_for(char32_t code_point);

    // The collection as a FallbackSource (font_for), for FontFallback. It
    // stays valid when the collection is moved.
    FallbackSource& fallback_source();

    // The chain [find(primary)] with this collection as its source.
    Result<FontFallback> fallback(const FontQuery& primary);

    // How many fonts the collection has loaded so far.
    std::size_t loaded_font_count() const;

private:
    class State;
    explicit FontCollection(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

}  // namespace lucid
