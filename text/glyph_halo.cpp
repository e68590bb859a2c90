#include <lucid/text/glyph_halo.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace lucid {

namespace {

// Twelve directions, 30 degrees apart.
constexpr std::array<std::array<float, 2>, 12> directions{{{1.0f, 0.0f}, {0.8660254f, 0.5f}, {0.5f, 0.8660254f},
                                                           {0.0f, 1.0f}, {-0.5f, 0.8660254f}, {-0.8660254f, 0.5f},
                                                           {-1.0f, 0.0f}, {-0.8660254f, -0.5f}, {-0.5f, -0.8660254f},
                                                           {0.0f, -1.0f}, {0.5f, -0.8660254f}, {0.8660254f, -0.5f}}};

// exp(-1.125 * (i*i + j*j)) for i*i + j*j = 0, 1, 2: a Gaussian on a 3x3
// grid 1.5 sigma apart, normalized over the grid.
constexpr float soft_weights[3] = {0.36761911f, 0.11934845f, 0.03874677f};

// The outline's taps: the centre and one ring, and a second ring past 1.5 px.
bool has_inner_ring(float radius) { return radius > 1.5f; }

// A texel's grey coverage: the mean of its three subpixels.
float grey_of(const std::uint8_t* p) {
    constexpr float third = 1.0f / (3.0f * 255.0f);
    return static_cast<float>(p[0]) * third + static_cast<float>(p[1]) * third + static_cast<float>(p[2]) * third;
}

// Bilinear between texel centres (i + 0.5) of any grey image `texel(x, y)`.
template <class Texel>
float bilinear(const Texel& texel, float qx, float qy) {
    const float ux = qx - 0.5f, uy = qy - 0.5f;
    const int ix = static_cast<int>(std::floor(ux)), iy = static_cast<int>(std::floor(uy));
    const float fx = ux - static_cast<float>(ix), fy = uy - static_cast<float>(iy);
    const float a = texel(ix, iy), b = texel(ix + 1, iy);
    const float c = texel(ix, iy + 1), d = texel(ix + 1, iy + 1);
    const float top = a + (b - a) * fx, bottom = c + (d - c) * fx;
    return top + (bottom - top) * fy;
}

// The halo's taps around q, over a grey image that reads zero outside the glyph.
template <class Texel>
float halo_taps(const Texel& texel, float qx, float qy, const GlyphHalo& halo) {
    if (halo.shape == HaloShape::soft) {
        const float step = 1.5f * halo.radius;
        float sum = 0.0f;
        for (int j = -1; j <= 1; ++j) {
            for (int i = -1; i <= 1; ++i) {
                sum += soft_weights[i * i + j * j] *
                       bilinear(texel, qx + static_cast<float>(i) * step, qy + static_cast<float>(j) * step);
            }
        }
        return sum;
    }
    float m = bilinear(texel, qx, qy);
    for (const auto& d : directions) m = std::max(m, bilinear(texel, qx + d[0] * halo.radius, qy + d[1] * halo.radius));
    if (has_inner_ring(halo.radius)) {
        const float r = 0.5f * halo.radius;
        for (const auto& d : directions) m = std::max(m, bilinear(texel, qx + d[0] * r, qy + d[1] * r));
    }
    return m;
}

// How far from q the taps reach along x or y.
float tap_reach(const GlyphHalo& halo) { return halo.shape == HaloShape::soft ? 1.5f * halo.radius : halo.radius; }

int taps(const GlyphHalo& halo) {
    if (halo.shape == HaloShape::soft) return 9;
    return has_inner_ring(halo.radius) ? 25 : 13;
}

}  // namespace

int glyph_halo_margin(const GlyphHalo& halo) {
    if (halo.shape == HaloShape::none || !(halo.radius > 0.0f)) return 0;
    // Grey coverage is non-zero up to half a texel past the bitmap, so the
    // halo is up to reach + 0.5 past it; every subpixel sample of the texel
    // `margin` outside lies at least reach + 0.5 + 1/6 away.
    return static_cast<int>(std::ceil(tap_reach(halo) + 0.5f));
}

float glyph_halo_at(const GlyphBitmap& g, float qx, float qy, const GlyphHalo& halo) {
    if (g.empty()) return 0.0f;
    const auto texel = [&g](int x, int y) {
        if (x < 0 || y < 0 || x >= g.width || y >= g.height) return 0.0f;
        return grey_of(&g.rgb[(static_cast<std::size_t>(y) * g.width + x) * 3]);
    };
    return halo_taps(texel, qx, qy, halo);
}

GlyphBitmap make_glyph_halo(const GlyphBitmap& g, const GlyphHalo& halo) {
    GlyphBitmap out;
    const int margin = glyph_halo_margin(halo);
    if (g.empty() || margin == 0) return out;
    out.width = g.width + 2 * margin + 1;
    out.height = g.height + 2 * margin;
    out.left = g.left - margin;
    out.top = g.top - margin;
    out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
    // The grey coverage once, with a zero border no tap reaches past: the
    // same values as glyph_halo_at reads, without a bounds check per read
    // (which were most of the cost).
    const int border = margin + static_cast<int>(std::ceil(tap_reach(halo))) + 2;
    const int gw = g.width + 2 * border + 2, gh = g.height + 2 * border + 2;
    std::vector<float> grey(static_cast<std::size_t>(gw) * gh, 0.0f);
    for (int y = 0; y < g.height; ++y) {
        for (int x = 0; x < g.width; ++x) {
            grey[static_cast<std::size_t>(y + border) * gw + x + border] =
                grey_of(&g.rgb[(static_cast<std::size_t>(y) * g.width + x) * 3]);
        }
    }
    const auto texel = [&grey, gw, border](int x, int y) {
        return grey[static_cast<std::size_t>(y + border) * gw + static_cast<std::size_t>(x + border)];
    };
    for (int y = 0; y < out.height; ++y) {
        const float qy = static_cast<float>(y - margin) + 0.5f;
        for (int x = 0; x < out.width; ++x) {
            std::uint8_t* p = &out.rgb[(static_cast<std::size_t>(y) * out.width + x) * 3];
            for (int k = 0; k < 3; ++k) {
                const float qx = static_cast<float>(x - margin) + (static_cast<float>(k) + 0.5f) / 3.0f;
                p[k] = static_cast<std::uint8_t>(std::lround(std::clamp(halo_taps(texel, qx, qy, halo), 0.0f, 1.0f) * 255.0f));
            }
        }
    }
    return out;
}

std::uint64_t glyph_halo_work(int glyph_width, int glyph_height, const GlyphHalo& halo) {
    const int margin = glyph_halo_margin(halo);
    if (glyph_width <= 0 || glyph_height <= 0 || margin == 0) return 0;
    const auto texels = static_cast<std::uint64_t>(glyph_width + 2 * margin + 1) *
                        static_cast<std::uint64_t>(glyph_height + 2 * margin);
    return 3 * texels * static_cast<std::uint64_t>(taps(halo));
}

}  // namespace lucid
