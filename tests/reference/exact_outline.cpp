#include "reference/exact_outline.hpp"

#include "text/stb_truetype.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace lucid::reference {

namespace {

constexpr int max_composite_depth = 16;
constexpr std::size_t max_glyph_points = 1u << 20;
constexpr double max_curve_pieces = 1 << 16;

Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
double length(Point a) { return std::hypot(a.x, a.y); }
Point midpoint(Point a, Point b) { return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}; }

Point evaluate(const OutlineSegment& s, double t) {
    const double u = 1.0 - t;
    switch (s.kind) {
    case OutlineSegment::Kind::line: return u * s.p0 + t * s.p1;
    case OutlineSegment::Kind::quadratic: return (u * u) * s.p0 + (2.0 * u * t) * s.c0 + (t * t) * s.p1;
    case OutlineSegment::Kind::cubic:
        return (u * u * u) * s.p0 + (3.0 * u * u * t) * s.c0 + (3.0 * u * t * t) * s.c1 + (t * t * t) * s.p1;
    }
    return s.p1;
}

Point derivative(const OutlineSegment& s, double t) {
    const double u = 1.0 - t;
    switch (s.kind) {
    case OutlineSegment::Kind::line: return s.p1 - s.p0;
    case OutlineSegment::Kind::quadratic: return (2.0 * u) * (s.c0 - s.p0) + (2.0 * t) * (s.p1 - s.c0);
    case OutlineSegment::Kind::cubic:
        return (3.0 * u * u) * (s.c0 - s.p0) + (6.0 * u * t) * (s.c1 - s.c0) + (3.0 * t * t) * (s.p1 - s.c1);
    }
    return {};
}

// Upper bound of |B''(t)| over [0, 1].
double second_derivative_bound(const OutlineSegment& s) {
    switch (s.kind) {
    case OutlineSegment::Kind::line: return 0.0;
    case OutlineSegment::Kind::quadratic: return 2.0 * length(s.p0 - 2.0 * s.c0 + s.p1);
    case OutlineSegment::Kind::cubic:
        return 6.0 * std::max(length(s.p0 - 2.0 * s.c0 + s.c1), length(s.c0 - 2.0 * s.c1 + s.p1));
    }
    return 0.0;
}

// ---- Bounds-checked big-endian reads ----------------------------------------

class Bytes {
public:
    explicit Bytes(std::span<const std::uint8_t> data) : data_(data) {}
    bool has(std::size_t offset, std::size_t count) const {
        return offset <= data_.size() && count <= data_.size() - offset;
    }
    // Reads past the end yield 0 and clear ok().
    std::uint8_t u8(std::size_t at) {
        if (!has(at, 1)) return fail();
        return data_[at];
    }
    std::uint16_t u16(std::size_t at) {
        if (!has(at, 2)) return fail();
        return static_cast<std::uint16_t>(data_[at] << 8 | data_[at + 1]);
    }
    std::uint32_t u32(std::size_t at) {
        if (!has(at, 4)) return fail();
        return std::uint32_t{data_[at]} << 24 | std::uint32_t{data_[at + 1]} << 16 |
               std::uint32_t{data_[at + 2]} << 8 | data_[at + 3];
    }
    std::int16_t s16(std::size_t at) { return static_cast<std::int16_t>(u16(at)); }
    std::int8_t s8(std::size_t at) { return static_cast<std::int8_t>(u8(at)); }
    bool ok() const { return ok_; }

private:
    std::uint8_t fail() {
        ok_ = false;
        return 0;
    }
    std::span<const std::uint8_t> data_;
    bool ok_ = true;
};

struct Table {
    std::size_t offset = 0;
    std::size_t length = 0;
    bool present = false;
};

struct RawPoint {
    Point p;
    bool on_curve;
};
using RawContour = std::vector<RawPoint>;

// Turns TrueType points into segments, inserting the implied on-curve point
// halfway between consecutive off-curve points (halving is exact in binary).
// The start point is chosen as stb_truetype does, so segment lists line up.
OutlineContour segments_from_points(const RawContour& pts) {
    OutlineContour out;
    const std::size_t n = pts.size();
    if (n < 2) return out;
    // Start on point 0, else on point 1 (point 0 then comes last), else
    // halfway between them (and every point follows, point 0 last).
    Point start = pts[0].p;
    std::size_t first = 1;      // the first point after the start
    std::size_t count = n - 1;  // points that follow the start, cyclically
    if (!pts[0].on_curve && pts[1].on_curve) {
        start = pts[1].p;
        first = 2;
    } else if (!pts[0].on_curve) {
        start = midpoint(pts[0].p, pts[1].p);
        count = n;
    }
    Point current = start;
    std::optional<Point> control;
    const auto emit_to = [&](Point end) {
        if (control)
            out.push_back({OutlineSegment::Kind::quadratic, current, *control, {}, end});
        else
            out.push_back({OutlineSegment::Kind::line, current, {}, {}, end});
        current = end;
    };
    for (std::size_t k = 0; k < count; ++k) {
        const RawPoint& q = pts[(first + k) % n];
        if (q.on_curve) {
            emit_to(q.p);
            control.reset();
        } else {
            if (control) emit_to(midpoint(*control, q.p));
            control = q.p;
        }
    }
    emit_to(start);
    return out;
}

}  // namespace

// ---- Flattening and area ---------------------------------------------------------

void flatten_segment(const OutlineSegment& segment, double tolerance, Contour& out) {
    if (!std::isfinite(tolerance) || !(tolerance > 0.0)) tolerance = flatten_tolerance_px;
    const double bound = second_derivative_bound(segment);
    // Linear interpolation over a parameter step 1/n errs by at most |B''| / (8 n^2).
    const double wanted = std::ceil(std::sqrt(bound / (8.0 * tolerance)));
    const int n = std::isfinite(wanted) ? static_cast<int>(std::clamp(wanted, 1.0, max_curve_pieces)) : 1;
    for (int i = 1; i < n; ++i) out.push_back(evaluate(segment, static_cast<double>(i) / n));
    out.push_back(segment.p1);
}

std::vector<Contour> flatten_outline(std::span<const OutlineContour> outline, const Placement& placement,
                                     double tolerance) {
    std::vector<Contour> polygons;
    for (const OutlineContour& contour : outline) {
        if (contour.empty()) continue;
        Contour poly{placement.apply(contour.front().p0)};
        for (const OutlineSegment& s : contour) {
            const OutlineSegment placed{s.kind, placement.apply(s.p0), placement.apply(s.c0),
                                        placement.apply(s.c1), placement.apply(s.p1)};
            flatten_segment(placed, tolerance, poly);
        }
        poly.pop_back();  // the closing point repeats the first
        if (poly.size() >= 3) polygons.push_back(std::move(poly));
    }
    return polygons;
}

double outline_signed_area(std::span<const OutlineContour> outline) {
    // (1/2) * integral of x y' - y x': a polynomial of degree <= 5 in t, which
    // 3-point Gauss-Legendre quadrature integrates exactly.
    const double r = std::sqrt(0.6);
    const std::array<double, 3> nodes{0.5 * (1.0 - r), 0.5, 0.5 * (1.0 + r)};
    const std::array<double, 3> weights{5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
    double area = 0.0;
    for (const OutlineContour& contour : outline)
        for (const OutlineSegment& s : contour)
            for (std::size_t i = 0; i < nodes.size(); ++i)
                area += 0.5 * weights[i] * cross(evaluate(s, nodes[i]), derivative(s, nodes[i]));
    return area;
}

// ---- ReferenceFont --------------------------------------------------------------

struct ReferenceFont::Impl {
    std::span<const std::uint8_t> file;
    stbtt_fontinfo info{};
    Table glyf, loca;
    int units_per_em = 0;
    int loca_format = 0;

    std::optional<std::vector<RawContour>> glyph_points(int glyph, int depth) const;
    std::optional<std::vector<OutlineContour>> cff_outline(int glyph) const;
};

namespace {

bool set_error(std::string* error, const char* message) {
    if (error) *error = message;
    return false;
}

// Reads the table directory at `face`, checking that every table lies inside
// the file, and returns the tables we read ourselves.
bool read_directory(Bytes& bytes, std::size_t face, Table& head, Table& glyf, Table& loca) {
    const std::uint16_t count = bytes.u16(face + 4);
    if (!bytes.ok() || !bytes.has(face + 12, std::size_t{count} * 16)) return false;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t rec = face + 12 + 16 * i;
        const std::uint32_t offset = bytes.u32(rec + 8);
        const std::uint32_t len = bytes.u32(rec + 12);
        if (!bytes.has(offset, len)) return false;
        const Table t{offset, len, true};
        const std::uint32_t tag = bytes.u32(rec);
        if (tag == 0x68656164u) head = t;  // 'head'
        if (tag == 0x676C7966u) glyf = t;  // 'glyf'
        if (tag == 0x6C6F6361u) loca = t;  // 'loca'
    }
    return bytes.ok();
}

}  // namespace

std::optional<ReferenceFont> ReferenceFont::open(std::span<const std::uint8_t> file, int face_index,
                                                 std::string* error) {
    Bytes bytes(file);
    if (face_index < 0 || file.size() < 12 || file.size() > 0x7fffffffu) {
        set_error(error, "not a font file (too short or too large) or negative face index");
        return std::nullopt;
    }
    // stb_truetype reads a collection header without knowing the file size.
    if (bytes.u32(0) == 0x74746366u &&  // 'ttcf'
        !bytes.has(12, std::size_t{bytes.u32(8)} * 4)) {
        set_error(error, "truncated font collection header");
        return std::nullopt;
    }
    const int face = stbtt_GetFontOffsetForIndex(file.data(), face_index);
    if (face < 0) {
        set_error(error, "no such face in the font file");
        return std::nullopt;
    }
    auto impl = std::make_unique<Impl>();
    impl->file = file;
    Table head;
    if (!read_directory(bytes, static_cast<std::size_t>(face), head, impl->glyf, impl->loca) ||
        !head.present || head.length < 54) {
        set_error(error, "malformed table directory or head table");
        return std::nullopt;
    }
    if (!stbtt_InitFont(&impl->info, file.data(), face)) {
        set_error(error, "stb_truetype rejected the font");
        return std::nullopt;
    }
    impl->units_per_em = bytes.u16(head.offset + 18);
    impl->loca_format = bytes.s16(head.offset + 50);
    if (impl->units_per_em <= 0 || impl->info.numGlyphs <= 0) {
        set_error(error, "font has no glyphs or no em size");
        return std::nullopt;
    }
    if (impl->info.cff.size == 0 && (!impl->glyf.present || !impl->loca.present)) {
        set_error(error, "font has neither glyf/loca nor CFF outlines");
        return std::nullopt;
    }
    return ReferenceFont(std::move(impl));
}

ReferenceFont::ReferenceFont(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ReferenceFont::ReferenceFont(ReferenceFont&&) noexcept = default;
ReferenceFont& ReferenceFont::operator=(ReferenceFont&&) noexcept = default;
ReferenceFont::~ReferenceFont() = default;

int ReferenceFont::units_per_em() const { return impl_->units_per_em; }
int ReferenceFont::glyph_count() const { return impl_->info.numGlyphs; }
bool ReferenceFont::is_cff() const { return impl_->info.cff.size != 0; }

int ReferenceFont::glyph_index(char32_t code_point) const {
    if (code_point > 0x10FFFF) return 0;
    const int g = stbtt_FindGlyphIndex(&impl_->info, static_cast<int>(code_point));
    return g >= 0 && g < glyph_count() ? g : 0;
}

int ReferenceFont::advance_units(int glyph) const {
    if (glyph < 0 || glyph >= glyph_count()) return 0;
    int advance = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&impl_->info, glyph, &advance, &lsb);
    return advance;
}

int ReferenceFont::kerning_units(int left, int right) const {
    if (left < 0 || right < 0 || left >= glyph_count() || right >= glyph_count()) return 0;
    return stbtt_GetGlyphKernAdvance(&impl_->info, left, right);
}

std::optional<std::vector<OutlineContour>> ReferenceFont::outline(int glyph) const {
    if (glyph < 0 || glyph >= glyph_count()) return std::nullopt;
    if (is_cff()) return impl_->cff_outline(glyph);
    const auto points = impl_->glyph_points(glyph, 0);
    if (!points) return std::nullopt;
    std::vector<OutlineContour> result;
    for (const RawContour& c : *points) {
        OutlineContour segs = segments_from_points(c);
        if (!segs.empty()) result.push_back(std::move(segs));
    }
    return result;
}

// CFF charstrings: stb_truetype's parser is the only one we have; it
// truncates coordinates to whole font units.
std::optional<std::vector<OutlineContour>> ReferenceFont::Impl::cff_outline(int glyph) const {
    stbtt_vertex* v = nullptr;
    const int n = stbtt_GetGlyphShape(&info, glyph, &v);
    std::vector<OutlineContour> result;
    Point start, current;
    const auto close = [&] {
        if (result.empty() || result.back().empty()) return;
        if (current.x != start.x || current.y != start.y)
            result.back().push_back({OutlineSegment::Kind::line, current, {}, {}, start});
    };
    for (int i = 0; i < n; ++i) {
        const Point p{static_cast<double>(v[i].x), static_cast<double>(v[i].y)};
        const Point c0{static_cast<double>(v[i].cx), static_cast<double>(v[i].cy)};
        const Point c1{static_cast<double>(v[i].cx1), static_cast<double>(v[i].cy1)};
        if (v[i].type == STBTT_vmove) {
            close();
            result.emplace_back();
            start = current = p;
            continue;
        }
        if (result.empty()) result.emplace_back();  // no leading move: start at the origin
        if (v[i].type == STBTT_vline)
            result.back().push_back({OutlineSegment::Kind::line, current, {}, {}, p});
        else if (v[i].type == STBTT_vcurve)
            result.back().push_back({OutlineSegment::Kind::quadratic, current, c0, {}, p});
        else if (v[i].type == STBTT_vcubic)
            result.back().push_back({OutlineSegment::Kind::cubic, current, c0, c1, p});
        current = p;
    }
    close();
    if (v) stbtt_FreeShape(&info, v);
    std::erase_if(result, [](const OutlineContour& c) { return c.empty(); });
    return result;
}

// Reads a glyph's points in font units; composites are resolved recursively
// with their affine transforms applied in double.
std::optional<std::vector<RawContour>> ReferenceFont::Impl::glyph_points(int glyph, int depth) const {
    if (depth > max_composite_depth || glyph < 0 || glyph >= info.numGlyphs) return std::nullopt;
    Bytes bytes(file);
    const auto g = static_cast<std::size_t>(glyph);
    std::size_t begin, end;
    if (loca_format == 0) {
        begin = std::size_t{bytes.u16(loca.offset + 2 * g)} * 2;
        end = std::size_t{bytes.u16(loca.offset + 2 * g + 2)} * 2;
    } else {
        begin = bytes.u32(loca.offset + 4 * g);
        end = bytes.u32(loca.offset + 4 * g + 4);
    }
    const std::size_t loca_bytes = (loca_format == 0 ? 2 : 4) * (g + 2);
    if (!bytes.ok() || loca_bytes > loca.length || begin > end || end > glyf.length) return std::nullopt;
    std::vector<RawContour> contours;
    if (begin == end) return contours;  // no outline (space)

    Bytes data(file.subspan(glyf.offset + begin, end - begin));
    const int contour_count = data.s16(0);
    if (!data.ok()) return std::nullopt;

    if (contour_count >= 0) {
        std::vector<std::size_t> ends;
        for (int c = 0; c < contour_count; ++c) {
            const std::size_t e = data.u16(10 + 2 * static_cast<std::size_t>(c));
            if (!ends.empty() && e < ends.back()) return std::nullopt;
            ends.push_back(e);
        }
        const std::size_t point_count = ends.empty() ? 0 : ends.back() + 1;
        std::size_t at = 10 + 2 * static_cast<std::size_t>(contour_count);
        at += 2 + data.u16(at);  // skip the instructions
        std::vector<std::uint8_t> flags;
        flags.reserve(point_count);
        while (flags.size() < point_count && data.ok()) {
            const std::uint8_t f = data.u8(at++);
            std::size_t repeat = 1;
            if (f & 0x08) repeat += data.u8(at++);
            for (std::size_t r = 0; r < repeat && flags.size() < point_count; ++r) flags.push_back(f);
        }
        std::vector<RawPoint> points(point_count);
        // Coordinates are deltas: a byte with a sign flag, a repeat of the
        // previous value, or a signed 16-bit word.
        const auto read_axis = [&](std::uint8_t short_bit, std::uint8_t same_bit, double Point::*axis) {
            long value = 0;
            for (std::size_t i = 0; i < point_count; ++i) {
                const std::uint8_t f = flags[i];
                if (f & short_bit) {
                    const int d = data.u8(at++);
                    value += (f & same_bit) ? d : -d;
                } else if (!(f & same_bit)) {
                    value += data.s16(at);
                    at += 2;
                }
                points[i].p.*axis = static_cast<double>(value);
            }
        };
        read_axis(0x02, 0x10, &Point::x);
        read_axis(0x04, 0x20, &Point::y);
        if (!data.ok()) return std::nullopt;
        std::size_t first = 0;
        for (std::size_t e : ends) {
            RawContour contour;
            for (std::size_t i = first; i <= e; ++i) contour.push_back({points[i].p, (flags[i] & 0x01) != 0});
            first = e + 1;
            contours.push_back(std::move(contour));
        }
        return contours;
    }

    // Composite glyph: components, each a glyph with a 2x2 matrix and an offset.
    std::size_t at = 10;
    std::size_t total_points = 0;
    std::uint16_t flags = 0;
    do {
        flags = data.u16(at);
        const int component = data.u16(at + 2);
        at += 4;
        int arg1, arg2;
        const bool xy_values = flags & 0x0002;
        if (flags & 0x0001) {  // ARG_1_AND_2_ARE_WORDS
            arg1 = xy_values ? data.s16(at) : data.u16(at);
            arg2 = xy_values ? data.s16(at + 2) : data.u16(at + 2);
            at += 4;
        } else {
            arg1 = xy_values ? data.s8(at) : data.u8(at);
            arg2 = xy_values ? data.s8(at + 1) : data.u8(at + 1);
            at += 2;
        }
        double a = 1.0, b = 0.0, c = 0.0, d = 1.0;  // x' = a x + c y, y' = b x + d y
        const auto f2dot14 = [&](std::size_t offset) { return data.s16(offset) / 16384.0; };
        if (flags & 0x0008) {  // WE_HAVE_A_SCALE
            a = d = f2dot14(at);
            at += 2;
        } else if (flags & 0x0040) {  // WE_HAVE_AN_X_AND_Y_SCALE
            a = f2dot14(at);
            d = f2dot14(at + 2);
            at += 4;
        } else if (flags & 0x0080) {  // WE_HAVE_A_TWO_BY_TWO
            a = f2dot14(at);
            b = f2dot14(at + 2);
            c = f2dot14(at + 4);
            d = f2dot14(at + 6);
            at += 8;
        }
        if (!data.ok()) return std::nullopt;
        auto child = glyph_points(component, depth + 1);
        if (!child) return std::nullopt;
        for (RawContour& contour : *child)
            for (RawPoint& q : contour) q.p = {a * q.p.x + c * q.p.y, b * q.p.x + d * q.p.y};
        Point offset;
        if (xy_values) {
            offset = {static_cast<double>(arg1), static_cast<double>(arg2)};
            // SCALED_COMPONENT_OFFSET, unless UNSCALED_COMPONENT_OFFSET (the default) is also set.
            if ((flags & 0x0800) && !(flags & 0x1000))
                offset = {a * offset.x + c * offset.y, b * offset.x + d * offset.y};
        } else {
            // Point matching: the parent's point arg1 meets the child's point arg2.
            const auto nth = [](const std::vector<RawContour>& cs,
                                std::size_t index) -> std::optional<Point> {
                for (const RawContour& contour : cs) {
                    if (index < contour.size()) return contour[index].p;
                    index -= contour.size();
                }
                return std::nullopt;
            };
            const auto parent = nth(contours, static_cast<std::size_t>(arg1));
            const auto own = nth(*child, static_cast<std::size_t>(arg2));
            if (!parent || !own) return std::nullopt;
            offset = *parent - *own;
        }
        for (RawContour& contour : *child) {
            total_points += contour.size();
            for (RawPoint& q : contour) q.p = q.p + offset;
            contours.push_back(std::move(contour));
        }
        if (total_points > max_glyph_points) return std::nullopt;
    } while (flags & 0x0020);  // MORE_COMPONENTS
    return contours;
}

}  // namespace lucid::reference
