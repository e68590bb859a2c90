// Kerning on, in rendered pixels: a line laid out by Lucid and the same line
// placed at HarfBuzz's positions render to identical images.
#include <gtest/gtest.h>

#include <hb.h>

#include <string>

#include <lucid/gfx/draw_list.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>

using namespace lucid;

namespace {

constexpr const char* kerned_text = "AVATAR WAVE Type, To. Yo! LT P. F, V; r. y,";

// HarfBuzz's pen positions for `text` in font units, converted to pixels.
LineLayout shape_with_harfbuzz(const std::string& path, const Font& font, double size) {
    hb_blob_t* blob = hb_blob_create_from_file(path.c_str());
    hb_face_t* face = hb_face_create(blob, 0);
    hb_font_t* hb = hb_font_create(face);
    const int upem = static_cast<int>(hb_face_get_upem(face));
    hb_font_set_scale(hb, upem, upem);
    hb_buffer_t* buffer = hb_buffer_create();
    hb_buffer_add_utf8(buffer, kerned_text, -1, 0, -1);
    hb_buffer_guess_segment_properties(buffer);
    hb_feature_t no_ligatures{};
    hb_feature_from_string("-liga", -1, &no_ligatures);
    hb_shape(hb, buffer, &no_ligatures, 1);
    unsigned count = 0;
    hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer, &count);
    hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buffer, &count);
    LineLayout line;
    long long pen = 0;
    const double scale = font.scale_for_size(size);
    for (unsigned i = 0; i < count; ++i) {
        line.glyphs.push_back({info[i].codepoint, static_cast<double>(pen + pos[i].x_offset) * scale});
        pen += pos[i].x_advance;
    }
    line.advance = static_cast<double>(pen) * scale;
    hb_buffer_destroy(buffer);
    hb_font_destroy(hb);
    hb_face_destroy(face);
    hb_blob_destroy(blob);
    return line;
}

class KerningPixels : public test::GlTest {};

}  // namespace

TEST_F(KerningPixels, LucidsKerningRendersExactlyLikeHarfBuzzPositions) {
    for (const std::string& path : {test::dejavu_sans(), test::dejavu("DejaVuSerif.ttf"),
                                    test::liberation("LiberationSans-Regular.ttf"),
                                    test::liberation("LiberationSerif-Regular.ttf")}) {
        SCOPED_TRACE(path);
        const Font font = test::load_font(path);
        const double size = 17.5;
        auto lucid_line = layout_line(font, size, decode_utf8(kerned_text), {true});
        ASSERT_TRUE(lucid_line);
        const LineLayout hb_line = shape_with_harfbuzz(path, font, size);
        ASSERT_EQ(hb_line.glyphs.size(), lucid_line->glyphs.size());
        GlyphAtlas atlas;
        GlyphCache cache(atlas);
        DrawList ours, theirs;
        ASSERT_TRUE(ours.add_text(cache, font, size, *lucid_line, 6.3, 24, {}));
        ASSERT_TRUE(theirs.add_text(cache, font, size, hb_line, 6.3, 24, {}));
        const auto a = render(ours, atlas, 480, 32, {255, 255, 255, 255});
        const auto b = render(theirs, atlas, 480, 32, {255, 255, 255, 255});
        EXPECT_EQ(a, b);
        // And kerning matters here: without it the pixels differ.
        auto unkerned = layout_line(font, size, decode_utf8(kerned_text), {false});
        DrawList plain;
        ASSERT_TRUE(plain.add_text(cache, font, size, *unkerned, 6.3, 24, {}));
        EXPECT_NE(render(plain, atlas, 480, 32, {255, 255, 255, 255}), a);
    }
}
