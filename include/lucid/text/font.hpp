// text/: fonts, UTF-8, glyph rasterization with the LCD filter, the glyph
// atlas and cache, kerning and line layout. CPU only, no GL.
//
// Font: a validated TrueType/OpenType face with its metrics, cmap, advances
// and kerning. Sizes are the em square in pixels, as in CSS; fractional
// sizes are allowed.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <lucid/text/error.hpp>

struct stbtt_fontinfo;

namespace lucid {

class KerningTable;
class ShapingFace;

using GlyphId = std::uint32_t;  // 0 is .notdef

struct FontMetrics {        // all in font units
    int units_per_em = 0;
    int ascent = 0;         // above the baseline, positive
    int descent = 0;        // below the baseline, negative
    int line_gap = 0;
};

// Limits on sizes accepted anywhere in Lucid (pixels per em).
inline constexpr double min_font_size_px = 0.25;
inline constexpr double max_font_size_px = 1024.0;

// Checks a font size: finite and within [min_font_size_px, max_font_size_px].
LUCID_API Status check_font_size(double size_px);

// What Lucid drew differently from what a font's data asked for, because
// drawing it as asked would stall or fail (docs/ARCHITECTURE.md, "Hostile
// fonts"). Each kind is reported once per font, by the first glyph it happens to.
enum class FontWarning : std::uint8_t {
    glyph_clipped,   // an outline reaching past max_glyph_reach_em or max_glyph_bitmap_px: drawn clipped
    glyph_replaced,  // a glyph no atlas page or frame's raster budget can hold: drawn as a missing-glyph box, or skipped
    glyph_damaged,   // an outline that failed validation: drawn empty
};

class LUCID_API Font {
public:
    // Loads face `face_index` of a file (TrueType, OpenType/CFF, or a .ttc).
    static Result<Font> load_file(const std::string& path, int face_index = 0);
    // Takes ownership of the bytes; `name` is used in messages.
    static Result<Font> load_memory(std::vector<std::uint8_t> bytes, int face_index = 0,
                                    std::string name = "font in memory");

    Font(Font&&) noexcept;
    Font& operator=(Font&&) noexcept;
    ~Font();

    const std::string& name() const;
    std::uint32_t id() const;           // unique per loaded font, for cache keys
    const FontMetrics& metrics() const;
    std::uint32_t glyph_count() const;

    // Pixels per font unit at `size_px` pixels per em.
    double scale_for_size(double size_px) const;

    GlyphId glyph_for(char32_t code_point) const;   // 0 when the font lacks it (or its cmap gives an id past the glyphs)
    int advance_units(GlyphId glyph) const;          // hmtx advance width, 0 to 65535
    int kerning_units(GlyphId left, GlyphId right) const;  // kern/GPOS pair adjustment to the advance
    const KerningTable& kerning() const;             // all of it (lucid/text/kerning.hpp), built at load
    bool glyph_is_damaged(GlyphId glyph) const;      // outline skipped by validation

    // The warnings given so far, oldest first: one sentence each, naming the
    // font, the glyph and what was drawn instead. Programs show them to
    // people (lucid-render prints them); a frame never fails because of them.
    std::vector<std::string> warnings() const;
    // Records `message` as this font's warning of `kind` unless it has one of
    // that kind already; true when recorded. For the rasterizer and the
    // glyph cache; thread-safe, like every const call.
    bool warn_once(FontWarning kind, std::string message) const;

    // For the rasterizer: the stb_truetype view of this face.
    const stbtt_fontinfo& stb_info() const;
    std::span<const std::uint8_t> bytes() const;
    // For layout: the font's HarfBuzz face (text/shaping_face.hpp), made on
    // the first call; thread-safe.
    const ShapingFace& shaping_face() const;

private:
    struct Impl;
    explicit Font(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace lucid
