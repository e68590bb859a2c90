#include <lucid/text/glyph_raster.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include "text/stb_truetype.hpp"

#include "text/glyph_outline.hpp"
#include "text/glyph_raster_plan.hpp"
#include "text/stb_raster_columns.hpp"

namespace lucid {

namespace {

struct ShapeDeleter {
    const stbtt_fontinfo* info;
    void operator()(stbtt_vertex* v) const { stbtt_FreeShape(info, v); }
};

struct Bounds {
    double x0 = std::numeric_limits<double>::max(), y0 = x0;
    double x1 = std::numeric_limits<double>::lowest(), y1 = x1;
    void add(double x, double y) {
        x0 = std::min(x0, x); y0 = std::min(y0, y);
        x1 = std::max(x1, x); y1 = std::max(y1, y);
    }
};

// Bounds from every point, control points included: the outline lies in their
// convex hull, so this never clips, even when the glyph header's box lies.
Bounds shape_bounds(const stbtt_vertex* v, int count) {
    Bounds b;
    for (int i = 0; i < count; ++i) {
        b.add(v[i].x, v[i].y);
        if (v[i].type == STBTT_vcurve || v[i].type == STBTT_vcubic) b.add(v[i].cx, v[i].cy);
        if (v[i].type == STBTT_vcubic) b.add(v[i].cx1, v[i].cy1);
    }
    return b;
}

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Raster samples per pixel in x and y.
struct RasterGrid {
    int x = 3, y = 1;
    bool vertical = false;
};
RasterGrid raster_grid(const RasterSettings& settings) {
    if (settings.mode == RasterMode::pixel) return {1, 1, false};
    if (settings.axis == RasterAxis::vertical) return {1, 3, true};
    return {3, 1, false};
}

// A vertical raster's samples, column by column, so the row filter runs
// down the columns: out[x * height + y] = in[y * width + x].
std::vector<std::uint8_t> transposed(const std::vector<std::uint8_t>& in, int width, int height) {
    std::vector<std::uint8_t> out(in.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            out[static_cast<std::size_t>(x) * height + y] = in[static_cast<std::size_t>(y) * width + x];
    return out;
}

// Whole pixels [lo, hi) along one axis.
struct Span {
    int lo, hi;
};

// `s` cut to at most `most` pixels: the window nearest its middle that still
// holds `keep` (the em square), within `s`. keep is shorter than most.
Span cap_span(Span s, int most, Span keep) {
    if (s.hi - s.lo <= most) return s;
    int start = floor_div(s.lo + s.hi, 2) - most / 2;
    start = std::clamp(start, keep.hi - most, keep.lo);
    start = std::clamp(start, s.lo, s.hi - most);
    return {start, start + most};
}

// The warnings, once per font (Font::warn_once), naming what was drawn.
void warn_clipped(const Font& font, GlyphId glyph, const Bounds& outline, double unit) {
    const double far = std::max({-outline.x0, outline.x1, -outline.y0, outline.y1}) * unit;
    char text[320];
    std::snprintf(text, sizeof text,
                  "glyph %u reaches %.1f em from its origin, past the %g em Lucid rasterizes: it is drawn "
                  "clipped to %g em (the font's other such glyphs are clipped without another warning)",
                  glyph, far / font.metrics().units_per_em, max_glyph_reach_em, max_glyph_reach_em);
    font.warn_once(FontWarning::glyph_clipped, "'" + font.name() + "': " + text);
}

void warn_capped(const Font& font, GlyphId glyph, double size_px, int width, int height) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "glyph %u at %g px needs a %dx%d px bitmap, more than the %d px Lucid rasterizes: it is drawn "
                  "clipped to the part around its em square (the font's other such glyphs are clipped without "
                  "another warning)",
                  glyph, size_px, width, height, max_glyph_bitmap_px);
    font.warn_once(FontWarning::glyph_clipped, "'" + font.name() + "': " + text);
}

void warn_damaged(const Font& font, GlyphId glyph) {
    font.warn_once(FontWarning::glyph_damaged,
                   "'" + font.name() + "': glyph " + std::to_string(glyph) +
                       "'s outline failed validation: it is drawn empty (the font's other damaged glyphs are "
                       "skipped without another warning)");
}

}  // namespace

Result<GlyphRasterPlan> plan_glyph_raster(const Font& font, GlyphId glyph, double size_px,
                                          const RasterSettings& settings, double offset_px) {
    if (auto size_ok = check_font_size(size_px); !size_ok) return size_ok.error();
    if (!std::isfinite(settings.curve_flatness_px) || settings.curve_flatness_px <= 0.0 ||
        settings.curve_flatness_px > 10.0) {
        return make_error(ErrorCode::invalid_argument,
                          "curve flatness must be a finite number in (0, 10] px");
    }
    if (!std::isfinite(offset_px) || offset_px < 0.0 || offset_px >= 1.0) {
        return make_error(ErrorCode::invalid_argument, "raster offset must be a finite number in [0, 1) px");
    }
    if (glyph >= font.glyph_count()) {
        return make_error(ErrorCode::invalid_argument,
                          "glyph id " + std::to_string(glyph) + " is not in font '" + font.name() + "'");
    }
    GlyphRasterPlan plan;
    plan.font_ = &font;
    plan.settings_ = settings;
    if (font.glyph_is_damaged(glyph)) {  // skipped: drawn as empty
        warn_damaged(font, glyph);
        return plan;
    }

    // The outline in half font units with its implied points exact
    // (text/glyph_outline.hpp), rasterized at half the scale; stb's own for
    // what that does not handle.
    const stbtt_fontinfo& info = font.stb_info();
    double unit = 1.0;  // font units per vertex unit
    if (std::optional<std::vector<stbtt_vertex>> exact = half_unit_outline(font, glyph)) {
        plan.vertices_ = std::move(*exact);
        unit = 0.5;
    } else {
        stbtt_vertex* shape = nullptr;
        const int count = stbtt_GetGlyphShape(&info, static_cast<int>(glyph), &shape);
        std::unique_ptr<stbtt_vertex, ShapeDeleter> owned(shape, ShapeDeleter{&info});
        if (count > 0 && shape) plan.vertices_.assign(shape, shape + count);
    }
    if (plan.vertices_.empty()) return plan;

    const RasterGrid grid = raster_grid(settings);
    const double scale = font.scale_for_size(size_px) * unit;  // per vertex unit
    const double scale_x = scale * grid.x, scale_y = scale * grid.y;
    const Bounds outline = shape_bounds(plan.vertices_.data(), static_cast<int>(plan.vertices_.size()));
    // In vertex units around the origin: the part of the outline rasterized.
    const double reach = max_glyph_reach_em * font.metrics().units_per_em / unit;
    Bounds b = outline;
    b.x0 = std::max(b.x0, -reach), b.x1 = std::min(b.x1, reach);
    b.y0 = std::max(b.y0, -reach), b.y1 = std::min(b.y1, reach);
    const bool past_reach = b.x0 != outline.x0 || b.x1 != outline.x1 || b.y0 != outline.y0 || b.y1 != outline.y1;
    if (past_reach && (b.x0 >= b.x1 || b.y0 >= b.y1)) {  // all of it out of reach
        warn_clipped(font, glyph, outline, unit);
        plan.vertices_.clear();
        return plan;
    }
    // In raster samples, and as the float stb adds to every vertex.
    plan.shift_x_ = static_cast<float>(offset_px * grid.x);

    // Box in raster samples, then widened to whole pixels so each atlas pixel
    // holds exactly one screen pixel's three subpixels.
    const double sx0 = std::floor(b.x0 * scale_x + plan.shift_x_), sx1 = std::ceil(b.x1 * scale_x + plan.shift_x_);
    const double sy0 = std::floor(-b.y1 * scale_y), sy1 = std::ceil(-b.y0 * scale_y);
    const Span columns{floor_div(static_cast<int>(sx0), grid.x), -floor_div(-static_cast<int>(sx1), grid.x)};
    const int row0 = floor_div(static_cast<int>(sy0), grid.y);
    const Span rows{row0, std::max(row0 + 1, -floor_div(-static_cast<int>(sy1), grid.y))};
    const int em_px = static_cast<int>(std::ceil(size_px));
    // The em square: from the origin 1 em right, from the baseline 1 em up.
    // The padding lies along the raster axis.
    const int pads = glyph_pad_left_px + glyph_pad_right_px;
    const Span kept_columns = cap_span(columns, max_glyph_bitmap_px - (grid.vertical ? 0 : pads), {0, em_px});
    const Span kept_rows = cap_span(rows, max_glyph_bitmap_px - (grid.vertical ? pads : 0), {-em_px, 0});
    const bool capped = kept_columns.lo != columns.lo || kept_columns.hi != columns.hi || kept_rows.lo != rows.lo ||
                        kept_rows.hi != rows.hi;
    plan.left_ = kept_columns.lo - (grid.vertical ? 0 : glyph_pad_left_px);
    plan.top_ = kept_rows.lo - (grid.vertical ? glyph_pad_left_px : 0);
    plan.width_ = kept_columns.hi - kept_columns.lo + (grid.vertical ? 0 : pads);
    plan.height_ = kept_rows.hi - kept_rows.lo + (grid.vertical ? pads : 0);
    plan.scale_ = scale;
    plan.cut_sideways_ = b.x0 != outline.x0 || b.x1 != outline.x1 || kept_columns.lo != columns.lo ||
                         kept_columns.hi != columns.hi;
    plan.clear_padding_ = past_reach || capped;
    if (past_reach) warn_clipped(font, glyph, outline, unit);
    else if (capped) warn_capped(font, glyph, size_px, columns.hi - columns.lo, rows.hi - rows.lo);
    return plan;
}

std::uint64_t GlyphRasterPlan::work() const {
    if (vertices_.empty()) return 0;
    const RasterGrid grid = raster_grid(settings_);
    const auto samples_per_px = static_cast<std::uint64_t>(grid.x * grid.y);
    return glyph_raster_overhead_work +
           samples_per_px * static_cast<std::uint64_t>(width_) * static_cast<std::uint64_t>(height_);
}

GlyphBitmap GlyphRasterPlan::rasterize() const {
    GlyphBitmap out;
    if (vertices_.empty()) return out;
    out.left = left_;
    out.top = top_;
    out.width = width_;
    out.height = height_;
    const RasterGrid grid = raster_grid(settings_);
    const int raster_w = out.width * grid.x, raster_h = out.height * grid.y;
    std::vector<std::uint8_t> coverage(static_cast<std::size_t>(raster_w) * raster_h, 0);
    stbtt__bitmap target{raster_w, raster_h, raster_w, coverage.data()};
    // stb divides the flatness by its smaller scale (the 1x one), so passing
    // it in pixels of that scale gives the same distance in pixels.
    const float flatness = static_cast<float>(settings_.curve_flatness_px);
    // stb only reads the vertices; its signature predates const.
    auto* vertices = const_cast<stbtt_vertex*>(vertices_.data());
    const int count = static_cast<int>(vertices_.size());
    const auto scale_x = static_cast<float>(scale_ * grid.x), scale_y = static_cast<float>(scale_ * grid.y);
    void* userdata = font_->stb_info().userdata;
    if (cut_sideways_) {
        // Edges beside the bitmap would each cost stb a loop over the row,
        // for every row (text/column_clip.hpp): the outline is clipped to
        // the columns first, inside the padding, which is cleared below (a
        // vertical raster has none sideways: clipped at its edges).
        const float keep = grid.vertical ? 0.0f : 1.0f;
        rasterize_in_columns(&target, flatness, vertices, count, scale_x, scale_y, shift_x_, 0.0f,
                             out.left * grid.x, out.top * grid.y, 1, keep, static_cast<float>(raster_w) - keep,
                             userdata);
    } else {
        stbtt_Rasterize(&target, flatness, vertices, count, scale_x, scale_y, shift_x_, 0.0f, out.left * grid.x,
                        out.top * grid.y, 1, userdata);
    }
    if (clear_padding_) {
        // stb drew the outline across the padding too; it stays empty, as
        // the shader's shift and the filter's spill expect.
        if (grid.vertical) {
            const auto pad_top = static_cast<std::size_t>(glyph_pad_left_px * grid.y) * raster_w;
            const auto pad_bottom = static_cast<std::size_t>(glyph_pad_right_px * grid.y) * raster_w;
            std::fill(coverage.begin(), coverage.begin() + static_cast<std::ptrdiff_t>(pad_top), std::uint8_t{0});
            std::fill(coverage.end() - static_cast<std::ptrdiff_t>(pad_bottom), coverage.end(), std::uint8_t{0});
        } else {
            for (int y = 0; y < out.height; ++y) {
                std::uint8_t* row = coverage.data() + static_cast<std::size_t>(y) * raster_w;
                std::fill(row, row + glyph_pad_left_px * grid.x, std::uint8_t{0});
                std::fill(row + raster_w - glyph_pad_right_px * grid.x, row + raster_w, std::uint8_t{0});
            }
        }
    }

    // The filter runs along the raster axis: a vertical raster is filtered
    // as the rows of its transpose, then each column's thirds are packed
    // into its pixels' r, g, b.
    if (grid.vertical) coverage = transposed(coverage, raster_w, raster_h);
    const int line = grid.vertical ? raster_h : raster_w, lines = grid.vertical ? raster_w : raster_h;
    std::vector<std::uint8_t> samples(coverage.size());
    switch (settings_.mode) {
        case RasterMode::lcd: apply_lcd_filter(coverage, samples, line, lines, lcd_filter_default); break;
        case RasterMode::lcd_light: apply_lcd_filter(coverage, samples, line, lines, lcd_filter_light); break;
        case RasterMode::lcd_unfiltered: samples = std::move(coverage); break;
        case RasterMode::pixel:
            out.rgb.resize(coverage.size() * 3);
            for (std::size_t i = 0; i < coverage.size(); ++i) {
                out.rgb[3 * i] = out.rgb[3 * i + 1] = out.rgb[3 * i + 2] = coverage[i];
            }
            return out;
    }
    if (!grid.vertical) {
        out.rgb = std::move(samples);
        return out;
    }
    out.rgb.resize(samples.size());
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int k = 0; k < 3; ++k)
                out.rgb[(static_cast<std::size_t>(y) * out.width + x) * 3 + k] =
                    samples[static_cast<std::size_t>(x) * raster_h + 3 * y + k];
    return out;
}

Result<GlyphBitmap> rasterize_glyph(const Font& font, GlyphId glyph, double size_px,
                                    const RasterSettings& settings, double offset_px) {
    auto plan = plan_glyph_raster(font, glyph, size_px, settings, offset_px);
    if (!plan) return plan.error();
    return plan->rasterize();
}

}  // namespace lucid
