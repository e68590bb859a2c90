// Error-against-cost charts, drawn by Lucid itself: rects for the frame,
// grid, ticks and points, Lucid text for every label, rendered offscreen
// through the same renderer the report measures.
#pragma once

#include <string>

#include <lucid/gfx/png_io.hpp>
#include "tools/lucid_report/report.hpp"

namespace lucid::report {

class ChartPainter {
public:
    // Loads the label fonts (DejaVu Sans and DejaVu Sans Bold from `dejavu_dir`).
    static Result<ChartPainter> create(const std::string& dejavu_dir);

    // Errors (invalid_argument): no points, a value that is not finite, a
    // cost that is not positive on a log axis; then those of the renderer.
    Result<ImageRgba8> draw(HeadlessSession& gl, const Chart& chart) const;

private:
    ChartPainter(Font regular, Font bold) : regular_(std::move(regular)), bold_(std::move(bold)) {}
    Font regular_, bold_;
};

}  // namespace lucid::report
