#include "examples/showcase/comparison_scene.hpp"

#include <string>

#include <lucid/text/utf8.hpp>

namespace lucid::showcase {

namespace {

struct Theme {
    Rgba8 background, text, caption, rule;
};
constexpr Theme light{{250, 250, 246, 255}, {24, 24, 28, 255}, {110, 110, 120, 255}, {215, 215, 210, 255}};
constexpr Theme dark{{28, 30, 36, 255}, {232, 232, 226, 255}, {140, 145, 155, 255}, {52, 56, 64, 255}};

// One pipeline stage of the comparison: how the row's sample is rendered.
struct Stage {
    const char* caption;
    RasterMode raster;
    TextRender render;
    bool subpixel_positioning;
};
constexpr Stage stages[] = {
    {"Pixel resolution (grayscale, whole-pixel pen)", RasterMode::pixel, TextRender::grayscale, false},
    {"3x horizontal raster, one alpha per pixel", RasterMode::lcd_unfiltered, TextRender::single_alpha, false},
    {"+ FreeType LCD filter", RasterMode::lcd, TextRender::single_alpha, false},
    {"+ subpixel positioning (shift in the shader)", RasterMode::lcd, TextRender::single_alpha, true},
    {"+ dual-source blending: Lucid's default", RasterMode::lcd, TextRender::subpixel, true},
};

struct Adjustment {
    const char* caption;
    CoverageCurve curve;
    float value;
};
constexpr Adjustment adjustments[] = {
    {"linear -0.2 (thinner)", CoverageCurve::linear, -0.2f},
    {"none", CoverageCurve::linear, 0.0f},
    {"linear +0.2 (bolder)", CoverageCurve::linear, 0.2f},
    {"linear +0.4", CoverageCurve::linear, 0.4f},
    {"pow 1.43 (thinner)", CoverageCurve::pow, 1.43f},
    {"pow 0.70 (bolder)", CoverageCurve::pow, 0.70f},
};

constexpr double panel_height = 500;

class Writer {
public:
    Writer(DrawList& list, GlyphCache& cache) : list_(list), cache_(cache) {}

    Status text(const Font& font, double size, const char* utf8, double x, double baseline, TextStyle style) {
        auto line = layout_line(font, size, decode_utf8(utf8));
        if (!line) return line.error();
        return list_.add_text(cache_, font, size, *line, x, baseline, style);
    }
    Status rect(double x, double y, double w, double h, Rgba8 c) { return list_.add_rect(x, y, w, h, c); }

private:
    DrawList& list_;
    GlyphCache& cache_;
};

#define LUCID_TRY(expr) \
    do {                \
        auto s_ = (expr); \
        if (!s_) return s_; \
    } while (0)

constexpr const char* sample_prefix = "Subpixel text: the word '";
constexpr const char* sample_text = "Subpixel text: the word 'live' stays whole. Illegible 1lI0O";

Status panel(Writer& w, const SceneFonts& f, const Theme& t, double x0, double y0, double width,
             std::vector<MagnifierSpot>& spots) {
    LUCID_TRY(w.rect(x0, y0, width, panel_height, t.background));
    TextStyle caption{t.caption};
    TextStyle body{t.text};
    double y = y0 + 30;
    for (const Stage& s : stages) {
        LUCID_TRY(w.text(*f.sans, 11, s.caption, x0 + 16, y, caption));
        TextStyle sample = body;
        sample.raster.mode = s.raster;
        sample.render = s.render;
        sample.subpixel_positioning = s.subpixel_positioning;
        LUCID_TRY(w.text(*f.sans, 13, sample_text, x0 + 16.4, y + 19, sample));
        auto prefix = layout_line(*f.sans, 13, decode_utf8(sample_prefix));
        if (!prefix) return prefix.error();
        const int src_x = static_cast<int>(x0 + 16.4 + prefix->advance) - 3;
        spots.push_back({src_x, static_cast<int>(y + 7), 26, 11, x0 + width - 12 - 26 * magnification, y - 12});
        LUCID_TRY(w.text(*f.sans_bold, 13, "DejaVu Sans Bold: AVA Wavy, even spacing", x0 + 16.7, y + 37, sample));
        y += 66;
    }
    LUCID_TRY(w.rect(x0 + 16, y - 14, width - 32, 1, t.rule));
    LUCID_TRY(w.text(*f.sans, 11, "Coverage adjustment (per instance, same draw call):", x0 + 16, y + 4, caption));
    y += 24;
    for (const Adjustment& a : adjustments) {
        TextStyle sample = body;
        sample.curve = a.curve;
        sample.coverage_adjust = a.value;
        LUCID_TRY(w.text(*f.serif, 13, "Hamburgefonstiv 0123", x0 + 16.2, y, sample));
        LUCID_TRY(w.text(*f.sans, 11, a.caption, x0 + 200, y, caption));
        y += 19;
    }
    return Ok{};
}

}  // namespace

Status build_comparison_scene(DrawList& list, GlyphCache& cache, const SceneFonts& fonts,
                              std::vector<MagnifierSpot>& spots) {
    list.clear();
    spots.clear();
    Writer w(list, cache);
    LUCID_TRY(w.rect(0, 0, scene_width, scene_height, {60, 64, 72, 255}));
    LUCID_TRY(w.text(*fonts.sans_bold, 20, "Lucid", 20, 34, {{245, 245, 240, 255}}));
    LUCID_TRY(w.text(*fonts.sans, 13,
                     "subpixel text in one OpenGL 4.5 draw call: each row adds one step of the pipeline",
                     86, 33, {{190, 195, 205, 255}}));
    const double panel_w = (scene_width - 60) / 2.0;
    LUCID_TRY(panel(w, fonts, light, 20, 56, panel_w, spots));
    LUCID_TRY(panel(w, fonts, dark, 40 + panel_w, 56, panel_w, spots));

    // A translucent overlay strip over both panels: text stays sharp on it.
    LUCID_TRY(w.rect(20, 56 + panel_height + 14, scene_width - 40, 40, {30, 120, 220, 150}));
    LUCID_TRY(w.text(*fonts.sans, 14,
                     "Translucent panel, colour text on colour: per-subpixel blending keeps the fringes away.",
                     32.3, 56 + panel_height + 39, {{255, 236, 140, 255}}));
    return Ok{};
}

Status add_magnifiers(DrawList& list, const std::vector<MagnifierSpot>& spots,
                      const std::vector<std::uint8_t>& rgba, int width, int height) {
    for (const MagnifierSpot& s : spots) {
        for (int y = 0; y < s.src_h; ++y) {
            for (int x = 0; x < s.src_w; ++x) {
                const int sx = s.src_x + x, sy = s.src_y + y;
                if (sx < 0 || sy < 0 || sx >= width || sy >= height) continue;
                const std::uint8_t* p = &rgba[(static_cast<std::size_t>(sy) * width + sx) * 4];
                LUCID_TRY(list.add_rect(s.dst_x + x * magnification, s.dst_y + y * magnification, magnification,
                                        magnification, Rgba8{p[0], p[1], p[2], 255}));
            }
        }
    }
    return Ok{};
}

#undef LUCID_TRY

}  // namespace lucid::showcase
