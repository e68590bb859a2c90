// loca + glyf, checked as stbtt__GetGlyfOffset and stbtt__GetGlyphShapeTT
// read them. A glyph whose own data is damaged (or that uses one that is)
// goes into bad_glyphs; only a loca too short for numGlyphs rejects the font.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "text/font_validation_detail.hpp"

namespace lucid::fontcheck {
namespace {

// stb recurses into components without limit; real fonts nest 1-3 deep.
constexpr std::uint32_t kMaxComponentDepth = 8;
// Bound on the vertices stb writes and copies for one glyph (it re-copies the
// accumulated outline for every component), so a composite DAG cannot make
// one GetGlyphShape call take minutes.
constexpr std::uint64_t kMaxGlyphWork = std::uint64_t{1} << 22;
// Repeat flags let ~540 bytes describe 65536 points, so the points of all
// glyphs are bounded too (a large CJK font has a few million).
constexpr std::uint64_t kMaxFontPoints = std::uint64_t{1} << 26;

std::uint64_t add_capped(std::uint64_t a, std::uint64_t b) {
    return std::min(a + b, kMaxGlyphWork + 1);  // both <= cap + 1: no overflow
}

// Composite flags (OpenType 'glyf').
constexpr std::uint16_t kArgsAreWords = 0x0001;
constexpr std::uint16_t kArgsAreXY = 0x0002;
constexpr std::uint16_t kHaveScale = 0x0008;
constexpr std::uint16_t kMoreComponents = 0x0020;
constexpr std::uint16_t kHaveXYScale = 0x0040;
constexpr std::uint16_t kHaveTwoByTwo = 0x0080;

// Simple-glyph point flags.
constexpr std::uint8_t kOnCurve = 0x01;
constexpr std::uint8_t kRepeat = 0x08;

// Bounds of the coordinates stb puts in a glyph's vertices (x, y, cx, cy).
struct Box {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    void add(double x, double y) {
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
};

// A component placement as stb applies it: x' = m * (a x + c y + e),
// y' = n * (b x + d y + f), with m = |(a, b)| and n = |(c, d)|.
struct Component {
    std::uint16_t glyph = 0;
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
};

struct Glyph {
    bool bad = false;
    std::vector<Component> components;  // non-empty only for a composite
    std::uint64_t vertices = 0;         // vertices stb produces (upper bound)
    std::uint64_t work = 0;             // vertices written + copied + calls
    std::uint32_t height = 0;           // composite nesting below this glyph
    bool has_box = false;               // false: stb returns no vertices
    Box box;
};

// stb converts a transformed component coordinate (a float) to short, which
// is undefined behaviour out of range; the margin covers float rounding.
bool place(const Component& c, const Box& child, Box& out) {
    const double m = std::sqrt(c.a * c.a + c.b * c.b), n = std::sqrt(c.c * c.c + c.d * c.d);
    for (const double x : {child.x0, child.x1})
        for (const double y : {child.y0, child.y1}) {
            const double px = m * (c.a * x + c.c * y + c.e), py = n * (c.b * x + c.d * y + c.f);
            if (std::fabs(px) > 32766 || std::fabs(py) > 32766) return false;
            out.add(px < 0 ? px - 1 : px + 1, py < 0 ? py - 1 : py + 1);
        }
    return true;
}

// One coordinate array as stb decodes it: a 1-byte delta when short_bit is
// set (sign from same_bit), nothing when only same_bit is set, else a 2-byte
// delta. Each vertex keeps the running sum cast to int16. (The int32 sum
// cannot overflow: 65536 points of at most 32768.)
bool decode_axis(Bytes g, std::uint64_t& p, const std::vector<std::uint8_t>& flags, std::uint8_t short_bit,
                 std::uint8_t same_bit, std::vector<std::int16_t>& out) {
    std::int32_t v = 0;
    out.clear();
    for (const std::uint8_t fl : flags) {
        if (fl & short_bit) {
            if (!g.has(p, 1)) return false;
            const std::int32_t delta = g.u8(p++);
            v += (fl & same_bit) ? delta : -delta;
        } else if (!(fl & same_bit)) {
            if (!g.has(p, 2)) return false;
            v += g.s16(p);
            p += 2;
        }
        out.push_back(static_cast<std::int16_t>(v));
    }
    return true;
}

}  // namespace

bool decode_simple_glyph(Bytes g, std::uint32_t contours, SimpleGlyphPoints& out) {
    out.flags.clear();
    out.contour_ends.clear();
    if (contours == 0 || !g.has(10, 2ull * contours + 2)) return false;
    for (std::uint32_t i = 0; i < contours; ++i) {
        const std::uint16_t end = g.u16(10 + 2ull * i);
        if (i > 0 && end <= out.contour_ends.back()) return false;  // endPtsOfContours must increase
        out.contour_ends.push_back(end);
    }
    const std::uint32_t points = std::uint32_t{out.contour_ends.back()} + 1;
    std::uint64_t p = 12 + 2ull * contours + g.u16(10 + 2ull * contours);  // past the instructions
    if (p > g.size()) return false;

    out.flags.assign(points, 0);
    std::uint8_t flag = 0;
    std::uint32_t repeat = 0;
    for (std::uint32_t i = 0; i < points; ++i) {
        if (repeat == 0) {
            if (!g.has(p, 1)) return false;
            flag = g.u8(p++);
            if (flag & kRepeat) {
                if (!g.has(p, 1)) return false;
                repeat = g.u8(p++);
            }
        } else {
            --repeat;
        }
        out.flags[i] = flag;
    }
    return decode_axis(g, p, out.flags, 0x02, 0x10, out.xs) && decode_axis(g, p, out.flags, 0x04, 0x20, out.ys);
}

namespace {

// A simple glyph (numberOfContours > 0) inside its slice `g`.
bool check_simple(Bytes g, std::uint32_t contours, SimpleGlyphPoints& pts, Glyph& out) {
    // The caller counts pts.flags.size() as this glyph's points, decoded or not.
    if (!decode_simple_glyph(g, contours, pts)) return false;
    const std::vector<std::uint8_t>& flags = pts.flags;
    const std::uint32_t points = static_cast<std::uint32_t>(flags.size());
    // A contour starting off-curve makes stb look at the next point; for a
    // final one-point contour that is one past its vertex buffer.
    const std::uint32_t last_start = contours == 1 ? 0 : std::uint32_t{pts.contour_ends[contours - 2]} + 1;
    if (last_start == points - 1 && !(flags[points - 1] & kOnCurve)) return false;
    const std::vector<std::int16_t>&xs = pts.xs, &ys = pts.ys;

    out.vertices = points + 2ull * contours;  // stb's own allocation bound
    out.work = out.vertices;
    out.has_box = true;  // midpoints stay inside; line vertices carry cx = cy = 0
    for (std::uint32_t i = 0; i < points; ++i) out.box.add(xs[i], ys[i]);
    return true;
}

// A composite glyph's component records, read as stb reads them.
bool parse_composite(Bytes g, std::uint32_t num_glyphs, std::vector<Component>& components) {
    std::uint64_t p = 10;
    auto f2dot14 = [&](std::uint64_t at) { return g.s16(at) / 16384.0; };
    for (;;) {
        if (!g.has(p, 4)) return false;
        const std::uint16_t flags = g.u16(p);
        Component c;
        c.glyph = g.u16(p + 2);
        p += 4;
        // Point-matching placement (no ARGS_ARE_XY_VALUES) hits an assert in stb.
        if (!(flags & kArgsAreXY)) return false;
        const std::uint64_t args = (flags & kArgsAreWords) ? 4 : 2;
        const std::uint64_t scale = (flags & kHaveScale) ? 2 : (flags & kHaveXYScale) ? 4 : (flags & kHaveTwoByTwo) ? 8 : 0;
        if (!g.has(p, args + scale)) return false;
        if (args == 4) {
            c.e = g.s16(p), c.f = g.s16(p + 2);
        } else {
            c.e = static_cast<std::int8_t>(g.u8(p)), c.f = static_cast<std::int8_t>(g.u8(p + 1));
        }
        p += args;
        if (scale == 2) {
            c.a = c.d = f2dot14(p);
        } else if (scale == 4) {
            c.a = f2dot14(p), c.d = f2dot14(p + 2);
        } else if (scale == 8) {
            c.a = f2dot14(p), c.b = f2dot14(p + 2), c.c = f2dot14(p + 4), c.d = f2dot14(p + 6);
        }
        p += scale;
        if (c.glyph >= num_glyphs) return false;
        components.push_back(c);
        if (!(flags & kMoreComponents)) return true;
    }
}

// Walks the component graph depth-first without recursion (a chain can be
// numGlyphs long), marking cycles, deep nesting, costly glyphs, placements
// out of stb's int16 range and glyphs that use a bad one.
void check_components(std::vector<Glyph>& glyphs) {
    enum : std::uint8_t { kNew, kActive, kDone };
    std::vector<std::uint8_t> state(glyphs.size(), kNew);
    struct Frame {
        std::uint32_t glyph;
        std::size_t next;
    };
    std::vector<Frame> stack;
    for (std::uint32_t root = 0; root < glyphs.size(); ++root) {
        if (state[root] != kNew) continue;
        if (glyphs[root].components.empty()) {
            state[root] = kDone;
            continue;
        }
        state[root] = kActive;
        stack.push_back({root, 0});
        while (!stack.empty()) {
            Frame& f = stack.back();
            Glyph& g = glyphs[f.glyph];
            if (f.next == g.components.size()) {
                if (g.height > kMaxComponentDepth || g.work > kMaxGlyphWork) g.bad = true;
                state[f.glyph] = kDone;
                stack.pop_back();
                continue;
            }
            const Component& placement = g.components[f.next];
            const std::uint16_t c = placement.glyph;
            if (state[c] == kNew && !glyphs[c].components.empty()) {
                state[c] = kActive;
                stack.push_back({c, 0});  // f and g are not used after this
                continue;
            }
            ++f.next;
            if (state[c] == kActive) {  // a cycle: stb would recurse forever
                g.bad = true;
                continue;
            }
            state[c] = kDone;
            const Glyph& child = glyphs[c];
            if (child.bad) {
                g.bad = true;
                continue;
            }
            if (child.has_box) {
                if (!place(placement, child.box, g.box)) g.bad = true;
                g.has_box = true;
            }
            g.height = std::max(g.height, std::min(child.height + 1, kMaxComponentDepth + 1));
            g.vertices = add_capped(g.vertices, child.vertices);
            // the call, the child's own work, and the copy of the outline so far
            g.work = add_capped(add_capped(g.work, 1 + child.work), g.vertices);
        }
    }
}

}  // namespace

Status check_glyf(Bytes loca, Bytes glyf, int index_to_loc_format, std::uint32_t num_glyphs,
                  std::vector<std::uint32_t>& bad_glyphs) {
    const std::uint64_t entry = index_to_loc_format == 0 ? 2 : 4;
    const std::uint64_t need = entry * (std::uint64_t{num_glyphs} + 1);
    if (loca.size() < need)
        return table_error("loca", "is " + num(loca.size()) + " bytes but numGlyphs=" +
                                       num(num_glyphs) + " needs at least " + num(need));
    auto offset = [&](std::uint32_t g) -> std::uint64_t {
        return index_to_loc_format == 0 ? 2ull * loca.u16(2ull * g) : loca.u32(4ull * g);
    };

    std::vector<Glyph> glyphs(num_glyphs);
    std::uint64_t points = 0;
    SimpleGlyphPoints pts;
    for (std::uint32_t i = 0; i < num_glyphs; ++i) {
        Glyph& g = glyphs[i];
        const std::uint64_t begin = offset(i), end = offset(i + 1);
        if (begin > end || end > glyf.size()) {
            g.bad = true;
            continue;
        }
        if (begin == end) continue;  // empty glyph: stb reads nothing
        const Bytes slice = glyf.sub(begin, end - begin);
        if (slice.size() < 10) {  // numberOfContours + bounding box
            g.bad = true;
            continue;
        }
        const std::int16_t contours = slice.s16(0);
        if (contours > 0) {
            g.bad = !check_simple(slice, static_cast<std::uint32_t>(contours), pts, g);
            if ((points += pts.flags.size()) > kMaxFontPoints)
                return table_error("glyf", "has more than " + num(kMaxFontPoints) + " points in all");
        } else if (contours < 0) {  // stb treats any negative count as composite
            if (!parse_composite(slice, num_glyphs, g.components)) {
                g.bad = true;
                g.components.clear();
            }
        }
    }
    check_components(glyphs);
    for (std::uint32_t i = 0; i < num_glyphs; ++i)
        if (glyphs[i].bad) bad_glyphs.push_back(i);
    return Ok{};
}

}  // namespace lucid::fontcheck
