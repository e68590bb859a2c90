// Section 20: the two flaws of the article's demo, measured against the exact
// reference on Lucid's own GL path: stb_truetype's built-in curve flatness
// (0.35 px of the smaller scale, 1.05 subpixels at 3x) and placing each
// bitmap at pen + lsb * scale instead of from the 3x raster's own box.
#include <string>

#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"
#include "tools/lucid_report/report.hpp"

namespace lucid::report {
namespace {

namespace ref = lucid::reference;

constexpr double flaw_sizes[] = {9, 12, 16, 24.5, 48};
constexpr double flaw_pens[] = {0, 0.25, 0.5, 0.77};
constexpr const char* flaw_text = "Hamburgefonstiv AVA 0.1";

struct Variant {
    std::string name;
    ref::ErrorSummary errors;
};

Result<std::vector<Section>> demo_flaws_section(Context& ctx) {
    std::vector<const CorpusFontSpec*> fonts;
    std::vector<double> sizes(std::begin(flaw_sizes), std::end(flaw_sizes));
    std::vector<double> pens(std::begin(flaw_pens), std::end(flaw_pens));
    for (const CorpusFontSpec& f : corpus_fonts) fonts.push_back(&f);
    if (ctx.quick) {
        fonts.resize(1);
        sizes = {12, 24.5};
        pens = {0.37};
    }
    const TextStyle lucid_style;
    TextStyle stb_style;
    stb_style.raster.curve_flatness_px = stb_default_flatness_px;
    Variant lucid{"**Lucid** (flatness " + fixed(lucid_style.raster.curve_flatness_px, 3) + " px, bitmap's own box)"};
    Variant stb{"stb's built-in flatness, " + fixed(stb_default_flatness_px, 2) + " px (= " +
                fixed(3 * stb_default_flatness_px, 2) + " subpixels at 3x)"};
    Variant placement{"demo placement: bitmap at `lsb * scale`"};

    for (const CorpusFontSpec* spec : fonts) {
        auto font = open_corpus_font(*spec, ctx.dejavu_dir, ctx.liberation_dir);
        if (!font) return font.error();
        for (double size : sizes) {
            for (double pen : pens) {
                LineCase c;
                c.font = &*font;
                c.size_px = size;
                c.pen_x = line_margin_px + pen;
                c.text = decode_utf8(flaw_text);
                c.foreground = dark_on_light.foreground;
                c.background = dark_on_light.background;
                auto prepared = prepare_line_reference(c);
                if (!prepared) return prepared.error();
                const LineLayout misplaced = with_demo_placement(font->font(), size, prepared->layout);
                auto a = measure_line(ctx.gl, c, *prepared, lucid_style);
                if (!a) return a.error();
                auto b = measure_line(ctx.gl, c, *prepared, stb_style);
                if (!b) return b.error();
                auto d = measure_line(ctx.gl, c, *prepared, lucid_style, &misplaced);
                if (!d) return d.error();
                lucid.errors.add(a->stats);
                stb.errors.add(b->stats);
                placement.errors.add(d->stats);
            }
        }
    }

    Section s;
    s.document = Document::accuracy;
    s.title = "The demo's flaws, measured";
    std::string size_list, pen_list;
    for (double v : sizes) size_list += (size_list.empty() ? "" : ", ") + trimmed(v);
    for (double v : pens) pen_list += (pen_list.empty() ? "" : ", ") + fixed(v, 2);
    s.body = "The same measurement with each flaw put back, everything else Lucid's: " +
             std::to_string(lucid.errors.lines) + " lines per variant (" + std::to_string(fonts.size()) +
             " fonts of the corpus at " + size_list + " px, pen offsets " + pen_list + ", dark on light, `" +
             flaw_text + "`).";
    Table t;
    t.header = {"variant", "mean error", "worst pixel", "mean PSNR", "mean error vs Lucid"};
    for (const Variant* v : {&lucid, &stb, &placement}) {
        t.rows.push_back({v->name, fixed(v->errors.mean(), 2), fixed(v->errors.worst, 1),
                          fixed(v->errors.psnr(), 1) + " dB",
                          fixed(v->errors.mean() / lucid.errors.mean(), 1) + "x"});
    }
    s.tables.push_back(std::move(t));
    const double stb_ratio = stb.errors.mean() / lucid.errors.mean();
    const double placement_ratio = placement.errors.mean() / lucid.errors.mean();
    const bool held = stb_ratio > min_stb_flatness_error_ratio && placement_ratio > min_demo_placement_error_ratio;
    s.conclusion = std::string(held ? "Both flaws are gone" : "**A flaw is not clearly gone**") +
                   ": stb's flatness costs " + fixed(stb_ratio, 1) + "x Lucid's error, the demo's placement " +
                   fixed(placement_ratio, 1) + "x. `tests/test_accuracy.cpp` asserts at least " +
                   fixed(min_stb_flatness_error_ratio, 0) + "x and " + fixed(min_demo_placement_error_ratio, 0) +
                   "x on its own corpus.";
    s.defaults.push_back({"glyph placement", "from the 3x raster's own box",
                          "mean " + fixed(lucid.errors.mean(), 2) + " levels (the demo's `lsb * scale`: " +
                              fixed(placement.errors.mean(), 2) + ")",
                          "none: the same bitmaps, placed differently"});
    return std::vector<Section>{std::move(s)};
}

}  // namespace

LUCID_REPORT_SECTION(20, demo_flaws, demo_flaws_section);

}  // namespace lucid::report
