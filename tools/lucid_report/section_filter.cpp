// Section 50: the LCD filter. FreeType's default filter, its light filter
// and none (RasterMode::lcd, lcd_light, lcd_unfiltered): each measured
// against its own exact counterpart (the reference filters its exact
// coverage with the same weights, in double), its colour fringing, and its
// raster cost, in one run.
#include <algorithm>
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

struct FilterSetting {
    const char* label;
    RasterMode mode;
    ref::ReferenceFilter exact;
};
constexpr FilterSetting settings[] = {
    {"FreeType default [8 77 86 77 8]/256", RasterMode::lcd, ref::ReferenceFilter::default_weights},
    {"FreeType light [0 85 86 85 0]/256", RasterMode::lcd_light, ref::ReferenceFilter::light},
    {"none (3x coverage as it is)", RasterMode::lcd_unfiltered, ref::ReferenceFilter::none},
};

bool is_default(const FilterSetting& s) { return s.mode == RasterSettings{}.mode; }

LineCorpus corpus_for(bool quick) {
    if (quick) return {{&corpus_fonts[0]}, {12}, {0.25, 0.77}};
    return {{&corpus_fonts[0], &corpus_fonts[1], &corpus_fonts[4]}, {9, 12, 16, 24.5}, {0.0, 0.25, 0.5, 0.77}};
}

// Colour fringing: the mean chroma, max(r, g, b) - min(r, g, b) in 8-bit
// levels, over the pixels black-on-white text touches (any channel below
// 255). Grey anti-aliasing has none; a subpixel edge has up to 255.
struct Fringing {
    double sum = 0;
    std::size_t pixels = 0;
    void add(const std::vector<std::uint8_t>& rgba) {
        for (std::size_t p = 0; p + 3 < rgba.size(); p += 4) {
            const auto [lo, hi] = std::minmax({rgba[p], rgba[p + 1], rgba[p + 2]});
            if (lo == 255) continue;
            sum += hi - lo;
            ++pixels;
        }
    }
    double mean() const { return pixels ? sum / static_cast<double>(pixels) : 0; }
};

// rasterize_glyph of every printable ASCII glyph of `fonts` at `size_px`.
Status raster_alphabet(const std::vector<CorpusFont>& fonts, double size_px, RasterMode mode) {
    RasterSettings raster;
    raster.mode = mode;
    for (const CorpusFont& f : fonts) {
        for (char32_t c = U'!'; c <= U'~'; ++c) {
            if (auto bitmap = rasterize_glyph(f.font(), f.font().glyph_for(c), size_px, raster); !bitmap)
                return bitmap.error();
        }
    }
    return Ok{};
}
constexpr int alphabet_size = U'~' - U'!' + 1;

Result<std::vector<Section>> filter_section(Context& ctx) {
    const LineCorpus corpus = corpus_for(ctx.quick);
    const std::u32string text = decode_utf8(corpus_sample_text);
    auto opened = open_corpus_fonts(corpus, ctx.dejavu_dir, ctx.liberation_dir);
    if (!opened) return opened.error();
    const std::vector<CorpusFont> fonts = std::move(opened).value();  // the cases point into it

    std::map<std::string, ref::ErrorSummary> own_error, default_error;
    std::map<std::string, Fringing> fringing, exact_fringing;
    auto measured = for_each_line(fonts, corpus, text, [&](const LineCase& c, double) -> Status {
        // The default filter's exact image: what each filter is also compared with.
        auto exact_default = prepare_line_reference(c);
        if (!exact_default) return exact_default.error();
        for (const FilterSetting& s : settings) {
            LineCase own = c;
            own.reference.filter = s.exact;
            auto exact = prepare_line_reference(own);
            if (!exact) return exact.error();
            TextStyle style;
            style.raster.mode = s.mode;
            auto m = measure_line(ctx.gl, own, *exact, style);
            if (!m) return m.error();
            own_error[s.label].add(m->stats);
            fringing[s.label].add(m->image.pixels);
            exact_fringing[s.label].add(ref::quantize_rgba8(exact->exact));
            auto against_default = ref::compare_with_reference(exact_default->exact, m->image.pixels,
                                                               exact_default->options);
            if (!against_default) return make_error(ErrorCode::invalid_argument, "frame sizes differ");
            default_error[s.label].add(*against_default);
        }
        return Ok{};
    });
    if (!measured) return measured.error();

    // Per glyph, us: every setting timed in the same interleaved rounds.
    constexpr double cost_sizes[] = {12, 48};
    std::map<std::string, std::vector<double>> cost_us;
    for (double size : cost_sizes) {
        Status failure = Ok{};
        std::vector<std::function<void()>> runs;
        for (const FilterSetting& s : settings) {
            runs.push_back([&, mode = s.mode] {
                if (auto ok = raster_alphabet(fonts, size, mode); !ok) failure = ok;
            });
        }
        const std::vector<double> seconds = interleaved_median_seconds(ctx.repetitions, runs);
        if (!failure) return failure.error();
        for (std::size_t i = 0; i < std::size(settings); ++i) {
            cost_us[settings[i].label].push_back(1e6 * seconds[i] / (alphabet_size * fonts.size()));
        }
    }
    const FilterSetting* baseline = nullptr;
    for (const FilterSetting& s : settings) if (is_default(s)) baseline = &s;
    if (!baseline) return make_error(ErrorCode::invalid_argument, "the default raster mode is not in the table");

    Section sec;
    sec.document = Document::accuracy;
    sec.title = "LCD filter: default, light or none";
    sec.body =
        "The 3x coverage is filtered horizontally before it is stored (`RasterSettings::mode`: `lcd`, "
        "`lcd_light`, `lcd_unfiltered`; `lucid-render --filter default|light|none`). A wider filter spreads "
        "each subpixel's coverage over its neighbours: less colour, less resolution. Each filter is measured "
        "against its own exact counterpart, the reference's exact subpixel coverage filtered with the same "
        "weights in double (`ReferenceTextOptions::filter`), so the error is Lucid's pipeline, not the "
        "filter's choice; a second column measures every filter against the default filter's exact image "
        "(how far it looks from the default). **Colour fringing** is the mean chroma, max(r, g, b) - min(r, "
        "g, b) in 8-bit levels, over the pixels that black-on-white text touches (any channel below 255): grey "
        "anti-aliasing has none, a bare subpixel edge up to 255.\n\n"
        "Corpus: " +
        std::to_string(own_error.at(baseline->label).lines) + " lines = " + std::to_string(fonts.size()) +
        " fonts x " + std::to_string(corpus.sizes.size()) + " sizes x " + std::to_string(corpus.pens.size()) +
        " pen fractions, text `" + corpus_sample_text + "`, black on white. Cost: `rasterize_glyph` (raster and filter) "
        "of printable ASCII of the same fonts, per glyph, median of " +
        std::to_string(ctx.repetitions) +
        " interleaved rounds (steady clock), ratio against the default measured alongside.";

    Table t;
    t.header = {"filter", "error vs its exact", "PSNR", "error vs default's exact", "fringing (chroma)",
                "exact fringing", "raster 12 px", "ratio", "raster 48 px", "ratio"};
    const std::vector<double>& base_cost = cost_us.at(baseline->label);
    for (const FilterSetting& s : settings) {
        const std::string label = is_default(s) ? std::string("**") + s.label + " (default)**" : s.label;
        const std::vector<double>& c = cost_us.at(s.label);
        t.rows.push_back({label, fixed(own_error.at(s.label).mean(), 3), fixed(own_error.at(s.label).psnr(), 1) + " dB",
                          fixed(default_error.at(s.label).mean(), 2), fixed(fringing.at(s.label).mean(), 1),
                          fixed(exact_fringing.at(s.label).mean(), 1), fixed(c[0], 2) + " us",
                          fixed(c[0] / base_cost[0], 2), fixed(c[1], 2) + " us", fixed(c[1] / base_cost[1], 2)});
    }
    sec.tables.push_back(std::move(t));

    Chart chart;
    chart.file = "trade_lcd_filter.png";
    chart.title = "LCD filter: colour fringing against raster cost";
    chart.x_label = "raster + filter per glyph at 12 px, us";
    chart.y_label = "mean chroma of touched pixels, levels";
    const char* short_names[] = {"default", "light", "none"};
    for (std::size_t i = 0; i < std::size(settings); ++i) {
        chart.points.push_back({short_names[i], cost_us.at(settings[i].label)[0],
                                fringing.at(settings[i].label).mean(), is_default(settings[i])});
    }
    sec.charts.push_back(std::move(chart));

    const Fringing& base_fringe = fringing.at(baseline->label);
    const Fringing& light_fringe = fringing.at(settings[1].label);
    const Fringing& none_fringe = fringing.at(settings[2].label);
    const double light_ratio = cost_us.at(settings[1].label)[0] / base_cost[0];
    const double none_ratio = cost_us.at(settings[2].label)[0] / base_cost[0];
    const ref::ErrorSummary& light_own = own_error.at(settings[1].label);
    const ref::ErrorSummary& light_vs_default = default_error.at(settings[1].label);
    const bool least_fringing =
        base_fringe.mean() <= light_fringe.mean() && base_fringe.mean() <= none_fringe.mean();
    sec.conclusion =
        "**Default: FreeType's default filter** (`RasterMode::lcd`): " +
        fixed(own_error.at(baseline->label).mean(), 2) + " levels from its exact counterpart, mean chroma " +
        fixed(base_fringe.mean(), 1) + " levels against " + fixed(light_fringe.mean(), 1) +
        " for the light filter and " + fixed(none_fringe.mean(), 1) + " unfiltered. Its raster takes " +
        fixed(base_cost[0], 2) + " us per glyph at 12 px; the light filter " + fixed(light_ratio, 2) + "x that, none " +
        fixed(none_ratio, 2) + "x, paid on cache misses only. " +
        (least_fringing ? "It has the least colour of the three, and colour fringing is what this trade is about, "
                          "so it stays the default. "
                        : "**It does not have the least colour here.** ") +
        "Unfiltered coverage is also the hardest for the shader's shift to resample (" +
        fixed(own_error.at(settings[2].label).mean(), 2) + " levels from its own exact image). " +
        (light_vs_default.mean() < light_own.mean()
             ? "The light filter's output is " + fixed(light_vs_default.mean(), 2) +
                   " levels from the *default* filter's exact image but " + fixed(light_own.mean(), 2) +
                   " from its own: the shader's linear interpolation is itself a small low-pass, so through the "
                   "shift the light filter keeps less of its extra sharpness than its weights promise. "
             : std::string()) +
        "Both other filters stay settings.";
    sec.defaults.push_back({"LCD filter (`RasterSettings::mode`)", "FreeType's default, [8 77 86 77 8]/256",
                            "mean chroma " + fixed(base_fringe.mean(), 1) + " (light " + fixed(light_fringe.mean(), 1) +
                                ", none " + fixed(none_fringe.mean(), 1) + "); " +
                                fixed(own_error.at(baseline->label).mean(), 2) + " levels from its exact image",
                            fixed(base_cost[0], 2) + " us per glyph at 12 px (light " + fixed(light_ratio, 2) +
                                "x, none " + fixed(none_ratio, 2) + "x); cache misses only"});
    return std::vector<Section>{std::move(sec)};
}

}  // namespace

LUCID_REPORT_SECTION(50, filter, filter_section);

}  // namespace lucid::report
