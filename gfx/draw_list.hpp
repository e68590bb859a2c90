// DrawList: the CPU-side builder of one frame's instances. It is all the
// renderer ever sees of the UI. No GL here.
#pragma once

#include <span>
#include <vector>

#include "gfx/color.hpp"
#include "gfx/instance.hpp"
#include "text/glyph_cache.hpp"
#include "text/line_layout.hpp"

namespace lucid {

enum class TextRender : std::uint8_t {
    subpixel,      // per-subpixel coverage and blend weights (opaque targets)
    grayscale,     // one coverage per pixel (transparent targets, rotated layouts)
    single_alpha,  // per-subpixel colour, one weight per pixel: the pre-dual-source look
};

enum class CoverageCurve : std::uint8_t {
    linear,  // coverage_adjust is a slope delta: > 0 bolder, < 0 thinner, 0 neutral
    pow,     // coverage_adjust is an exponent: < 1 bolder, > 1 thinner, 1 neutral
};

// Accepted ranges; values outside are rejected with invalid_argument.
inline constexpr float max_linear_coverage_adjust = 10.0f;  // |adjust| <= 10
inline constexpr float min_pow_coverage_exponent = 0.1f;
inline constexpr float max_pow_coverage_exponent = 10.0f;

struct TextStyle {
    Rgba8 color{0, 0, 0, 255};
    TextRender render = TextRender::subpixel;
    CoverageCurve curve = CoverageCurve::linear;
    float coverage_adjust = 0.0f;
    bool subpixel_positioning = true;
    RasterSettings raster{};
};

Status check_text_style(const TextStyle& style);

class DrawList {
public:
    void clear() { instances_.clear(); }

    // A solid rectangle; fractional edges are anti-aliased by exact area.
    Status add_rect(double x, double y, double width, double height, Rgba8 color);

    // One line of laid-out text with its origin at (origin_x, baseline_y);
    // the baseline is rounded to a whole pixel (no vertical shift exists).
    Status add_text(GlyphCache& cache, const Font& font, double size_px, const LineLayout& line,
                    double origin_x, double baseline_y, const TextStyle& style);

    std::span<const Instance> instances() const { return instances_; }
    std::size_t size() const { return instances_.size(); }

private:
    std::vector<Instance> instances_;
};

}  // namespace lucid
