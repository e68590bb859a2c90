// The shaping tests' oracle: HarfBuzz itself, opened separately on the
// font file (it shares nothing with Lucid's ShapingFace), shaping a whole
// string with the segment properties it guesses. Positions in px, pen plus
// offset, from the first glyph's pen, baseline 0, y down.
#pragma once

#include <hb.h>

#include <string>
#include <vector>

#include <lucid/text/font.hpp>

namespace lucid::test {

struct OracleGlyph {
    GlyphId glyph;
    double x, y;  // px: pen plus offset, baseline 0, y down
};

// hb_shape on the whole string with the segment properties HarfBuzz guesses.
inline std::vector<OracleGlyph> oracle(const std::string& path, const std::string& text, double size) {
    hb_blob_t* blob = hb_blob_create_from_file(path.c_str());
    hb_face_t* face = hb_face_create(blob, 0);
    hb_font_t* font = hb_font_create(face);
    const unsigned upem = hb_face_get_upem(face);
    hb_font_set_scale(font, static_cast<int>(upem), static_cast<int>(upem));
    hb_buffer_t* buffer = hb_buffer_create();
    hb_buffer_add_utf8(buffer, text.data(), static_cast<int>(text.size()), 0, -1);
    hb_buffer_set_flags(buffer, static_cast<hb_buffer_flags_t>(HB_BUFFER_FLAG_BOT | HB_BUFFER_FLAG_EOT));
    hb_buffer_guess_segment_properties(buffer);
    hb_shape(font, buffer, nullptr, 0);
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer, &count);
    const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buffer, &count);
    const double scale = size / upem;
    std::vector<OracleGlyph> out;
    long long pen = 0;
    for (unsigned i = 0; i < count; ++i) {
        out.push_back({info[i].codepoint, (pen + pos[i].x_offset) * scale, -pos[i].y_offset * scale});
        pen += pos[i].x_advance;
    }
    hb_buffer_destroy(buffer);
    hb_font_destroy(font);
    hb_face_destroy(face);
    hb_blob_destroy(blob);
    return out;
}

}  // namespace lucid::test
