// Section 40: subpixel positioning. The shader's shift alone (one raster per
// glyph, the default), resampled by Catmull-Rom or linearly, against cached
// shift variants (2..4 rasters at offsets, the shader shifting the rest),
// spread across a subpixel or across a pixel, the exact mode (a raster per
// pen phase) and no subpixel positioning at all: error against the exact
// reference, atlas memory, raster cost and the shader's cost, in one run.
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
    ShiftKernel kernel = ShiftKernel::cubic;
    TextQuality quality = TextQuality::standard;
};
constexpr ShiftSetting settings[] = {
    {"no subpixel positioning (pen rounded)", false, 1, ShiftSpacing::subpixel},
    {"shader shift, linear: 1 raster (the default before)", true, 1, ShiftSpacing::subpixel, ShiftKernel::linear},
    {"shader shift, Catmull-Rom: 1 raster", true, 1, ShiftSpacing::subpixel},
    {"2 variants per subpixel", true, 2, ShiftSpacing::subpixel},
    {"3 variants per subpixel", true, 3, ShiftSpacing::subpixel},
    {"4 variants per subpixel", true, 4, ShiftSpacing::subpixel},
    {"4 variants per subpixel, linear", true, 4, ShiftSpacing::subpixel, ShiftKernel::linear},
    {"2 variants per pixel (1/2 px grid)", true, 2, ShiftSpacing::pixel},
    {"3 variants per pixel (1/3 px grid)", true, 3, ShiftSpacing::pixel},
    {"4 variants per pixel (1/4 px grid)", true, 4, ShiftSpacing::pixel},
    {"exact mode: a raster per 1/576 px phase", true, 1, ShiftSpacing::subpixel, ShiftKernel::cubic,
     TextQuality::exact},
};
constexpr std::size_t linear_row = 1, four_variants_row = 5, exact_row = std::size(settings) - 1;

TextStyle style_for(const ShiftSetting& s) {
    TextStyle style;
    style.subpixel_positioning = s.positioning;
    style.shift_variants = s.variants;
    style.shift_spacing = s.spacing;
    style.shift_kernel = s.kernel;
    style.quality = s.quality;
    return style;
}

bool is_default(const ShiftSetting& s) {
    const TextStyle d;
    return s.positioning == d.subpixel_positioning && s.variants == d.shift_variants &&
           (s.variants == 1 || s.spacing == d.shift_spacing) && s.kernel == d.shift_kernel && s.quality == d.quality;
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
    double page_ms = 0;           // a page of text: median GPU time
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
    ref::ErrorSummary floor;
    auto measured = for_each_line(fonts, corpus, text, [&](const LineCase& c, double) -> Status {
        auto prepared = prepare_line_reference(c);
        if (!prepared) return prepared.error();
        floor.add(quantization_floor(*prepared));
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
    // The shader's side: a page of 14 px text per setting, every shift on it.
    constexpr int page_w = 1024, page_h = 768;
    std::vector<DrawList> pages;
    pages.reserve(std::size(settings));
    for (const ShiftSetting& s : settings) {
        auto page = text_page(ctx.gl, fonts.front().font(), 14, text, style_for(s), page_w, page_h);
        if (!page) return page.error();
        pages.push_back(std::move(page).value());
    }
    std::vector<GpuFrame> frames;
    for (DrawList& page : pages) frames.push_back({&page, page_w, page_h});
    auto page_ms = interleaved_median_gpu_ms(ctx.gl, frames, ctx.repetitions);
    if (!page_ms) return page_ms.error();
    for (std::size_t i = 0; i < std::size(settings); ++i) cost[settings[i].label].page_ms = (*page_ms)[i];
    const ShiftSetting* baseline = nullptr;
    for (const ShiftSetting& s : settings) if (is_default(s)) baseline = &s;
    if (!baseline) return make_error(ErrorCode::invalid_argument, "the default shift setting is not in the table");
    const Cost& base = cost.at(baseline->label);
    const ref::ErrorSummary& base_error = error.at(baseline->label);

    Section sec;
    sec.document = Document::accuracy;
    sec.title = "Subpixel positioning: shader shift, cached shift variants and the exact mode";
    sec.body =
        "A glyph at a fractional pen needs its coverage moved by the fraction. Lucid's shader resamples the "
        "*filtered* subpixels of one raster by the fraction: exact at whole subpixels (1/3 px), a resampling in "
        "between (`TextStyle::shift_kernel`). *Catmull-Rom* (the default) passes a cubic through four "
        "neighbouring subpixels; *linear*, the article's interpolation between two, was the default before. "
        "Cached shift variants rasterize a glyph at n offsets (stb_truetype's subpixel shift at 3x) and leave "
        "the shader only the rest: `TextStyle::shift_variants` (1..4) and `TextStyle::shift_spacing`. *Per "
        "subpixel*: offsets k/(3n) px, picked by the pen's phase within its subpixel (floor(phase * n)), so "
        "the shader's resampling spans 1/n of a subpixel. *Per pixel*: offsets k/n px, picked by floor(fraction "
        "* n), the grid glyph caches commonly use (quarter pixels, for one, in Skia); with a shader that is "
        "exact at thirds, it only moves the resampling error around. The *exact mode* (`TextStyle::quality = "
        "TextQuality::exact`, `lucid-render --quality exact`) rasterizes each glyph at its own pen's fraction "
        "rounded to 1/" + std::to_string(exact_phases_per_px) + " px, with nothing left to the shader, curve "
        "flatness " + trimmed(exact_flatness_px) + " px and the size kept to 1/" +
        std::to_string(exact_size_steps_per_px) + " px; the table's last rows and the conclusion measure it).\n\n"
        "Error: each line through Lucid's GL path against the exact reference (`line_error.cpp`), " +
        std::to_string(base_error.lines) + " lines = " + std::to_string(fonts.size()) + " fonts x " +
        std::to_string(corpus.sizes.size()) + " sizes x " + std::to_string(corpus.pens.size()) +
        " pen fractions, text `" + corpus_sample_text + "`, dark on light. Cost: the same corpus through a fresh atlas "
        "and cache (every pen of every line): atlas entries and their bytes, and the time to fill the cold "
        "cache (raster, LCD filter, atlas insert; median of " +
        std::to_string(ctx.repetitions) +
        " interleaved rounds, steady clock), ratio against the default measured alongside; and a 1024x768 page "
        "of 14 px text, each row at another pen fraction, GPU timer query, median of " +
        std::to_string(ctx.repetitions) + " interleaved draws (on " + ctx.gl.context.capabilities().renderer +
        ", software rasterization: the GPU is the CPU).";

    Table t;
    t.header = {"setting", "mean error", "worst pixel", "mean PSNR", "worst line", "atlas entries", "atlas KiB",
                "rasters", "cold fill ms", "fill vs default", "page GPU ms", "page vs default"};
    for (const ShiftSetting& s : settings) {
        const ref::ErrorSummary& e = error.at(s.label);
        const Cost& c = cost.at(s.label);
        const std::string label = is_default(s) ? std::string("**") + s.label + " (default)**" : s.label;
        t.rows.push_back({label, fixed(e.mean(), 3), fixed(e.worst, 1), fixed(e.psnr(), 1) + " dB",
                          fixed(worst_line.at(s.label), 2), std::to_string(c.fill.entries), fixed(c.fill.atlas_kib, 1),
                          std::to_string(c.fill.rasters), fixed(c.fill_ms, 2),
                          fixed(c.fill_ms / std::max(base.fill_ms, 1e-9), 2) + "x", fixed(c.page_ms, 2),
                          fixed(c.page_ms / std::max(base.page_ms, 1e-9), 2) + "x"});
    }
    t.rows.push_back({"the exact reference rounded to 8 bits (the floor)", fixed(floor.mean(), 3), fixed(floor.worst, 1),
                      fixed(floor.psnr(), 1) + " dB", "", "", "", "", "", "", "", ""});
    sec.tables.push_back(std::move(t));

    Chart chart;
    chart.file = "trade_shift_variants.png";
    chart.title = "Subpixel positioning: error against atlas memory (pen rounding is off the chart)";
    chart.x_label = "atlas KiB for the corpus";
    chart.y_label = "mean error, 8-bit levels";
    chart.log_x = true;
    for (const ShiftSetting& s : settings) {
        if (!s.positioning) continue;  // an order of magnitude above the rest: it would flatten the chart
        std::string name = s.quality == TextQuality::exact ? "exact"
                           : s.variants == 1             ? "1 raster"
                                                         : std::to_string(s.variants) +
                                                               (s.spacing == ShiftSpacing::subpixel ? "/subpixel" : "/pixel");
        if (s.kernel == ShiftKernel::linear) name += ", linear";
        chart.points.push_back({name, cost.at(s.label).fill.atlas_kib, error.at(s.label).mean(), is_default(s)});
    }
    sec.charts.push_back(std::move(chart));

    const ShiftSetting& linear = settings[linear_row];
    const ShiftSetting& best = settings[four_variants_row];
    const ShiftSetting& exact = settings[exact_row];
    const ref::ErrorSummary& linear_error = error.at(linear.label);
    const ref::ErrorSummary& best_error = error.at(best.label);
    const ref::ErrorSummary& exact_error = error.at(exact.label);
    const Cost& linear_cost = cost.at(linear.label);
    const Cost& best_cost = cost.at(best.label);
    const Cost& exact_cost = cost.at(exact.label);
    const ref::ErrorSummary& rounded = error.at(settings[0].label);
    double pixel_grid_best = 1e9;
    for (const ShiftSetting& s : settings)
        if (s.spacing == ShiftSpacing::pixel) pixel_grid_best = std::min(pixel_grid_best, error.at(s.label).mean());
    const auto ratio = [](double a, double b) { return fixed(a / std::max(b, 1e-9), 2) + "x"; };
    sec.conclusion =
        "**Default: " + std::string(baseline->label) + "**: " + fixed(base_error.mean(), 2) +
        " levels mean error (worst pixel " + fixed(base_error.worst, 1) + ", worst line " +
        fixed(worst_line.at(baseline->label), 2) + "), " + std::to_string(base.fill.entries) + " atlas entries (" +
        fixed(base.fill.atlas_kib, 1) + " KiB) and a " + fixed(base.fill_ms, 2) +
        " ms cold fill for this corpus. Catmull-Rom takes " +
        fixed(100.0 * (1.0 - base_error.mean() / std::max(linear_error.mean(), 1e-9)), 0) +
        " % off the linear shift's " + fixed(linear_error.mean(), 2) + " levels for the same atlas and fill. Both "
        "kernels are one shader, the kernel a flag per instance, so their pages cost the same here (" +
        fixed(base.page_ms, 2) + " against " + fixed(linear_cost.page_ms, 2) + " ms): the cubic's four texel "
        "reads, two more than the linear shader before it read, are paid by the one shader either way, and on a "
        "software rasterizer, which runs every branch, by every fragment of every kind. Rounding the pen instead costs " +
        fixed(rounded.mean(), 2) + " levels. Four variants per subpixel reach " + fixed(best_error.mean(), 2) +
        " levels (linear: " + fixed(error.at(settings[four_variants_row + 1].label).mean(), 2) + ") for " +
        ratio(best_cost.fill.atlas_kib, base.fill.atlas_kib) + " the atlas memory and " +
        ratio(best_cost.fill_ms, base.fill_ms) + " the cold-fill time; variants spread across a pixel do no better "
        "than one raster (best " + fixed(pixel_grid_best, 2) + "). The exact mode is " + fixed(exact_error.mean(), 3) +
        " levels from exact, " + fixed(exact_error.mean() - floor.mean(), 3) + " above the 8-bit floor (worst line " + fixed(worst_line.at(exact.label), 2) + ") for " +
        std::to_string(exact_cost.fill.entries) + " entries (" + ratio(exact_cost.fill.atlas_kib, base.fill.atlas_kib) +
        " the atlas) and " + ratio(exact_cost.fill_ms, base.fill_ms) +
        " the cold fill on this corpus, whose every line sits at another pen fraction (PERFORMANCE.md, \"UI frames "
        "(bench_ui)\", measures a real UI's first frame and atlas with it); its page draws in " +
        ratio(exact_cost.page_ms, base.page_ms) + " the default's time. One raster stays the default: the atlas, "
        "which is what a UI with much text runs out of (PERFORMANCE.md, \"Atlas page size and eviction "
        "policy\"), and every cache miss grow with the rasters per glyph.";
    sec.defaults.push_back({"subpixel positioning (`TextStyle::shift_kernel`, `shift_variants`, `quality`)",
                            "1 raster, shifted by the shader's Catmull-Rom",
                            "mean " + fixed(base_error.mean(), 2) + " levels (linear shift, the default before: " +
                                fixed(linear_error.mean(), 2) + "; pen rounded: " + fixed(rounded.mean(), 2) +
                                "; exact mode: " + fixed(exact_error.mean(), 2) + ")",
                            fixed(base.fill.atlas_kib, 1) + " KiB of atlas for the corpus (exact mode " +
                                ratio(exact_cost.fill.atlas_kib, base.fill.atlas_kib) + "); two more texel reads per fragment"});
    return std::vector<Section>{std::move(sec)};
}

}  // namespace

LUCID_REPORT_SECTION(40, shift, shift_section);

}  // namespace lucid::report
