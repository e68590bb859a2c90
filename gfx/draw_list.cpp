#include "gfx/draw_list.hpp"

#include <cmath>

#include "text/glyph_placement.hpp"

namespace lucid {

namespace {

// Farther than this from the origin a float can no longer address whole
// pixels exactly; nothing that far is on any framebuffer (16384 px max).
constexpr double max_target_coordinate = 1 << 24;

bool on_float_grid(double v) { return std::fabs(v) < max_target_coordinate; }

}  // namespace

Status check_text_style(const TextStyle& style) {
    const float k = style.coverage_adjust;
    if (!std::isfinite(k)) {
        return make_error(ErrorCode::invalid_argument, "coverage adjustment must be finite");
    }
    if (style.curve == CoverageCurve::linear && std::fabs(k) > max_linear_coverage_adjust) {
        return make_error(ErrorCode::invalid_argument,
                          "linear coverage adjustment must be within [-10, 10]");
    }
    if (style.curve == CoverageCurve::pow &&
        (k < min_pow_coverage_exponent || k > max_pow_coverage_exponent)) {
        return make_error(ErrorCode::invalid_argument,
                          "pow coverage exponent must be within [0.1, 10] (1 is neutral)");
    }
    return Ok{};
}

Status DrawList::add_rect(double x, double y, double width, double height, Rgba8 color) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(width) || !std::isfinite(height)) {
        return make_error(ErrorCode::invalid_argument, "rectangle coordinates must be finite");
    }
    if (width < 0 || height < 0) {
        return make_error(ErrorCode::invalid_argument, "rectangle size must not be negative");
    }
    if (!on_float_grid(x) || !on_float_grid(y) || !on_float_grid(x + width) || !on_float_grid(y + height)) {
        return make_error(ErrorCode::invalid_argument, "rectangle lies beyond +-2^24 px");
    }
    Instance inst{};
    inst.x = static_cast<float>(x);
    inst.y = static_cast<float>(y);
    inst.width = static_cast<float>(width);
    inst.height = static_cast<float>(height);
    inst.color = pack_rgba8(color);
    inst.kind = static_cast<std::uint8_t>(InstanceKind::rect);
    instances_.push_back(inst);
    return Ok{};
}

Status DrawList::add_text(GlyphCache& cache, const Font& font, double size_px, const LineLayout& line,
                          double origin_x, double baseline_y, const TextStyle& style) {
    if (!std::isfinite(origin_x) || !std::isfinite(baseline_y)) {
        return make_error(ErrorCode::invalid_argument, "text origin must be finite");
    }
    if (auto ok = check_text_style(style); !ok) return ok;

    std::uint8_t flags = 0;
    if (style.render == TextRender::grayscale) flags |= flag_grayscale;
    if (style.render == TextRender::single_alpha) flags |= flag_single_alpha;
    if (style.curve == CoverageCurve::pow) flags |= flag_coverage_pow;
    const double baseline = std::floor(baseline_y + 0.5);

    for (const PositionedGlyph& g : line.glyphs) {
        auto cached = cache.get_or_insert(font, g.glyph, size_px, style.raster);
        if (!cached) return cached.error();
        if (cached->empty()) continue;
        const GlyphPlacement at = place_glyph(origin_x + g.x, cached->left, style.subpixel_positioning);
        const double top = baseline + cached->top;
        if (!on_float_grid(at.pixel_x) || !on_float_grid(top)) continue;  // far off any target
        Instance inst{};
        inst.x = static_cast<float>(at.pixel_x);
        inst.y = static_cast<float>(top);
        inst.width = cached->rect.width;
        inst.height = cached->rect.height;
        inst.atlas_x = cached->rect.x;
        inst.atlas_y = cached->rect.y;
        inst.atlas_w = cached->rect.width;
        inst.atlas_h = cached->rect.height;
        inst.color = pack_rgba8(style.color);
        inst.shift = at.shift;
        inst.coverage_adjust = style.coverage_adjust;
        inst.kind = static_cast<std::uint8_t>(InstanceKind::glyph);
        inst.flags = flags;
        instances_.push_back(inst);
    }
    return Ok{};
}

}  // namespace lucid
