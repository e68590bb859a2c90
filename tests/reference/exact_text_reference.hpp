// Exact reference renderer for one line of LCD text, and the error
// measurement of an 8-bit rendering against it.
//
// It shares nothing with Lucid's text path: outlines are read exactly
// (exact_outline.hpp), placed at their exact fractional positions, flattened
// within flatten_tolerance_px, covered exactly per subpixel cell under the
// nonzero rule (exact_coverage.hpp), LCD-filtered and blended in double.
// Nothing is rounded or snapped anywhere.
//
// What is exact and what is not:
//   - TrueType outlines, placement, layout (advances and kerning scaled by
//     size_px / unitsPerEm in double): exact.
//   - Curves: flattened; coverage error per subpixel below about 1e-4, 1/36
//     of an 8-bit level (see flatten_tolerance_px). CFF outlines come
//     truncated to whole font units by stb_truetype.
//   - Coverage, filter, blend, sRGB conversions: exact up to double rounding.
//   - The whole line is one shape: where glyphs overlap, their union is
//     covered once. A renderer that composites glyph by glyph blends such
//     pixels twice; that difference is part of what this reference measures.
//   - Unhinted; ignores GSUB/GPOS beyond stb_truetype's pair kerning; one
//     glyph per code point (cmap), .notdef for code points the font lacks.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reference/exact_coverage.hpp"
#include "reference/exact_outline.hpp"

namespace lucid::reference {

struct ReferenceColor {
    double r = 0.0, g = 0.0, b = 0.0, a = 1.0;  // straight alpha, sRGB-encoded, 0..1
};

enum class ReferenceBlend {
    perceptual,    // blend the sRGB-encoded values directly
    linear_light,  // decode to linear light, blend, encode (an sRGB framebuffer)
    gamma22,       // as linear_light, but the foreground decoded with pow(c, 2.2): the
                   // common shortcut (Lucid's BlendSpace::gamma22), for checking that mode
};

// Which LCD filter the reference applies, in double, to its exact subpixel
// coverage: each of Lucid's RasterModes measured against its own exact counterpart.
enum class ReferenceFilter {
    default_weights,  // FreeType's default, {8, 77, 86, 77, 8} / 256 (RasterMode::lcd)
    light,            // FreeType's light, {0, 85, 86, 85, 0} / 256 (RasterMode::lcd_light)
    none,             // the coverage itself (RasterMode::lcd_unfiltered)
};

// Where a pixel's three subpixels lie, and which colour each one shows:
// side by side, red (or blue) leftmost; or stacked, red (or blue) on top.
// The filter runs along the same axis.
enum class ReferenceSubpixelOrder {
    rgb,
    bgr,
    vrgb,
    vbgr,
};

struct ReferenceTextOptions {
    double size_px = 16.0;    // em square in pixels
    double pen_x = 0.0;       // origin of the first glyph, pixels from the left edge
    double baseline_y = 0.0;  // pixels from the top edge, y grows down
    bool kerning = true;      // pair kerning (stbtt_GetGlyphKernAdvance)
    ReferenceColor foreground{0, 0, 0, 1};
    ReferenceColor background{1, 1, 1, 1};
    ReferenceBlend blend = ReferenceBlend::perceptual;
    ReferenceFilter filter = ReferenceFilter::default_weights;
    ReferenceSubpixelOrder order = ReferenceSubpixelOrder::rgb;
    // false: one coverage per pixel, the mean of its three subpixels. With
    // filter `none` that mean is the exact area of the pixel the outline
    // covers: the exact grayscale image.
    bool subpixel = true;
};

// Top row first, 4 doubles per pixel (r, g, b, a). The colour channels are
// premultiplied by the result's alpha (for an opaque background that is the
// straight colour) and sRGB-encoded; alpha is linear coverage.
struct ReferenceImage {
    int width = 0, height = 0;
    std::vector<double> rgba;
};

struct PlacedGlyph {
    int glyph = 0;
    double origin_x = 0.0;  // pixels
};

// Sizes accepted by render_reference_text.
inline constexpr double max_reference_size_px = 4096.0;
inline constexpr int max_reference_side = 1 << 14;

// Lays `text` out on one line: each glyph's origin is the pen; the pen moves by
// advance * scale, plus kerning * scale between pairs when enabled. Nothing is
// rounded. scale = size_px / unitsPerEm.
std::vector<PlacedGlyph> layout_reference_line(const ReferenceFont& font, std::u32string_view text,
                                               double size_px, double pen_x, bool kerning);

// Renders glyphs placed by someone else (a shaper: tests/test_shaping_pixels
// places them with HarfBuzz) on options.baseline_y, each at its origin_x;
// options.pen_x and options.kerning are not used. Errors as below.
ReferenceImage render_reference_glyphs(const ReferenceFont& font, std::span<const PlacedGlyph> glyphs,
                                       const ReferenceTextOptions& options, int width, int height,
                                       std::string* error = nullptr);

// Renders one line of text over options.background. Empty text (or only
// blank glyphs) yields the plain background. Rejected inputs (a font that
// doesn't open, a size, position or colour that is not finite or out of range,
// width/height not in [1, max_reference_side]) yield an empty image (0 x 0)
// and a message in *error when given.
ReferenceImage render_reference_text(std::span<const std::uint8_t> font_file, int face_index,
                                     std::u32string_view text, const ReferenceTextOptions& options, int width,
                                     int height, std::string* error = nullptr);
ReferenceImage render_reference_text(const ReferenceFont& font, std::u32string_view text,
                                     const ReferenceTextOptions& options, int width, int height,
                                     std::string* error = nullptr);

// Exact coverage of one glyph's outline with its origin at (origin_x,
// baseline_y) pixels: cell (i, j) covers x in [i*cell_w, (i+1)*cell_w) and
// y in [j*cell_h, (j+1)*cell_h). Empty grid when the glyph is malformed or
// the arguments are rejected by rasterize_nonzero.
CoverageGrid reference_glyph_coverage(const ReferenceFont& font, int glyph, double size_px, double origin_x,
                                      double baseline_y, int width, int height, double cell_w, double cell_h);

// ---- The pixel pipeline, public for tests -----------------------------------

// An LCD filter, by default FreeType's {8, 77, 86, 77, 8} / 256, centred on
// each sample of each row of `row_width` samples; samples beyond a row's ends
// count as zero. Returns a new buffer; empty if the sizes don't fit.
using ReferenceFilterWeights = std::array<double, 5>;
inline constexpr ReferenceFilterWeights lcd_filter_weights{8 / 256.0, 77 / 256.0, 86 / 256.0, 77 / 256.0,
                                                           8 / 256.0};
inline constexpr ReferenceFilterWeights lcd_filter_light_weights{0.0, 85 / 256.0, 86 / 256.0, 85 / 256.0, 0.0};
std::vector<double> lcd_filter_rows(std::span<const double> samples, int row_width,
                                    const ReferenceFilterWeights& weights = lcd_filter_weights);

// IEC 61966-2-1 transfer functions, exact piecewise forms, for values in [0, 1].
double srgb_to_linear(double encoded);
double linear_to_srgb(double linear);

// One pixel: premultiplied "over" per channel. For channel k with coverage
// c_k and foreground alpha a: out_k = F_k*a*c_k + B_k*B_a*(1 - a*c_k), with
// F and B decoded to linear light first (and out_k encoded after) when
// blend == linear_light (gamma22: F decoded with pow 2.2, B and out_k with
// the exact curves, as an sRGB target does); for a non-opaque result that stores the encoded
// premultiplied value, as an sRGB framebuffer would. Alpha (never encoded):
// with m = mean(c), out_a = a*m + B_a*(1 - a*m).
std::array<double, 4> blend_pixel(const ReferenceColor& foreground, const ReferenceColor& background,
                                  ReferenceBlend blend, std::array<double, 3> coverage);

// ---- Measuring an 8-bit rendering -------------------------------------------

// Errors in 8-bit levels (0..255) over the colour channels (r, g, b) of the
// pixels the text touches: those where the reference differs from the
// background pixel by more than 1e-6 in any channel, or the 8-bit image
// differs from the background rounded to 8 bits. psnr_db is
// 10 log10(255^2 / mean squared error); +infinity when the error is zero
// (identical images, or no touched pixel: then pixels == 0 and all errors 0).
struct ErrorStats {
    double mean_abs = 0.0;
    double max_abs = 0.0;
    double psnr_db = 0.0;
    std::size_t pixels = 0;
};

// Many lines' statistics summarised: the mean of their means, the worst
// pixel, the mean of their PSNRs (a line without error counts as 99 dB).
struct ErrorSummary {
    double sum_mean = 0.0, worst = 0.0, sum_psnr = 0.0;
    int lines = 0;
    void add(const ErrorStats& s) {
        sum_mean += s.mean_abs;
        worst = s.max_abs > worst ? s.max_abs : worst;
        sum_psnr += s.psnr_db < 99.0 ? s.psnr_db : 99.0;
        ++lines;
    }
    double mean() const { return lines ? sum_mean / lines : 0.0; }
    double psnr() const { return lines ? sum_psnr / lines : 0.0; }
};

// `rgba8`: same size as `reference`, top row first, 4 bytes per pixel, encoded
// like the reference (premultiplied, sRGB). `options` gives the background and
// blend the reference was rendered with. nullopt when the sizes differ.
std::optional<ErrorStats> compare_with_reference(const ReferenceImage& reference,
                                                 std::span<const std::uint8_t> rgba8,
                                                 const ReferenceTextOptions& options);

// The reference rounded to 8 bits (round half up): the best any 8-bit
// renderer could do.
std::vector<std::uint8_t> quantize_rgba8(const ReferenceImage& reference);

}  // namespace lucid::reference
