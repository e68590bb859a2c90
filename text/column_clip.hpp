// Clipping a flattened outline to a band of columns without changing what
// it covers inside the band. stb_truetype rasterizes an edge that leaves
// the bitmap sideways with a per-pixel loop over the whole row, for every
// row it spans: a glyph clipped to the raster bound with many long edges
// beside the bitmap took seconds (text/glyph_raster.cpp). Clipped first,
// those edges become vertical lines on the band's sides, which stb draws in
// constant time per row, and every point inside the band keeps its
// coverage: an edge to a point's left adds the heights at which it enters
// and leaves the point's row, which moving it sideways does not change,
// and an edge to its right adds nothing.
#pragma once

#include <vector>

namespace lucid {

struct OutlinePoint {
    float x, y;
};

// `points` holds closed contours one after another, `lengths` their point
// counts (each contour closes from its last point to its first). Every
// point's x is clamped to [x0, x1], with a point inserted wherever an edge
// crosses x0 or x1, so each contour stays closed and keeps its winding at
// every point with x0 < x < x1. x0 < x1.
void clip_contours_to_columns(std::vector<OutlinePoint>& points, std::vector<int>& lengths, float x0, float x1);

}  // namespace lucid
