// Section 70: coverage adjustment. The shader reshapes each subpixel's
// coverage, linearly (a slope) or by pow (an exponent); at matching nominal
// strength the two darken a stem differently and cost the shader
// differently. Stem darkness against the exact outline and shader cost, in
// one run.
#include <algorithm>
#include <cmath>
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

// Matching nominal strength: the same output at half coverage. Linear slope
// k gives 0.5 (1 + k) (bolder) or 0.5 + 0.5 k (thinner, k < 0); pow
// exponent e gives 0.5^e, so e = -log2 of that.
float matching_exponent(float linear) {
    const double at_half = linear >= 0 ? 0.5 * (1 + linear) : 0.5 + 0.5 * linear;
    return static_cast<float>(-std::log2(at_half));
}

struct CoverageSetting {
    std::string label, short_name;
    CoverageCurve curve;
    float adjust;
};

std::vector<CoverageSetting> settings() {
    std::vector<CoverageSetting> out{{"linear 0 (none)", "none", CoverageCurve::linear, 0.0f},
                                     {"pow 1 (none, through pow)", "pow 1", CoverageCurve::pow, 1.0f}};
    for (float k : {-0.25f, 0.25f, 0.5f}) {
        const float e = matching_exponent(k);
        out.push_back({"linear " + fixed(k, 2), "lin " + fixed(k, 2), CoverageCurve::linear, k});
        out.push_back({"pow " + fixed(e, 3) + " (matches linear " + fixed(k, 2) + ")", "pow " + fixed(e, 2),
                       CoverageCurve::pow, e});
    }
    return out;
}

TextStyle style_for(const CoverageSetting& s) {
    TextStyle style;
    style.curve = s.curve;
    style.coverage_adjust = s.adjust;
    return style;
}

bool is_default(const CoverageSetting& s) {
    const TextStyle d;
    return s.curve == d.curve && s.adjust == d.coverage_adjust;
}

struct Stem {
    const CorpusFontSpec* font;
    const char* text;
};

struct Corpus {
    std::vector<Stem> stems;
    std::vector<double> sizes, pens;
};

Corpus corpus_for(bool quick) {
    if (quick) return {{{&corpus_fonts[0], "l"}}, {12}, {0.43}};
    return {{{&corpus_fonts[0], "l"}, {&corpus_fonts[4], "I"}}, {9, 12, 16, 24.5}, {0.1, 0.43, 0.77}};
}

// Stem ink in px: per row, the coverage moved from white towards black,
// summed across the row; averaged over the middle half of the rows the
// exact image inks (away from serifs and terminals). `value(p, k)` is
// channel k of pixel p in [0, 1].
template <typename Value>
double stem_ink(int width, int height, const std::vector<int>& rows, Value value) {
    double sum = 0;
    for (int y : rows) {
        for (int x = 0; x < width; ++x) {
            const std::size_t p = static_cast<std::size_t>(y) * width + x;
            for (int k = 0; k < 3; ++k) sum += (1.0 - value(p, k)) / 3.0;
        }
    }
    (void)height;
    return rows.empty() ? 0 : sum / static_cast<double>(rows.size());
}

std::vector<int> stem_rows(const ref::ReferenceImage& exact) {
    std::vector<int> inked;
    for (int y = 0; y < exact.height; ++y) {
        for (int x = 0; x < exact.width; ++x) {
            if (exact.rgba[(static_cast<std::size_t>(y) * exact.width + x) * 4] < 1 - 1e-6) {
                inked.push_back(y);
                break;
            }
        }
    }
    if (inked.size() < 4) return inked;
    const std::size_t quarter = inked.size() / 4;
    return std::vector<int>(inked.begin() + static_cast<std::ptrdiff_t>(quarter),
                            inked.end() - static_cast<std::ptrdiff_t>(quarter));
}

Result<std::vector<Section>> coverage_section(Context& ctx) {
    const Corpus corpus = corpus_for(ctx.quick);
    const std::vector<CoverageSetting> all = settings();
    std::vector<CorpusFont> fonts;
    for (const Stem& stem : corpus.stems) {
        auto font = open_corpus_font(*stem.font, ctx.dejavu_dir, ctx.liberation_dir);
        if (!font) return font.error();
        fonts.push_back(std::move(font).value());
    }

    // Ink per setting and size, summed over stems and pens; the exact ink alongside.
    std::map<std::string, std::map<double, double>> ink;
    std::map<double, double> exact_ink;
    std::map<std::string, ref::ErrorSummary> error;
    for (std::size_t f = 0; f < fonts.size(); ++f) {
        for (double size : corpus.sizes) {
            for (double pen : corpus.pens) {
                LineCase c;
                c.font = &fonts[f];
                c.size_px = size;
                c.pen_x = line_margin_px + pen;
                c.text = decode_utf8(corpus.stems[f].text);
                auto prepared = prepare_line_reference(c);
                if (!prepared) return prepared.error();
                const ref::ReferenceImage& exact = prepared->exact;
                const std::vector<int> rows = stem_rows(exact);
                exact_ink[size] += stem_ink(exact.width, exact.height, rows,
                                            [&](std::size_t p, int k) { return exact.rgba[4 * p + k]; });
                for (const CoverageSetting& s : all) {
                    auto m = measure_line(ctx.gl, c, *prepared, style_for(s));
                    if (!m) return m.error();
                    error[s.label].add(m->stats);
                    const std::vector<std::uint8_t>& px = m->image.pixels;
                    ink[s.label][size] += stem_ink(exact.width, exact.height, rows,
                                                   [&](std::size_t p, int k) { return px[4 * p + k] / 255.0; });
                }
            }
        }
    }

    // Shader cost: a page of text per setting, timed alongside.
    const int page_w = ctx.quick ? 512 : 1024, page_h = ctx.quick ? 384 : 768;
    constexpr Rgba8 white{255, 255, 255, 255};
    std::vector<DrawList> pages;
    for (const CoverageSetting& s : all) {
        auto page = text_page(ctx.gl, fonts.front().font(), 14, decode_utf8("Hamburgefonstiv AVA 0.1"), style_for(s),
                              page_w, page_h);
        if (!page) return page.error();
        pages.push_back(std::move(page).value());
    }
    std::vector<GpuFrame> frames;
    for (DrawList& page : pages) frames.push_back({&page, page_w, page_h, white, BlendSpace::perceptual});
    auto gpu_ms = interleaved_median_gpu_ms(ctx.gl, frames, ctx.repetitions);
    if (!gpu_ms) return gpu_ms.error();

    std::size_t base = all.size();
    for (std::size_t i = 0; i < all.size(); ++i)
        if (is_default(all[i])) base = i;
    if (base == all.size()) return make_error(ErrorCode::invalid_argument, "the default coverage adjustment is not in the table");
    const auto darkening = [&](const std::string& label, double size) {
        return 100.0 * (ink.at(label).at(size) / std::max(exact_ink.at(size), 1e-9) - 1.0);
    };
    const auto mean_darkening = [&](const std::string& label) {
        double sum = 0;
        for (double size : corpus.sizes) sum += darkening(label, size);
        return sum / static_cast<double>(corpus.sizes.size());
    };
    const double samples = static_cast<double>(fonts.size() * corpus.pens.size());

    Section sec;
    sec.document = Document::accuracy;
    sec.title = "Coverage adjustment: linear or pow";
    sec.body =
        "`TextStyle::curve` and `coverage_adjust` (`lucid-render --coverage-curve linear|pow --coverage-adjust "
        "K`) reshape every subpixel's coverage c in the shader: *linear* with slope k, min(c (1 + k), 1) for "
        "k >= 0 and max(1 - (1 - c)(1 - k), 0) below; *pow*, c^e. Matching nominal strength: the same output at "
        "half coverage, e = -log2(0.5 (1 + k)) for bolder, -log2(0.5 + 0.5 k) for thinner. **Stem darkness**: "
        "the ink across a vertical stem, the coverage summed across each row of the middle half of the stem "
        "(away from its ends), in pixels of full coverage, against the exact outline's (reference, default "
        "filter): " +
        std::to_string(fonts.size()) + " stems (" + [&] {
            std::string names;
            for (std::size_t f = 0; f < fonts.size(); ++f)
                names += (f ? ", '" : "'") + std::string(corpus.stems[f].text) + "' of " + fonts[f].name();
            return names;
        }() + ") x " + std::to_string(corpus.pens.size()) +
        " pens, black on white, perceptual. **Shader cost**: a " + std::to_string(page_w) + "x" +
        std::to_string(page_h) + " page of 14 px text per setting, GPU timer query, median of " +
        std::to_string(ctx.repetitions) + " interleaved draws (on " + ctx.gl.context.capabilities().renderer +
        " the GPU is the CPU).";

    Table stems;
    stems.caption = "Stem ink, px (exact first), and the change against exact:";
    stems.header = {"setting"};
    for (double size : corpus.sizes) stems.header.push_back(fixed(size, size == std::floor(size) ? 0 : 1) + " px");
    stems.header.insert(stems.header.end(), {"mean change", "error vs exact", "page GPU ms", "ratio"});
    {
        std::vector<std::string> row{"exact outline"};
        for (double size : corpus.sizes) row.push_back(fixed(exact_ink.at(size) / samples, 3));
        row.insert(row.end(), {"", "", "", ""});
        stems.rows.push_back(std::move(row));
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        const CoverageSetting& s = all[i];
        std::vector<std::string> row{is_default(s) ? "**" + s.label + " (default)**" : s.label};
        for (double size : corpus.sizes) {
            const double d = darkening(s.label, size);
            row.push_back(fixed(ink.at(s.label).at(size) / samples, 3) + " (" + (d >= 0 ? "+" : "") + fixed(d, 1) + " %)");
        }
        const double mean = mean_darkening(s.label);
        row.push_back(std::string(mean >= 0 ? "+" : "") + fixed(mean, 1) + " %");
        row.push_back(fixed(error.at(s.label).mean(), 2));
        row.push_back(fixed((*gpu_ms)[i], 2));
        row.push_back(fixed((*gpu_ms)[i] / std::max((*gpu_ms)[base], 1e-9), 2));
        stems.rows.push_back(std::move(row));
    }
    sec.tables.push_back(std::move(stems));

    Chart chart;
    chart.file = "trade_coverage_adjustment.png";
    chart.title = "Coverage adjustment: stem darkening against shader cost";
    chart.x_label = "GPU ms per " + std::to_string(page_w) + "x" + std::to_string(page_h) + " page of text";
    chart.y_label = "stem ink vs exact, % (mean of sizes)";
    for (std::size_t i = 0; i < all.size(); ++i)
        chart.points.push_back({all[i].short_name, (*gpu_ms)[i], mean_darkening(all[i].label), is_default(all[i])});
    sec.charts.push_back(std::move(chart));

    // Bolder at +0.25 and +0.5: the pairs a user picks first.
    const CoverageSetting &lin = all[4], &pw = all[5], &lin_strong = all[6], &pw_strong = all[7];
    const double pow_ratio = (*gpu_ms)[1] / std::max((*gpu_ms)[base], 1e-9);
    double fastest_linear = 1e30, slowest_linear = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (all[i].curve != CoverageCurve::linear) continue;
        fastest_linear = std::min(fastest_linear, (*gpu_ms)[i]);
        slowest_linear = std::max(slowest_linear, (*gpu_ms)[i]);
    }
    const double linear_spread = slowest_linear / std::max(fastest_linear, 1e-9);  // the timing noise
    const double faint = 0.1;
    sec.conclusion =
        "**Default: no adjustment (linear, 0)**: stems keep the exact outline's ink (" +
        fixed(mean_darkening(all[base].label), 1) + " % on average, " + fixed(error.at(all[base].label).mean(), 2) +
        " levels from exact), so the weight is the font's, not Lucid's; adjustment is a look, and a setting. At "
        "matching nominal strength the curves are not the same look: " + lin.label + " darkens stems by " +
        fixed(mean_darkening(lin.label), 1) + " %, " + pw.label + " by " + fixed(mean_darkening(pw.label), 1) +
        " %; at twice the strength " + fixed(mean_darkening(lin_strong.label), 1) + " % against " +
        fixed(mean_darkening(pw_strong.label), 1) + " %, because pow lifts faint coverage most (" + fixed(faint, 1) +
        " becomes " + fixed(std::pow(faint, pw_strong.adjust), 2) + " at e = " + fixed(pw_strong.adjust, 3) +
        ", against " + fixed(faint * (1 + lin_strong.adjust), 2) +
        " linear) and so widens the edge, while linear saturates the edge's inner half. Shader cost: pow 1 takes " +
        fixed(pow_ratio, 2) + "x the neutral linear page (" + fixed((*gpu_ms)[1], 2) + " against " +
        fixed((*gpu_ms)[base], 2) + " ms); the linear settings, which run the same code, spread over " +
        fixed(linear_spread, 2) + "x between themselves, " +
        (pow_ratio < linear_spread ? std::string("so on this machine the curve's cost is within the noise. ")
                                   : std::string("so pow is measurably slower here. ")) +
        "Linear stays the default curve because its strength reads directly (k = 0.25: every partial subpixel "
        "gets a quarter more coverage, capped at full) and it leaves faint edges faint.";
    sec.defaults.push_back({"coverage adjustment (`TextStyle::curve`, `coverage_adjust`)", "linear, 0 (none)",
                            "stem ink " + fixed(mean_darkening(all[base].label), 1) + " % from the exact outline's",
                            fixed((*gpu_ms)[base], 2) + " ms per text page; pow " + fixed(pow_ratio, 2) +
                                "x (" + (pow_ratio < linear_spread ? "within" : "beyond") +
                                " the linear settings' own spread of " + fixed(linear_spread, 2) + "x)"});
    return std::vector<Section>{std::move(sec)};
}

}  // namespace

LUCID_REPORT_SECTION(70, coverage, coverage_section);

}  // namespace lucid::report
