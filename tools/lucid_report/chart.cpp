#include "tools/lucid_report/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/utf8.hpp>

namespace lucid::report {

namespace {

// [SECTION] Geometry and colours

constexpr int image_width = 880, image_height = 520;
constexpr double plot_left = 84, plot_right = image_width - 40, plot_top = 78, plot_bottom = image_height - 72;
constexpr double title_size = 18, label_size = 13, tick_size = 12, point_label_size = 12;
constexpr double point_radius = 5, default_radius = 7.5;

constexpr Rgba8 paper{255, 255, 255, 255};
constexpr Rgba8 ink{28, 31, 38, 255};
constexpr Rgba8 muted{88, 94, 106, 255};
constexpr Rgba8 grid{231, 234, 240, 255};
constexpr Rgba8 axis{120, 126, 138, 255};
constexpr Rgba8 point_fill{47, 111, 208, 255};
constexpr Rgba8 sweep_line{160, 186, 228, 255};
constexpr Rgba8 default_fill{226, 88, 34, 255};
constexpr Rgba8 default_ring{150, 48, 12, 255};

// [SECTION] Axes

struct Axis {
    double lo = 0, hi = 1;  // in axis space: the value, or log10 of it
    bool log = false;
    std::vector<double> ticks;  // values (not logs)
    double step = 1;            // linear tick step, for label decimals

    double to_axis(double v) const { return log ? std::log10(v) : v; }
    double fraction(double v) const { return (to_axis(v) - lo) / (hi - lo); }
};

double nice_step(double raw) {
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
        if (raw <= m * decade) return m * decade;
    }
    return 10 * decade;
}

void linear_ticks(Axis& a, double lo, double hi) {
    a.step = nice_step((hi - lo) / 5);
    for (double t = std::ceil(lo / a.step) * a.step; t <= hi + 1e-9 * a.step; t += a.step) {
        a.ticks.push_back(std::abs(t) < 1e-12 * a.step ? 0.0 : t);
    }
}

// Pads the data range by 6% each side; a non-negative y range starts at 0
// when its minimum is small against its maximum (the honest baseline).
Axis make_axis(double min, double max, bool log, bool allow_zero) {
    Axis a;
    a.log = log;
    double lo = a.to_axis(min), hi = a.to_axis(max);
    if (hi - lo < 1e-12) {
        const double pad = log ? 0.15 : std::max(std::abs(lo) * 0.1, 1e-3);
        lo -= pad;
        hi += pad;
    } else {
        const double pad = 0.06 * (hi - lo);
        const bool from_zero = allow_zero && !log && min >= 0 && min < 0.35 * max;
        lo = from_zero ? 0 : lo - pad;
        hi += pad;
    }
    a.lo = lo;
    a.hi = hi;
    if (!log) {
        linear_ticks(a, lo, hi);
        return a;
    }
    const double decades = hi - lo;
    const std::vector<double> multipliers = decades < 1.0   ? std::vector<double>{1, 2, 3, 5}
                                            : decades < 2.5 ? std::vector<double>{1, 2, 5}
                                                            : std::vector<double>{1};
    for (int k = static_cast<int>(std::floor(lo)); k <= static_cast<int>(std::ceil(hi)); ++k) {
        for (double m : multipliers) {
            const double v = m * std::pow(10.0, k);
            if (std::log10(v) >= lo - 1e-9 && std::log10(v) <= hi + 1e-9) a.ticks.push_back(v);
        }
    }
    if (a.ticks.size() < 2) {  // a narrow log range: plain steps read better
        a.ticks.clear();
        linear_ticks(a, std::pow(10.0, lo), std::pow(10.0, hi));
    }
    return a;
}

std::string tick_label(const Axis& a, double v) {
    if (v == 0) return "0";
    const double unit = a.log ? std::abs(v) : a.step;
    int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(unit) - 1e-9)));
    if (!a.log && std::abs(a.step * std::pow(10.0, decimals) - std::round(a.step * std::pow(10.0, decimals))) > 1e-6)
        ++decimals;  // steps such as 2.5
    if (a.log) {
        // 1.5e-3 needs one digit more than its decade.
        while (decimals < 9 && std::abs(v * std::pow(10.0, decimals) - std::round(v * std::pow(10.0, decimals))) > 1e-6)
            ++decimals;
    }
    return fixed(v, decimals);
}

// [SECTION] Drawing

struct Box {
    double x0, y0, x1, y1;
    bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    double overlap_area(const Box& o) const {
        const double w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
        return w > 0 && h > 0 ? w * h : 0;
    }
};

enum class Align { left, center, right };

class Canvas {
public:
    Canvas(HeadlessSession& gl, const Font& regular, const Font& bold) : gl_(gl), regular_(regular), bold_(bold) {}

    DrawList& list() { return list_; }

    Status rect(double x, double y, double w, double h, Rgba8 color) { return list_.add_rect(x, y, w, h, color); }

    Status disc(double cx, double cy, double r, Rgba8 fill, Rgba8 ring = {0, 0, 0, 0}, float ring_width = 0) {
        RectStyle style{fill, CornerRadii::all(static_cast<float>(r)), ring_width, ring};
        return list_.add_rect(cx - r, cy - r, 2 * r, 2 * r, style);
    }

    // A line as a row of overlapping round dots: DrawList has axis-aligned
    // primitives only, and dots 0.75 px apart read as one smooth stroke.
    Status line(double x0, double y0, double x1, double y1, double width, Rgba8 color) {
        const double length = std::hypot(x1 - x0, y1 - y0);
        const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.75)));
        for (int i = 0; i <= steps; ++i) {
            const double t = static_cast<double>(i) / steps;
            if (auto ok = disc(x0 + t * (x1 - x0), y0 + t * (y1 - y0), width / 2, color); !ok) return ok;
        }
        return Ok{};
    }

    // Width and height (ascent + descent) of a label.
    Result<Box> measure(const std::string& utf8, double size, bool bold) const {
        auto line = layout_line(bold ? bold_ : regular_, size, decode_utf8(utf8));
        if (!line) return line.error();
        return Box{0, -line->ascent, line->advance, line->descent};
    }

    // Draws a label and returns its box. `baseline` is the text's baseline.
    Result<Box> text(const std::string& utf8, double x, double baseline, double size, Rgba8 color, bool bold = false,
                     Align align = Align::left) {
        const Font& font = bold ? bold_ : regular_;
        auto line = layout_line(font, size, decode_utf8(utf8));
        if (!line) return line.error();
        const double left = align == Align::left ? x : align == Align::center ? x - line->advance / 2 : x - line->advance;
        TextStyle style;
        style.color = color;
        if (auto ok = list_.add_text(gl_.cache, font, size, *line, left, baseline, style); !ok) return ok.error();
        return Box{left, baseline - line->ascent, left + line->advance, baseline + line->descent};
    }

private:
    HeadlessSession& gl_;
    const Font& regular_;
    const Font& bold_;
    DrawList list_;
};

Status check_chart(const Chart& chart) {
    if (chart.points.empty())
        return make_error(ErrorCode::invalid_argument, "chart \"" + chart.title + "\" has no points");
    for (const ChartPoint& p : chart.points) {
        if (!std::isfinite(p.cost) || !std::isfinite(p.error))
            return make_error(ErrorCode::invalid_argument,
                              "chart \"" + chart.title + "\": point \"" + p.label + "\" is not finite");
        if (chart.log_x && p.cost <= 0)
            return make_error(ErrorCode::invalid_argument, "chart \"" + chart.title + "\": point \"" + p.label +
                                                               "\" has a cost that is not positive on a log axis");
    }
    return Ok{};
}

#define LUCID_TRY(expr)                        \
    if (auto lucid_try_ = (expr); !lucid_try_) \
        return lucid_try_.error();

}  // namespace

Result<ChartPainter> ChartPainter::create(const std::string& dejavu_dir) {
    auto regular = Font::load_file(dejavu_dir + "/DejaVuSans.ttf");
    if (!regular) return regular.error();
    auto bold = Font::load_file(dejavu_dir + "/DejaVuSans-Bold.ttf");
    if (!bold) return bold.error();
    return ChartPainter(std::move(regular).value(), std::move(bold).value());
}

Result<ImageRgba8> ChartPainter::draw(HeadlessSession& gl, const Chart& chart) const {
    LUCID_TRY(check_chart(chart));
    gl.cache.begin_frame();
    Canvas canvas(gl, regular_, bold_);

    double min_cost = chart.points[0].cost, max_cost = min_cost;
    double min_error = chart.points[0].error, max_error = min_error;
    for (const ChartPoint& p : chart.points) {
        min_cost = std::min(min_cost, p.cost);
        max_cost = std::max(max_cost, p.cost);
        min_error = std::min(min_error, p.error);
        max_error = std::max(max_error, p.error);
    }
    const Axis x_axis = make_axis(min_cost, max_cost, chart.log_x, false);
    const Axis y_axis = make_axis(min_error, max_error, false, true);
    const auto px = [&](double v) { return plot_left + x_axis.fraction(v) * (plot_right - plot_left); };
    const auto py = [&](double v) { return plot_bottom - y_axis.fraction(v) * (plot_bottom - plot_top); };

    // Title, y label above its axis (Lucid draws no rotated text), legend.
    LUCID_TRY(canvas.text(chart.title, 20, 34, title_size, ink, true));
    LUCID_TRY(canvas.text(chart.y_label, 20, 62, label_size, muted));
    {
        double right = plot_right;
        auto legend_entry = [&](const std::string& label, Rgba8 fill, double r) -> Status {
            auto box = canvas.measure(label, label_size, false);
            if (!box) return box.error();
            const double text_left = right - box->x1;
            if (auto ok = canvas.text(label, text_left, 62, label_size, muted); !ok) return ok.error();
            if (auto ok = canvas.disc(text_left - 6 - r, 62 - 4.5, r, fill); !ok) return ok;
            right = text_left - 6 - 2 * r - 18;
            return Ok{};
        };
        LUCID_TRY(legend_entry("default", default_fill, default_radius - 1.5));
        LUCID_TRY(legend_entry("measured setting", point_fill, point_radius));
    }

    // Grid and ticks, then the axes over them.
    for (double t : y_axis.ticks) {
        const double v = std::round(py(t));
        LUCID_TRY(canvas.rect(plot_left, v, plot_right - plot_left, 1, grid));
        LUCID_TRY(canvas.rect(plot_left - 5, v, 5, 1, axis));
        LUCID_TRY(canvas.text(tick_label(y_axis, t), plot_left - 9, v + 4.5, tick_size, muted, false, Align::right));
    }
    for (double t : x_axis.ticks) {
        const double h = std::round(px(t));
        LUCID_TRY(canvas.rect(h, plot_top, 1, plot_bottom - plot_top, grid));
        LUCID_TRY(canvas.rect(h, plot_bottom, 1, 5, axis));
        LUCID_TRY(canvas.text(tick_label(x_axis, t), h + 0.5, plot_bottom + 21, tick_size, muted, false, Align::center));
    }
    LUCID_TRY(canvas.rect(plot_left, plot_top, 1, plot_bottom - plot_top + 1, axis));
    LUCID_TRY(canvas.rect(plot_left, plot_bottom, plot_right - plot_left, 1, axis));
    const bool says_log = chart.x_label.find("log") != std::string::npos;
    const std::string x_title = chart.x_label + (chart.log_x && !says_log ? "  (log scale)" : "");
    LUCID_TRY(canvas.text(x_title, (plot_left + plot_right) / 2, image_height - 22, label_size, muted, false,
                          Align::center));

    if (chart.connect_points) {
        for (std::size_t i = 1; i < chart.points.size(); ++i) {
            const ChartPoint &a = chart.points[i - 1], &b = chart.points[i];
            LUCID_TRY(canvas.line(px(a.cost), py(a.error), px(b.cost), py(b.error), 2, sweep_line));
        }
    }

    // Points, the default last so that it sits on top.
    std::vector<Box> taken;  // what labels must not cover: the points and the sweep line
    for (const ChartPoint& p : chart.points) {
        const double r = p.is_default ? default_radius : point_radius;
        taken.push_back({px(p.cost) - r - 2, py(p.error) - r - 2, px(p.cost) + r + 2, py(p.error) + r + 2});
    }
    if (chart.connect_points) {
        for (std::size_t i = 1; i < chart.points.size(); ++i) {
            const double x0 = px(chart.points[i - 1].cost), y0 = py(chart.points[i - 1].error);
            const double x1 = px(chart.points[i].cost), y1 = py(chart.points[i].error);
            const int steps = std::max(1, static_cast<int>(std::hypot(x1 - x0, y1 - y0) / 4));
            for (int k = 0; k <= steps; ++k) {
                const double t = static_cast<double>(k) / steps, sx = x0 + t * (x1 - x0), sy = y0 + t * (y1 - y0);
                taken.push_back({sx - 2, sy - 2, sx + 2, sy + 2});
            }
        }
    }
    // Labels: the first of sixteen places around the point that stays inside
    // the plot and clear of every point, the line and other labels; else the
    // least covered (covering another label counts most). Default first, so
    // it gets the best place.
    struct Placed {
        const ChartPoint* point;
        Box box;
        double ascent;
    };
    std::vector<Placed> placed;
    std::vector<const ChartPoint*> order;
    for (const ChartPoint& p : chart.points) order.push_back(&p);
    std::stable_partition(order.begin(), order.end(), [](const ChartPoint* p) { return p->is_default; });
    const Box plot{plot_left + 2, plot_top, plot_right, plot_bottom - 2};
    for (const ChartPoint* p : order) {
        if (p->label.empty()) continue;
        auto size = canvas.measure(p->label, point_label_size, p->is_default);
        if (!size) return size.error();
        const double w = size->x1, ascent = -size->y0, h = ascent + size->y1;
        const double cx = px(p->cost), cy = py(p->error);
        Box best{};
        double best_cost = -1;
        for (const double gap : {(p->is_default ? default_radius : point_radius) + 5, h + 14}) {
            const double places[8][2] = {{cx + gap, cy - h / 2},             {cx - gap - w, cy - h / 2},
                                         {cx - w / 2, cy - gap - h},         {cx - w / 2, cy + gap},
                                         {cx + gap * 0.7, cy - gap - h},     {cx + gap * 0.7, cy + gap},
                                         {cx - gap * 0.7 - w, cy - gap - h}, {cx - gap * 0.7 - w, cy + gap}};
            for (const auto& place : places) {
                const Box b{place[0], place[1], place[0] + w, place[1] + h};
                double cost = 0;
                for (const Box& t : taken) cost += b.overlap_area(t);
                for (const Placed& other : placed) cost += 3 * b.overlap_area(other.box);
                const double inside = Box{std::max(b.x0, plot.x0), std::max(b.y0, plot.y0), std::min(b.x1, plot.x1),
                                          std::min(b.y1, plot.y1)}
                                          .overlap_area(b);
                cost += 4 * (w * h - inside);
                if (best_cost < 0 || cost < best_cost) {
                    best_cost = cost;
                    best = b;
                }
                if (cost == 0) break;
            }
            if (best_cost == 0) break;
        }
        placed.push_back({p, best, ascent});
    }

    // Plates under everything, so no point is ever hidden; then the points,
    // the default last so that it sits on top; then the text over all.
    for (const Placed& l : placed) {
        LUCID_TRY(canvas.rect(l.box.x0 - 2, l.box.y0 - 1, l.box.x1 - l.box.x0 + 4, l.box.y1 - l.box.y0 + 2, paper));
    }
    for (int pass = 0; pass < 2; ++pass) {
        for (const ChartPoint& p : chart.points) {
            if (p.is_default != (pass == 1)) continue;
            if (p.is_default) {
                LUCID_TRY(canvas.disc(px(p.cost), py(p.error), default_radius, default_fill, default_ring, 1.5f));
            } else {
                LUCID_TRY(canvas.disc(px(p.cost), py(p.error), point_radius, point_fill));
            }
        }
    }
    for (const Placed& l : placed) {
        LUCID_TRY(canvas.text(l.point->label, l.box.x0, std::round(l.box.y0 + l.ascent), point_label_size,
                              l.point->is_default ? default_ring : ink, l.point->is_default));
    }

    return render_offscreen(gl.renderer, canvas.list(), gl.glyphs, image_width, image_height, paper);
}

}  // namespace lucid::report
