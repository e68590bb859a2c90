// Section 10: Lucid's GL output against the exact reference over the fixed
// corpus of issue #6: five fonts (sans, serif, mono, bold, condensed), sizes
// 6 to 96 px with fractional ones, pen offsets across the pixel, and four
// colour cases (dark on light, light on dark, colour on colour, translucent).
#include <map>
#include <string>

#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"
#include "tools/lucid_report/report.hpp"

namespace lucid::report {
namespace {

namespace ref = lucid::reference;

constexpr double corpus_sizes[] = {6, 7.5, 9, 12, 16, 24.5, 48, 96};
constexpr double pen_fractions[] = {0, 0.25, 0.5, 0.77};
LineCorpus corpus_for(bool quick) {
    LineCorpus c;
    if (quick) {
        c.fonts = {&corpus_fonts[0], &corpus_fonts[4]};
        c.sizes = {9, 24.5};
        c.pens = {0.25, 0.77};
        return c;
    }
    for (const CorpusFontSpec& f : corpus_fonts) c.fonts.push_back(&f);
    c.sizes.assign(std::begin(corpus_sizes), std::end(corpus_sizes));
    c.pens.assign(std::begin(pen_fractions), std::end(pen_fractions));
    return c;
}

std::string size_name(double size) { return trimmed(size) + " px"; }

// One row per font plus "all fonts", one column per size.
Table font_by_size(const LineCorpus& corpus, const std::map<std::string, std::map<double, ref::ErrorSummary>>& by_font,
                   const std::map<double, ref::ErrorSummary>& by_size, const std::string& caption,
                   std::string (*cell)(const ref::ErrorSummary&)) {
    Table t;
    t.caption = caption;
    t.header = {"font"};
    for (double s : corpus.sizes) t.header.push_back(size_name(s));
    for (const CorpusFontSpec* f : corpus.fonts) {
        std::vector<std::string> row{f->name};
        for (double s : corpus.sizes) row.push_back(cell(by_font.at(f->name).at(s)));
        t.rows.push_back(std::move(row));
    }
    std::vector<std::string> all{"**all fonts**"};
    for (double s : corpus.sizes) all.push_back(cell(by_size.at(s)));
    t.rows.push_back(std::move(all));
    return t;
}

std::string hex(Rgba8 c) {
    char text[16];
    std::snprintf(text, sizeof text, c.a == 255 ? "#%02x%02x%02x" : "#%02x%02x%02x%02x", c.r, c.g, c.b, c.a);
    return text;
}

// The settings measured beside the default on every line: the default
// before Catmull-Rom (issue #18's "today") and the exact mode.
struct Setting {
    const char* name;
    TextStyle style;
};
std::vector<Setting> compared_settings() {
    TextStyle linear, exact;
    linear.shift_kernel = ShiftKernel::linear;
    exact.quality = TextQuality::exact;
    return {{"default (Catmull-Rom shift)", TextStyle{}}, {"linear shift (the default before)", linear},
            {"exact mode", exact}};
}

// Error pooled per setting, with its worst line.
struct SettingError {
    ref::ErrorSummary all;
    std::map<double, ref::ErrorSummary> by_size;
    std::map<std::string, ref::ErrorSummary> by_font;
    double worst_line = 0;
    std::string worst_line_name;
};

std::vector<std::string> summary_cells(const ref::ErrorSummary& s) {
    return {std::to_string(s.lines), fixed(s.mean(), 2), fixed(s.worst, 1), fixed(s.psnr(), 1) + " dB"};
}

// What the comparison table says, against issue #18's targets: the
// default at or below 1.0 level with no size or font worse than the linear
// shift's, the exact mode within 0.1 level of the floor.
std::string the_trade(const LineCorpus& corpus, const std::vector<SettingError>& e, const ref::ErrorSummary& floor) {
    const SettingError &cubic = e[0], &linear = e[1], &exact = e[2];
    std::vector<std::string> worse;
    for (double size : corpus.sizes)
        if (cubic.by_size.at(size).mean() > linear.by_size.at(size).mean()) worse.push_back(size_name(size));
    for (const CorpusFontSpec* f : corpus.fonts)
        if (cubic.by_font.at(f->name).mean() > linear.by_font.at(f->name).mean()) worse.push_back(f->name);
    std::string worse_text;
    for (const std::string& w : worse) worse_text += (worse_text.empty() ? "" : ", ") + w;
    const double above_floor = exact.all.mean() - floor.mean();
    return std::string("\n\nThe shader's Catmull-Rom shift brings the default to ") + fixed(cubic.all.mean(), 2) +
           " levels from the linear shift's " + fixed(linear.all.mean(), 2) + " (" +
           fixed(100.0 * (1.0 - cubic.all.mean() / std::max(linear.all.mean(), 1e-9)), 0) + " % less; issue #18 asks "
           "for 1.0 or less), and " +
           (worse.empty() ? std::string("every size and every font is closer to exact than before")
                          : "**these are further from exact than before: " + worse_text + "**") +
           ". The exact mode is " + fixed(exact.all.mean(), 3) + " levels from exact, " + fixed(above_floor, 3) +
           " above the 8-bit floor of " + fixed(floor.mean(), 3) + " (issue #18 asks for 0.1 at most" +
           (above_floor <= 0.1 ? "" : ": **not met**") + "): what is left is 8-bit coverage and 8-bit blending, "
           "and kerned glyphs blended twice where they overlap, which sets its worst pixel (" +
           fixed(exact.all.worst, 1) + " levels; \"Where the remaining error comes from\").";
}

Result<std::vector<Section>> accuracy_section(Context& ctx) {
    const LineCorpus corpus = corpus_for(ctx.quick);
    auto opened = open_corpus_fonts(corpus, ctx.dejavu_dir, ctx.liberation_dir);
    if (!opened) return opened.error();
    const std::vector<CorpusFont> fonts = std::move(opened).value();  // the cases point into it
    std::map<std::string, std::map<double, ref::ErrorSummary>> by_font_size;
    std::map<double, ref::ErrorSummary> by_size, by_pen;
    std::map<std::string, ref::ErrorSummary> by_colour;
    ref::ErrorSummary all, floor;
    double worst_line = 0;
    std::string worst_line_name;
    const std::vector<Setting> settings = compared_settings();
    std::vector<SettingError> compared(settings.size());

    const std::u32string text = decode_utf8(corpus_sample_text);
    auto measured = for_each_line(fonts, corpus, text, [&](const LineCase& line, double pen) -> Status {
        const std::string& font = line.font->name();
        const double size = line.size_px;
        for (const ColourCase& colours : colour_cases) {
            LineCase c = line;
            c.foreground = colours.foreground;
            c.background = colours.background;
            auto prepared = prepare_line_reference(c);
            if (!prepared) return prepared.error();
            auto m = measure_line(ctx.gl, c, *prepared, TextStyle{});
            if (!m) return m.error();
            by_font_size[font][size].add(m->stats);
            by_size[size].add(m->stats);
            by_pen[pen].add(m->stats);
            by_colour[colours.name].add(m->stats);
            all.add(m->stats);
            floor.add(quantization_floor(*prepared));
            const std::string line_name = font + ", " + size_name(size) + ", pen +" + fixed(pen, 2) + ", " + colours.name;
            if (m->stats.mean_abs > worst_line) {
                worst_line = m->stats.mean_abs;
                worst_line_name = line_name;
            }
            for (std::size_t k = 0; k < settings.size(); ++k) {
                auto other = k == 0 ? m : measure_line(ctx.gl, c, *prepared, settings[k].style);
                if (!other) return other.error();
                SettingError& e = compared[k];
                e.all.add(other->stats);
                e.by_size[size].add(other->stats);
                e.by_font[font].add(other->stats);
                if (other->stats.mean_abs > e.worst_line) {
                    e.worst_line = other->stats.mean_abs;
                    e.worst_line_name = line_name;
                }
            }
        }
        return Ok{};
    });
    if (!measured) return measured.error();

    Section s;
    s.document = Document::accuracy;
    s.title = "Lucid against the exact reference";
    s.body =
        "`tests/reference/` is an exact reference renderer that shares nothing with Lucid's text path: TrueType "
        "outlines are read exactly (its own bounds-checked `glyf` reader, in double), placed at their exact "
        "fractional positions, flattened to within 1e-4 subpixel, covered exactly per subpixel cell under the "
        "nonzero rule (true union coverage, overlapping contours included), filtered with FreeType's default LCD "
        "filter in double and blended per subpixel in double. Each line below goes through Lucid's real GL path "
        "(`layout_line`, `DrawList::add_text`, the glyph cache and atlas, the shader's shift and the dual-source "
        "blend on " +
        ctx.gl.context.capabilities().renderer +
        ") with the default settings, and is compared with the reference "
        "(`tools/lucid_report/line_error.cpp`, which `tests/test_accuracy.cpp` uses too): mean and maximum "
        "absolute error in 8-bit levels (0..255) over the colour channels of the pixels the text touches, and "
        "PSNR over those pixels. Tables pool lines: the mean of their means, the worst pixel of any, the mean of "
        "their PSNRs.\n\n"
        "Corpus: " +
        std::to_string(all.lines) + " lines = " + std::to_string(corpus.fonts.size()) + " fonts x " +
        std::to_string(corpus.sizes.size()) + " sizes x " + std::to_string(corpus.pens.size()) +
        " pen offsets (fraction of a pixel after a whole-pixel margin) x " + std::to_string(std::size(colour_cases)) +
        " colour cases, text `" + corpus_sample_text + "`.";

    s.tables.push_back(font_by_size(corpus, by_font_size, by_size,
                                    "Mean error (levels) by font and size, over pens and colour cases:",
                                    [](const ref::ErrorSummary& e) { return fixed(e.mean(), 2); }));
    s.tables.push_back(font_by_size(corpus, by_font_size, by_size, "Worst pixel (levels):",
                                    [](const ref::ErrorSummary& e) { return fixed(e.worst, 1); }));
    s.tables.push_back(font_by_size(corpus, by_font_size, by_size, "Mean PSNR (dB):",
                                    [](const ref::ErrorSummary& e) { return fixed(e.psnr(), 1); }));

    Table colours;
    colours.caption = "By colour case, over every font, size and pen:";
    colours.header = {"case", "text", "background", "lines", "mean error", "worst pixel", "mean PSNR"};
    for (const ColourCase& c : colour_cases) {
        std::vector<std::string> row{c.name, "`" + hex(c.foreground) + "`", "`" + hex(c.background) + "`"};
        for (std::string& cell : summary_cells(by_colour.at(c.name))) row.push_back(std::move(cell));
        colours.rows.push_back(std::move(row));
    }
    s.tables.push_back(std::move(colours));

    Table pens;
    pens.caption = "By pen offset (the shader's subpixel shift), over everything else:";
    pens.header = {"pen offset px", "lines", "mean error", "worst pixel", "mean PSNR"};
    for (double p : corpus.pens) {
        std::vector<std::string> row{fixed(p, 2)};
        for (std::string& cell : summary_cells(by_pen.at(p))) row.push_back(std::move(cell));
        pens.rows.push_back(std::move(row));
    }
    s.tables.push_back(std::move(pens));

    Table overall;
    overall.caption = "Overall:";
    overall.header = {"", "lines", "mean error", "worst pixel", "mean PSNR"};
    std::vector<std::string> lucid_row{"**Lucid**"}, floor_row{"the exact reference rounded to 8 bits (the floor)"};
    for (std::string& cell : summary_cells(all)) lucid_row.push_back(std::move(cell));
    for (std::string& cell : summary_cells(floor)) floor_row.push_back(std::move(cell));
    overall.rows = {lucid_row, floor_row};
    s.tables.push_back(std::move(overall));

    // The default against the shift before it and the exact mode, on the same lines.
    Table vs;
    vs.caption = "The default, the linear shift it replaced (issue #18) and the exact mode (`TextQuality::exact`), "
                 "each line measured all three ways; mean error (levels) by size, and overall with the worst "
                 "line:";
    vs.header = {"setting"};
    for (double size : corpus.sizes) vs.header.push_back(size_name(size));
    for (const char* h : {"all", "worst pixel", "worst line", "mean PSNR"}) vs.header.push_back(h);
    Table by_font;
    by_font.caption = "Mean error (levels) by font, the same lines:";
    by_font.header = {"setting"};
    for (const CorpusFontSpec* f : corpus.fonts) by_font.header.push_back(f->name);
    for (std::size_t k = 0; k < settings.size(); ++k) {
        const SettingError& e = compared[k];
        std::vector<std::string> row{k == 0 ? std::string("**") + settings[k].name + "**" : settings[k].name};
        for (double size : corpus.sizes) row.push_back(fixed(e.by_size.at(size).mean(), 2));
        row.push_back(fixed(e.all.mean(), 2));
        row.push_back(fixed(e.all.worst, 1));
        row.push_back(fixed(e.worst_line, 2) + " (" + e.worst_line_name + ")");
        row.push_back(fixed(e.all.psnr(), 1) + " dB");
        vs.rows.push_back(std::move(row));
        std::vector<std::string> font_row{vs.rows.back().front()};
        for (const CorpusFontSpec* f : corpus.fonts) font_row.push_back(fixed(e.by_font.at(f->name).mean(), 2));
        by_font.rows.push_back(std::move(font_row));
    }
    std::vector<std::string> floor_sizes{"the floor (exact, rounded to 8 bits)"};
    for (std::size_t i = 0; i < corpus.sizes.size(); ++i) floor_sizes.push_back("");
    floor_sizes.insert(floor_sizes.end(), {fixed(floor.mean(), 2), fixed(floor.worst, 1), "", fixed(floor.psnr(), 1) + " dB"});
    vs.rows.push_back(std::move(floor_sizes));
    s.tables.push_back(std::move(vs));
    s.tables.push_back(std::move(by_font));

    const ref::ErrorSummary &small = by_size.at(corpus.sizes.front()), &large = by_size.at(corpus.sizes.back());
    s.conclusion = "Over the whole corpus Lucid is " + fixed(all.mean(), 2) + " levels from exact on average (" +
                   fixed(all.psnr(), 1) + " dB); from the smallest size to the largest the error " +
                   (large.mean() < small.mean() ? "falls" : "does not fall") + ", from " + fixed(small.mean(), 2) +
                   " at " + size_name(corpus.sizes.front()) + " to " + fixed(large.mean(), 2) + " at " +
                   size_name(corpus.sizes.back()) + ". The worst line (" + worst_line_name + ") has a mean of " +
                   fixed(worst_line, 2) + " levels. `tests/test_accuracy.cpp` holds stated bounds on the same "
                   "measurement (llvmpipe): every line's mean below " + fixed(max_line_mean_error, 1) +
                   " levels, its corpus's mean below " + fixed(max_corpus_mean_error, 1) + " and mean PSNR above " +
                   fixed(min_corpus_psnr_db, 0) + " dB; this corpus " +
                   (worst_line < max_line_mean_error && all.mean() < max_corpus_mean_error &&
                            all.psnr() > min_corpus_psnr_db
                        ? "keeps all three."
                        : "**breaks at least one of them**.") +
                   the_trade(corpus, compared, floor);
    return std::vector<Section>{std::move(s)};
}

}  // namespace

LUCID_REPORT_SECTION(10, accuracy, accuracy_section);

}  // namespace lucid::report
