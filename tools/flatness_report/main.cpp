// flatness-report: the error of each curve flatness value against the exact
// reference renderer (tests/reference), as Markdown tables, for choosing
// RasterSettings::curve_flatness_px (issue #3). The cost of the same values
// is bench/bench_flatness.cpp.
//
//   flatness-report
//
// 1. GL output. One line of text through Lucid's whole path (layout, raster,
//    atlas, shader shift, blend on llvmpipe) against render_reference_text,
//    measured exactly as tests/test_accuracy.cpp measures it. The shader's
//    shift (linear interpolation between subpixels) is part of this error.
// 2. Raster alone. rasterize_glyph's bitmap against the exact coverage of
//    the same glyph at the bitmap's own origin (shift 0), per subpixel: no
//    shift, no blend, so what is left is flattening, stb_truetype's float
//    rasterizer, its outline rounding and 8-bit quantization. A third
//    reference, the exact outline with its implied on-curve points rounded
//    the way stbtt_GetGlyphShape rounds them ((a + b) >> 1 in font units),
//    separates that rounding from flattening.
// 3. Line pieces per glyph after stb's flattening, for the mix that
//    bench_flatness times: a count that machine load cannot blur.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <stb/stb_truetype.h>

#include "gfx/draw_list.hpp"
#include "gfx/gl_context.hpp"
#include "gfx/render_target.hpp"
#include "gfx/renderer.hpp"
#include "reference/exact_text_reference.hpp"
#include "text/glyph_raster.hpp"
#include "text/utf8.hpp"

using namespace lucid;
namespace ref = lucid::reference;

namespace {

// [SECTION] Corpus

// The issue asks for 0.35 .. 0.01; the error still falls at 0.01, so the
// list goes on to where it stops falling.
constexpr double flatness_values[] = {stb_default_flatness_px, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001};
constexpr double finest_flatness_px = 0.001;
constexpr double sizes_px[] = {12, 16, 24.5, 48};
constexpr double pens_px[] = {4.0, 4.25, 4.5, 4.77};  // as tests/test_accuracy.cpp
const char* const texts[] = {"Hamburgefonstiv AVA 0.1", "Quick brown fox, jumps: 3 @ 8%? Gg&Ss"};
constexpr char32_t first_code_point = U'!', last_code_point = U'~';  // the raster corpus
constexpr int margin_px = 4;
constexpr Rgba8 foreground{0, 0, 0, 255}, background{255, 255, 255, 255};  // dark on light

struct CorpusFont {
    std::string name;
    Font font;
    std::vector<std::uint8_t> bytes;
    std::optional<ref::ReferenceFont> reference;  // views `bytes`
};

std::optional<CorpusFont> open_font(const std::string& dir, const std::string& name) {
    auto font = Font::load_file(dir + "/" + name);
    if (!font) {
        std::fprintf(stderr, "flatness-report: %s\n", font.error().message.c_str());
        return std::nullopt;
    }
    CorpusFont out{name, std::move(font).value(), {}, std::nullopt};
    out.bytes.assign(out.font.bytes().begin(), out.font.bytes().end());
    return out;
}

// [SECTION] Statistics

// Absolute errors in 8-bit levels, pooled over every touched sample.
struct Pool {
    double sum = 0, sum_sq = 0, worst = 0;
    std::size_t samples = 0;
    void add(double e) {
        sum += e;
        sum_sq += e * e;
        worst = std::max(worst, e);
        ++samples;
    }
    double mean() const { return samples ? sum / static_cast<double>(samples) : 0; }
    double psnr() const {
        const double mse = samples ? sum_sq / static_cast<double>(samples) : 0;
        return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    }
};

// Summarised as tests/test_accuracy.cpp does.
using LineSummary = ref::ErrorSummary;

// How much two 8-bit images of one size differ: largest difference and the
// share of colour values that differ at all.
struct Change {
    int worst = 0;
    std::size_t changed = 0, values = 0;
    void add(int a, int b) {
        worst = std::max(worst, std::abs(a - b));
        changed += a != b;
        ++values;
    }
    double percent() const { return values ? 100.0 * static_cast<double>(changed) / static_cast<double>(values) : 0; }
};

std::string fmt(double v, const char* format = "%.3f") {
    if (!std::isfinite(v)) return "inf";
    char s[32];
    std::snprintf(s, sizeof s, format, v);
    return s;
}

// [SECTION] GL output against the exact reference

struct GlContext {
    HeadlessGlContext context;
    Renderer renderer;
};

struct GlLineResult {
    ref::ErrorStats stats;
    std::vector<std::uint8_t> pixels;
};

struct GlLine {
    int width = 0, height = 0;
    double baseline = 0;
    ref::ReferenceTextOptions options;
    ref::ReferenceImage exact;
};

ref::ReferenceColor to_reference(Rgba8 c) { return {c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0}; }

// The line's frame and its exact reference image (independent of flatness).
std::optional<GlLine> prepare_line(const CorpusFont& f, const LineLayout& line, const std::u32string& text,
                                   double size, double pen) {
    GlLine out;
    out.width = static_cast<int>(std::ceil(pen + line.advance)) + 2 * margin_px;
    out.baseline = margin_px + std::ceil(line.ascent);
    out.height = static_cast<int>(std::ceil(out.baseline + line.descent)) + margin_px;
    out.options.size_px = size;
    out.options.pen_x = pen;
    out.options.baseline_y = out.baseline;
    out.options.foreground = to_reference(foreground);
    out.options.background = to_reference(background);
    std::string error;
    out.exact = ref::render_reference_text(*f.reference, text, out.options, out.width, out.height, &error);
    if (!error.empty()) {
        std::fprintf(stderr, "flatness-report: reference: %s\n", error.c_str());
        return std::nullopt;
    }
    return out;
}

std::optional<GlLineResult> render_line(GlContext& gl, const CorpusFont& f, const LineLayout& line,
                                        const GlLine& frame, double size, double flatness) {
    TextStyle style;
    style.color = foreground;
    style.raster.curve_flatness_px = flatness;
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    auto target = RenderTarget::create(frame.width, frame.height, BlendSpace::perceptual);
    if (!target) {
        std::fprintf(stderr, "flatness-report: %s\n", target.error().message.c_str());
        return std::nullopt;
    }
    if (auto ok = list.add_text(cache, f.font, size, line, frame.options.pen_x, frame.baseline, style); !ok) {
        std::fprintf(stderr, "flatness-report: %s\n", ok.error().message.c_str());
        return std::nullopt;
    }
    target->bind();
    target->clear(background);
    if (auto ok = gl.renderer.render(list, atlas, {frame.width, frame.height, BlendSpace::perceptual}); !ok) {
        std::fprintf(stderr, "flatness-report: %s\n", ok.error().message.c_str());
        return std::nullopt;
    }
    GlLineResult out;
    out.pixels = target->read_rgba();
    auto stats = ref::compare_with_reference(frame.exact, out.pixels, frame.options);
    if (!stats) return std::nullopt;
    out.stats = *stats;
    return out;
}

bool gl_table(std::vector<CorpusFont>& fonts) {
    auto context = HeadlessGlContext::create();
    if (!context) {
        std::fprintf(stderr, "flatness-report: %s\n", context.error().message.c_str());
        return false;
    }
    auto renderer = Renderer::create();
    if (!renderer) {
        std::fprintf(stderr, "flatness-report: %s\n", renderer.error().message.c_str());
        return false;
    }
    GlContext gl{std::move(context).value(), std::move(renderer).value()};

    std::map<double, LineSummary> summary;
    std::map<double, std::map<double, LineSummary>> by_size;  // flatness -> size -> lines
    std::map<double, Change> change;                          // against the finest value's pixels
    LineSummary floor;                                        // the reference rounded to 8 bits
    for (CorpusFont& f : fonts) {
        for (double size : sizes_px) {
            for (const char* utf8 : texts) {
                const std::u32string text = decode_utf8(utf8);
                auto line = layout_line(f.font, size, text);
                if (!line) {
                    std::fprintf(stderr, "flatness-report: %s\n", line.error().message.c_str());
                    return false;
                }
                for (double pen : pens_px) {
                    const auto frame = prepare_line(f, *line, text, size, pen);
                    if (!frame) return false;
                    floor.add(*ref::compare_with_reference(frame->exact, ref::quantize_rgba8(frame->exact), frame->options));
                    std::map<double, std::vector<std::uint8_t>> pixels;
                    for (double flatness : flatness_values) {
                        auto r = render_line(gl, f, *line, *frame, size, flatness);
                        if (!r) return false;
                        summary[flatness].add(r->stats);
                        by_size[flatness][size].add(r->stats);
                        pixels[flatness] = std::move(r->pixels);
                    }
                    const auto& finest = pixels[finest_flatness_px];
                    for (double flatness : flatness_values) {
                        for (std::size_t i = 0; i < finest.size(); ++i) {
                            if (i % 4 != 3) change[flatness].add(pixels[flatness][i], finest[i]);
                        }
                    }
                }
            }
        }
    }

    const int lines = summary.begin()->second.lines;
    std::printf("## GL output against the exact reference\n\n");
    std::printf("%d lines: %zu fonts x %zu sizes x %zu texts x %zu pen offsets, dark on light, llvmpipe.\n",
                lines, fonts.size(), std::size(sizes_px), std::size(texts), std::size(pens_px));
    std::printf("Errors in 8-bit levels over touched pixels (as tests/test_accuracy.cpp); 'vs %g' compares "
                "the 8-bit output with the output at %g px.\n\n",
                finest_flatness_px, finest_flatness_px);
    std::printf("| flatness px | mean | worst | PSNR dB | max diff vs %g | values changed vs %g |\n",
                finest_flatness_px, finest_flatness_px);
    std::printf("|---|---:|---:|---:|---:|---:|\n");
    for (double flatness : flatness_values) {
        const LineSummary& s = summary[flatness];
        const Change& c = change[flatness];
        std::printf("| %g | %s | %s | %s | %d | %s%% |\n", flatness, fmt(s.mean()).c_str(),
                    fmt(s.worst, "%.1f").c_str(), fmt(s.psnr(), "%.2f").c_str(), c.worst,
                    fmt(c.percent(), "%.2f").c_str());
    }
    std::printf("| exact, rounded to 8 bits | %s | %s | %s | | |\n\n", fmt(floor.mean()).c_str(),
                fmt(floor.worst, "%.1f").c_str(), fmt(floor.psnr(), "%.2f").c_str());

    std::printf("Mean error (levels) per size:\n\n| flatness px |");
    for (double size : sizes_px) std::printf(" %g px |", size);
    std::printf("\n|---|");
    for (std::size_t i = 0; i < std::size(sizes_px); ++i) std::printf("---:|");
    std::printf("\n");
    for (double flatness : flatness_values) {
        std::printf("| %g |", flatness);
        for (double size : sizes_px) std::printf(" %s |", fmt(by_size[flatness][size].mean()).c_str());
        std::printf("\n");
    }
    std::printf("\n");
    return true;
}

// [SECTION] The raster alone against the exact coverage

// stbtt_GetGlyphShape computes each implied on-curve point as (a + b) >> 1
// in integer font units: the floor of the exact midpoint. Original on-curve
// points are whole units, so flooring every segment end reproduces stb's
// outline (for glyphs without scaled composite components, whose points stb
// truncates instead).
std::vector<ref::OutlineContour> rounded_like_stb(std::vector<ref::OutlineContour> outline) {
    const auto floor_point = [](ref::Point p) { return ref::Point{std::floor(p.x), std::floor(p.y)}; };
    for (ref::OutlineContour& contour : outline) {
        for (ref::OutlineSegment& s : contour) {
            s.p0 = floor_point(s.p0);
            s.p1 = floor_point(s.p1);
        }
    }
    return outline;
}

struct OutlineCounts {
    std::size_t implied = 0, rounded = 0, fractional_controls = 0;
};

// Implied points are the ends of two consecutive quadratic segments that lie
// at the midpoint of their controls; rounded ones are those off the unit grid.
void count_implied(const std::vector<ref::OutlineContour>& outline, OutlineCounts& counts) {
    for (const ref::OutlineContour& contour : outline) {
        for (std::size_t i = 0; i < contour.size(); ++i) {
            const ref::OutlineSegment& s = contour[i];
            const ref::OutlineSegment& next = contour[(i + 1) % contour.size()];
            if (s.kind == ref::OutlineSegment::Kind::quadratic &&
                (s.c0.x != std::floor(s.c0.x) || s.c0.y != std::floor(s.c0.y)))
                ++counts.fractional_controls;
            if (s.kind != ref::OutlineSegment::Kind::quadratic || next.kind != ref::OutlineSegment::Kind::quadratic)
                continue;
            if (s.p1.x != 0.5 * (s.c0.x + next.c0.x) || s.p1.y != 0.5 * (s.c0.y + next.c0.y)) continue;
            ++counts.implied;
            counts.rounded += s.p1.x != std::floor(s.p1.x) || s.p1.y != std::floor(s.p1.y);
        }
    }
}

ref::CoverageGrid coverage_of(std::span<const ref::OutlineContour> outline, double size, int units_per_em,
                              const GlyphBitmap& b) {
    const ref::Placement placement{size / units_per_em, -static_cast<double>(b.left), -static_cast<double>(b.top)};
    return ref::rasterize_nonzero(ref::flatten_outline(outline, placement), 3 * b.width, b.height, 1.0 / 3.0, 1.0);
}

// |reference * 255 - byte| over samples where either is non-zero.
void compare_coverage(std::span<const double> exact, std::span<const std::uint8_t> bytes, Pool& pool) {
    for (std::size_t i = 0; i < exact.size(); ++i) {
        const double r = std::clamp(exact[i], 0.0, 1.0);
        if (r > 1e-6 || bytes[i] != 0) pool.add(std::abs(r * 255.0 - bytes[i]));
    }
}

struct GlyphWorst {
    double error = 0;
    std::string what;
};

bool raster_table(std::vector<CorpusFont>& fonts) {
    std::map<double, Pool> unfiltered, unfiltered_rounded, filtered;
    std::map<double, std::map<double, Pool>> unfiltered_by_size, rounded_by_size;
    std::map<double, Change> filtered_change;  // against the finest value's bitmap
    Pool rounding_alone, quantization_floor;
    OutlineCounts counts;
    std::vector<GlyphWorst> worst_glyphs;  // at the finest value, against the rounded outline
    std::size_t glyphs = 0;

    for (CorpusFont& f : fonts) {
        const int upem = f.reference->units_per_em();
        for (char32_t c = first_code_point; c <= last_code_point; ++c) {
            const GlyphId glyph = f.font.glyph_for(c);
            auto outline = f.reference->outline(static_cast<int>(glyph));
            if (!outline) {
                std::fprintf(stderr, "flatness-report: %s: no outline for U+%04X\n", f.name.c_str(), unsigned(c));
                return false;
            }
            count_implied(*outline, counts);
            const auto rounded = rounded_like_stb(*outline);
            for (double size : sizes_px) {
                ++glyphs;
                // The box does not depend on flatness (it comes from the
                // outline's points), so one pair of references serves all.
                std::optional<ref::CoverageGrid> exact, exact_rounded;
                std::vector<double> exact_filtered;
                std::vector<std::uint8_t> finest_filtered;
                for (auto it = std::rbegin(flatness_values); it != std::rend(flatness_values); ++it) {
                    const double flatness = *it;  // finest first
                    auto raw = rasterize_glyph(f.font, glyph, size, {RasterMode::lcd_unfiltered, flatness});
                    auto lcd = rasterize_glyph(f.font, glyph, size, {RasterMode::lcd, flatness});
                    if (!raw || !lcd) {
                        std::fprintf(stderr, "flatness-report: %s\n", (raw ? lcd : raw).error().message.c_str());
                        return false;
                    }
                    if (raw->empty()) break;
                    if (!exact) {
                        exact = coverage_of(*outline, size, upem, *raw);
                        exact_rounded = coverage_of(rounded, size, upem, *raw);
                        exact_filtered = ref::lcd_filter_rows(exact->coverage, exact->width);
                        for (std::size_t i = 0; i < exact->coverage.size(); ++i) {
                            const double e = std::clamp(exact->coverage[i], 0.0, 1.0) * 255.0;
                            const double r = std::clamp(exact_rounded->coverage[i], 0.0, 1.0) * 255.0;
                            if (e > 1e-4 || r > 1e-4) rounding_alone.add(std::abs(e - r));
                            if (e > 1e-4) quantization_floor.add(std::abs(e - std::floor(e + 0.5)));
                        }
                    }
                    if (exact->coverage.size() != raw->rgb.size() || exact_filtered.size() != lcd->rgb.size()) {
                        std::fprintf(stderr, "flatness-report: %s U+%04X: bitmap and reference sizes differ\n",
                                     f.name.c_str(), unsigned(c));
                        return false;
                    }
                    compare_coverage(exact->coverage, raw->rgb, unfiltered[flatness]);
                    compare_coverage(exact->coverage, raw->rgb, unfiltered_by_size[flatness][size]);
                    compare_coverage(exact_rounded->coverage, raw->rgb, unfiltered_rounded[flatness]);
                    compare_coverage(exact_rounded->coverage, raw->rgb, rounded_by_size[flatness][size]);
                    compare_coverage(exact_filtered, lcd->rgb, filtered[flatness]);
                    if (flatness == finest_flatness_px) {
                        finest_filtered = lcd->rgb;
                        Pool one;
                        compare_coverage(exact_rounded->coverage, raw->rgb, one);
                        char what[96];
                        std::snprintf(what, sizeof what, "%s '%c' %g px", f.name.c_str(), static_cast<char>(c), size);
                        worst_glyphs.push_back({one.worst, what});
                    }
                    for (std::size_t i = 0; i < finest_filtered.size(); ++i)
                        filtered_change[flatness].add(lcd->rgb[i], finest_filtered[i]);
                }
            }
        }
    }

    std::printf("## The raster alone against the exact coverage (shift 0)\n\n");
    std::printf("%zu glyphs: printable ASCII of %zu fonts x %zu sizes. Per subpixel, in 8-bit levels, over samples "
                "where the reference or the bitmap is non-zero.\n",
                glyphs, fonts.size(), std::size(sizes_px));
    std::printf("'unfiltered': the 3x coverage (RasterMode::lcd_unfiltered) against the exact outline's coverage, "
                "and against the outline with stb's implied-point rounding (isolates flattening). "
                "'filtered': the LCD-filtered bitmap against the exact coverage filtered in double.\n\n");
    std::printf("| flatness px | unfiltered mean | max | PSNR dB | vs rounded outline: mean | max | PSNR dB | "
                "filtered mean | max | PSNR dB | filtered max diff vs %g | changed vs %g |\n",
                finest_flatness_px, finest_flatness_px);
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (double flatness : flatness_values) {
        const Pool &u = unfiltered[flatness], &r = unfiltered_rounded[flatness], &l = filtered[flatness];
        const Change& c = filtered_change[flatness];
        std::printf("| %g | %s | %s | %s | %s | %s | %s | %s | %s | %s | %d | %s%% |\n", flatness,
                    fmt(u.mean()).c_str(), fmt(u.worst, "%.1f").c_str(), fmt(u.psnr(), "%.2f").c_str(),
                    fmt(r.mean()).c_str(), fmt(r.worst, "%.1f").c_str(), fmt(r.psnr(), "%.2f").c_str(),
                    fmt(l.mean()).c_str(), fmt(l.worst, "%.1f").c_str(), fmt(l.psnr(), "%.2f").c_str(), c.worst,
                    fmt(c.percent(), "%.2f").c_str());
    }
    std::printf("| rounded outline vs exact (no raster) | %s | %s | %s | | | | | | | | |\n",
                fmt(rounding_alone.mean()).c_str(), fmt(rounding_alone.worst, "%.2f").c_str(),
                fmt(rounding_alone.psnr(), "%.2f").c_str());
    std::printf("| exact rounded to 8 bits | %s | %s | %s | | | | | | | | |\n\n",
                fmt(quantization_floor.mean()).c_str(), fmt(quantization_floor.worst, "%.2f").c_str(),
                fmt(quantization_floor.psnr(), "%.2f").c_str());

    const auto per_size = [](const char* title, std::map<double, std::map<double, Pool>>& pools) {
        std::printf("%s\n\n| flatness px |", title);
        for (double size : sizes_px) std::printf(" %g px mean | max |", size);
        std::printf("\n|---|");
        for (std::size_t i = 0; i < std::size(sizes_px); ++i) std::printf("---:|---:|");
        std::printf("\n");
        for (double flatness : flatness_values) {
            std::printf("| %g |", flatness);
            for (double size : sizes_px) {
                const Pool& p = pools[flatness][size];
                std::printf(" %s | %s |", fmt(p.mean()).c_str(), fmt(p.worst, "%.1f").c_str());
            }
            std::printf("\n");
        }
        std::printf("\n");
    };
    per_size("Unfiltered raster against the exact outline, per size:", unfiltered_by_size);
    per_size("Unfiltered raster against the rounded outline (flattening isolated), per size:", rounded_by_size);

    std::sort(worst_glyphs.begin(), worst_glyphs.end(),
              [](const GlyphWorst& a, const GlyphWorst& b) { return a.error > b.error; });
    std::printf("Worst glyphs at %g px against the rounded outline (what flattening does not explain):\n\n",
                finest_flatness_px);
    for (std::size_t i = 0; i < std::min<std::size_t>(5, worst_glyphs.size()); ++i)
        std::printf("- %s: max %.1f levels\n", worst_glyphs[i].what.c_str(), worst_glyphs[i].error);
    std::printf("\nOn-curve points between two quadratic segments at their controls' midpoint (implied, or "
                "stored there) in the raster corpus: %zu, of which %zu (%.0f%%) are off the unit grid and rounded "
                "by stb (by 0.5 unit, i.e. %.4f px at 48 px for 2048 units/em). "
                "Quadratic controls off the unit grid (scaled composites): %zu.\n",
                counts.implied, counts.rounded,
                counts.implied ? 100.0 * static_cast<double>(counts.rounded) / static_cast<double>(counts.implied) : 0.0,
                0.5 * 48 / 2048, counts.fractional_controls);
    return true;
}

// [SECTION] Line pieces after flattening

// The pieces stbtt__tesselate_curve makes of one quadratic: the same float
// arithmetic and the same test (the curve's midpoint against the chord's),
// the same recursion limit (beyond depth 16 stb adds no point).
int stb_curve_pieces(float x0, float y0, float x1, float y1, float x2, float y2, float flatness_sq, int depth) {
    const float mx = (x0 + 2 * x1 + x2) / 4, my = (y0 + 2 * y1 + y2) / 4;
    const float dx = (x0 + x2) / 2 - mx, dy = (y0 + y2) / 2 - my;
    if (depth > 16) return 0;
    if (dx * dx + dy * dy <= flatness_sq) return 1;
    return stb_curve_pieces(x0, y0, (x0 + x1) / 2.0f, (y0 + y1) / 2.0f, mx, my, flatness_sq, depth + 1) +
           stb_curve_pieces(mx, my, (x1 + x2) / 2.0f, (y1 + y2) / 2.0f, x2, y2, flatness_sq, depth + 1);
}

// Line pieces of one glyph as stbtt_Rasterize flattens it (TrueType: lines
// and quadratics) at `flatness` px measured against the vertical scale, as
// rasterize_glyph passes it.
std::size_t stb_line_pieces(const Font& font, GlyphId glyph, double size, double flatness) {
    stbtt_vertex* v = nullptr;
    const int count = stbtt_GetGlyphShape(&font.stb_info(), static_cast<int>(glyph), &v);
    const float objspace = static_cast<float>(flatness) / static_cast<float>(font.scale_for_size(size));
    std::size_t pieces = 0;
    float x = 0, y = 0;
    for (int i = 0; i < count; ++i) {
        if (v[i].type == STBTT_vline) ++pieces;
        if (v[i].type == STBTT_vcurve)
            pieces += static_cast<std::size_t>(
                stb_curve_pieces(x, y, v[i].cx, v[i].cy, v[i].x, v[i].y, objspace * objspace, 0));
        x = v[i].x;
        y = v[i].y;
    }
    stbtt_FreeShape(&font.stb_info(), v);
    return pieces;
}

void pieces_table(const std::vector<CorpusFont>& fonts) {
    constexpr double bench_sizes_px[] = {12, 16, 24, 48};  // as bench_flatness
    const std::size_t bench_fonts = 2;                      // DejaVu Sans and Serif
    std::printf("## Line pieces per glyph after flattening (the bench_flatness mix)\n\n");
    std::printf("Printable ASCII of DejaVu Sans and DejaVu Serif; stb's subdivision replayed (no timing).\n\n");
    std::printf("| flatness px |");
    for (double size : bench_sizes_px) std::printf(" %g px | ratio |", size);
    std::printf("\n|---|");
    for (std::size_t i = 0; i < std::size(bench_sizes_px); ++i) std::printf("---:|---:|");
    std::printf("\n");
    std::map<double, double> base;
    for (double flatness : flatness_values) {
        std::printf("| %g |", flatness);
        for (double size : bench_sizes_px) {
            std::size_t pieces = 0, glyphs = 0;
            for (std::size_t f = 0; f < bench_fonts && f < fonts.size(); ++f) {
                for (char32_t c = first_code_point; c <= last_code_point; ++c, ++glyphs)
                    pieces += stb_line_pieces(fonts[f].font, fonts[f].font.glyph_for(c), size, flatness);
            }
            const double per_glyph = static_cast<double>(pieces) / static_cast<double>(glyphs);
            if (flatness == stb_default_flatness_px) base[size] = per_glyph;
            std::printf(" %.1f | %.2f |", per_glyph, per_glyph / base[size]);
        }
        std::printf("\n");
    }
    std::printf("\n");
}

}  // namespace

int main() {
    std::vector<CorpusFont> fonts;
    for (const auto& [dir, name] : {std::pair<std::string, std::string>{LUCID_DEJAVU_DIR, "DejaVuSans.ttf"},
                                    {LUCID_DEJAVU_DIR, "DejaVuSerif.ttf"},
                                    {LUCID_LIBERATION_DIR, "LiberationSans-Regular.ttf"}}) {
        auto f = open_font(dir, name);
        if (!f) return 1;
        fonts.push_back(std::move(*f));
    }
    // Open the references only now: they view `bytes`, which must not move again.
    for (CorpusFont& f : fonts) {
        std::string error;
        f.reference = ref::ReferenceFont::open(f.bytes, 0, &error);
        if (!f.reference) {
            std::fprintf(stderr, "flatness-report: %s: %s\n", f.name.c_str(), error.c_str());
            return 1;
        }
    }
    std::printf("# Curve flatness: error against the exact reference\n\n");
    if (!raster_table(fonts)) return 1;
    std::printf("\n");
    if (!gl_table(fonts)) return 1;
    pieces_table(fonts);
    return 0;
}
