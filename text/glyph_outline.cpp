#include "text/glyph_outline.hpp"

#include <cstdint>
#include <limits>

#include "text/font_validation_detail.hpp"

namespace lucid {

namespace {

using fontcheck::Bytes;
using Coord = decltype(stbtt_vertex{}.x);

constexpr int max_component_depth = 8;  // as the validator bounds it

// Composite flags (OpenType 'glyf').
constexpr std::uint16_t args_are_words = 0x0001;
constexpr std::uint16_t args_are_xy = 0x0002;
constexpr std::uint16_t any_scale = 0x0008 | 0x0040 | 0x0080;  // scale, x and y scale, 2x2
constexpr std::uint16_t more_components = 0x0020;

// Builds vertices in half units from whole-unit inputs; `ok` turns false
// when one does not fit.
struct Writer {
    std::vector<stbtt_vertex>& out;
    bool ok = true;

    static bool fits(int half) {
        return half >= std::numeric_limits<Coord>::min() && half <= std::numeric_limits<Coord>::max();
    }
    // (x, y) and (cx, cy) are already in half units.
    void add(unsigned char type, int x, int y, int cx = 0, int cy = 0) {
        if (!fits(x) || !fits(y) || !fits(cx) || !fits(cy)) ok = false;
        stbtt_vertex v{};
        v.type = type;
        v.x = static_cast<Coord>(x);
        v.y = static_cast<Coord>(y);
        v.cx = static_cast<Coord>(cx);
        v.cy = static_cast<Coord>(cy);
        out.push_back(v);
    }
};

// The glyf slice of `glyph`, as stbtt__GetGlyfOffset finds it; empty for a
// glyph without an outline.
Bytes glyph_slice(const Font& font, GlyphId glyph) {
    const stbtt_fontinfo& info = font.stb_info();
    const Bytes file(font.bytes());
    const auto loca = static_cast<std::uint64_t>(info.loca), glyf = static_cast<std::uint64_t>(info.glyf);
    std::uint64_t begin = 0, end = 0;
    if (info.indexToLocFormat == 0) {
        begin = glyf + 2ull * file.u16(loca + 2ull * glyph);
        end = glyf + 2ull * file.u16(loca + 2ull * glyph + 2);
    } else {
        begin = glyf + file.u32(loca + 4ull * glyph);
        end = glyf + file.u32(loca + 4ull * glyph + 4);
    }
    return begin < end ? file.sub(begin, end - begin) : Bytes();
}

// A simple glyph, contour by contour, with stb's choice of start points and
// segment order. Coordinates are doubled; implied points are the sums.
bool simple_outline(Bytes g, std::uint32_t contours, Writer& w) {
    // Reused between glyphs (a simple glyph never contains another).
    thread_local fontcheck::SimpleGlyphPoints pts;
    if (!fontcheck::decode_simple_glyph(g, contours, pts)) return false;
    const std::size_t n = pts.flags.size();
    w.out.reserve(w.out.size() + n + 2 * contours);  // stb's own bound
    const auto on = [&](std::size_t i) { return (pts.flags[i] & 1) != 0; };
    const auto X = [&](std::size_t i) { return 2 * int{pts.xs[i]}; };
    const auto Y = [&](std::size_t i) { return 2 * int{pts.ys[i]}; };
    bool start_off = false, was_off = false;
    int sx = 0, sy = 0, scx = 0, scy = 0, cx = 0, cy = 0;  // half units
    const auto close = [&] {
        if (start_off) {
            if (was_off) w.add(STBTT_vcurve, (cx + scx) / 2, (cy + scy) / 2, cx, cy);
            w.add(STBTT_vcurve, sx, sy, scx, scy);
        } else {
            w.add(was_off ? STBTT_vcurve : STBTT_vline, sx, sy, was_off ? cx : 0, was_off ? cy : 0);
        }
    };
    std::size_t next_move = 0, contour = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i == next_move) {
            if (i != 0) close();
            start_off = !on(i);
            if (start_off) {
                if (i + 1 >= n) return false;  // stb would read past the points (the validator refuses it)
                scx = X(i);
                scy = Y(i);
                if (!on(i + 1)) {
                    sx = (X(i) + X(i + 1)) / 2;  // exact: both are even
                    sy = (Y(i) + Y(i + 1)) / 2;
                } else {
                    sx = X(i + 1);
                    sy = Y(i + 1);
                    ++i;  // the start point is that next one
                }
            } else {
                sx = X(i);
                sy = Y(i);
            }
            w.add(STBTT_vmove, sx, sy);
            was_off = false;
            if (contour >= pts.contour_ends.size()) return false;
            next_move = std::size_t{pts.contour_ends[contour++]} + 1;
        } else if (!on(i)) {
            if (was_off) w.add(STBTT_vcurve, (cx + X(i)) / 2, (cy + Y(i)) / 2, cx, cy);
            cx = X(i);
            cy = Y(i);
            was_off = true;
        } else {
            w.add(was_off ? STBTT_vcurve : STBTT_vline, X(i), Y(i), was_off ? cx : 0, was_off ? cy : 0);
            was_off = false;
        }
    }
    if (n > 0) close();
    return true;
}

bool outline(const Font& font, GlyphId glyph, int depth, Writer& w);

// Components placed by offsets only, appended in order.
bool composite_outline(const Font& font, Bytes g, int depth, Writer& w) {
    std::uint64_t p = 10;
    for (;;) {
        if (!g.has(p, 4)) return false;
        const std::uint16_t flags = g.u16(p), component = g.u16(p + 2);
        p += 4;
        if (!(flags & args_are_xy) || (flags & any_scale)) return false;
        int dx = 0, dy = 0;
        if (flags & args_are_words) {
            if (!g.has(p, 4)) return false;
            dx = g.s16(p);
            dy = g.s16(p + 2);
            p += 4;
        } else {
            if (!g.has(p, 2)) return false;
            dx = static_cast<std::int8_t>(g.u8(p));
            dy = static_cast<std::int8_t>(g.u8(p + 1));
            p += 2;
        }
        const std::size_t first = w.out.size();
        if (!outline(font, component, depth + 1, w)) return false;
        // stb moves every field of the component's vertices, lines and moves included.
        for (std::size_t i = first; i < w.out.size(); ++i) {
            stbtt_vertex& v = w.out[i];
            const int x = v.x + 2 * dx, y = v.y + 2 * dy, cx = v.cx + 2 * dx, cy = v.cy + 2 * dy;
            if (!Writer::fits(x) || !Writer::fits(y) || !Writer::fits(cx) || !Writer::fits(cy)) return false;
            v.x = static_cast<Coord>(x);
            v.y = static_cast<Coord>(y);
            v.cx = static_cast<Coord>(cx);
            v.cy = static_cast<Coord>(cy);
        }
        if (!(flags & more_components)) return true;
    }
}

bool outline(const Font& font, GlyphId glyph, int depth, Writer& w) {
    if (depth > max_component_depth || glyph >= font.glyph_count()) return false;
    const Bytes g = glyph_slice(font, glyph);
    if (g.size() == 0) return true;  // no outline
    if (g.size() < 10) return false;
    const std::int16_t contours = g.s16(0);
    if (contours > 0) return simple_outline(g, static_cast<std::uint32_t>(contours), w);
    if (contours < 0) return composite_outline(font, g, depth, w);
    return true;  // zero contours: stb lists nothing
}

}  // namespace

std::optional<std::vector<stbtt_vertex>> half_unit_outline(const Font& font, GlyphId glyph) {
    const stbtt_fontinfo& info = font.stb_info();
    if (info.cff.size != 0 || info.glyf == 0) return std::nullopt;  // CFF outlines: stb's own
    std::vector<stbtt_vertex> vertices;
    Writer w{vertices};
    if (!outline(font, glyph, 0, w) || !w.ok) return std::nullopt;
    return vertices;
}

}  // namespace lucid
