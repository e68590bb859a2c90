// Exact area coverage of polygons on a grid, nonzero fill rule.
//
// Part of the reference renderer that measures Lucid's text error: it shares
// no code with Lucid's rasterizer. "Exact" means exact up to double rounding
// (relative error around 1e-15 per cell): no sampling, no supersampling.
//
// Method: every row of cells is cut into horizontal sub-bands at each edge
// endpoint and at each crossing of two edges. Inside a sub-band no two edges
// cross, so sorting them by x and walking their winding numbers gives the
// exact regions with nonzero winding: trapezoids bounded by two straight
// edges. Each trapezoid's area inside each cell is integrated in closed form.
// Overlapping contours, self-intersections and holes are therefore all
// handled exactly (union under the nonzero rule), unlike a signed-area
// accumulation rasterizer, which is only exact where contours don't overlap
// (DejaVu Sans has 66 glyphs with overlapping contours, e.g. U+00C7, where
// the signed sum overstates the area by up to 2%).
// The only residue is double rounding: crossing heights and cut positions are
// rounded, so slivers of about 1e-16 cell may be misassigned; results are
// clamped to [0, 1].
#pragma once

#include <span>
#include <vector>

namespace lucid::reference {

struct Point {
    double x = 0.0;
    double y = 0.0;
};

// A closed polygon: the edge from the last point back to the first is implied.
using Contour = std::vector<Point>;

// Coverage in [0, 1] per cell, row-major, top row (smallest y) first.
struct CoverageGrid {
    int width = 0;
    int height = 0;
    std::vector<double> coverage;

    double at(int column, int row) const;  // column/row must be in range
};

// Shoelace area of all contours, summed with sign. With y growing down the
// sign is positive for contours that run clockwise on screen.
double signed_area(std::span<const Contour> contours);

// Cell (i, j) covers x in [i*cell_w, (i+1)*cell_w) and y in [j*cell_h,
// (j+1)*cell_h); its value is the area of the nonzero-winding region inside
// it divided by the cell's area. Geometry outside the grid is clipped.
// Returns an empty grid (0 x 0) when width/height are not positive or too
// large (2^20 a side, 2^26 cells), a cell size is not finite and positive, or
// a point is not finite or lies beyond 1e12 cells from the origin.
CoverageGrid rasterize_nonzero(std::span<const Contour> contours, int width, int height, double cell_w,
                               double cell_h);

}  // namespace lucid::reference
