// One headless text rendering: font, size, text and settings in; the exact
// framebuffer pixels and the frame's counters out. lucid-render is a thin
// command line over this, and the golden and accuracy tests call it directly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/png_io.hpp>
#include <lucid/gfx/renderer.hpp>

namespace lucid {

inline constexpr int render_margin_px = 8;
inline constexpr int max_render_side_px = 16384;

struct TextRenderJob {
    // Primary first; the rest are fallbacks. Each a font file or, when it is
    // none (no folder, no font file extension, no such file), a family name
    // found through fontconfig (FontCollection).
    std::vector<std::string> font_paths;
    int face_index = 0;             // of each font file
    double size_px = 16;
    std::string text;               // UTF-8, must be valid; newlines break lines
    std::optional<double> wrap;     // wrap width in px (also the alignment box)
    TextAlign align = TextAlign::start;  // start: right for a right-to-left paragraph
    Shaping shaping = Shaping::automatic;
    double x = render_margin_px;    // pen position of the first glyph origin
    std::optional<double> y;        // baseline from the top; default: margin + ascent
    std::optional<int> width, height;  // default: text box plus margin
    Rgba8 foreground{0, 0, 0, 255};
    Rgba8 background{255, 255, 255, 255};
    bool kerning = true;
    TextStyle style;                // colour is taken from foreground
    BlendSpace blend = BlendSpace::perceptual;
    TextTarget target{};            // the display's stripe order (--subpixel-order); see target_over
};

struct TextRenderOutput {
    ImageRgba8 image;
    FrameStats stats;
    int atlas_width = 0, atlas_height = 0;
    std::size_t glyphs_cached = 0;
    std::vector<std::string> warnings;  // the fonts' (Font::warnings): what was drawn clipped or replaced
};

Result<TextRenderOutput> render_text_job(const TextRenderJob& job);

// The target text is drawn for over `background`: one that is not opaque
// leaves transparent pixels under the text, so it is drawn grayscale
// (lucid/gfx/subpixel_order.hpp). Both the text and the scene path use it.
TextTarget target_over(TextTarget target, Rgba8 background);

}  // namespace lucid
