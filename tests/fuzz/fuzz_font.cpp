// The font loader's fuzz entry point: any bytes are a font file. A font that
// loads must keep everything the rest of Lucid relies on, and its work must
// stay small (docs/RELIABILITY.md, "Fuzzing"). The whole input is the font;
// its last four bytes also choose a size, a raster mode, a glyph and a code
// point, so libFuzzer can steer those without breaking the font's tables.
//
// Checked on a font that loads: metrics in range, below 16 KB
// validate_font agrees and kerning rebuilt from the bytes is the same
// table, cmap answers inside the font, a line laid out is finite and its pen the sum of advances and
// kerning (monotone without kerning), multi-line layout finite, bitmaps
// within max_glyph_reach_em and max_glyph_bitmap_px with empty padding
// columns, the glyph cache's atlas holding exactly the rasterized pixels,
// and at most one warning of each kind.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <lucid/text/font.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/font_validation.hpp>
#include <lucid/text/glyph_atlas.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/glyph_halo.hpp>
#include <lucid/text/glyph_raster.hpp>
#include <lucid/text/kerning.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/text_layout.hpp>

#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace lucid;

// Larger inputs are ignored: a font's validation and kerning are linear in
// its size (an 82 KB CFF font costs ~9 ms here), and libFuzzer's speed comes
// from small inputs. tools/dev.sh passes the same -max_len.
constexpr std::size_t max_font_bytes = 1 << 16;
// Below this size the font is validated again and its kerning rebuilt from
// the bytes, as cross-checks of the load. Above it (the mutants of the two
// Debian fonts, 21 and 30 KB) validation is the load's alone: run a second
// time, it was 19% of the target's time (perf, 20,000 runs over the seeds).
constexpr std::size_t max_cross_check_bytes = 1 << 14;

// Small sizes keep a hostile glyph's bitmap small: it is bounded by
// 2 * max_glyph_reach_em ems a side, 152 px at 9.5 px, and its cost grows
// with the square of the size. Rasterization was 46% of the target's time
// with sizes up to 12 px (a mutant of the far-reaching .notdef seed cost
// 50-60 ms); max_glyph_bitmap_px (4095) is far beyond any size here either
// way. 1/64 px multiples, as the cache keys them.
constexpr double sizes_px[] = {7, 9.5, 5.25, 8.75, 4.015625, 8, 6.5, 3.5};

void check_bitmap(const GlyphBitmap& b, double size_px, RasterMode mode) {
    LUCID_REQUIRE(b.width >= 0 && b.height >= 0);
    LUCID_REQUIRE(b.width <= max_glyph_bitmap_px && b.height <= max_glyph_bitmap_px);
    LUCID_REQUIRE(b.rgb.size() == static_cast<std::size_t>(b.width) * b.height * 3);
    if (b.empty()) return;
    // The outline is kept within max_glyph_reach_em of the origin; the box
    // adds the padding, whole-pixel rounding and the shift (< 1 px).
    const double reach = std::ceil(max_glyph_reach_em * size_px);
    LUCID_REQUIRE(b.left >= -reach - glyph_pad_left_px - 1);
    LUCID_REQUIRE(b.left + b.width <= reach + glyph_pad_right_px + 2);
    LUCID_REQUIRE(b.top >= -reach - 1);
    LUCID_REQUIRE(b.top + b.height <= reach + 1);
    LUCID_REQUIRE(b.width >= glyph_pad_left_px + glyph_pad_right_px);
    // The outer padding columns stay empty: the shader's shift reads them as zero.
    (void)mode;
    for (int y = 0; y < b.height; ++y) {
        const std::uint8_t* row = b.rgb.data() + static_cast<std::size_t>(y) * b.width * 3;
        for (int c = 0; c < 3; ++c) {
            LUCID_REQUIRE(row[c] == 0);
            LUCID_REQUIRE(row[(b.width - 1) * 3 + c] == 0);
        }
    }
}

void check_line(const Font& font, const LineLayout& line, std::u32string_view text, double size_px, bool kerning) {
    LUCID_REQUIRE(line.glyphs.size() == text.size());
    LUCID_REQUIRE(std::isfinite(line.advance) && std::isfinite(line.ascent) && std::isfinite(line.descent) &&
                  std::isfinite(line.line_gap));
    const double scale = font.scale_for_size(size_px);
    long long pen = 0;
    for (std::size_t i = 0; i < line.glyphs.size(); ++i) {
        const PositionedGlyph& g = line.glyphs[i];
        LUCID_REQUIRE(g.glyph < font.glyph_count());
        if (kerning && i > 0) pen += font.kerning_units(line.glyphs[i - 1].glyph, g.glyph);
        LUCID_REQUIRE(std::isfinite(g.x));
        LUCID_REQUIRE(std::fabs(g.x - static_cast<double>(pen) * scale) <= 1e-9 * (1 + std::fabs(g.x)));
        if (!kerning && i > 0) LUCID_REQUIRE(g.x >= line.glyphs[i - 1].x);
        const int advance = font.advance_units(g.glyph);
        LUCID_REQUIRE(advance >= 0 && advance <= 0xFFFF);
        pen += advance;
    }
    LUCID_REQUIRE(std::fabs(line.advance - static_cast<double>(pen) * scale) <= 1e-9 * (1 + std::fabs(line.advance)));
}

void check_font(const Font& font, std::span<const std::uint8_t> bytes, fuzz::Bytes& options) {
    const FontMetrics& m = font.metrics();
    LUCID_REQUIRE(m.units_per_em >= 16 && m.units_per_em <= 16384);
    LUCID_REQUIRE(font.glyph_count() >= 1 && font.glyph_count() <= 0xFFFF);
    LUCID_REQUIRE(std::isfinite(font.scale_for_size(12)) && font.scale_for_size(12) > 0);

    const std::uint8_t size_pick = options.u8(), mode_pick = options.u8();
    const std::uint16_t glyph_pick = options.u16();
    const double size_px = sizes_px[size_pick % std::size(sizes_px)];
    const char32_t chosen = 0x20 + (size_pick >> 3) * 0x3F + glyph_pick % 0x60;

    // Validation agrees with the load; kerning built again from the bytes
    // is the table the font holds.
    const KerningTable& kerning = font.kerning();
    LUCID_REQUIRE(kerning.memory_bytes() >= kerning.pair_count() * 2 * 12);
    if (bytes.size() <= max_cross_check_bytes) {
        auto validation = validate_font(bytes, 0);
        LUCID_REQUIRE(validation.ok());
        for (std::size_t i = 0; i < validation->bad_glyphs.size(); ++i) {
            LUCID_REQUIRE(validation->bad_glyphs[i] < font.glyph_count());
            if (i > 0) LUCID_REQUIRE(validation->bad_glyphs[i - 1] < validation->bad_glyphs[i]);
            LUCID_REQUIRE(font.glyph_is_damaged(validation->bad_glyphs[i]));
        }
        auto rebuilt = KerningTable::build(bytes, validation->face_offset, font.glyph_count());
        LUCID_REQUIRE(rebuilt.ok());
        LUCID_REQUIRE(rebuilt->pair_count() == kerning.pair_count() && rebuilt->source() == kerning.source());
    }

    // A short line, with and without kerning.
    std::u32string text = U"AVATAR To, Wä fi 1/2 ";
    text += chosen;
    text += U"\u2026\uFFFD";
    for (char32_t c : text) LUCID_REQUIRE(font.glyph_for(c) < font.glyph_count());
    for (bool kern : {true, false}) {
        auto line = layout_line(font, size_px, text, {.kerning = kern});
        LUCID_REQUIRE(line.ok());
        check_line(font, *line, text, size_px, kern);
        for (std::size_t i = 1; i < line->glyphs.size(); ++i) {
            const PairKerning k = kerning.lookup(line->glyphs[i - 1].glyph, line->glyphs[i].glyph);
            LUCID_REQUIRE(k.advance == font.kerning_units(line->glyphs[i - 1].glyph, line->glyphs[i].glyph));
        }
    }

    // Wrapped, tabbed, truncated layout over this font's own metrics.
    auto chain = FontFallback::create({&font});
    LUCID_REQUIRE(chain.ok());
    TextLayoutOptions lo;
    lo.max_width = 40 + (mode_pick >> 2);
    lo.max_lines = 3;
    lo.ellipsis = true;
    auto layout = layout_text(*chain, "AVA To,\tWa\xC3\xA4g fi-fl\nx\xE2\x80\xA6 Tab\tQ", size_px, lo);
    LUCID_REQUIRE(layout.ok());
    LUCID_REQUIRE(!layout->lines.empty() && layout->lines.size() <= 3);
    LUCID_REQUIRE(std::isfinite(layout->width) && std::isfinite(layout->height) && layout->line_height >= 0);
    for (const TextGlyph& g : layout->glyphs) {
        LUCID_REQUIRE(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.advance));
        LUCID_REQUIRE(g.glyph < font.glyph_count() && g.font == 0);
    }

    // A few glyphs through the rasterizer and the glyph cache.
    const auto mode = static_cast<RasterMode>(mode_pick % 4);
    const RasterSettings settings{.mode = mode};
    const GlyphId glyphs[] = {0, font.glyph_for(U'A'), font.glyph_for(chosen),
                              static_cast<GlyphId>(glyph_pick % font.glyph_count())};
    GlyphAtlas atlas(256, 64, 1024);
    GlyphCache cache(atlas);
    for (double size : {size_px, sizes_px[(size_pick + 3) % std::size(sizes_px)]}) {
        for (GlyphId g : glyphs) {
            cache.begin_frame();  // every glyph may be evicted for the next
            const std::uint64_t misses = cache.stats().misses;
            if (size != size_px) {  // the second size through the cache alone
                auto cached = cache.get_or_insert(font, g, size, settings);
                LUCID_REQUIRE(cached.ok());
                continue;
            }
            auto cached = cache.get_or_insert(font, g, size, settings);
            LUCID_REQUIRE(cached.ok());
            // The same glyph again, still cached: its bitmap was checked
            // (rasterizing it again cost up to 3 of the 6 rasterizations
            // of a font whose glyphs all map to .notdef).
            if (cache.stats().misses == misses) continue;
            auto bitmap = rasterize_glyph(font, g, size, settings);
            LUCID_REQUIRE(bitmap.ok());
            check_bitmap(*bitmap, size, mode);
            LUCID_REQUIRE(cached->empty() == bitmap->empty());
            if (cached->empty()) continue;
            const AtlasRect r = cached->rect;
            LUCID_REQUIRE(r.x + r.width <= atlas.width() && r.y + r.height <= atlas.height());
            LUCID_REQUIRE(r.width == bitmap->width && r.height == bitmap->height);
            LUCID_REQUIRE(cached->left == bitmap->left && cached->top == bitmap->top);
            const auto pixels = atlas.pixels();
            for (int y = 0; y < r.height; ++y) {
                const std::size_t row = (static_cast<std::size_t>(r.y + y) * atlas.width() + r.x) * 3;
                LUCID_REQUIRE(std::memcmp(pixels.data() + row, bitmap->rgb.data() + static_cast<std::size_t>(y) * r.width * 3,
                                          static_cast<std::size_t>(r.width) * 3) == 0);
            }
        }
    }
    auto again = cache.get_or_insert(font, glyphs[0], size_px, settings);
    LUCID_REQUIRE(again.ok() && cache.stats().hits >= 1);

    // For half the inputs, one halo (an outline or a soft shadow) of the
    // chosen glyph: the glyph's own entry grown by the margin, its last
    // column empty, and for a quarter its texels make_glyph_halo's (making
    // it again was half of the halo's cost, and halos a quarter of the
    // target's time when every input made one and checked it).
    if (glyph_pick & 4) {
        cache.begin_frame();
        const GlyphHalo halo{glyph_pick & 1 ? HaloShape::soft : HaloShape::outline, glyph_pick & 2 ? 2.0f : 1.25f};
        auto base = cache.get_or_insert(font, glyphs[2], size_px, settings);
        auto ringed = cache.get_or_insert(font, glyphs[2], size_px, settings, {}, halo);
        LUCID_REQUIRE(base.ok() && ringed.ok());
        if (!ringed->empty() && !ringed->deferred) {
            LUCID_REQUIRE(!base->empty());
            const int margin = glyph_halo_margin(halo);
            const AtlasRect r = ringed->rect;
            LUCID_REQUIRE(r.x + r.width <= atlas.width() && r.y + r.height <= atlas.height());
            LUCID_REQUIRE(r.width == base->rect.width + 2 * margin + 1 && r.height == base->rect.height + 2 * margin);
            LUCID_REQUIRE(ringed->left == base->left - margin && ringed->top == base->top - margin);
            const auto pixels = atlas.pixels();
            for (int y = 0; y < r.height; ++y) {
                const std::size_t last = (static_cast<std::size_t>(r.y + y) * atlas.width() + r.x + r.width - 1) * 3;
                LUCID_REQUIRE(pixels[last] == 0 && pixels[last + 1] == 0 && pixels[last + 2] == 0);
            }
            if (glyph_pick & 8) {
                const GlyphBitmap source{base->rect.width, base->rect.height, base->left, base->top,
                                         atlas.copy_rect(base->rect)};
                const GlyphBitmap expected = make_glyph_halo(source, halo);
                for (int y = 0; y < r.height; ++y) {
                    const std::size_t row = (static_cast<std::size_t>(r.y + y) * atlas.width() + r.x) * 3;
                    LUCID_REQUIRE(std::memcmp(pixels.data() + row, expected.rgb.data() + static_cast<std::size_t>(y) * r.width * 3,
                                              static_cast<std::size_t>(r.width) * 3) == 0);
                }
            }
        }
    }

    const auto warnings = font.warnings();
    LUCID_REQUIRE(warnings.size() <= 3);  // one per kind of FontWarning at most
    for (const std::string& w : warnings) LUCID_REQUIRE(!w.empty());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > max_font_bytes) return 0;
    std::vector<std::uint8_t> bytes(data, data + size);
    const std::size_t tail = size < 4 ? size : 4;
    fuzz::Bytes options(data + size - tail, tail);
    auto font = Font::load_memory(bytes, 0, "fuzzed font");
    if (!font) {
        LUCID_REQUIRE(!font.error().message.empty());
        LUCID_REQUIRE(font.error().code == ErrorCode::corrupt_font);
        return 0;
    }
    check_font(*font, bytes, options);
    return 0;
}
