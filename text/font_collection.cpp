#include <lucid/text/font_collection.hpp>

#include <algorithm>
#include <array>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fontconfig/fontconfig.h>

namespace lucid {

namespace {

struct ConfigDeleter {
    void operator()(FcConfig* c) const { FcConfigDestroy(c); }
};
struct PatternDeleter {
    void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
struct FontSetDeleter {
    void operator()(FcFontSet* s) const { FcFontSetDestroy(s); }
};
struct CharSetDeleter {
    void operator()(FcCharSet* c) const { FcCharSetDestroy(c); }
};
using PatternPtr = std::unique_ptr<FcPattern, PatternDeleter>;
using FontSetPtr = std::unique_ptr<FcFontSet, FontSetDeleter>;

// The names fontconfig's configuration maps to its preferred families.
constexpr std::array<std::string_view, 10> generic_families{
    "sans-serif", "serif", "monospace", "system-ui", "cursive", "fantasy", "emoji", "math", "sans", "mono"};

const FcChar8* fc_text(const std::string& s) { return reinterpret_cast<const FcChar8*>(s.c_str()); }

const char* string_of(FcPattern* pattern, const char* object, int n = 0) {
    FcChar8* s = nullptr;
    if (FcPatternGetString(pattern, object, n, &s) != FcResultMatch) return nullptr;
    return reinterpret_cast<const char*>(s);
}

bool same_family(const char* a, const std::string& b) {
    return FcStrCmpIgnoreCase(reinterpret_cast<const FcChar8*>(a), fc_text(b)) == 0;
}

bool is_generic(const std::string& family) {
    return std::any_of(generic_families.begin(), generic_families.end(),
                       [&](std::string_view g) { return same_family(std::string(g).c_str(), family); });
}

// A font may carry several family names (localized ones among them).
bool has_family(FcPattern* font, const std::string& family) {
    for (int i = 0; const char* f = string_of(font, FC_FAMILY, i); ++i)
        if (same_family(f, family)) return true;
    return false;
}

int slant_of(FontSlant slant) {
    switch (slant) {
        case FontSlant::italic: return FC_SLANT_ITALIC;
        case FontSlant::oblique: return FC_SLANT_OBLIQUE;
        case FontSlant::upright: break;
    }
    return FC_SLANT_ROMAN;
}

bool is_surrogate_or_beyond(char32_t cp) { return (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF; }

// Controls, joiners and variation selectors: some font lists each of them
// (U+200D is in Noto Sans Hanifi Rohingya), but a font found for one would
// draw nothing and take a place in a chain.
bool is_never_drawn(char32_t cp) {
    return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0x200C || cp == 0x200D ||
           (cp >= 0xFE00 && cp <= 0xFE0F) || (cp >= 0xE0100 && cp <= 0xE01EF);
}

}  // namespace

class FontCollection::State final : public FallbackSource {
public:
    explicit State(FcConfig* config) : config_(config) {}

    Result<const Font*> find(const FontQuery& query) {
        if (query.family.empty()) return make_error(ErrorCode::invalid_argument, "a font query needs a family name");
        if (query.weight < 1 || query.weight > 1000) {
            return make_error(ErrorCode::invalid_argument, "font weight " + std::to_string(query.weight) +
                                                               " is outside the CSS range 1..1000");
        }
        PatternPtr pattern(FcPatternCreate());
        if (!pattern || !FcPatternAddString(pattern.get(), FC_FAMILY, fc_text(query.family)) ||
            !FcPatternAddDouble(pattern.get(), FC_WEIGHT, FcWeightFromOpenTypeDouble(query.weight)) ||
            !FcPatternAddInteger(pattern.get(), FC_SLANT, slant_of(query.slant))) {
            return out_of_memory();
        }
        const FontSetPtr candidates = sorted(pattern.get());
        if (!candidates) return out_of_memory();
        // The family's own faces sort first (its binding is strong), nearest
        // style first; the first face of another family ends them.
        const bool generic = is_generic(query.family);
        const char* nearest = nullptr;    // that face's family
        std::optional<Error> unreadable;  // why the family's first face failed to load
        for (int i = 0; i < candidates->nfont; ++i) {
            FcPattern* candidate = candidates->fonts[i];
            if (!generic && !has_family(candidate, query.family)) {
                nearest = string_of(candidate, FC_FAMILY);
                break;
            }
            auto font = load(candidate);
            if (font) return font;
            if (!unreadable) unreadable = font.error();
        }
        if (unreadable) {
            return make_error(unreadable->code,
                              "no font of the family '" + query.family + "' could be loaded: " + unreadable->message);
        }
        return make_error(ErrorCode::file_not_found,
                          "no installed font has the family '" + query.family + "'" +
                              (nearest ? std::string(" (fontconfig's nearest is '") + nearest + "')" : std::string()));
    }

    const Font* font_for(char32_t code_point) override {
        if (is_surrogate_or_beyond(code_point) || is_never_drawn(code_point)) return nullptr;
        if (auto it = answers_.find(code_point); it != answers_.end()) return it->second;
        const Font* font = find_covering(code_point);
        answers_.emplace(code_point, font);
        return font;
    }

    std::size_t loaded_font_count() const { return fonts_.size(); }

private:
    static Error out_of_memory() {
        return make_error(ErrorCode::invalid_argument, "fontconfig could not build a font query (out of memory)");
    }

    // fontconfig's candidates for `pattern`, best first, after the
    // configuration's substitutions (aliases, default families, language).
    FontSetPtr sorted(FcPattern* pattern) {
        if (!FcConfigSubstitute(config_.get(), pattern, FcMatchPattern)) return nullptr;
        FcDefaultSubstitute(pattern);
        FcResult result = FcResultMatch;
        return FontSetPtr(FcFontSort(config_.get(), pattern, FcFalse, nullptr, &result));
    }

    // A font fontconfig listed, each file and face loaded once (a failure too).
    Result<const Font*> load(FcPattern* candidate) {
        const char* file = string_of(candidate, FC_FILE);
        if (file == nullptr) return make_error(ErrorCode::file_not_found, "fontconfig listed a font without a file");
        int index = 0;
        (void)FcPatternGetInteger(candidate, FC_INDEX, 0, &index);
        // The high bits name a variable font's instance; Lucid draws a
        // face's default outlines, so every instance is the one face.
        const int face = index & 0xFFFF;
        auto [it, is_new] = loaded_.try_emplace({file, face}, Error{});
        if (is_new) it->second = load_file(candidate, file, face);
        return it->second;
    }

    Result<const Font*> load_file(FcPattern* candidate, const std::string& file, int face) {
        // Type 1, PCF and other formats fontconfig lists but stb_truetype
        // does not read: refused without reading the file.
        const char* format = string_of(candidate, FC_FONTFORMAT);
        if (format && std::string_view(format) != "TrueType" && std::string_view(format) != "CFF") {
            return make_error(ErrorCode::corrupt_font, "'" + file + "' is a " + format +
                                                           " font; Lucid reads TrueType and OpenType fonts");
        }
        auto font = Font::load_file(file, face);
        if (!font) return font.error();
        return &fonts_.emplace_back(std::move(font).value());
    }

    // A font covering `code_point`: one found for an earlier code point if
    // it has it (one font per script, not per letter, and no fontconfig
    // query), else fontconfig's preferred installed font that loads and has it.
    const Font* find_covering(char32_t code_point) {
        for (const Font* f : covering_)
            if (f->glyph_for(code_point) != 0) return f;
        std::unique_ptr<FcCharSet, CharSetDeleter> wanted(FcCharSetCreate());
        PatternPtr pattern(FcPatternCreate());
        if (!wanted || !pattern || !FcCharSetAddChar(wanted.get(), code_point) ||
            !FcPatternAddCharSet(pattern.get(), FC_CHARSET, wanted.get())) {
            return nullptr;
        }
        const FontSetPtr candidates = sorted(pattern.get());
        if (!candidates) return nullptr;
        for (int i = 0; i < candidates->nfont; ++i) {
            FcPattern* candidate = candidates->fonts[i];
            FcCharSet* has = nullptr;
            if (FcPatternGetCharSet(candidate, FC_CHARSET, 0, &has) != FcResultMatch ||
                !FcCharSetHasChar(has, code_point)) {
                continue;
            }
            auto font = load(candidate);
            if (!font || (*font)->glyph_for(code_point) == 0) continue;  // unreadable, or its cmap disagrees
            covering_.push_back(*font);
            return *font;
        }
        return nullptr;
    }

    std::unique_ptr<FcConfig, ConfigDeleter> config_;
    std::deque<Font> fonts_;  // a deque: growing never moves a font
    std::map<std::pair<std::string, int>, Result<const Font*>> loaded_;  // (file, face) -> font or why not
    std::vector<const Font*> covering_;                    // font_for's fonts, first found first
    std::unordered_map<char32_t, const Font*> answers_;    // font_for's answers, nullptr included
};

Result<FontCollection> FontCollection::create() {
    FcConfig* config = FcInitLoadConfigAndFonts();
    if (config == nullptr) {
        return make_error(ErrorCode::file_unreadable, "fontconfig could not load its configuration and font list");
    }
    return FontCollection(std::make_unique<State>(config));
}

FontCollection::FontCollection(std::unique_ptr<State> state) : state_(std::move(state)) {}
FontCollection::FontCollection(FontCollection&&) noexcept = default;
FontCollection& FontCollection::operator=(FontCollection&&) noexcept = default;
FontCollection::~FontCollection() = default;

Result<const Font*> FontCollection::find(const FontQuery& query) { return state_->find(query); }

Result<const Font*> FontCollection::default_ui_font() { return state_->find({"system-ui"}); }

const Font* FontCollection::font_for(char32_t code_point) { return state_->font_for(code_point); }

FallbackSource& FontCollection::fallback_source() { return *state_; }

Result<FontFallback> FontCollection::fallback(const FontQuery& primary) {
    auto font = find(primary);
    if (!font) return font.error();
    return FontFallback::create({*font}, state_.get());
}

std::size_t FontCollection::loaded_font_count() const { return state_->loaded_font_count(); }

}  // namespace lucid
