// Section 40: subpixel positioning. The shader's shift alone (one raster per
// glyph, the default) against cached shift variants (2..4 rasters at
// offsets, the shader shifting the rest), spread across a subpixel or across
// a pixel, and against no subpixel positioning at all: error against the
// exact reference, atlas memory and raster cost, measured in one run.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"
#include "tools/lucid_report/report.hpp"
#include "tools/lucid_report/trade_timing.hpp"

namespace lucid::report {
namespace {

namespace ref = lucid::reference;

struct ShiftSetting {
    const char* label;
    bool positioning;
    int variants;
    ShiftSpacing spacing;
};
constexpr ShiftSetting settings[] = {
    {"no subpixel positioning (pen rounded)", false, 1, ShiftSpacing::subpixel},
    {"shader shift only: 1 raster", true, 1, ShiftSpacing::subpixel},
    {"2 variants per subpixel", true, 2, ShiftSpacing::subpixel},
    {"3 variants per subpixel", true, 3, ShiftSpacing::subpixel},
    {"4 variants per subpixel", true, 4, ShiftSpacing::subpixel},
    {"2 variants per pixel (1/2 px grid)", true, 2, ShiftSpacing::pixel},
    {"3 variants per pixel (1/3 px grid)", true, 3, ShiftSpacing::pixel},
    {"4 variants per pixel (1/4 px grid)", true, 4, ShiftSpacing::pixel},
};

TextStyle style_for(const ShiftSetting& s) {
    TextStyle style;
    style.subpixel_positioning = s.positioning;
    style.shift_variants = s.variants;
    style.shift_spacing = s.spacing;
    return style;
}

bool is_default(const ShiftSetting& s) {
    const TextStyle d;
    return s.positioning == d.subpixel_positioning && s.variants == d.shift_variants &&
           (s.variants == 1 || s.spacing == d.shift_spacing);
}

LineCorpus corpus_for(bool quick) {
    if (quick) return {{&corpus_fonts[0]}, {12}, {0.1, 0.45, 0.8}};
    LineCorpus c{{&corpus_fonts[0], &corpus_fonts[1], &corpus_fonts[4]}, {9, 12, 16, 24.5}, {}};
    for (int k = 0; k < 8; ++k) c.pens.push_back(k / 8.0 + 0.03);  // across the pixel, off the variant grids
    return c;
}

struct Cost {
    ColdFill fill;                // what the corpus stores
    double fill_ms = 0;           // a cold cache filled with the corpus: median
};

Result<std::vector<Section>> shift_section(Context& ctx) {
    const LineCorpus corpus = corpus_for(ctx.quick);
    const std::u32string text = decode_utf8(corpus_sample_text);
    auto opened = open_corpus_fonts(corpus, ctx.dejavu_dir, ctx.liberation_dir);
    if (!opened) return opened.error();
    const std::vector<CorpusFont> fonts = std::move(opened).value();  // the cases point into it
    auto laid_out = layout_corpus_lines(fonts, corpus, text);
    if (!laid_out) return laid_out.error();
    const std::vector<std::vector<LineLayout>> lines = std::move(laid_out).value();  // [font][size]

    // Error: every line's reference once, every setting against it.
    std::map<std::string, ref::ErrorSummary> error;
    std::map<std::string, double> worst_line;
    auto measured = for_each_line(fonts, corpus, text, [&](const LineCase& c, double) -> Status {
        auto prepared = prepare_line_reference(c);
        if (!prepared) return prepared.error();
        for (const ShiftSetting& s : settings) {
            auto m = measure_line(ctx.gl, c, *prepared, style_for(s));
            if (!m) return m.error();
            error[s.label].add(m->stats);
            worst_line[s.label] = std::max(worst_line[s.label], m->stats.mean_abs);
        }
        return Ok{};
    });
    if (!measured) return measured.error();

    std::map<std::string, Cost> cost;
    Status failure = Ok{};
    std::vector<std::function<void()>> fills;
    for (const ShiftSetting& s : settings) {
        fills.push_back([&, label = s.label, style = style_for(s)] {
            if (auto ok = fill_cold_cache(fonts, lines, corpus, style, cost[label].fill); !ok) failure = ok;
        });
    }
    const std::vector<double> fill_seconds = interleaved_median_seconds(ctx.repetitions, fills);
    if (!failure) return failure.error();
    for (std::size_t i = 0; i < std::size(settings); ++i) cost[settings[i].label].fill_ms = 1e3 * fill_seconds[i];
    const ShiftSetting* baseline = nullptr;
    for (const ShiftSetting& s : settings) if (is_default(s)) baseline = &s;
    if (!baseline) return make_error(ErrorCode::invalid_argument, "the default shift setting is not in the table");
    const Cost& base = cost.at(baseline->label);
    const ref::ErrorSummary& base_error = error.at(baseline->label);

    Section sec;
    sec.document = Document::accuracy;
    sec.title = "Subpixel positioning: shader shift and cached shift variants";
    sec.body =
        "A glyph at a fractional pen needs its coverage moved by the fraction. Lucid's shader does it by linear "
        "interpolation between neighbouring *filtered* subpixels: exact at whole subpixels (1/3 px), a "
        "resampling in between. Cached shift variants rasterize a glyph at n offsets (stb_truetype's subpixel "
        "shift at 3x) and leave the shader only the rest: `TextStyle::shift_variants` (1..4) and "
        "`TextStyle::shift_spacing`. *Per subpixel*: offsets k/(3n) px, picked by the pen's phase within its "
        "subpixel (floor(phase * n)), so the shader's interpolation spans 1/n of a subpixel. *Per pixel*: "
        "offsets k/n px, picked by floor(fraction * n), the grid glyph caches commonly use (quarter pixels, "
        "for one, in Skia); with a shader that is exact at thirds, it only moves the interpolation error around "
        "(the 1/3 px grid rasterizes exactly what the shader already shifts exactly).\n\n"
        "Error: each line through Lucid's GL path against the exact reference (`line_error.cpp`), " +
        std::to_string(base_error.lines) + " lines = " + std::to_string(fonts.size()) + " fonts x " +
        std::to_string(corpus.sizes.size()) + " sizes x " + std::to_string(corpus.pens.size()) +
        " pen fractions, text `" + corpus_sample_text + "`, dark on light. Cost: the same corpus through a fresh atlas "
        "and cache (every pen of every line): atlas entries and their bytes, and the time to fill the cold "
        "cache (raster, LCD filter, atlas insert; median of " +
        std::to_string(ctx.repetitions) +
        " interleaved rounds, steady clock), ratio against the default measured alongside. Every variant draws the same instance "
        "and runs the same shader, so the draw costs the same.";

    Table t;
    t.header = {"setting", "mean error", "worst pixel", "mean PSNR", "worst line", "atlas entries", "atlas KiB",
                "rasters", "cold fill ms", "fill vs default"};
    for (const ShiftSetting& s : settings) {
        const ref::ErrorSummary& e = error.at(s.label);
        const Cost& c = cost.at(s.label);
        const std::string label = is_default(s) ? std::string("**") + s.label + " (default)**" : s.label;
        t.rows.push_back({label, fixed(e.mean(), 3), fixed(e.worst, 1), fixed(e.psnr(), 1) + " dB",
                          fixed(worst_line.at(s.label), 2), std::to_string(c.fill.entries), fixed(c.fill.atlas_kib, 1),
                          std::to_string(c.fill.rasters), fixed(c.fill_ms, 2),
                          fixed(c.fill_ms / std::max(base.fill_ms, 1e-9), 2) + "x"});
    }
    sec.tables.push_back(std::move(t));

    Chart chart;
    chart.file = "trade_shift_variants.png";
    chart.title = "Shift variants: error against atlas memory (pen rounding is off the chart)";
    chart.x_label = "atlas KiB for the corpus";
    chart.y_label = "mean error, 8-bit levels";
    for (const ShiftSetting& s : settings) {
        if (!s.positioning) continue;  // an order of magnitude above the rest: it would flatten the chart
        const char* grid = s.variants == 1 ? " raster" : s.spacing == ShiftSpacing::subpixel ? "/subpixel" : "/pixel";
        chart.points.push_back({std::to_string(s.variants) + grid, cost.at(s.label).fill.atlas_kib,
                                error.at(s.label).mean(), is_default(s)});
    }
    sec.charts.push_back(std::move(chart));

    const ShiftSetting& best = settings[4];  // 4 variants per subpixel
    const ref::ErrorSummary& best_error = error.at(best.label);
    const Cost& best_cost = cost.at(best.label);
    const ref::ErrorSummary& rounded = error.at(settings[0].label);
    double pixel_grid_best = 1e9;
    for (const ShiftSetting& s : settings)
        if (s.spacing == ShiftSpacing::pixel) pixel_grid_best = std::min(pixel_grid_best, error.at(s.label).mean());
    const double gain = base_error.mean() - best_error.mean();
    sec.conclusion =
        "**Default: " + std::string(baseline->label) + "** (`shift_variants = " +
        std::to_string(TextStyle{}.shift_variants) + "`): " + fixed(base_error.mean(), 2) +
        " levels mean error (worst pixel " + fixed(base_error.worst, 1) + "), " + std::to_string(base.fill.entries) +
        " atlas entries (" + fixed(base.fill.atlas_kib, 1) + " KiB) and a " + fixed(base.fill_ms, 2) +
        " ms cold fill for this corpus. Rounding the pen instead costs " + fixed(rounded.mean(), 2) +
        " levels. Four variants per subpixel cut the error to " + fixed(best_error.mean(), 2) + " levels (" +
        fixed(100.0 * gain / std::max(base_error.mean(), 1e-9), 0) + " % less, worst pixel " +
        fixed(best_error.worst, 1) + ") for " + fixed(best_cost.fill.atlas_kib / std::max(base.fill.atlas_kib, 1e-9), 1) +
        "x the atlas memory and " + fixed(best_cost.fill_ms / std::max(base.fill_ms, 1e-9), 1) +
        "x the cold-fill time; variants spread across a pixel do no better than one raster (best " +
        fixed(pixel_grid_best, 2) +
        "), which is why `shift_spacing` defaults to per subpixel. The default stays one raster: the gain is " +
        (gain < 1 ? std::string("under one level") : fixed(gain, 2) + " levels") +
        " on average, while the atlas, which is what a UI with much text runs out of (PERFORMANCE.md, \"Atlas "
        "page size and eviction policy\": a page barely too small re-rasters in many frames), and every cache "
        "miss grow with the number of variants. Large text, or text that moves slowly across the pixel grid, "
        "where the shader's resampling shows most, can ask for 3 or 4 variants per subpixel when memory allows.";
    sec.defaults.push_back({"subpixel positioning (`TextStyle::shift_variants`, `shift_spacing`)",
                            "1 raster, shifted by the shader",
                            "mean " + fixed(base_error.mean(), 2) + " levels (pen rounded: " + fixed(rounded.mean(), 2) +
                                "; 4 variants per subpixel: " + fixed(best_error.mean(), 2) + ")",
                            fixed(base.fill.atlas_kib, 1) + " KiB of atlas for the corpus; 4 variants take " +
                                fixed(best_cost.fill.atlas_kib / std::max(base.fill.atlas_kib, 1e-9), 1) + "x that"});
    return std::vector<Section>{std::move(sec)};
}

}  // namespace

LUCID_REPORT_SECTION(40, shift, shift_section);

}  // namespace lucid::report
