// Section 30: curve flatness, the trade of RasterSettings::curve_flatness_px
// (issue #3), both sides measured in this run; and section 31, where the
// error that remains at the default comes from.
//
// 1. Error of the GL output: one line through Lucid's whole path against
//    the exact reference (line_error.hpp), per flatness value.
// 2. Error of the raster alone: rasterize_glyph's bitmap against the exact
//    coverage of the same glyph at the bitmap's own origin (shift 0), per
//    subpixel: no shift, no blend, so what is left is flattening,
//    stb_truetype's float rasterizer and 8-bit quantization. A third
//    reference, the exact outline with its implied on-curve points rounded
//    the way stbtt_GetGlyphShape rounds them ((a + b) >> 1 in font units),
//    measures what Lucid's half-unit outlines (text/glyph_outline.hpp) avoid.
// 3. Cost: raster + LCD filter per glyph, the median of repetitions, as a
//    ratio to stb's 0.35 px timed alongside; and line pieces per glyph after
//    stb's flattening, a count that machine load cannot blur.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>

#include "text/stb_truetype.hpp"

#include <lucid/text/glyph_raster.hpp>
#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"
#include "tools/lucid_report/report.hpp"

namespace lucid::report {
namespace {

namespace ref = lucid::reference;

// [SECTION] Corpus

// The issue asks for 0.35 .. 0.01; the error still falls at 0.01, so the
// list goes on to where it stops falling. Coarsest first.
constexpr double flatness_values[] = {stb_default_flatness_px, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001};
constexpr double quick_flatness_values[] = {stb_default_flatness_px, 0.05, 0.005, 0.001};
constexpr double finest_flatness_px = 0.001;
constexpr double gl_sizes_px[] = {12, 16, 24.5, 48};
constexpr double gl_pens[] = {0, 0.25, 0.5, 0.77};
const char* const gl_texts[] = {"Hamburgefonstiv AVA 0.1", "Quick brown fox, jumps: 3 @ 8%? Gg&Ss"};
constexpr double cost_sizes_px[] = {12, 16, 24, 48};  // as bench/bench_flatness.cpp
constexpr std::size_t cost_fonts = 2;                 // DejaVu Sans and DejaVu Serif, as bench_flatness
constexpr char32_t first_code_point = U'!', last_code_point = U'~';  // printable ASCII
// Two renderings whose every 8-bit value is within this many levels of each
// other cannot be told apart: it is the spread between two correct blenders
// (llvmpipe's fixed point against a float one, docs/ARCHITECTURE.md).
constexpr int indistinguishable_levels = 2;

struct Plan {
    std::vector<double> flatness, gl_sizes, pens, cost_sizes;
    std::vector<const char*> texts;
    std::size_t fonts = 0;
    int code_point_step = 1;  // raster corpus: every code point, or every n-th
    double seconds_per_sample = 0.01;
};

Plan plan_for(bool quick) {
    Plan p;
    if (quick) {
        p.flatness.assign(std::begin(quick_flatness_values), std::end(quick_flatness_values));
        p.gl_sizes = {12, 24.5};
        p.pens = {0.25};
        p.texts = {gl_texts[0]};
        p.cost_sizes = {12, 48};
        p.fonts = 2;
        p.code_point_step = 5;
        p.seconds_per_sample = 0.002;
        return p;
    }
    p.flatness.assign(std::begin(flatness_values), std::end(flatness_values));
    p.gl_sizes.assign(std::begin(gl_sizes_px), std::end(gl_sizes_px));
    p.pens.assign(std::begin(gl_pens), std::end(gl_pens));
    p.texts.assign(std::begin(gl_texts), std::end(gl_texts));
    p.cost_sizes.assign(std::begin(cost_sizes_px), std::end(cost_sizes_px));
    p.fonts = std::size(corpus_fonts);
    return p;
}

std::string flatness_name(double f) { return trimmed(f); }
std::string size_name(double size) { return trimmed(size) + " px"; }

// [SECTION] Statistics

// Absolute errors in 8-bit levels, pooled over every compared sample.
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

// How much two 8-bit images of one size differ: largest difference and the
// share of values that differ at all.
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

// [SECTION] GL output against the exact reference

struct GlResults {
    std::map<double, ref::ErrorSummary> summary;
    std::map<double, std::map<double, ref::ErrorSummary>> by_size;  // flatness -> size
    std::map<double, Change> change;                                // against the finest value's pixels
    ref::ErrorSummary floor;                                        // the reference rounded to 8 bits
};

Status measure_gl(Context& ctx, const Plan& plan, const std::vector<CorpusFont>& fonts, GlResults& out) {
    for (const CorpusFont& font : fonts) {
        for (double size : plan.gl_sizes) {
            for (const char* utf8 : plan.texts) {
                for (double pen : plan.pens) {
                    LineCase c;
                    c.font = &font;
                    c.size_px = size;
                    c.pen_x = line_margin_px + pen;
                    c.text = decode_utf8(utf8);
                    auto prepared = prepare_line_reference(c);
                    if (!prepared) return prepared.error();
                    out.floor.add(quantization_floor(*prepared));
                    std::map<double, std::vector<std::uint8_t>> pixels;
                    for (double flatness : plan.flatness) {
                        TextStyle style;
                        style.raster.curve_flatness_px = flatness;
                        auto m = measure_line(ctx.gl, c, *prepared, style);
                        if (!m) return m.error();
                        out.summary[flatness].add(m->stats);
                        out.by_size[flatness][size].add(m->stats);
                        pixels[flatness] = std::move(m->image.pixels);
                    }
                    const std::vector<std::uint8_t>& finest = pixels.at(finest_flatness_px);
                    for (double flatness : plan.flatness) {
                        for (std::size_t i = 0; i < finest.size(); ++i) {
                            if (i % 4 != 3) out.change[flatness].add(pixels[flatness][i], finest[i]);
                        }
                    }
                }
            }
        }
    }
    return Ok{};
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
    std::size_t implied = 0, rounded = 0;
};

// Implied points are the ends of two consecutive quadratic segments that lie
// at the midpoint of their controls; rounded ones are those off the unit grid.
void count_implied(const std::vector<ref::OutlineContour>& outline, OutlineCounts& counts) {
    for (const ref::OutlineContour& contour : outline) {
        for (std::size_t i = 0; i < contour.size(); ++i) {
            const ref::OutlineSegment& s = contour[i];
            const ref::OutlineSegment& next = contour[(i + 1) % contour.size()];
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

struct RasterResults {
    std::map<double, Pool> unfiltered, unfiltered_rounded, filtered;
    std::map<double, std::map<double, Pool>> rounded_by_size;  // flatness -> size, flattening isolated
    std::map<double, Change> filtered_change;                  // against the finest value's bitmap
    std::map<double, Pool> rounding_alone;                     // size -> exact vs rounded outline, no raster
    Pool quantization_floor;
    std::size_t glyphs = 0;
};

Status measure_raster(const Plan& plan, const std::vector<CorpusFont>& fonts, RasterResults& out) {
    for (const CorpusFont& f : fonts) {
        const int upem = f.reference().units_per_em();
        for (char32_t c = first_code_point; c <= last_code_point; c += static_cast<char32_t>(plan.code_point_step)) {
            const GlyphId glyph = f.font().glyph_for(c);
            auto outline = f.reference().outline(static_cast<int>(glyph));
            if (!outline)
                return make_error(ErrorCode::corrupt_font, f.name() + ": the reference reads no outline for U+" +
                                                               std::to_string(static_cast<unsigned>(c)));
            const auto rounded = rounded_like_stb(*outline);
            for (double size : plan.gl_sizes) {
                // The box does not depend on flatness (it comes from the
                // outline's points), so one set of references serves all.
                std::optional<ref::CoverageGrid> exact, exact_rounded;
                std::vector<double> exact_filtered;
                std::vector<std::uint8_t> finest_filtered;
                for (auto it = plan.flatness.rbegin(); it != plan.flatness.rend(); ++it) {
                    const double flatness = *it;  // finest first
                    auto raw = rasterize_glyph(f.font(), glyph, size, {RasterMode::lcd_unfiltered, flatness});
                    if (!raw) return raw.error();
                    auto lcd = rasterize_glyph(f.font(), glyph, size, {RasterMode::lcd, flatness});
                    if (!lcd) return lcd.error();
                    if (raw->empty()) break;
                    if (!exact) {
                        ++out.glyphs;
                        exact = coverage_of(*outline, size, upem, *raw);
                        exact_rounded = coverage_of(rounded, size, upem, *raw);
                        exact_filtered = ref::lcd_filter_rows(exact->coverage, exact->width);
                        for (std::size_t i = 0; i < exact->coverage.size(); ++i) {
                            const double e = std::clamp(exact->coverage[i], 0.0, 1.0) * 255.0;
                            const double r = std::clamp(exact_rounded->coverage[i], 0.0, 1.0) * 255.0;
                            if (e > 1e-4 || r > 1e-4) out.rounding_alone[size].add(std::abs(e - r));
                            if (e > 1e-4) out.quantization_floor.add(std::abs(e - std::floor(e + 0.5)));
                        }
                    }
                    if (exact->coverage.size() != raw->rgb.size() || exact_filtered.size() != lcd->rgb.size())
                        return make_error(ErrorCode::invalid_argument,
                                          f.name() + ": a bitmap and its reference differ in size");
                    compare_coverage(exact->coverage, raw->rgb, out.unfiltered[flatness]);
                    compare_coverage(exact_rounded->coverage, raw->rgb, out.unfiltered_rounded[flatness]);
                    compare_coverage(exact_rounded->coverage, raw->rgb, out.rounded_by_size[flatness][size]);
                    compare_coverage(exact_filtered, lcd->rgb, out.filtered[flatness]);
                    if (flatness == finest_flatness_px) finest_filtered = lcd->rgb;
                    for (std::size_t i = 0; i < finest_filtered.size(); ++i)
                        out.filtered_change[flatness].add(lcd->rgb[i], finest_filtered[i]);
                }
            }
        }
    }
    return Ok{};
}

// Implied points of every glyph of one font, and how many stb rounds.
OutlineCounts implied_points(const CorpusFont& f) {
    OutlineCounts counts;
    for (int g = 0; g < f.reference().glyph_count(); ++g) {
        if (auto outline = f.reference().outline(g)) count_implied(*outline, counts);
    }
    return counts;
}

// [SECTION] Cost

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

struct MixGlyph {
    const Font* font;
    GlyphId glyph;
};

struct CostResults {
    std::map<double, std::map<double, double>> us_per_glyph;  // flatness -> size
    std::map<double, std::map<double, double>> pieces;        // flatness -> size, line pieces per glyph
    std::size_t mix_glyphs = 0;
    double mean_us(double flatness) const {
        double sum = 0;
        for (const auto& [size, us] : us_per_glyph.at(flatness)) sum += us;
        return sum / static_cast<double>(us_per_glyph.at(flatness).size());
    }
};

// Raster + LCD filter of the whole mix, `batch` times.
Status rasterize_mix(const std::vector<MixGlyph>& mix, double size, double flatness, int batch) {
    const RasterSettings settings{RasterMode::lcd, flatness};
    for (int b = 0; b < batch; ++b) {
        for (const MixGlyph& g : mix) {
            auto bitmap = rasterize_glyph(*g.font, g.glyph, size, settings);
            if (!bitmap) return bitmap.error();
        }
    }
    return Ok{};
}

Status measure_cost(Context& ctx, const Plan& plan, const std::vector<CorpusFont>& fonts, CostResults& out) {
    std::vector<MixGlyph> mix;
    for (std::size_t f = 0; f < std::min(cost_fonts, fonts.size()); ++f) {
        for (char32_t c = first_code_point; c <= last_code_point; ++c)
            mix.push_back({&fonts[f].font(), fonts[f].font().glyph_for(c)});
    }
    out.mix_glyphs = mix.size();
    for (double size : plan.cost_sizes) {
        // A batch long enough to time, from one untimed pass at the finest value.
        Status failed = Ok{};
        const double one = median_seconds(1, [&] {
            if (auto ok = rasterize_mix(mix, size, finest_flatness_px, 1); !ok) failed = ok;
        });
        if (!failed) return failed;
        const int batch = std::max(1, static_cast<int>(std::ceil(plan.seconds_per_sample / std::max(one, 1e-9) / 2)));
        // Repetitions interleave the values, each in a rotated order, so a
        // slow phase of the machine does not land on one value.
        std::map<double, std::vector<double>> samples;
        for (int r = 0; r < ctx.repetitions; ++r) {
            for (std::size_t i = 0; i < plan.flatness.size(); ++i) {
                const double flatness = plan.flatness[(i + static_cast<std::size_t>(r)) % plan.flatness.size()];
                samples[flatness].push_back(median_seconds(1, [&] {
                    if (auto ok = rasterize_mix(mix, size, flatness, batch); !ok) failed = ok;
                }));
                if (!failed) return failed;
            }
        }
        for (double flatness : plan.flatness) {
            out.us_per_glyph[flatness][size] =
                median(samples[flatness]) * 1e6 / (static_cast<double>(batch) * static_cast<double>(mix.size()));
            std::size_t pieces = 0;
            for (const MixGlyph& g : mix) pieces += stb_line_pieces(*g.font, g.glyph, size, flatness);
            out.pieces[flatness][size] = static_cast<double>(pieces) / static_cast<double>(mix.size());
        }
    }
    return Ok{};
}

// [SECTION] The documents

// The coarsest (so the cheapest) value whose GL output stays within
// indistinguishable_levels of the finest value's.
double chosen_flatness(const Plan& plan, const GlResults& gl) {
    for (double f : plan.flatness) {
        if (gl.change.at(f).worst <= indistinguishable_levels) return f;
    }
    return finest_flatness_px;
}

std::string value_label(double f) {
    const double default_px = RasterSettings{}.curve_flatness_px;
    return flatness_name(f) + (f == stb_default_flatness_px ? " (stb)" : f == default_px ? " (default)" : "");
}

Section trade_section(const Plan& plan, const std::vector<CorpusFont>& fonts, const GlResults& gl,
                      const RasterResults& raster, const CostResults& cost, int repetitions) {
    const double default_px = RasterSettings{}.curve_flatness_px;
    Section s;
    s.document = Document::accuracy;
    s.title = "Curve flatness: the trade, and the default";
    std::string font_list;
    for (const CorpusFont& f : fonts) font_list += (font_list.empty() ? "" : ", ") + f.name();
    std::string sizes;
    for (double v : plan.gl_sizes) sizes += (sizes.empty() ? "" : ", ") + size_name(v);
    std::string cost_sizes;
    for (double v : plan.cost_sizes) cost_sizes += (cost_sizes.empty() ? "" : " / ") + fixed(v, 0);
    s.body =
        "`RasterSettings::curve_flatness_px` is the largest distance between a curve and the polygon stb_truetype "
        "flattens it to. stb's own " + flatness_name(stb_default_flatness_px) +
        " px is measured against its *smaller* (vertical) scale, i.e. " + fixed(3 * stb_default_flatness_px, 2) +
        " subpixels at 3x. Both sides of the trade are measured here, in one run.\n\n"
        "**Error of the GL output**: " +
        std::to_string(gl.summary.at(plan.flatness.front()).lines) + " lines per value (" + font_list + " at " +
        sizes + "; " + std::to_string(plan.texts.size()) + " texts; " + std::to_string(plan.pens.size()) +
        " pen offsets; dark on light) through Lucid's whole path, against the exact reference. \"vs " +
        flatness_name(finest_flatness_px) + "\" compares the 8-bit output with the output at " +
        flatness_name(finest_flatness_px) +
        " px.\n\n"
        "**Error of the raster alone** (shift 0): " +
        std::to_string(raster.glyphs) +
        " glyph bitmaps (printable ASCII of the same fonts and sizes), per subpixel, over samples where the "
        "reference or the bitmap is non-zero. 'unfiltered': the 3x coverage (`RasterMode::lcd_unfiltered`) "
        "against the exact outline's coverage, and against the outline as `stbtt_GetGlyphShape` rounds it "
        "(what rasterizing stb's own vertices would approach; Lucid rasterizes exact half-unit outlines, so it "
        "is further from that one); 'filtered': the LCD-filtered bitmap against the exact coverage filtered "
        "in double.\n\n"
        "**Cost**: raster + LCD filter (`rasterize_glyph`) of printable ASCII of " +
        fonts[0].name() + " and " + fonts[std::min<std::size_t>(1, fonts.size() - 1)].name() + " (" +
        std::to_string(cost.mix_glyphs) + " glyphs, the mix of `bench/bench_flatness.cpp`) at " + cost_sizes +
        " px, CPU time per glyph: the median of " + std::to_string(repetitions) +
        " repetitions, values interleaved, as a ratio to stb's 0.35 px timed in the same run. Line pieces per "
        "glyph after stb's flattening (replayed, not timed) say the same without noise.";

    Table main;
    main.caption = "The trade:";
    main.header = {"flatness px", "GL mean error", "GL PSNR", "max diff vs " + flatness_name(finest_flatness_px),
                   "values changed", "raster max error (unfiltered, per subpixel)", "cost per glyph, mean of sizes",
                   "ratio"};
    const double stb_cost = cost.mean_us(stb_default_flatness_px);  // the baseline of every ratio
    for (double f : plan.flatness) {
        const ref::ErrorSummary& e = gl.summary.at(f);
        const bool bold = f == default_px;
        const auto b = [&](const std::string& v) { return bold ? "**" + v + "**" : v; };
        main.rows.push_back({b(value_label(f)), b(fixed(e.mean(), 2)), b(fixed(e.psnr(), 1) + " dB"),
                             b(std::to_string(gl.change.at(f).worst)), fixed(gl.change.at(f).percent(), 2) + " %",
                             fixed(raster.unfiltered.at(f).worst, 1), fixed(cost.mean_us(f), 2) + " us",
                             fixed(cost.mean_us(f) / stb_cost, 2)});
    }
    main.rows.push_back({"exact, rounded to 8 bits", fixed(gl.floor.mean(), 2), fixed(gl.floor.psnr(), 1) + " dB",
                         "", "", "", "", ""});
    s.tables.push_back(std::move(main));

    Table costs;
    costs.caption = "Cost per glyph by size (raster + LCD filter, median, ratio to stb's 0.35 px in this run) and "
                    "line pieces per glyph:";
    costs.header = {"flatness px"};
    for (double size : plan.cost_sizes) {
        costs.header.push_back(fixed(size, 0) + " px");
        costs.header.push_back("ratio");
        costs.header.push_back("pieces");
    }
    for (double f : plan.flatness) {
        std::vector<std::string> row{value_label(f)};
        for (double size : plan.cost_sizes) {
            const double us = cost.us_per_glyph.at(f).at(size);
            row.push_back(fixed(us, 2) + " us");
            row.push_back(fixed(us / cost.us_per_glyph.at(stb_default_flatness_px).at(size), 2));
            row.push_back(fixed(cost.pieces.at(f).at(size), 1));
        }
        costs.rows.push_back(std::move(row));
    }
    s.tables.push_back(std::move(costs));

    Table rasters;
    rasters.caption = "The raster alone (8-bit levels per subpixel):";
    rasters.header = {"flatness px", "unfiltered mean", "max", "PSNR", "vs stb's rounded outline: mean", "max",
                      "filtered mean", "max", "filtered max diff vs " + flatness_name(finest_flatness_px)};
    for (double f : plan.flatness) {
        const Pool &u = raster.unfiltered.at(f), &r = raster.unfiltered_rounded.at(f), &l = raster.filtered.at(f);
        rasters.rows.push_back({value_label(f), fixed(u.mean(), 3), fixed(u.worst, 1), fixed(u.psnr(), 1) + " dB",
                                fixed(r.mean(), 3), fixed(r.worst, 1), fixed(l.mean(), 3), fixed(l.worst, 1),
                                std::to_string(raster.filtered_change.at(f).worst)});
    }
    rasters.rows.push_back({"exact rounded to 8 bits", fixed(raster.quantization_floor.mean(), 3),
                            fixed(raster.quantization_floor.worst, 2), fixed(raster.quantization_floor.psnr(), 1) + " dB",
                            "", "", "", "", ""});
    s.tables.push_back(std::move(rasters));

    Table by_size;
    by_size.caption = "GL mean error by size (levels):";
    by_size.header = {"flatness px"};
    for (double size : plan.gl_sizes) by_size.header.push_back(size_name(size));
    for (double f : plan.flatness) {
        std::vector<std::string> row{value_label(f)};
        for (double size : plan.gl_sizes) row.push_back(fixed(gl.by_size.at(f).at(size).mean(), 2));
        by_size.rows.push_back(std::move(row));
    }
    s.tables.push_back(std::move(by_size));

    Chart chart;
    chart.file = "trade_flatness.png";
    chart.title = "Curve flatness: error against cost";
    chart.x_label = "raster + LCD filter per glyph, CPU us (median, mean of " + cost_sizes + " px)";
    chart.y_label = "GL mean error, 8-bit levels";
    chart.connect_points = true;
    for (double f : plan.flatness)
        chart.points.push_back({flatness_name(f) + " px", cost.mean_us(f), gl.summary.at(f).mean(), f == default_px});
    s.charts.push_back(std::move(chart));

    const double chosen = chosen_flatness(plan, gl);
    const double default_small = cost.us_per_glyph.at(default_px).at(plan.cost_sizes.front());
    const double stb_small = cost.us_per_glyph.at(stb_default_flatness_px).at(plan.cost_sizes.front());
    const double ratio_small = default_small / stb_small;
    const double ratio_large = cost.us_per_glyph.at(default_px).at(plan.cost_sizes.back()) /
                               cost.us_per_glyph.at(stb_default_flatness_px).at(plan.cost_sizes.back());
    const double alphabet_size = plan.cost_sizes.size() > 1 ? plan.cost_sizes[1] : plan.cost_sizes[0];
    const double alphabet = static_cast<double>(last_code_point - U' ' + 1);  // printable ASCII and space
    const double alphabet_default = alphabet * cost.us_per_glyph.at(default_px).at(alphabet_size) / 1000;
    const double alphabet_stb = alphabet * cost.us_per_glyph.at(stb_default_flatness_px).at(alphabet_size) / 1000;
    s.conclusion = "**Default " + flatness_name(default_px) + " px** (GL mean error " +
                   fixed(gl.summary.at(default_px).mean(), 2) + " levels against stb's " +
                   fixed(gl.summary.at(stb_default_flatness_px).mean(), 2) + "). ";
    if (chosen == default_px) {
        s.conclusion += "It is the coarsest, so the cheapest, value whose output cannot be told from the finest "
                        "(every value within " + std::to_string(indistinguishable_levels) + " levels of " +
                        flatness_name(finest_flatness_px) + " px's; measured " +
                        std::to_string(gl.change.at(default_px).worst) + ")";
    } else {
        s.conclusion += "**This run would choose " + flatness_name(chosen) +
                        " px**: the coarsest value within " + std::to_string(indistinguishable_levels) +
                        " levels of " + flatness_name(finest_flatness_px) + " px's output; the default measured " +
                        std::to_string(gl.change.at(default_px).worst) + " levels";
    }
    s.conclusion += ", at " + fixed(ratio_small, 1) + "x stb's raster cost at " + fixed(plan.cost_sizes.front(), 0) +
                    " px (" + fixed(default_small, 1) + " us per glyph) and " + fixed(ratio_large, 1) + "x at " +
                    fixed(plan.cost_sizes.back(), 0) +
                    " px. The cost is paid on glyph-cache misses only: a new " + fixed(alphabet, 0) + "-glyph alphabet at " +
                    fixed(alphabet_size, 0) + " px takes about " + fixed(alphabet_default, 2) + " ms instead of " +
                    fixed(alphabet_stb, 2) +
                    " ms. Finer values still lower the raster's own worst error (" +
                    fixed(raster.unfiltered.at(default_px).worst, 1) + " levels per subpixel at the default, " +
                    fixed(raster.unfiltered.at(finest_flatness_px).worst, 1) + " at " +
                    flatness_name(finest_flatness_px) +
                    " px), but not the drawn text's: the shader's shift sets that (next section). The flatness is "
                    "a setting (`RasterSettings::curve_flatness_px`, `lucid-render --flatness`).";
    s.defaults.push_back({"curve flatness (`RasterSettings::curve_flatness_px`)", flatness_name(default_px) + " px",
                          "GL mean " + fixed(gl.summary.at(default_px).mean(), 2) + " levels (stb's 0.35 px: " +
                              fixed(gl.summary.at(stb_default_flatness_px).mean(), 2) + ")",
                          fixed(default_small, 1) + " us per glyph at " + fixed(plan.cost_sizes.front(), 0) + " px, " +
                              fixed(ratio_small, 1) + "x stb's; cache misses only"});
    return s;
}

Section remaining_error_section(const Plan& plan, const RasterResults& raster, const OutlineCounts& sans,
                                const std::string& sans_name) {
    Section s;
    s.document = Document::accuracy;
    s.title = "Where the remaining error comes from";
    std::string rounding_max, rounding_sizes;
    double mean_lo = 1e9, mean_hi = 0;
    for (double size : plan.gl_sizes) {
        const Pool& p = raster.rounding_alone.at(size);
        rounding_max += (rounding_max.empty() ? "" : " / ") + fixed(p.worst, 1);
        rounding_sizes += (rounding_sizes.empty() ? "" : " / ") + trimmed(size);
        mean_lo = std::min(mean_lo, p.mean());
        mean_hi = std::max(mean_hi, p.mean());
    }
    const auto at_default = raster.unfiltered.find(RasterSettings{}.curve_flatness_px);
    const Pool default_raster = at_default != raster.unfiltered.end() ? at_default->second : Pool{};
    const double share =
        sans.implied ? 100.0 * static_cast<double>(sans.rounded) / static_cast<double>(sans.implied) : 0.0;
    s.body =
        "1. **The shader's shift.** Resampling neighbouring *filtered* subpixels (Catmull-Rom by default, "
        "linear before) is not a re-rasterization at the exact position: the box-sampled coverage has a kink "
        "wherever an edge crosses a subpixel's border, which no interpolation between samples a subpixel apart "
        "recovers, so its error depends on the pen's fraction (the pen-offset table above). This is the price "
        "of one atlas entry per glyph and size; the exact mode (\"Subpixel positioning\") does not pay it.\n"
        "2. **stb_truetype's rasterizer**, in float, and the flattening (the flatness table above): at the "
        "default the raster alone is " +
        fixed(default_raster.mean(), 3) + " levels per subpixel from exact on average, at most " +
        fixed(default_raster.worst, 1) + ".\n"
        "3. **Overlapping glyphs** are blended twice where the reference covers their union once (kerned pairs "
        "such as \"AV\").\n"
        "4. **8-bit coverage** in the atlas and 8-bit blending: the exact coverage rounded to 8 bits is " +
        fixed(raster.quantization_floor.mean(), 3) + " levels from exact on average (at most " +
        fixed(raster.quantization_floor.worst, 2) + ").";
    s.conclusion =
        "**Fixed: stb_truetype's outline decoding.** `stbtt_GetGlyphShape` computes implied on-curve points as "
        "`(a+b)>>1` in font units, dropping half a unit whenever `a+b` is odd (" +
        std::to_string(sans.rounded) + " of " + std::to_string(sans.implied) + " implied points, " +
        fixed(share, 0) + " %, in " + sans_name +
        "). Against the exact outline, with the same exact rasterizer, that alone costs up to " + rounding_max +
        " levels at " + rounding_sizes + " px (mean " + fixed(mean_lo, 3) + " to " + fixed(mean_hi, 3) +
        "). Lucid gives stb's rasterizer the same vertex list in half font units with those points exact "
        "(`text/glyph_outline.hpp`, half the scale; `tests/test_glyph_outline.cpp` checks every glyph of five "
        "fonts against the exact reader). Left to stb, in whole units: composites with scaled or rotated "
        "components, and CFF outlines (none in this corpus).";
    return s;
}

Result<std::vector<Section>> flatness_section(Context& ctx) {
    const Plan plan = plan_for(ctx.quick);
    std::vector<CorpusFont> fonts;
    for (std::size_t i = 0; i < plan.fonts; ++i) {
        auto f = open_corpus_font(corpus_fonts[i], ctx.dejavu_dir, ctx.liberation_dir);
        if (!f) return f.error();
        fonts.push_back(std::move(f).value());
    }
    CostResults cost;
    if (auto ok = measure_cost(ctx, plan, fonts, cost); !ok) return ok.error();
    GlResults gl;
    if (auto ok = measure_gl(ctx, plan, fonts, gl); !ok) return ok.error();
    RasterResults raster;
    if (auto ok = measure_raster(plan, fonts, raster); !ok) return ok.error();
    const OutlineCounts sans = implied_points(fonts.front());
    return std::vector<Section>{trade_section(plan, fonts, gl, raster, cost, ctx.repetitions),
                                remaining_error_section(plan, raster, sans, fonts.front().name())};
}

}  // namespace

LUCID_REPORT_SECTION(30, flatness, flatness_section);

}  // namespace lucid::report
