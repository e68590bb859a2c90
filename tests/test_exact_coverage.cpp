// Self-tests of the exact reference's coverage rasterizer (tests/reference/
// exact_coverage): against independent per-cell polygon clipping and
// sampling, for holes, overlaps, self-intersections and clipping; and of
// its curve flattening and outline area.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "support/reference_test_helpers.hpp"

namespace {

using namespace lucid::reference;
using namespace lucid::reference::test;

// ---- Rasterizer --------------------------------------------------------------

TEST(ExactCoverage, SquareAtFractionalPositionIsExactPerCell) {
    for (double cw : {1.0, 1.0 / 3.0}) {
        const double x0 = 1.3 * cw, x1 = 4.55 * cw, y0 = 0.25, y1 = 2.8;
        for (bool cw_orient : {true, false}) {
            const std::vector<Contour> poly{rect(x0, y0, x1, y1, cw_orient)};
            const CoverageGrid g = rasterize_nonzero(poly, 7, 4, cw, 1.0);
            ASSERT_EQ(g.width, 7);
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 7; ++i)
                    EXPECT_NEAR(g.at(i, j),
                                overlap(x0, x1, i * cw, (i + 1) * cw) * overlap(y0, y1, j, j + 1.0) / cw,
                                1e-12)
                        << i << "," << j;
        }
    }
}

TEST(ExactCoverage, RightTriangleCutsDiagonalCellsInHalf) {
    const std::vector<Contour> tri{{{0, 0}, {4, 0}, {0, 4}}};
    const CoverageGrid g = rasterize_nonzero(tri, 5, 5, 1.0, 1.0);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
            const double want = i + j < 3 ? 1.0 : i + j == 3 ? 0.5 : 0.0;
            EXPECT_NEAR(g.at(i, j), want, 1e-14) << i << "," << j;
        }
}

TEST(ExactCoverage, TriangleMatchesClipping) {
    const Contour tri{{0.2, 0.1}, {5.7, 1.3}, {2.1, 4.9}};
    const std::vector<Contour> polys{tri};
    const CoverageGrid g = rasterize_nonzero(polys, 7, 6, 1.0, 1.0);
    expect_grids_near(g.coverage, clipped_coverage(tri, 7, 6, 1.0, 1.0), 1e-12);
}

TEST(ExactCoverage, RandomConcavePolygonsMatchClippingAndShoelace) {
    std::mt19937 rng(12345);
    for (int trial = 0; trial < 40; ++trial) {
        const double cw = trial % 2 ? 1.0 / 3.0 : 1.0;
        const int w = static_cast<int>(std::lround(12 / cw)), h = 12;
        const Contour star = random_star(rng, 6.0, 6.0, 1.0, 5.5, 5 + trial % 20);
        const std::vector<Contour> polys{star};
        const CoverageGrid g = rasterize_nonzero(polys, w, h, cw, 1.0);
        expect_grids_near(g.coverage, clipped_coverage(star, w, h, cw, 1.0), 1e-11);
        const double area = std::abs(signed_area(polys));
        EXPECT_NEAR(total(g) * cw, area, 1e-9 * area);
    }
}

TEST(ExactCoverage, HoleIsSubtracted) {
    const Contour outer = rect(0.5, 0.5, 5.5, 5.25, true);
    const Contour inner = rect(1.75, 1.6, 4.2, 3.9, false);  // opposite direction
    const std::vector<Contour> polys{outer, inner};
    const CoverageGrid g = rasterize_nonzero(polys, 6, 6, 1.0, 1.0);
    const auto o = clipped_coverage(outer, 6, 6, 1.0, 1.0);
    const auto in = clipped_coverage(inner, 6, 6, 1.0, 1.0);
    for (std::size_t i = 0; i < o.size(); ++i) EXPECT_NEAR(g.coverage[i], o[i] - in[i], 1e-12) << i;
    EXPECT_NEAR(total(g), std::abs(signed_area(polys)), 1e-9);
}

TEST(ExactCoverage, SameDirectionOverlapIsTheUnion) {
    // The two squares overlap inside partially covered cells, where summing
    // signed areas would count the overlap twice.
    const double a[4] = {0.3, 0.2, 2.6, 2.45}, b[4] = {0.9, 0.7, 3.4, 3.1};
    const std::vector<Contour> polys{rect(a[0], a[1], a[2], a[3]), rect(b[0], b[1], b[2], b[3])};
    const CoverageGrid g = rasterize_nonzero(polys, 4, 4, 1.0, 1.0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double ca = overlap(a[0], a[2], i, i + 1.0) * overlap(a[1], a[3], j, j + 1.0);
            const double cb = overlap(b[0], b[2], i, i + 1.0) * overlap(b[1], b[3], j, j + 1.0);
            const double both = overlap(std::max(a[0], b[0]), std::min(a[2], b[2]), i, i + 1.0) *
                                overlap(std::max(a[1], b[1]), std::min(a[3], b[3]), j, j + 1.0);
            EXPECT_NEAR(g.at(i, j), ca + cb - both, 1e-12) << i << "," << j;
        }
}

TEST(ExactCoverage, OverlappingTrianglesAreTheirUnion) {
    // Inclusion-exclusion over convex intersections gives the exact union.
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> coord(0.2, 5.8);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<Contour> tris;
        while (tris.size() < 3) {
            Contour t{{coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
            const std::vector<Contour> one{t};
            if (std::abs(signed_area(one)) < 0.5) continue;
            if (signed_area(one) < 0) std::reverse(t.begin(), t.end());
            tris.push_back(t);
        }
        const CoverageGrid g = rasterize_nonzero(tris, 6, 6, 1.0, 1.0);
        const Contour ab = clip_convex(tris[0], tris[1]), ac = clip_convex(tris[0], tris[2]),
                      bc = clip_convex(tris[1], tris[2]), abc = clip_convex(ab, tris[2]);
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 6; ++i) {
                const auto in_cell = [&](const Contour& c) {
                    return c.empty() ? 0.0 : area_in_rect(c, i, j, i + 1.0, j + 1.0);
                };
                const double want = in_cell(tris[0]) + in_cell(tris[1]) + in_cell(tris[2]) - in_cell(ab) -
                                    in_cell(ac) - in_cell(bc) + in_cell(abc);
                EXPECT_NEAR(g.at(i, j), want, 1e-12) << "trial " << trial << " cell " << i << "," << j;
            }
    }
}

TEST(ExactCoverage, AbuttingSquaresLeaveNoSeam) {
    const std::vector<Contour> polys{rect(0.4, 0.3, 2.37, 2.7), rect(2.37, 0.3, 3.6, 2.7)};
    const CoverageGrid g = rasterize_nonzero(polys, 4, 3, 1.0, 1.0);
    EXPECT_NEAR(g.at(2, 1), 1.0, 1e-15);
    EXPECT_NEAR(g.at(1, 1), 1.0, 1e-15);
    EXPECT_NEAR(total(g), (3.6 - 0.4) * (2.7 - 0.3), 1e-12);
}

TEST(ExactCoverage, OppositeDirectionOverlapCancels) {
    const std::vector<Contour> polys{rect(0.3, 0.2, 2.6, 2.45, true), rect(0.9, 0.7, 3.4, 3.1, false)};
    const CoverageGrid g = rasterize_nonzero(polys, 4, 4, 1.0, 1.0);
    const double both = (2.6 - 0.9) * (2.45 - 0.7);
    const double sym_diff = (2.6 - 0.3) * (2.45 - 0.2) + (3.4 - 0.9) * (3.1 - 0.7) - 2 * both;
    EXPECT_NEAR(total(g), sym_diff, 1e-12);
}

TEST(ExactCoverage, SelfIntersectingBowtieCoversBothLobes) {
    // Signed area is 0; nonzero fill covers both triangles.
    const std::vector<Contour> bowtie{{{0, 0}, {4, 4}, {4, 0}, {0, 4}}};
    EXPECT_NEAR(signed_area(bowtie), 0.0, 1e-15);
    const CoverageGrid g = rasterize_nonzero(bowtie, 4, 4, 1.0, 1.0);
    EXPECT_NEAR(total(g), 8.0, 1e-12);
    // Left lobe: x < min(y, 4 - y); right lobe: x > max(y, 4 - y).
    EXPECT_NEAR(g.at(0, 0), 0.5, 1e-12);
    EXPECT_NEAR(g.at(0, 1), 1.0, 1e-12);
    EXPECT_NEAR(g.at(1, 0), 0.0, 1e-12);
    EXPECT_NEAR(g.at(1, 1), 0.5, 1e-12);
    EXPECT_NEAR(g.at(3, 0), 0.5, 1e-12);
    EXPECT_NEAR(g.at(3, 2), 1.0, 1e-12);
}

TEST(ExactCoverage, WholeColumnTranslationShiftsCoverage) {
    std::mt19937 rng(7);
    const double cw = 1.0 / 3.0;
    const Contour star = random_star(rng, 3.0, 3.0, 0.5, 2.2, 17);
    for (int k : {1, 2, 5}) {
        Contour moved = star;
        for (Point& p : moved) p.x += k * cw;
        const std::vector<Contour> a{star}, b{moved};
        const CoverageGrid ga = rasterize_nonzero(a, 30, 6, cw, 1.0);
        const CoverageGrid gb = rasterize_nonzero(b, 30, 6, cw, 1.0);
        for (int j = 0; j < 6; ++j) {
            for (int i = 0; i < k; ++i) EXPECT_EQ(gb.at(i, j), 0.0);
            for (int i = 0; i + k < 30; ++i) EXPECT_NEAR(gb.at(i + k, j), ga.at(i, j), 1e-12);
        }
    }
}

TEST(ExactCoverage, GeometryOutsideTheGridIsClipped) {
    std::mt19937 rng(99);
    const Contour star = random_star(rng, 0.5, 3.5, 1.0, 4.0, 23);  // crosses all four edges
    const std::vector<Contour> polys{star};
    const CoverageGrid g = rasterize_nonzero(polys, 5, 5, 1.0, 1.0);
    expect_grids_near(g.coverage, clipped_coverage(star, 5, 5, 1.0, 1.0), 1e-11);
    const std::vector<Contour> far{rect(-10, -3, -5, 9)};
    EXPECT_EQ(total(rasterize_nonzero(far, 5, 5, 1.0, 1.0)), 0.0);
    const std::vector<Contour> around{rect(-10, -3, 50, 90)};  // edges outside, cells inside
    EXPECT_NEAR(total(rasterize_nonzero(around, 5, 5, 1.0, 1.0)), 25.0, 1e-12);
}

TEST(ExactCoverage, RejectsBadInputAndToleratesDegenerateContours) {
    const std::vector<Contour> nan{{{0, 0}, {std::nan(""), 1}, {1, 1}}};
    EXPECT_TRUE(rasterize_nonzero(nan, 4, 4, 1, 1).coverage.empty());
    const std::vector<Contour> inf{{{0, 0}, {std::numeric_limits<double>::infinity(), 1}, {1, 1}}};
    EXPECT_TRUE(rasterize_nonzero(inf, 4, 4, 1, 1).coverage.empty());
    const std::vector<Contour> huge{{{0, 0}, {1e13, 1}, {1, 1}}};
    EXPECT_TRUE(rasterize_nonzero(huge, 4, 4, 1, 1).coverage.empty());
    const std::vector<Contour> ok{rect(0, 0, 1, 1)};
    EXPECT_TRUE(rasterize_nonzero(ok, 0, 4, 1, 1).coverage.empty());
    EXPECT_TRUE(rasterize_nonzero(ok, 4, -1, 1, 1).coverage.empty());
    EXPECT_TRUE(rasterize_nonzero(ok, 4, 4, 0, 1).coverage.empty());
    EXPECT_TRUE(rasterize_nonzero(ok, 4, 4, 1, std::nan("")).coverage.empty());
    EXPECT_TRUE(rasterize_nonzero(ok, 1 << 20, 1 << 20, 1, 1).coverage.empty());
    const std::vector<Contour> degenerate{{}, {{1, 1}}, {{0, 0}, {3, 3}}, {{0, 1}, {2, 1}, {3, 1}}};
    const CoverageGrid g = rasterize_nonzero(degenerate, 4, 4, 1, 1);
    ASSERT_EQ(g.coverage.size(), 16u);
    EXPECT_EQ(total(g), 0.0);
}

// ---- Flattening and outline area ----------------------------------------------

double distance_to_polyline(Point p, const Contour& poly) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
        const Point a = poly[i], b = poly[i + 1];
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double len2 = dx * dx + dy * dy;
        const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
    }
    return best;
}

TEST(Flattening, CurvesStayWithinTolerance) {
    const OutlineSegment quad{OutlineSegment::Kind::quadratic, {0, 0}, {7, 13}, {}, {15, 1}};
    const OutlineSegment cubic{OutlineSegment::Kind::cubic, {0, 0}, {2, 14}, {20, -9}, {11, 6}};
    for (const OutlineSegment& s : {quad, cubic}) {
        for (double tol : {1e-2, flatten_tolerance_px}) {
            Contour poly{s.p0};
            flatten_segment(s, tol, poly);
            EXPECT_GT(poly.size(), 3u);
            EXPECT_EQ(poly.back().x, s.p1.x);
            EXPECT_EQ(poly.back().y, s.p1.y);
            for (int i = 0; i <= 2000; ++i) {
                const double t = i / 2000.0, u = 1 - t;
                const Point p = s.kind == OutlineSegment::Kind::quadratic
                                    ? Point{u * u * s.p0.x + 2 * u * t * s.c0.x + t * t * s.p1.x,
                                            u * u * s.p0.y + 2 * u * t * s.c0.y + t * t * s.p1.y}
                                    : Point{u * u * u * s.p0.x + 3 * u * u * t * s.c0.x +
                                                3 * u * t * t * s.c1.x + t * t * t * s.p1.x,
                                            u * u * u * s.p0.y + 3 * u * u * t * s.c0.y +
                                                3 * u * t * t * s.c1.y + t * t * t * s.p1.y};
                ASSERT_LE(distance_to_polyline(p, poly), tol * (1 + 1e-9));
            }
        }
    }
    Contour line{{0, 0}};
    flatten_segment({OutlineSegment::Kind::line, {0, 0}, {}, {}, {3, 4}}, flatten_tolerance_px, line);
    EXPECT_EQ(line.size(), 2u);
}

TEST(Flattening, OutlineAreaIsExactForCurves) {
    // A quadratic "circle" of four arcs, and a cubic one: the closed-form area
    // must match a very fine polygon's shoelace area.
    const auto quad = [](Point a, Point c, Point b) {
        return OutlineSegment{OutlineSegment::Kind::quadratic, a, c, {}, b};
    };
    const std::vector<OutlineContour> q{{quad({1, 0}, {1, 1}, {0, 1}), quad({0, 1}, {-1, 1}, {-1, 0}),
                                         quad({-1, 0}, {-1, -1}, {0, -1}), quad({0, -1}, {1, -1}, {1, 0})}};
    const double k = 0.5522847498;
    const auto cub = [](Point a, Point c0, Point c1, Point b) {
        return OutlineSegment{OutlineSegment::Kind::cubic, a, c0, c1, b};
    };
    const std::vector<OutlineContour> c{
        {cub({1, 0}, {1, k}, {k, 1}, {0, 1}), cub({0, 1}, {-k, 1}, {-1, k}, {-1, 0}),
         cub({-1, 0}, {-1, -k}, {-k, -1}, {0, -1}), cub({0, -1}, {k, -1}, {1, -k}, {1, 0})}};
    for (const auto* outline : {&q, &c}) {
        const double exact = outline_signed_area(*outline);
        const auto fine = flatten_outline(*outline, {1.0, 0.0, 0.0}, 1e-9);
        EXPECT_NEAR(-signed_area(fine), exact, 1e-8);  // the placement flips y
    }
    EXPECT_NEAR(outline_signed_area(q), 2.0 + 4.0 / 3.0, 1e-14);  // diamond plus 4 parabolic segments
}

}  // namespace
