#include <lucid/text/font.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <system_error>
#include <filesystem>

#include "text/shaping_face.hpp"
#include "text/stb_truetype.hpp"

#include <lucid/text/font_validation.hpp>
#include <lucid/text/kerning.hpp>

namespace lucid {

struct Font::Impl {
    std::vector<std::uint8_t> bytes;
    std::string name;
    std::uint32_t id = 0;
    stbtt_fontinfo info{};
    FontMetrics metrics;
    std::vector<std::uint32_t> bad_glyphs;  // sorted
    KerningTable kerning;
    // Written while glyphs are drawn from a const Font, so behind a lock.
    std::mutex warnings_lock;
    std::vector<std::string> warnings;
    std::vector<FontWarning> warned;  // the kinds already given
    int face_index = 0;
    // Made on first use: most fonts of a program never need shaping.
    std::once_flag shaping_once;
    std::unique_ptr<ShapingFace> shaping;
};

namespace {

std::atomic<std::uint32_t> next_font_id{1};

std::uint16_t read_u16(std::span<const std::uint8_t> b, std::size_t at) {
    return static_cast<std::uint16_t>((b[at] << 8) | b[at + 1]);
}

}  // namespace

Status check_font_size(double size_px) {
    if (!std::isfinite(size_px)) {
        return make_error(ErrorCode::invalid_argument, "font size must be a finite number");
    }
    if (size_px < min_font_size_px || size_px > max_font_size_px) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "font size %g px is outside the supported range [%g, %g] px",
                      size_px, min_font_size_px, max_font_size_px);
        return make_error(ErrorCode::invalid_argument, buf);
    }
    return Ok{};
}

Result<Font> Font::load_file(const std::string& path, int face_index) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        return make_error(ErrorCode::file_not_found, "font file '" + path + "' does not exist");
    }
    if (std::filesystem::is_directory(path, ec)) {
        return make_error(ErrorCode::file_unreadable, "font path '" + path + "' is a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return make_error(ErrorCode::file_unreadable, "font file '" + path + "' cannot be opened");
    }
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        return make_error(ErrorCode::file_unreadable, "font file '" + path + "' could not be read");
    }
    return load_memory(std::move(bytes), face_index, path);
}

Result<Font> Font::load_memory(std::vector<std::uint8_t> bytes, int face_index, std::string name) {
    auto validation = validate_font(bytes, face_index);
    if (!validation) {
        return make_error(ErrorCode::corrupt_font, "'" + name + "': " + validation.error().message);
    }
    auto impl = std::make_unique<Impl>();
    impl->bytes = std::move(bytes);
    impl->name = std::move(name);
    impl->id = next_font_id.fetch_add(1);
    impl->face_index = face_index;
    impl->bad_glyphs = std::move(validation->bad_glyphs);
    const int offset = static_cast<int>(validation->face_offset);
    if (!stbtt_InitFont(&impl->info, impl->bytes.data(), offset)) {
        return make_error(ErrorCode::corrupt_font,
                          "'" + impl->name + "': stb_truetype rejected the font's tables");
    }
    FontMetrics& m = impl->metrics;
    stbtt_GetFontVMetrics(&impl->info, &m.ascent, &m.descent, &m.line_gap);
    // unitsPerEm is at offset 18 of 'head'; validation guaranteed the table.
    m.units_per_em = read_u16(impl->bytes, static_cast<std::size_t>(impl->info.head) + 18);
    // Built once here so layout never searches tables; damaged kerning
    // rejects the font, like any other table validation rejects.
    auto kerning = KerningTable::build(impl->bytes, validation->face_offset,
                                       static_cast<std::uint32_t>(impl->info.numGlyphs));
    if (!kerning) return make_error(ErrorCode::corrupt_font, "'" + impl->name + "': " + kerning.error().message);
    impl->kerning = std::move(kerning).value();
    return Font(std::move(impl));
}

Font::Font(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;
Font::~Font() = default;

const std::string& Font::name() const { return impl_->name; }
std::uint32_t Font::id() const { return impl_->id; }
const FontMetrics& Font::metrics() const { return impl_->metrics; }
std::uint32_t Font::glyph_count() const { return static_cast<std::uint32_t>(impl_->info.numGlyphs); }

double Font::scale_for_size(double size_px) const {
    return size_px / static_cast<double>(impl_->metrics.units_per_em);
}

GlyphId Font::glyph_for(char32_t code_point) const {
    if (code_point > 0x10FFFF) return 0;
    // A cmap may map a code point past maxp.numGlyphs; such an id has no
    // advance, no outline, and the rasterizer refuses it, so it is .notdef.
    const int glyph = stbtt_FindGlyphIndex(&impl_->info, static_cast<int>(code_point));
    return glyph > 0 && glyph < impl_->info.numGlyphs ? static_cast<GlyphId>(glyph) : 0;
}

int Font::advance_units(GlyphId glyph) const {
    if (glyph >= glyph_count()) return 0;
    int advance = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&impl_->info, static_cast<int>(glyph), &advance, &lsb);
    // hmtx advances are unsigned 16-bit; stb reads them signed, which made
    // one of 32768 units or more negative (the pen went back).
    return static_cast<std::uint16_t>(advance);
}

int Font::kerning_units(GlyphId left, GlyphId right) const {
    return impl_->kerning.lookup(left, right).advance;
}

const KerningTable& Font::kerning() const { return impl_->kerning; }

bool Font::glyph_is_damaged(GlyphId glyph) const {
    return std::binary_search(impl_->bad_glyphs.begin(), impl_->bad_glyphs.end(), glyph);
}

std::vector<std::string> Font::warnings() const {
    const std::lock_guard lock(impl_->warnings_lock);
    return impl_->warnings;
}

bool Font::warn_once(FontWarning kind, std::string message) const {
    const std::lock_guard lock(impl_->warnings_lock);
    if (std::find(impl_->warned.begin(), impl_->warned.end(), kind) != impl_->warned.end()) return false;
    impl_->warned.push_back(kind);
    impl_->warnings.push_back(std::move(message));
    return true;
}

const stbtt_fontinfo& Font::stb_info() const { return impl_->info; }
std::span<const std::uint8_t> Font::bytes() const { return impl_->bytes; }

const ShapingFace& Font::shaping_face() const {
    std::call_once(impl_->shaping_once, [this] {
        impl_->shaping = std::make_unique<ShapingFace>(impl_->bytes, impl_->face_index, glyph_count());
    });
    return *impl_->shaping;
}

}  // namespace lucid
