// Section 60: colour transfer. Blending on the encoded values (perceptual,
// the default), in linear light with the exact IEC 61966-2-1 curves, and in
// linear light with colours decoded by pow 2.2 (the shortcut): error against
// the exact curves for text and flat colours, the weight balance of dark and
// light text, and the shader cost, in one run.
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

struct ColourSetting {
    const char* label;
    const char* short_name;
    BlendSpace space;
};
constexpr ColourSetting settings[] = {
    {"perceptual (blend the encoded values)", "perceptual", BlendSpace::perceptual},
    {"linear light, exact sRGB curves", "linear, exact", BlendSpace::linear_light},
    {"linear light, colours decoded with pow 2.2", "pow 2.2", BlendSpace::gamma22},
};

bool is_default(const ColourSetting& s) { return s.space == FrameDesc{}.blend; }

LineCorpus corpus_for(bool quick) {
    if (quick) return {{&corpus_fonts[0]}, {16}, {0.37}};
    return {{&corpus_fonts[0], &corpus_fonts[1]}, {12, 16, 24.5}, {0.25, 0.77}};
}

// [SECTION] Flat colours: one column per 8-bit level

struct RampError {
    double mean = 0, worst = 0;
    int worst_level = 0;
};

// A 256 x 4 image, column v a rect of grey v at `alpha` over `background`,
// against what the exact curves give: the requested level when opaque, the
// linear-light composite when not.
Result<RampError> ramp_error(HeadlessSession& gl, BlendSpace space, std::uint8_t alpha, Rgba8 background) {
    DrawList list;
    for (int v = 0; v < 256; ++v) {
        const auto level = static_cast<std::uint8_t>(v);
        if (auto ok = list.add_rect(v, 0, 1, 4, Rgba8{level, level, level, alpha}); !ok) return ok.error();
    }
    auto image = render_offscreen(gl.renderer, list, gl.glyphs, 256, 4, background, space);
    if (!image) return image.error();
    RampError e;
    const double a = alpha / 255.0;
    for (int v = 0; v < 256; ++v) {
        const double bg = ref::srgb_to_linear(background.r / 255.0);
        const double exact = 255.0 * ref::linear_to_srgb(a * ref::srgb_to_linear(v / 255.0) + (1 - a) * bg);
        const double got = image->pixels[static_cast<std::size_t>(v) * 4];  // row 0, red
        const double err = std::abs(got - exact);
        e.mean += err / 256.0;
        if (err > e.worst) {
            e.worst = err;
            e.worst_level = v;
        }
    }
    return e;
}

// [SECTION] Weight balance: black on white against white on black

// Ink of a line image: how far its colour channels move from the background
// towards the text colour, in pixels' worth of full coverage.
double ink(const std::vector<std::uint8_t>& rgba, bool dark_text) {
    double sum = 0;
    for (std::size_t p = 0; p + 3 < rgba.size(); p += 4)
        for (std::size_t k = 0; k < 3; ++k) sum += dark_text ? (255 - rgba[p + k]) / 255.0 : rgba[p + k] / 255.0;
    return sum / 3;
}

Result<std::vector<Section>> colour_section(Context& ctx) {
    const LineCorpus corpus = corpus_for(ctx.quick);
    const std::u32string text = decode_utf8(corpus_sample_text);
    auto opened = open_corpus_fonts(corpus, ctx.dejavu_dir, ctx.liberation_dir);
    if (!opened) return opened.error();
    const std::vector<CorpusFont> fonts = std::move(opened).value();  // the cases point into it

    // Text: every colour case in every space, against the exact linear-light
    // reference and against the reference of its own space.
    std::map<std::string, std::map<std::string, ref::ErrorSummary>> vs_exact;  // setting -> colour case
    std::map<std::string, ref::ErrorSummary> vs_exact_all, vs_own;
    std::map<std::string, double> dark_ink, light_ink;
    constexpr Rgba8 black{0, 0, 0, 255}, white{255, 255, 255, 255};
    auto measured = for_each_line(fonts, corpus, text, [&](const LineCase& base, double) -> Status {
        for (const ColourCase& colours : colour_cases) {
            LineCase c = base;
            c.foreground = colours.foreground;
            c.background = colours.background;
            c.blend = BlendSpace::linear_light;
            auto exact = prepare_line_reference(c);
            if (!exact) return exact.error();
            for (const ColourSetting& s : settings) {
                LineCase in_space = c;
                in_space.blend = s.space;
                auto own = prepare_line_reference(in_space);
                if (!own) return own.error();
                auto m = measure_line(ctx.gl, in_space, *own, TextStyle{});
                if (!m) return m.error();
                vs_own[s.label].add(m->stats);
                auto e = ref::compare_with_reference(exact->exact, m->image.pixels, exact->options);
                if (!e) return make_error(ErrorCode::invalid_argument, "frame sizes differ");
                vs_exact[s.label][colours.name].add(*e);
                vs_exact_all[s.label].add(*e);
            }
        }
        for (const ColourSetting& s : settings) {
            for (bool dark : {true, false}) {
                LineCase c = base;
                c.foreground = dark ? black : white;
                c.background = dark ? white : black;
                c.blend = s.space;
                auto m = measure_line(ctx.gl, c, TextStyle{});
                if (!m) return m.error();
                (dark ? dark_ink : light_ink)[s.label] += ink(m->image.pixels, dark);
            }
        }
        return Ok{};
    });
    if (!measured) return measured.error();

    std::map<std::string, RampError> opaque_ramp, half_ramp;
    for (const ColourSetting& s : settings) {
        auto opaque = ramp_error(ctx.gl, s.space, 255, black);
        if (!opaque) return opaque.error();
        opaque_ramp[s.label] = *opaque;
        auto half = ramp_error(ctx.gl, s.space, 128, white);
        if (!half) return half.error();
        half_ramp[s.label] = *half;
    }

    // Shader cost: one page of text per space, timed alongside.
    const int page_w = ctx.quick ? 512 : 1024, page_h = ctx.quick ? 384 : 768;
    auto page = text_page(ctx.gl, fonts.front().font(), 14, text, TextStyle{}, page_w, page_h);
    if (!page) return page.error();
    std::vector<GpuFrame> frames;
    for (const ColourSetting& s : settings) frames.push_back({&*page, page_w, page_h, white, s.space});
    auto gpu_ms = interleaved_median_gpu_ms(ctx.gl, frames, ctx.repetitions);
    if (!gpu_ms) return gpu_ms.error();

    const ColourSetting* baseline = nullptr;
    std::size_t base_index = 0;
    for (std::size_t i = 0; i < std::size(settings); ++i)
        if (is_default(settings[i])) baseline = &settings[i], base_index = i;
    if (!baseline) return make_error(ErrorCode::invalid_argument, "the default blend space is not in the table");

    Section sec;
    sec.document = Document::accuracy;
    sec.title = "Colour transfer: perceptual, linear light, pow 2.2";
    sec.body =
        "`FrameDesc::blend` (`lucid-render --blend perceptual|linear|gamma22`). *Perceptual* blends the "
        "sRGB-encoded values. *Linear light* renders into an sRGB target with `GL_FRAMEBUFFER_SRGB`: the "
        "shaders decode colours with the exact IEC 61966-2-1 curve and the target decodes, blends and encodes "
        "with the same curve. *pow 2.2* (`BlendSpace::gamma22`) is the common shortcut: the shaders decode "
        "with pow(c, 2.2) while the target still encodes exactly, so what comes out is not what went in.\n\n"
        "Errors are against the exact curves: text against the exact reference blending in linear light "
        "(`ReferenceBlend::linear_light`), flat colours against the exact composite. Perceptual blending is a "
        "different blend by design, so its text error here is the distance between the two ideas, not a "
        "flaw; the column 'vs its own exact' measures each mode against the reference blending the same way "
        "(perceptual; linear light; pow 2.2 decode), i.e. whether the GL path does what it says. Text: " +
        std::to_string(vs_own.at(baseline->label).lines) + " lines per mode = " + std::to_string(fonts.size()) +
        " fonts x " + std::to_string(corpus.sizes.size()) + " sizes x " + std::to_string(corpus.pens.size()) +
        " pens x " + std::to_string(std::size(colour_cases)) + " colour cases, `" + corpus_sample_text +
        "`. Flat colours: each 8-bit grey drawn as a rect, opaque over black and at alpha 128 over white. "
        "**Weight balance**: the ink of white-on-black text divided by the ink of black-on-white text, both "
        "measured as coverage moved from the background towards the text colour (1: equally heavy). "
        "**Shader cost**: a " +
        std::to_string(page_w) + "x" + std::to_string(page_h) +
        " page of 14 px text per mode, GPU timer query, median of " + std::to_string(ctx.repetitions) +
        " interleaved draws (on " + ctx.gl.context.capabilities().renderer + " the GPU is the CPU).";

    Table text_table;
    text_table.caption = "Text, mean error in 8-bit levels against the exact linear-light reference, by colour case:";
    text_table.header = {"mode"};
    for (const ColourCase& c : colour_cases) text_table.header.push_back(c.name);
    text_table.header.insert(text_table.header.end(), {"all", "vs its own exact", "weight balance"});
    for (const ColourSetting& s : settings) {
        std::vector<std::string> row{is_default(s) ? std::string("**") + s.label + " (default)**" : s.label};
        for (const ColourCase& c : colour_cases) row.push_back(fixed(vs_exact.at(s.label).at(c.name).mean(), 2));
        row.push_back(fixed(vs_exact_all.at(s.label).mean(), 2));
        row.push_back(fixed(vs_own.at(s.label).mean(), 2));
        row.push_back(fixed(light_ink.at(s.label) / std::max(dark_ink.at(s.label), 1e-9), 3));
        text_table.rows.push_back(std::move(row));
    }
    sec.tables.push_back(std::move(text_table));

    Table flat;
    flat.caption = "Flat colours against the exact curves (levels), and the shader cost:";
    flat.header = {"mode", "opaque: mean", "worst", "at level", "alpha 128 over white: mean", "worst", "at level",
                   "page GPU ms", "ratio"};
    for (std::size_t i = 0; i < std::size(settings); ++i) {
        const ColourSetting& s = settings[i];
        const RampError &o = opaque_ramp.at(s.label), &h = half_ramp.at(s.label);
        flat.rows.push_back({is_default(s) ? std::string("**") + s.label + " (default)**" : s.label, fixed(o.mean, 2),
                             fixed(o.worst, 1), o.worst > 0 ? std::to_string(o.worst_level) : "-", fixed(h.mean, 2),
                             fixed(h.worst, 1), h.worst > 0 ? std::to_string(h.worst_level) : "-", fixed((*gpu_ms)[i], 2),
                             fixed((*gpu_ms)[i] / std::max((*gpu_ms)[base_index], 1e-9), 2)});
    }
    sec.tables.push_back(std::move(flat));

    Chart chart;
    chart.file = "trade_colour_transfer.png";
    chart.title = "Colour transfer: error against the exact curves, and shader cost";
    chart.x_label = "GPU ms per " + std::to_string(page_w) + "x" + std::to_string(page_h) + " page of text";
    chart.y_label = "text error vs exact linear light, levels";
    for (std::size_t i = 0; i < std::size(settings); ++i)
        chart.points.push_back({settings[i].short_name, (*gpu_ms)[i], vs_exact_all.at(settings[i].label).mean(),
                                is_default(settings[i])});
    sec.charts.push_back(std::move(chart));

    const ColourSetting &linear = settings[1], &pow22 = settings[2];
    const double balance_perceptual = light_ink.at(baseline->label) / std::max(dark_ink.at(baseline->label), 1e-9);
    const double balance_linear = light_ink.at(linear.label) / std::max(dark_ink.at(linear.label), 1e-9);
    const RampError& pow_opaque = opaque_ramp.at(pow22.label);
    sec.conclusion =
        "**Default: perceptual.** It keeps dark and light text equally heavy (weight balance " +
        fixed(balance_perceptual, 3) + "; linear light " + fixed(balance_linear, 3) +
        ": light text on dark comes out heavier, dark text on light thinner) and draws flat colours and artwork "
        "as they were designed, which is the seed's argument, measured. It is " +
        fixed(vs_exact_all.at(baseline->label).mean(), 2) +
        " levels from a linear-light blend, by design, and is the cheapest of the three to draw. Linear light "
        "with the exact curves is a setting for those who want physically linear blending: " +
        fixed(vs_exact_all.at(linear.label).mean(), 2) + " levels from its exact reference, flat colours within " +
        fixed(opaque_ramp.at(linear.label).worst, 1) + " level, at " +
        fixed((*gpu_ms)[1] / std::max((*gpu_ms)[base_index], 1e-9), 2) +
        "x the perceptual page's time on llvmpipe, which blends sRGB targets in float on the CPU (a GPU's "
        "blender converts in fixed function; not measured here). pow 2.2 takes " +
        fixed((*gpu_ms)[2] / std::max((*gpu_ms)[1], 1e-9), 2) +
        "x the exact curve's time here and distorts dark shades: an opaque grey comes out up to " +
        fixed(pow_opaque.worst, 1) + " levels off (level " + std::to_string(pow_opaque.worst_level) +
        "); it exists only to be measured.";
    sec.defaults.push_back({"colour transfer (`FrameDesc::blend`)", "perceptual",
                            "dark/light weight balance " + fixed(balance_perceptual, 3) + " (linear light " +
                                fixed(balance_linear, 3) + "); opaque flat colours within " +
                                fixed(opaque_ramp.at(baseline->label).worst, 1) + " level of exact",
                            fixed((*gpu_ms)[base_index], 2) + " ms per text page; linear light " +
                                fixed((*gpu_ms)[1] / std::max((*gpu_ms)[base_index], 1e-9), 1) + "x on llvmpipe"});
    return std::vector<Section>{std::move(sec)};
}

}  // namespace

LUCID_REPORT_SECTION(60, color, colour_section);

}  // namespace lucid::report
