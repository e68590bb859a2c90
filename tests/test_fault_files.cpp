// Issue #17: a font or image file that vanishes or is truncated between two
// frames. Lucid reads font and PNG files whole into memory when they are
// loaded (Font::load_file, read_png; nothing is memory-mapped or read again
// later), so what was loaded keeps drawing, glyphs first needed after the
// file changed included, and loading the changed file again is an error
// naming the file and what is wrong with it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <lucid/gfx/image_atlas.hpp>
#include <lucid/gfx/png_io.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/glyph_raster.hpp>

#include "support/atlas_read_back.hpp"
#include "support/test_fonts.hpp"

namespace lucid {
namespace {

namespace fs = std::filesystem;

class FaultFiles : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override {
        dir = fs::temp_directory_path() / ("lucid_fault_files_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        ASSERT_TRUE(fs::create_directories(dir));
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    std::string copy_of(const std::string& source, const char* name) {
        const fs::path to = dir / name;
        fs::copy_file(source, to, fs::copy_options::overwrite_existing);
        return to.string();
    }
    // Truncates in place (the same inode, as another program rewriting it would).
    static void truncate_to(const std::string& path, std::uintmax_t size) { fs::resize_file(path, size); }
};

// Looks up every code point's glyph through the cache (a frame's text) and
// checks the atlas holds exactly what the reference font rasterizes.
void expect_glyphs_drawn(GlyphCache& cache, const Font& font, const Font& reference, std::u32string_view text) {
    for (char32_t c : text) {
        const GlyphId g = font.glyph_for(c);
        ASSERT_NE(g, 0u) << static_cast<std::uint32_t>(c);
        auto cached = cache.get_or_insert(font, g, 18);
        ASSERT_TRUE(cached) << cached.error().message;
        auto want = rasterize_glyph(reference, reference.glyph_for(c), 18);
        ASSERT_TRUE(want);
        EXPECT_EQ(test::read_back(cache.atlas(), cached->rect), want->rgb) << static_cast<std::uint32_t>(c);
    }
}

TEST_F(FaultFiles, AFontFileThatVanishesKeepsDrawingAndFailsToLoadAgain) {
    const Font reference = test::load_font(test::dejavu_sans());
    const std::string path = copy_of(test::dejavu_sans(), "vanishing.ttf");
    auto font = Font::load_file(path);
    ASSERT_TRUE(font) << font.error().message;
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    cache.begin_frame();
    expect_glyphs_drawn(cache, *font, reference, U"Frame one");

    ASSERT_TRUE(fs::remove(path));
    cache.begin_frame();
    expect_glyphs_drawn(cache, *font, reference, U"Frame two: new glyphs QZ%&");  // rasterized after the file went
    EXPECT_TRUE(font->warnings().empty());

    auto again = Font::load_file(path);
    ASSERT_FALSE(again);
    EXPECT_EQ(again.error().code, ErrorCode::file_not_found);
    EXPECT_EQ(again.error().message, "font file '" + path + "' does not exist");
}

TEST_F(FaultFiles, AFontFileTruncatedInPlaceKeepsDrawingAndIsCorruptWhenLoadedAgain) {
    const Font reference = test::load_font(test::dejavu_sans());
    const std::string path = copy_of(test::dejavu_sans(), "truncated.ttf");
    auto font = Font::load_file(path);
    ASSERT_TRUE(font) << font.error().message;
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    cache.begin_frame();
    expect_glyphs_drawn(cache, *font, reference, U"Frame one");

    // Cut to half, then to a few bytes, then emptied: each a later frame.
    for (std::uintmax_t size : {fs::file_size(path) / 2, std::uintmax_t{12}, std::uintmax_t{0}}) {
        truncate_to(path, size);
        cache.begin_frame();
        expect_glyphs_drawn(cache, *font, reference, U"Later: new glyphs QZ%&@#");
        auto again = Font::load_file(path);
        ASSERT_FALSE(again) << size;
        EXPECT_EQ(again.error().code, ErrorCode::corrupt_font) << size;
        EXPECT_EQ(again.error().message.find("'" + path + "': "), 0u) << again.error().message;
    }
    // Overwritten in place by something else entirely.
    { std::ofstream(path, std::ios::binary | std::ios::trunc) << "not a font at all"; }
    cache.begin_frame();
    expect_glyphs_drawn(cache, *font, reference, U"0123456789");
    EXPECT_EQ(Font::load_file(path).error().code, ErrorCode::corrupt_font);
}

ImageRgba8 checker(int w, int h) {
    ImageRgba8 image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * w + x) * 4];
            const bool on = ((x / 4) + (y / 4)) % 2 == 0;
            p[0] = on ? 230 : 10;
            p[1] = static_cast<std::uint8_t>(x * 7);
            p[2] = static_cast<std::uint8_t>(y * 5);
            p[3] = on ? 255 : 128;
        }
    }
    return image;
}

std::vector<std::uint8_t> atlas_texels(const ImageAtlas& atlas, const AtlasRect& r) {
    std::vector<std::uint8_t> out;
    for (int y = r.y; y < r.y + r.height; ++y) {
        const auto row = atlas.pixels().begin() + (static_cast<std::ptrdiff_t>(y) * atlas.width() + r.x) * 4;
        out.insert(out.end(), row, row + r.width * 4);
    }
    return out;
}

TEST_F(FaultFiles, AnImageFileThatVanishesOrIsTruncatedKeepsItsAtlasEntry) {
    const ImageRgba8 original = checker(24, 20);
    const std::string path = (dir / "icon.png").string();
    ASSERT_TRUE(write_png(path, original));
    auto image = read_png(path);
    ASSERT_TRUE(image) << image.error().message;
    ASSERT_EQ(image->pixels, original.pixels);
    ImageAtlas atlas(64, 64);
    auto entry = atlas.insert(image->width, image->height, image->pixels);
    ASSERT_TRUE(entry) << entry.error().message;

    const std::uintmax_t size = fs::file_size(path);
    for (std::uintmax_t cut : {size * 3 / 4, size / 2, std::uintmax_t{8}, std::uintmax_t{0}}) {
        truncate_to(path, cut);
        EXPECT_EQ(atlas_texels(atlas, entry->rect), original.pixels) << cut;  // the entry is in memory
        auto again = read_png(path);
        ASSERT_FALSE(again) << cut;
        EXPECT_EQ(again.error().code, ErrorCode::file_unreadable) << cut;
        EXPECT_EQ(again.error().message.find("'" + path + "' is not a readable PNG ("), 0u) << again.error().message;
    }
    ASSERT_TRUE(fs::remove(path));
    EXPECT_EQ(atlas_texels(atlas, entry->rect), original.pixels);
    auto gone = read_png(path);
    ASSERT_FALSE(gone);
    EXPECT_EQ(gone.error().code, ErrorCode::file_not_found);
    EXPECT_EQ(gone.error().message, "cannot open '" + path + "'");
    // The atlas takes new images as before.
    EXPECT_TRUE(atlas.insert(original.width, original.height, original.pixels));
}

}  // namespace
}  // namespace lucid
