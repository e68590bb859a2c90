// Helpers of the exact reference's self-tests (test_exact_coverage.cpp,
// test_exact_reference.cpp): an independent coverage oracle (per-cell
// polygon clipping and sampling), shapes, and the DejaVu Sans file.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/exact_coverage.hpp"
#include "reference/exact_outline.hpp"
#include "reference/exact_text_reference.hpp"

#ifndef LUCID_DEJAVU_DIR
#error "LUCID_DEJAVU_DIR must name the directory holding DejaVuSans.ttf"
#endif

namespace lucid::reference::test {

// ---- Independent coverage: Sutherland-Hodgman clipping per cell ------------
// Clipping a simple (possibly concave) polygon to a rectangle leaves a
// polygon whose shoelace area is the exact area inside the rectangle.

inline Contour clip_half_plane(const Contour& poly, int axis, double bound, bool keep_greater) {
    Contour out;
    const auto coord = [axis](const Point& p) { return axis == 0 ? p.x : p.y; };
    const auto inside = [&](const Point& p) { return keep_greater ? coord(p) >= bound : coord(p) <= bound; };
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Point& a = poly[i];
        const Point& b = poly[(i + 1) % poly.size()];
        if (inside(a)) out.push_back(a);
        if (inside(a) != inside(b)) {
            const double t = (bound - coord(a)) / (coord(b) - coord(a));
            out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
        }
    }
    return out;
}

inline double area_in_rect(const Contour& poly, double x0, double y0, double x1, double y1) {
    Contour c = clip_half_plane(poly, 0, x0, true);
    c = clip_half_plane(c, 0, x1, false);
    c = clip_half_plane(c, 1, y0, true);
    c = clip_half_plane(c, 1, y1, false);
    const std::vector<Contour> one{c};
    return std::abs(signed_area(one));
}

// Expected coverage of a simple polygon on a grid, by clipping.
inline std::vector<double> clipped_coverage(const Contour& poly, int w, int h, double cw, double ch) {
    std::vector<double> out;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            out.push_back(area_in_rect(poly, i * cw, j * ch, (i + 1) * cw, (j + 1) * ch) / (cw * ch));
    return out;
}

// Clips `poly` to a convex polygon with positive signed_area (interior on
// the left of each edge in these coordinates).
inline Contour clip_convex(Contour poly, const Contour& convex) {
    for (std::size_t e = 0; e < convex.size() && !poly.empty(); ++e) {
        const Point a = convex[e], b = convex[(e + 1) % convex.size()];
        const auto side = [&](const Point& p) {
            return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        };
        Contour out;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Point& p = poly[i];
            const Point& q = poly[(i + 1) % poly.size()];
            const double sp = side(p), sq = side(q);
            if (sp >= 0) out.push_back(p);
            if ((sp >= 0) != (sq >= 0)) {
                const double t = sp / (sp - sq);
                out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
            }
        }
        poly = std::move(out);
    }
    return poly;
}

// Nonzero coverage per cell by sampling: an independent, approximate check
// for shapes whose exact union is hard to compute another way.
inline std::vector<double> sampled_coverage(std::span<const Contour> contours, int w, int h, double cw, int n) {
    std::vector<double> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0);
    std::vector<std::pair<double, int>> crossings;
    for (int j = 0; j < h; ++j)
        for (int sy = 0; sy < n; ++sy) {
            const double y = j + (sy + 0.5) / n;
            crossings.clear();
            for (const Contour& c : contours)
                for (std::size_t i = 0; i < c.size(); ++i) {
                    const Point a = c[i], b = c[(i + 1) % c.size()];
                    if ((a.y <= y) != (b.y <= y))
                        crossings.push_back(
                            {a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y), b.y > a.y ? 1 : -1});
                }
            std::sort(crossings.begin(), crossings.end());
            std::size_t k = 0;
            int winding = 0;
            for (int i = 0; i < w; ++i)
                for (int sx = 0; sx < n; ++sx) {
                    const double x = (i + (sx + 0.5) / n) * cw;
                    while (k < crossings.size() && crossings[k].first <= x) winding += crossings[k++].second;
                    if (winding != 0) out[static_cast<std::size_t>(j) * w + i] += 1.0 / (n * n);
                }
        }
    return out;
}

inline Contour rect(double x0, double y0, double x1, double y1, bool clockwise_on_screen = true) {
    if (clockwise_on_screen) return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
}

inline double overlap(double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

// A simple, generally concave polygon: a star with random radii around (cx, cy).
inline Contour random_star(std::mt19937& rng, double cx, double cy, double r_min, double r_max, int points) {
    std::uniform_real_distribution<double> radius(r_min, r_max);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    Contour c;
    for (int i = 0; i < points; ++i) {
        const double angle = (i + 0.5 + jitter(rng)) * 2.0 * 3.14159265358979323846 / points;
        const double r = radius(rng);
        c.push_back({cx + r * std::cos(angle), cy + r * std::sin(angle)});
    }
    return c;
}

inline double total(const CoverageGrid& g) { return std::accumulate(g.coverage.begin(), g.coverage.end(), 0.0); }

inline void expect_grids_near(const std::vector<double>& got, const std::vector<double>& want, double tol) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "cell " << i;
}

inline std::vector<std::uint8_t> read_font(const char* name) {
    const std::string path = std::string(LUCID_DEJAVU_DIR) + "/" + name;
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in.good()) << "missing font " << path;
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline const std::vector<std::uint8_t>& dejavu_sans() {
    static const std::vector<std::uint8_t> bytes = read_font("DejaVuSans.ttf");
    return bytes;
}

inline ReferenceFont open_dejavu() {
    std::string error;
    auto font = ReferenceFont::open(dejavu_sans(), 0, &error);
    if (!font) throw std::runtime_error("DejaVuSans.ttf: " + error);
    return std::move(*font);
}

inline double outline_length_px(std::span<const Contour> polygons) {
    double len = 0.0;
    for (const Contour& c : polygons)
        for (std::size_t i = 0; i < c.size(); ++i)
            len += std::hypot(c[(i + 1) % c.size()].x - c[i].x, c[(i + 1) % c.size()].y - c[i].y);
    return len;
}

}  // namespace lucid::reference::test
