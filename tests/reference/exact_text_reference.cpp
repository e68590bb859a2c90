#include "reference/exact_text_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace lucid::reference {

namespace {

constexpr double max_reference_position = 1e9;

void set_error(std::string* error, std::string message) {
    if (error) *error = std::move(message);
}

bool valid_color(const ReferenceColor& c) {
    for (double v : {c.r, c.g, c.b, c.a})
        if (!std::isfinite(v) || v < 0.0 || v > 1.0) return false;
    return true;
}

// Empty when the options and image size can be rendered.
std::string check_inputs(const ReferenceTextOptions& o, int width, int height) {
    if (!std::isfinite(o.size_px) || !(o.size_px > 0.0) || o.size_px > max_reference_size_px)
        return "size_px must be finite and in (0, max_reference_size_px]";
    if (!std::isfinite(o.pen_x) || !std::isfinite(o.baseline_y) ||
        std::abs(o.pen_x) > max_reference_position || std::abs(o.baseline_y) > max_reference_position)
        return "pen_x and baseline_y must be finite and within +-1e9";
    if (!valid_color(o.foreground) || !valid_color(o.background))
        return "colour channels must be finite and in [0, 1]";
    if (o.order != ReferenceSubpixelOrder::rgb && o.order != ReferenceSubpixelOrder::bgr &&
        o.order != ReferenceSubpixelOrder::vrgb && o.order != ReferenceSubpixelOrder::vbgr)
        return "unknown subpixel order";
    if (width < 1 || height < 1 || width > max_reference_side || height > max_reference_side)
        return "width and height must be in [1, max_reference_side]";
    return {};
}

// A contour lies inside the convex hull of its control points, and a closed
// contour has winding 0 everywhere outside its hull: skipping glyphs whose
// control-point box misses the image changes no pixel.
bool may_touch_image(std::span<const OutlineContour> outline, const Placement& placement, int width,
                     int height) {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
    double x1 = -x0, y1 = -x0;
    for (const OutlineContour& contour : outline)
        for (const OutlineSegment& s : contour)
            for (const Point& p : {s.p0, s.c0, s.c1, s.p1}) {
                const Point q = placement.apply(p);
                x0 = std::min(x0, q.x);
                x1 = std::max(x1, q.x);
                y0 = std::min(y0, q.y);
                y1 = std::max(y1, q.y);
            }
    return x1 > 0.0 && x0 < width && y1 > 0.0 && y0 < height;
}

// Stacked cells (rows of `width`, 3 per pixel row) column by column, so
// that the row filter runs down the columns: out[x * rows + y] = in[y * width + x].
std::vector<double> transpose_cells(const std::vector<double>& in, int width, int rows) {
    std::vector<double> out(in.size());
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < width; ++x)
            out[static_cast<std::size_t>(x) * rows + y] = in[static_cast<std::size_t>(y) * width + x];
    return out;
}

// Columns of 3 * height stacked cells back to pixels, each pixel's three
// cells top to bottom: out[3 (y width + x) + k] = in[x * 3 height + 3 y + k].
std::vector<double> pixel_order_from_columns(const std::vector<double>& in, int width, int height) {
    std::vector<double> out(in.size());
    const auto rows = static_cast<std::size_t>(3 * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int k = 0; k < 3; ++k)
                out[3 * (static_cast<std::size_t>(y) * width + x) + k] = in[x * rows + 3 * y + k];
    return out;
}

double to_level(double v) { return std::floor(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); }

}  // namespace

std::vector<PlacedGlyph> layout_reference_line(const ReferenceFont& font, std::u32string_view text,
                                               double size_px, double pen_x, bool kerning) {
    const double scale = size_px / font.units_per_em();
    std::vector<PlacedGlyph> placed;
    placed.reserve(text.size());
    // The pen is summed in whole font units (exact) and scaled once per glyph.
    long long pen_units = 0;
    int previous = -1;
    for (char32_t code_point : text) {
        const int glyph = font.glyph_index(code_point);
        if (kerning && previous >= 0) pen_units += font.kerning_units(previous, glyph);
        placed.push_back({glyph, pen_x + static_cast<double>(pen_units) * scale});
        pen_units += font.advance_units(glyph);
        previous = glyph;
    }
    return placed;
}

CoverageGrid reference_glyph_coverage(const ReferenceFont& font, int glyph, double size_px, double origin_x,
                                      double baseline_y, int width, int height, double cell_w,
                                      double cell_h) {
    const auto outline = font.outline(glyph);
    if (!outline || !std::isfinite(size_px) || !(size_px > 0.0)) return {};
    const Placement placement{size_px / font.units_per_em(), origin_x, baseline_y};
    return rasterize_nonzero(flatten_outline(*outline, placement), width, height, cell_w, cell_h);
}

ReferenceImage render_reference_text(std::span<const std::uint8_t> font_file, int face_index,
                                     std::u32string_view text, const ReferenceTextOptions& options, int width,
                                     int height, std::string* error) {
    std::string message;
    const auto font = ReferenceFont::open(font_file, face_index, &message);
    if (!font) {
        set_error(error, "font: " + message);
        return {};
    }
    return render_reference_text(*font, text, options, width, height, error);
}

ReferenceImage render_reference_text(const ReferenceFont& font, std::u32string_view text,
                                     const ReferenceTextOptions& options, int width, int height,
                                     std::string* error) {
    if (std::string problem = check_inputs(options, width, height); !problem.empty()) {
        set_error(error, std::move(problem));
        return {};
    }
    const auto placed = layout_reference_line(font, text, options.size_px, options.pen_x, options.kerning);
    return render_reference_glyphs(font, placed, options, width, height, error);
}

ReferenceImage render_reference_glyphs(const ReferenceFont& font, std::span<const PlacedGlyph> glyphs,
                                       const ReferenceTextOptions& options, int width, int height,
                                       std::string* error) {
    if (std::string problem = check_inputs(options, width, height); !problem.empty()) {
        set_error(error, std::move(problem));
        return {};
    }
    const double scale = options.size_px / font.units_per_em();
    std::map<int, std::vector<OutlineContour>> outlines;
    std::vector<Contour> polygons;
    for (const PlacedGlyph& placed : glyphs) {
        if (!std::isfinite(placed.origin_x)) {
            set_error(error, "a placed glyph's origin must be finite");
            return {};
        }
        auto it = outlines.find(placed.glyph);
        if (it == outlines.end()) {
            auto outline = font.outline(placed.glyph);
            if (!outline) {
                set_error(error, "malformed outline for glyph " + std::to_string(placed.glyph));
                return {};
            }
            it = outlines.emplace(placed.glyph, std::move(*outline)).first;
        }
        const Placement placement{scale, placed.origin_x, options.baseline_y};
        if (!may_touch_image(it->second, placement, width, height)) continue;
        for (Contour& c : flatten_outline(it->second, placement)) polygons.push_back(std::move(c));
    }

    // Three cells per pixel along the subpixel axis: side by side (x in
    // thirds) or stacked (y in thirds).
    const bool vertical = options.order == ReferenceSubpixelOrder::vrgb || options.order == ReferenceSubpixelOrder::vbgr;
    const int columns = vertical ? width : 3 * width, rows = vertical ? 3 * height : height;
    CoverageGrid grid = rasterize_nonzero(polygons, columns, rows, vertical ? 1.0 : 1.0 / 3.0, vertical ? 1.0 / 3.0 : 1.0);
    if (grid.coverage.empty()) {
        set_error(error, "rasterizer rejected the geometry");
        return {};
    }
    // cells[3 p + k]: pixel p's k-th subpixel, leftmost or topmost first.
    std::vector<double> cells = vertical ? transpose_cells(grid.coverage, columns, rows) : std::move(grid.coverage);
    const int line = vertical ? rows : columns;
    std::vector<double> filtered;
    switch (options.filter) {
        case ReferenceFilter::default_weights: filtered = lcd_filter_rows(cells, line); break;
        case ReferenceFilter::light: filtered = lcd_filter_rows(cells, line, lcd_filter_light_weights); break;
        case ReferenceFilter::none: filtered = std::move(cells); break;
    }
    if (filtered.empty()) {
        set_error(error, "unknown filter");
        return {};
    }
    std::vector<double> coverage = vertical ? pixel_order_from_columns(filtered, width, height) : std::move(filtered);
    const bool reversed = options.order == ReferenceSubpixelOrder::bgr || options.order == ReferenceSubpixelOrder::vbgr;

    ReferenceImage image;
    image.width = width;
    image.height = height;
    image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    for (std::size_t p = 0; p < image.rgba.size() / 4; ++p) {
        std::array<double, 3> c{};
        for (std::size_t k = 0; k < 3; ++k) c[reversed ? 2 - k : k] = std::clamp(coverage[3 * p + k], 0.0, 1.0);
        if (!options.subpixel) c.fill((c[0] + c[1] + c[2]) / 3.0);
        const auto px = blend_pixel(options.foreground, options.background, options.blend, c);
        std::copy(px.begin(), px.end(), image.rgba.begin() + static_cast<std::ptrdiff_t>(4 * p));
    }
    return image;
}

std::vector<double> lcd_filter_rows(std::span<const double> samples, int row_width,
                                    const ReferenceFilterWeights& weights) {
    if (row_width <= 0 || samples.size() % static_cast<std::size_t>(row_width) != 0) return {};
    const auto w = static_cast<std::ptrdiff_t>(row_width);
    std::vector<double> out(samples.size(), 0.0);
    for (std::size_t row = 0; row < samples.size(); row += static_cast<std::size_t>(w)) {
        const double* in = samples.data() + row;
        for (std::ptrdiff_t i = 0; i < w; ++i) {
            double sum = 0.0;
            for (std::ptrdiff_t k = -2; k <= 2; ++k)
                if (i + k >= 0 && i + k < w)
                    sum += weights[static_cast<std::size_t>(k + 2)] * in[i + k];
            out[row + static_cast<std::size_t>(i)] = sum;
        }
    }
    return out;
}

double srgb_to_linear(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

double linear_to_srgb(double linear) {
    return linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

std::array<double, 4> blend_pixel(const ReferenceColor& foreground, const ReferenceColor& background,
                                  ReferenceBlend blend, std::array<double, 3> coverage) {
    const bool linear = blend != ReferenceBlend::perceptual;
    const auto decode = [linear](double v) { return linear ? srgb_to_linear(v) : v; };
    const auto encode = [linear](double v) { return linear ? linear_to_srgb(v) : v; };
    // gamma22's shortcut applies to the colours the shader decodes, not to the target.
    const auto decode_fg = [&](double v) { return blend == ReferenceBlend::gamma22 ? std::pow(v, 2.2) : decode(v); };
    const std::array<double, 3> fg{decode_fg(foreground.r), decode_fg(foreground.g), decode_fg(foreground.b)};
    const std::array<double, 3> bg{decode(background.r), decode(background.g), decode(background.b)};
    std::array<double, 4> out{};
    for (std::size_t k = 0; k < 3; ++k) {
        const double a = foreground.a * coverage[k];
        out[k] = encode(fg[k] * a + bg[k] * background.a * (1.0 - a));
    }
    const double a = foreground.a * (coverage[0] + coverage[1] + coverage[2]) / 3.0;
    out[3] = a + background.a * (1.0 - a);
    return out;
}

std::optional<ErrorStats> compare_with_reference(const ReferenceImage& reference,
                                                 std::span<const std::uint8_t> rgba8,
                                                 const ReferenceTextOptions& options) {
    if (reference.width < 0 || reference.height < 0) return std::nullopt;
    const std::size_t size =
        static_cast<std::size_t>(reference.width) * static_cast<std::size_t>(reference.height) * 4;
    if (reference.rgba.size() != size || rgba8.size() != size) return std::nullopt;

    const auto bg = blend_pixel(options.foreground, options.background, options.blend, {0.0, 0.0, 0.0});
    ErrorStats stats;
    double sum = 0.0, sum_sq = 0.0;
    for (std::size_t p = 0; p < size; p += 4) {
        bool touched = false;
        for (std::size_t k = 0; k < 4; ++k)
            touched =
                touched || std::abs(reference.rgba[p + k] - bg[k]) > 1e-6 || rgba8[p + k] != to_level(bg[k]);
        if (!touched) continue;
        ++stats.pixels;
        for (std::size_t k = 0; k < 3; ++k) {
            // Compare in 0..1 first: a level that equals the reference exactly gives 0.
            const double e = std::abs(reference.rgba[p + k] - rgba8[p + k] / 255.0) * 255.0;
            sum += e;
            sum_sq += e * e;
            stats.max_abs = std::max(stats.max_abs, e);
        }
    }
    const double samples = 3.0 * static_cast<double>(stats.pixels);
    stats.mean_abs = stats.pixels ? sum / samples : 0.0;
    const double mse = stats.pixels ? sum_sq / samples : 0.0;
    stats.psnr_db =
        mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    return stats;
}

std::vector<std::uint8_t> quantize_rgba8(const ReferenceImage& reference) {
    std::vector<std::uint8_t> out(reference.rgba.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = static_cast<std::uint8_t>(to_level(reference.rgba[i]));
    return out;
}

}  // namespace lucid::reference
