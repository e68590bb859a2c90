// Text halos as atlas entries: a glyph's grey coverage dilated by a radius
// (an outline) or blurred by a Gaussian (a soft shadow), made once per
// glyph, size, shift variant and halo by the glyph cache and drawn like a
// grayscale glyph. Evaluating the halo per fragment instead costs 36 to 100
// atlas reads (9 to 25 bilinear taps) where a glyph costs two, on every
// fragment of a software rasterizer, which runs each branch of the shader
// for every kind; the entry's price is that the halo is sampled at three
// points per texel and interpolated across the instance's shift in thirds
// of a pixel (the error is measured in tests/test_glyph_halo.cpp; it is
// smaller than the per-fragment halo's).
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <span>

#include <lucid/text/glyph_raster.hpp>

namespace lucid {

enum class HaloShape : std::uint8_t {
    none,
    outline,  // the coverage dilated by `radius` px
    soft,     // a Gaussian blur of sigma `radius` px
};

// The largest outline radius or shadow sigma in target px (a style's 8 px,
// lucid::max_text_halo_px, at content scale 8).
inline constexpr float max_glyph_halo_px = 64.0f;
// The cache keys and makes halos at radii quantized to 1/64 px.
inline constexpr int glyph_halo_steps_per_px = 64;

struct GlyphHalo {
    HaloShape shape = HaloShape::none;
    float radius = 0;  // px, (0, max_glyph_halo_px]
    bool operator==(const GlyphHalo&) const = default;
};

// Texels a halo reaches past its glyph's bitmap on the left, top and bottom
// (the right side has one more, for the up to one pixel of shift the
// instance is drawn with): beyond them the halo is exactly zero.
LUCID_API int glyph_halo_margin(const GlyphHalo& halo);

// The halo at q (the glyph bitmap's pixels, texel centres at i + 0.5),
// evaluated exactly: the bitmap's grey coverage (mean of the subpixels)
// bilinear between texels and zero outside, then the largest of the centre
// and 12 taps on the circle of `radius` (and 12 on the half circle past
// 1.5 px, where the ring's taps lie more than a pixel apart), or the
// Gaussian of sigma `radius` sampled on a 3x3 grid 1.5 sigma apart.
// The reference that entries are sampled from.
LUCID_API float glyph_halo_at(const GlyphBitmap& glyph, float qx, float qy, const GlyphHalo& halo);

// The halo entry of a glyph bitmap: margin texels larger on the left, top
// and bottom and margin + 1 on the right, its box moved by the margin. Each
// texel holds the halo at its three subpixel centres (x + 1/6, 1/2, 5/6 at
// the row's centre), rounded to 8 bits, in r, g, b: drawn as a grayscale
// glyph, their mean is the halo averaged across the pixel, and the shader's
// shift moves them in thirds of a pixel, as it moves a glyph's subpixels.
// Empty for an empty glyph or no halo.
LUCID_API GlyphBitmap make_glyph_halo(const GlyphBitmap& glyph, const GlyphHalo& halo);

// What make_glyph_halo costs in raster work units (lucid/text/glyph_raster.hpp):
// one per tap of each subpixel sample, bilinear reads included.
LUCID_API std::uint64_t glyph_halo_work(int glyph_width, int glyph_height, const GlyphHalo& halo);

}  // namespace lucid
