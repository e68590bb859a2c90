#include "reference/exact_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace lucid::reference {

namespace {

constexpr long long max_cells = 1LL << 26;
constexpr int max_side = 1 << 20;
// Far beyond any glyph, small enough that coordinate differences can't overflow.
constexpr double max_coordinate = 1e12;

// An edge clipped to one row of cells, in cell units (cells are 1 x 1).
struct Segment {
    double y0, y1;  // y0 < y1, or y0 == y1 for a horizontal edge
    double x0, x1;  // x at y0 and at y1
    int dir;        // +1 when the original edge runs towards larger y, 0 if horizontal

    double xmin() const { return std::min(x0, x1); }
    double xmax() const { return std::max(x0, x1); }
    double x_at(double y) const {
        if (y <= y0) return x0;
        if (y >= y1) return x1;
        return x0 + (x1 - x0) * ((y - y0) / (y1 - y0));
    }
};

// One boundary of a sub-band: a straight piece from (xa, ya) to (xb, yb).
struct Cut {
    double xa, xb;
    int dir;
};

// Mean over a straight piece running from x = xa to x = xb (uniformly in y)
// of clamp(x - c, 0, 1): the fraction of column [c, c+1) lying left of the
// piece. Split at c and c+1 so each part is linear and no cancellation occurs.
double mean_left_fraction(double xa, double xb, double c) {
    const double lo = std::min(xa, xb);
    const double hi = std::max(xa, xb);
    const double c1 = c + 1.0;
    if (hi <= c) return 0.0;
    if (lo >= c1) return 1.0;
    const double len = hi - lo;
    if (len <= 0.0) return lo - c;
    const double a = std::max(lo, c);
    const double b = std::min(hi, c1);
    const double ramp = (b - a) * (0.5 * (a + b) - c);
    const double full = hi > c1 ? hi - std::max(lo, c1) : 0.0;
    return (ramp + full) / len;
}

int clamp_to_int(double v, int lo, int hi) {
    if (!(v > lo)) return lo;  // also catches NaN
    if (v >= hi) return hi;
    return static_cast<int>(v);
}

// Fills one row of cells from the segments crossing it.
class RowFiller {
public:
    // Accumulates into `row` (cells of one grid row) the coverage of `segs`.
    void fill(std::span<double> row, std::vector<Segment>& segs, double row_top) {
        row_ = row;
        std::sort(segs.begin(), segs.end(),
                  [](const Segment& a, const Segment& b) { return a.xmin() < b.xmin(); });
        // Clusters: maximal groups of segments with overlapping x ranges. The
        // vertical strip between two clusters holds no edge, so its winding is
        // constant; count it once, with a horizontal ray through the row.
        const double ray_y = row_top + 0.5;
        int winding = 0;
        double prev_right = 0.0;
        std::size_t begin = 0;
        while (begin < segs.size()) {
            std::size_t end = begin + 1;
            double right = segs[begin].xmax();
            while (end < segs.size() && segs[end].xmin() <= right) {
                right = std::max(right, segs[end].xmax());
                ++end;
            }
            const double left = segs[begin].xmin();
            if (winding != 0 && begin > 0) add_span({prev_right, prev_right, 0}, {left, left, 0}, 1.0);
            const std::span<const Segment> cluster(segs.data() + begin, end - begin);
            fill_cluster(cluster, winding, left, right, row_top);
            for (const Segment& s : cluster)
                if (s.y0 <= ray_y && ray_y < s.y1) winding += s.dir;
            prev_right = right;
            begin = end;
        }
    }

private:
    // `cluster` is sorted by xmin; `winding` is the winding left of it.
    void fill_cluster(std::span<const Segment> cluster, int winding, double left, double right,
                      double row_top) {
        ys_.clear();
        ys_.push_back(row_top);
        ys_.push_back(row_top + 1.0);
        for (const Segment& s : cluster) {
            ys_.push_back(s.y0);
            ys_.push_back(s.y1);
        }
        for (std::size_t i = 0; i < cluster.size(); ++i)
            for (std::size_t j = i + 1; j < cluster.size() && cluster[j].xmin() <= cluster[i].xmax(); ++j)
                add_crossing(cluster[i], cluster[j]);
        std::sort(ys_.begin(), ys_.end());
        ys_.erase(std::unique(ys_.begin(), ys_.end()), ys_.end());

        by_top_.clear();
        for (const Segment& s : cluster)
            if (s.dir != 0) by_top_.push_back(&s);
        std::sort(by_top_.begin(), by_top_.end(),
                  [](const Segment* a, const Segment* b) { return a->y0 < b->y0; });

        active_.clear();
        std::size_t next = 0;
        for (std::size_t k = 0; k + 1 < ys_.size(); ++k) {
            const double ya = ys_[k];
            const double yb = ys_[k + 1];
            std::erase_if(active_, [ya](const Segment* s) { return s->y1 <= ya; });
            while (next < by_top_.size() && by_top_[next]->y0 <= ya) active_.push_back(by_top_[next++]);
            // Every active segment now spans [ya, yb] and none cross inside it.
            cuts_.clear();
            for (const Segment* s : active_) cuts_.push_back({s->x_at(ya), s->x_at(yb), s->dir});
            std::sort(cuts_.begin(), cuts_.end(),
                      [](const Cut& a, const Cut& b) { return a.xa + a.xb < b.xa + b.xb; });
            fill_sub_band(winding, left, right, yb - ya);
        }
    }

    void fill_sub_band(int winding, double left, double right, double h) {
        Cut open{left, left, 0};
        for (const Cut& cut : cuts_) {
            const int before = winding;
            winding += cut.dir;
            if (before == 0 && winding != 0) open = cut;
            if (before != 0 && winding == 0) add_span(open, cut, h);
        }
        if (winding != 0) add_span(open, {right, right, 0}, h);
    }

    void add_crossing(const Segment& a, const Segment& b) {
        const double lo = std::max(a.y0, b.y0);
        const double hi = std::min(a.y1, b.y1);
        if (!(hi > lo)) return;
        const double d_lo = a.x_at(lo) - b.x_at(lo);
        const double d_hi = a.x_at(hi) - b.x_at(hi);
        if ((d_lo < 0.0 && d_hi > 0.0) || (d_lo > 0.0 && d_hi < 0.0)) {
            const double y = lo + (hi - lo) * (d_lo / (d_lo - d_hi));
            if (y > lo && y < hi) ys_.push_back(y);
        }
    }

    // Adds the area between cuts l and r (l left of r) over a sub-band of height h.
    void add_span(const Cut& l, const Cut& r, double h) {
        const int width = static_cast<int>(row_.size());
        const double lo = std::floor(std::min(l.xa, l.xb));
        const double hi = std::floor(std::max(r.xa, r.xb));
        if (hi < 0.0 || lo >= width) return;
        const int first = clamp_to_int(lo, 0, width - 1);
        const int last = clamp_to_int(hi, 0, width - 1);
        for (int c = first; c <= last; ++c) {
            const double cd = c;
            row_[static_cast<std::size_t>(c)] +=
                h * (mean_left_fraction(r.xa, r.xb, cd) - mean_left_fraction(l.xa, l.xb, cd));
        }
    }

    std::span<double> row_;
    std::vector<double> ys_;
    std::vector<const Segment*> by_top_;
    std::vector<const Segment*> active_;
    std::vector<Cut> cuts_;
};

// Splits the edge a -> b (cell units) into the rows it crosses.
void bucket_edge(Point a, Point b, std::vector<std::vector<Segment>>& rows) {
    const int height = static_cast<int>(rows.size());
    if (a.y == b.y) {
        // A horizontal edge changes no winding count, but one inside a row
        // separates the regions above and below it: kept (dir 0) so that it
        // joins the x clusters it spans. On a row boundary it separates nothing.
        const double r = std::floor(a.y);
        if (a.y != r && a.y > 0.0 && a.y < height)
            rows[static_cast<std::size_t>(r)].push_back({a.y, a.y, a.x, b.x, 0});
        return;
    }
    const int dir = b.y > a.y ? 1 : -1;
    const Point top = dir > 0 ? a : b;
    const Point bottom = dir > 0 ? b : a;
    const int first = clamp_to_int(std::floor(top.y), 0, height);
    const int last = clamp_to_int(std::ceil(bottom.y), 0, height);
    const auto x_at = [&](double y) {
        if (y <= top.y) return top.x;
        if (y >= bottom.y) return bottom.x;
        return top.x + (bottom.x - top.x) * ((y - top.y) / (bottom.y - top.y));
    };
    for (int r = first; r < last; ++r) {
        const double y0 = std::max(top.y, static_cast<double>(r));
        const double y1 = std::min(bottom.y, static_cast<double>(r) + 1.0);
        if (y1 > y0) rows[static_cast<std::size_t>(r)].push_back({y0, y1, x_at(y0), x_at(y1), dir});
    }
}

}  // namespace

double CoverageGrid::at(int column, int row) const {
    return coverage[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(column)];
}

double signed_area(std::span<const Contour> contours) {
    double twice = 0.0;
    for (const Contour& c : contours) {
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Point& p = c[i];
            const Point& q = c[(i + 1) % c.size()];
            twice += p.x * q.y - q.x * p.y;
        }
    }
    return 0.5 * twice;
}

CoverageGrid rasterize_nonzero(std::span<const Contour> contours, int width, int height, double cell_w,
                               double cell_h) {
    if (width <= 0 || height <= 0 || width > max_side || height > max_side ||
        static_cast<long long>(width) * height > max_cells)
        return {};
    if (!std::isfinite(cell_w) || !std::isfinite(cell_h) || !(cell_w > 0.0) || !(cell_h > 0.0)) return {};

    std::vector<std::vector<Segment>> rows(static_cast<std::size_t>(height));
    for (const Contour& contour : contours) {
        for (const Point& p : contour)
            if (!(std::abs(p.x / cell_w) <= max_coordinate) || !(std::abs(p.y / cell_h) <= max_coordinate))
                return {};  // also rejects NaN
        for (std::size_t i = 0; i < contour.size(); ++i) {
            const Point& p = contour[i];
            const Point& q = contour[(i + 1) % contour.size()];
            bucket_edge({p.x / cell_w, p.y / cell_h}, {q.x / cell_w, q.y / cell_h}, rows);
        }
    }

    CoverageGrid grid;
    grid.width = width;
    grid.height = height;
    grid.coverage.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0);
    RowFiller filler;
    for (int r = 0; r < height; ++r) {
        std::vector<Segment>& segs = rows[static_cast<std::size_t>(r)];
        if (segs.empty()) continue;
        const std::span<double> row(grid.coverage.data() + static_cast<std::size_t>(r) * width,
                                    static_cast<std::size_t>(width));
        filler.fill(row, segs, r);
    }
    // Exact values lie in [0, 1]; clamp away the last-bit rounding residue.
    for (double& v : grid.coverage) v = std::clamp(v, 0.0, 1.0);
    return grid;
}

}  // namespace lucid::reference
