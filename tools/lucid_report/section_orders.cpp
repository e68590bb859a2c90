// Section 45: grayscale text and the subpixel orders of real displays. Each
// mode against its own exact image (the reference with the same stripe
// order, or exact per-pixel area coverage for grayscale), with what each
// costs in atlas memory, cold-fill time and shader time, in one run; and
// which targets fall back to grayscale, read from DrawList itself.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"
#include "tools/lucid_report/report.hpp"
#include "tools/lucid_report/trade_timing.hpp"

namespace lucid::report {
namespace {

namespace ref = lucid::reference;

struct OrderSetting {
    const char* label;
    SubpixelOrder order;
    TextRender render;
    int phases = TextStyle{}.stacked_x_phases;  // stacked stripes: x rasters per pixel
    bool filtered_grayscale = false;            // grayscale as Lucid drew it before: the mean of filtered samples
    RasterMode mode = RasterSettings{}.mode;    // pixel: one sample per pixel, what a one-channel entry holds
};
constexpr OrderSetting settings[] = {
    {"subpixel, RGB", SubpixelOrder::rgb, TextRender::subpixel},
    {"subpixel, BGR", SubpixelOrder::bgr, TextRender::subpixel},
    {"subpixel, vertical RGB", SubpixelOrder::vrgb, TextRender::subpixel},
    {"subpixel, vertical BGR", SubpixelOrder::vbgr, TextRender::subpixel},
    {"subpixel, vertical RGB, 6 x phases", SubpixelOrder::vrgb, TextRender::subpixel, 6},
    {"subpixel, vertical RGB, 4 x phases", SubpixelOrder::vrgb, TextRender::subpixel, 4},
    {"subpixel, vertical RGB, 3 x phases", SubpixelOrder::vrgb, TextRender::subpixel, 3},
    {"grayscale", SubpixelOrder::rgb, TextRender::grayscale},
    {"grayscale from the LCD-filtered samples (before)", SubpixelOrder::rgb, TextRender::subpixel,
     TextStyle{}.stacked_x_phases, true},
    {"grayscale from one sample per pixel (a one-channel entry)", SubpixelOrder::rgb, TextRender::grayscale,
     TextStyle{}.stacked_x_phases, false, RasterMode::pixel},
};
constexpr std::size_t rgb_index = 0, vrgb_index = 2, gray_index = 7, before_index = 8, one_channel_index = 9;

bool is_default(const OrderSetting& s) {
    return s.order == TextTarget{}.order && s.render == TextStyle{}.render && !s.filtered_grayscale;
}
bool is_stacked_default(const OrderSetting& s) {
    return stacked_stripes(s.order) && s.phases == TextStyle{}.stacked_x_phases;
}

TextStyle style_for(const OrderSetting& s) {
    TextStyle style;
    style.render = s.render;
    style.stacked_x_phases = s.phases;
    style.raster.mode = s.mode;
    return style;
}

// The earlier shader path: subpixel entries (LCD-filtered) drawn with one
// coverage per pixel, their mean.
void draw_filtered_grayscale(DrawList& list) {
    for (Layer layer : {Layer::content, Layer::overlay, Layer::popup, Layer::tooltip}) {
        const auto instances = list.layer_instances(layer);
        for (std::size_t i = 0; i < instances.size(); ++i) {
            Instance inst = instances[i];
            if (inst.kind != static_cast<std::uint8_t>(InstanceKind::glyph)) continue;
            inst.flags = static_cast<std::uint8_t>(inst.flags | flag_grayscale);
            list.set_instance(layer, i, inst);
        }
    }
}
std::function<void(DrawList&)> alteration_for(const OrderSetting& s) {
    return s.filtered_grayscale ? std::function<void(DrawList&)>(draw_filtered_grayscale) : nullptr;
}

LineCorpus corpus_for(bool quick) {
    if (quick) return {{&corpus_fonts[0]}, {12}, {0.25, 0.77}};
    return {{&corpus_fonts[0], &corpus_fonts[1], &corpus_fonts[2], &corpus_fonts[3], &corpus_fonts[4]},
            {9, 12, 16, 24.5},
            {0.0, 0.25, 0.5, 0.77}};
}

// Stacked stripes shift baselines too: each line's baseline gets a fraction
// that differs from its pen's.
double baseline_fraction_for(double pen) { return std::fmod(pen + 0.37, 1.0); }

// A line case for `s`: its target, its fractional baseline where stacked,
// and the exact grayscale image for grayscale text.
LineCase case_for(const LineCase& c, const OrderSetting& s) {
    LineCase out = c;
    out.target.order = s.order;
    if (stacked_stripes(s.order)) out.baseline_fraction = baseline_fraction_for(c.pen_x - line_margin_px);
    if (s.render == TextRender::grayscale || s.filtered_grayscale) {
        out.reference.subpixel = false;
        out.reference.filter = ref::ReferenceFilter::none;
    }
    return out;
}

struct Cost {
    ColdFill fill;         // what the corpus stores
    double fill_ms = 0;    // a cold cache filled with the corpus: median
    double page_ms = 0;    // a page of text: median GPU time
};

std::string label_of(const OrderSetting& s) {
    if (is_default(s)) return std::string("**") + s.label + " (default)**";
    if (is_stacked_default(s)) return std::string(s.label) + " (" + std::to_string(s.phases) + " x phases, the default)";
    return s.label;
}

Result<std::vector<Section>> orders_section(Context& ctx) {
    const LineCorpus corpus = corpus_for(ctx.quick);
    const std::u32string text = decode_utf8(corpus_sample_text);
    auto opened = open_corpus_fonts(corpus, ctx.dejavu_dir, ctx.liberation_dir);
    if (!opened) return opened.error();
    const std::vector<CorpusFont> fonts = std::move(opened).value();  // the cases point into it
    const ColourCase colours[] = {dark_on_light, light_on_dark};

    // Error: each line against each mode's own exact image.
    std::map<std::string, ref::ErrorSummary> error;
    std::map<std::string, std::map<double, ref::ErrorSummary>> by_size;
    std::map<std::string, double> worst_line;
    ref::ErrorSummary floor;
    auto measured = for_each_line(fonts, corpus, text, [&](const LineCase& line, double) -> Status {
        for (const ColourCase& colour : ctx.quick ? std::span(colours, 1) : std::span(colours)) {
            LineCase coloured = line;
            coloured.foreground = colour.foreground;
            coloured.background = colour.background;
            for (const OrderSetting& s : settings) {
                const LineCase c = case_for(coloured, s);
                auto prepared = prepare_line_reference(c);
                if (!prepared) return prepared.error();
                auto m = measure_line(ctx.gl, c, *prepared, style_for(s), nullptr, alteration_for(s));
                if (!m) return m.error();
                error[s.label].add(m->stats);
                by_size[s.label][c.size_px].add(m->stats);
                worst_line[s.label] = std::max(worst_line[s.label], m->stats.mean_abs);
                if (is_default(s)) floor.add(quantization_floor(*prepared));
            }
        }
        return Ok{};
    });
    if (!measured) return measured.error();

    // Cost: atlas and cold fill, interleaved; a page of 14 px text on the GPU.
    auto laid_out = layout_corpus_lines(fonts, corpus, text);
    if (!laid_out) return laid_out.error();
    const std::vector<std::vector<LineLayout>> lines = std::move(laid_out).value();  // [font][size]
    std::map<std::string, Cost> cost;
    Status failure = Ok{};
    std::vector<std::function<void()>> fills;
    for (const OrderSetting& s : settings)
        fills.push_back([&, setting = &s] {
            if (auto ok = fill_cold_cache(fonts, lines, corpus, style_for(*setting), cost[setting->label].fill,
                                          {setting->order}, baseline_fraction_for);
                !ok)
                failure = ok;
        });
    const std::vector<double> fill_seconds = interleaved_median_seconds(ctx.repetitions, fills);
    if (!failure) return failure.error();
    constexpr int page_w = 1024, page_h = 768;
    std::vector<DrawList> pages;
    pages.reserve(std::size(settings));
    for (const OrderSetting& s : settings) {
        auto page = text_page(ctx.gl, fonts.front().font(), 14, text, style_for(s), page_w, page_h, {s.order});
        if (!page) return page.error();
        if (s.filtered_grayscale) draw_filtered_grayscale(*page);
        pages.push_back(std::move(page).value());
    }
    std::vector<GpuFrame> frames;
    for (DrawList& page : pages) frames.push_back({&page, page_w, page_h});
    auto page_ms = interleaved_median_gpu_ms(ctx.gl, frames, ctx.repetitions);
    if (!page_ms) return page_ms.error();
    for (std::size_t i = 0; i < std::size(settings); ++i) {
        cost[settings[i].label].fill_ms = 1e3 * fill_seconds[i];
        cost[settings[i].label].page_ms = (*page_ms)[i];
    }
    const OrderSetting& rgb = settings[rgb_index];
    const OrderSetting& gray = settings[gray_index];
    const OrderSetting& vrgb = settings[vrgb_index];
    const OrderSetting& before = settings[before_index];
    const Cost& base = cost.at(rgb.label);

    Section sec;
    sec.document = Document::accuracy;
    sec.title = "Grayscale text and subpixel orders";
    sec.body =
        "Subpixel text is right only on the display's own pixels, in its stripe order, over an opaque "
        "background. `DrawList::set_text_target` (and `widgets::Context::set_text_target`) says what the "
        "target is (`lucid/gfx/subpixel_order.hpp`): the stripe order, which `system_subpixel_order()` reads "
        "from fontconfig's `rgba`, and whether the pixels under the text may be transparent or the target is "
        "transformed afterwards. `lucid-render --subpixel-order rgb|bgr|vrgb|vbgr|none|system` sets it.\n\n"
        "- **BGR** uses the same atlas entries as RGB (the filter is symmetric); the shader hands the first "
        "stripe's coverage to blue.\n"
        "- **Vertical RGB and BGR** (a monitor turned a quarter) rasterize at 3x vertically and filter down the "
        "columns (`RasterAxis::vertical`); a texel's r, g, b are its pixel's top, middle and bottom thirds, and "
        "the shader's shift runs down the column, by the baseline's fraction, so text on such a display keeps "
        "fractional baselines. Across, a glyph's pen fraction is served by the nearest of "
        "`TextStyle::stacked_x_phases` rasters 1/n px apart (by default " +
        std::to_string(TextStyle{}.stacked_x_phases) + ", so at most 1/" +
        std::to_string(2 * TextStyle{}.stacked_x_phases) +
        " px off; the 1/4 px grid of glyph caches such as Skia's is measured beside it), each an atlas entry.\n"
        "- **Grayscale** is rasterized unfiltered at 3x: the shader shifts the three samples like subpixel "
        "text and averages them, which is the area of the pixel the outline covers at the pen's fraction "
        "(exact up to the shift's linear interpolation inside one third of a pixel). Before, it was the mean "
        "of the *filtered* samples, which spreads every edge over the filter's five taps: the row 'before' "
        "draws the subpixel entries with the grayscale flag, as that shader path did. The other way to hold "
        "grayscale, one coverage per pixel (a one-channel entry, a third of the bytes), is measured by the "
        "1x raster (`RasterMode::pixel`): the shader's shift then interpolates between whole pixels.\n\n"
        "Error: each line through Lucid's GL path against the exact reference drawn for the same mode "
        "(`ReferenceTextOptions::order`; for grayscale one unfiltered coverage per pixel), " +
        std::to_string(error.at(rgb.label).lines) + " lines per mode = " + std::to_string(fonts.size()) +
        " fonts x " + std::to_string(corpus.sizes.size()) + " sizes x " + std::to_string(corpus.pens.size()) +
        " pen fractions x " + (ctx.quick ? "1 colour case" : "2 colour cases (dark on light, light on dark)") +
        ", text `" + corpus_sample_text +
        "`; on stacked stripes each baseline also has a fraction (the pen's + 0.37, mod 1). Cost: the same "
        "corpus through a fresh atlas and cache (atlas bytes, and the cold fill's median of " +
        std::to_string(ctx.repetitions) +
        " interleaved rounds), and a 1024x768 page of 14 px text, GPU timer query, median of " +
        std::to_string(ctx.repetitions) + " interleaved draws (on " + ctx.gl.context.capabilities().renderer +
        " the GPU is the CPU).";

    Table t;
    t.header = {"mode", "mean error", "worst pixel", "mean PSNR", "worst line", "atlas KiB", "cold fill ms",
                "page GPU ms", "ratio"};
    for (const OrderSetting& s : settings) {
        const ref::ErrorSummary& e = error.at(s.label);
        const Cost& c = cost.at(s.label);
        t.rows.push_back({label_of(s), fixed(e.mean(), 2), fixed(e.worst, 1), fixed(e.psnr(), 1) + " dB",
                          fixed(worst_line.at(s.label), 2), fixed(c.fill.atlas_kib, 1), fixed(c.fill_ms, 2),
                          fixed(c.page_ms, 2), fixed(c.page_ms / std::max(base.page_ms, 1e-9), 2)});
    }
    t.rows.push_back({"the exact reference rounded to 8 bits (the floor)", fixed(floor.mean(), 2),
                      fixed(floor.worst, 1), fixed(floor.psnr(), 1) + " dB", "", "", "", "", ""});
    sec.tables.push_back(std::move(t));

    Table sizes;
    sizes.caption = "Mean error (levels) by size, over fonts, pens and colour cases:";
    sizes.header = {"mode"};
    for (double size : corpus.sizes) sizes.header.push_back(trimmed(size) + " px");
    for (const OrderSetting& s : settings) {
        std::vector<std::string> row{label_of(s)};
        for (double size : corpus.sizes) row.push_back(fixed(by_size.at(s.label).at(size).mean(), 2));
        sizes.rows.push_back(std::move(row));
    }
    sec.tables.push_back(std::move(sizes));

    // Which targets fall back, as DrawList decides it.
    Table fallback;
    fallback.caption = "Where subpixel text cannot be right, text asked for as subpixel is drawn grayscale "
                       "(the instances of `TextRender::grayscale`, so the grayscale row's error):";
    fallback.header = {"target", "subpixel text is drawn"};
    struct Case {
        const char* what;
        TextTarget target;
    };
    const Case cases[] = {
        {"RGB display, opaque, untransformed (the default)", {}},
        {"BGR display", {SubpixelOrder::bgr}},
        {"vertical RGB display", {SubpixelOrder::vrgb}},
        {"display without stripes (`none`)", {SubpixelOrder::none}},
        {"order unknown (fontconfig says nothing)", {SubpixelOrder::unknown}},
        {"transparent pixels under the text (`opaque_background = false`)", {SubpixelOrder::rgb, false}},
        {"drawn to be transformed afterwards (`transformed = true`)", {SubpixelOrder::rgb, true, true}},
    };
    for (const Case& c : cases) {
        DrawList list;
        list.set_text_target(c.target);
        const TextStyle drawn = list.style_on_target({});
        const std::string how = drawn.render == TextRender::grayscale
                                    ? "grayscale"
                                    : std::string("subpixel, ") + std::string(subpixel_order_name(c.target.order)) +
                                          (list.stacks_text({}) ? " (stacked raster)" : "");
        fallback.rows.push_back({c.what, how});
    }
    sec.tables.push_back(std::move(fallback));

    const ref::ErrorSummary& e_rgb = error.at(rgb.label);
    const ref::ErrorSummary& e_gray = error.at(gray.label);
    const ref::ErrorSummary& e_vrgb = error.at(vrgb.label);
    const double ratio = e_gray.mean() / std::max(e_rgb.mean(), 1e-9);
    const double v_ratio = e_vrgb.mean() / std::max(e_rgb.mean(), 1e-9);
    // A cost of `s` as a multiple of RGB's: the atlas, the cold fill or the page.
    enum class Of { atlas, fill, page };
    const auto times_rgb = [&](const OrderSetting& s, Of of) {
        const auto value = [of](const Cost& c) {
            return of == Of::atlas ? c.fill.atlas_kib : of == Of::fill ? c.fill_ms : c.page_ms;
        };
        return fixed(value(cost.at(s.label)) / std::max(value(base), 1e-9), 2) + "x";
    };
    const OrderSetting& quarters = settings[5];
    sec.conclusion =
        "**Grayscale** is " + fixed(e_gray.mean(), 2) + " levels from exact pixel coverage on average, " +
        fixed(ratio, 2) + "x RGB subpixel text's " + fixed(e_rgb.mean(), 2) +
        " against its own exact image (`tests/test_accuracy.cpp` holds both within " +
        fixed(max_mode_error_ratio, 1) + "x of RGB with the linear shift they were made for, and every mode closer "
        "to exact with the Catmull-Rom shift, which gains RGB the most), where the mean of the filtered samples was " +
        fixed(error.at(before.label).mean(), 2) + "; it costs the RGB page's shader time (" +
        times_rgb(gray, Of::page) + ") and an entry of the same size (text drawn both ways keeps both). "
        "A one-channel entry of one sample per pixel would take a third of the bytes (" +
        fixed(cost.at(settings[one_channel_index].label).fill.atlas_kib / 3, 1) + " KiB against " +
        fixed(cost.at(gray.label).fill.atlas_kib, 1) + " for this corpus) but measures " +
        fixed(error.at(settings[one_channel_index].label).mean(), 2) +
        " levels, and needs a second atlas format in the one draw: the three unfiltered samples cost less error "
        "for their bytes. "
        "**BGR** has RGB's error and atlas (the same entries, one swizzle), and " +
        times_rgb(settings[1], Of::page) + " its page time. **Vertical RGB and BGR** measure " +
        fixed(e_vrgb.mean(), 2) + " levels (" + fixed(v_ratio, 2) + "x RGB) with " +
        std::to_string(vrgb.phases) + " x phases, for " + times_rgb(vrgb, Of::atlas) +
        " RGB's atlas and " + times_rgb(vrgb, Of::fill) + " its cold fill on this corpus; at 4 phases, " +
        fixed(error.at(quarters.label).mean(), 2) + " levels for " + times_rgb(quarters, Of::atlas) +
        " the atlas. The default is " + std::to_string(vrgb.phases) +
        " phases, the most the cache allows (`max_pixel_shift_variants`): the error falls with every step "
        "of the grid (a glyph is up to 1/8 px off at 4 phases, 1/24 px at 12) while the atlas grows by "
        "less than the number of phases, since a text uses only the phases its pens land on; "
        "`TextStyle::stacked_x_phases` trades it back for memory.";
    sec.defaults.push_back({"text target (`DrawList::set_text_target`)", "RGB, opaque, untransformed",
                            "subpixel " + fixed(e_rgb.mean(), 2) + " levels; grayscale " + fixed(e_gray.mean(), 2) +
                                " (" + fixed(ratio, 2) + "x; the filtered mean before: " +
                                fixed(error.at(before.label).mean(), 2) + ")",
                            "grayscale: " + times_rgb(gray, Of::page) + " the page's GPU time"});
    sec.defaults.push_back({"x phases on stacked stripes (`TextStyle::stacked_x_phases`)",
                            std::to_string(vrgb.phases),
                            "vertical RGB " + fixed(e_vrgb.mean(), 2) + " levels (" + fixed(v_ratio, 2) +
                                "x RGB; 4 phases: " + fixed(error.at(quarters.label).mean(), 2) + ")",
                            times_rgb(vrgb, Of::atlas) + " RGB's atlas for the corpus (4 phases: " +
                                times_rgb(quarters, Of::atlas) + ")"});
    return std::vector<Section>{std::move(sec)};
}

}  // namespace

LUCID_REPORT_SECTION(45, orders, orders_section);

}  // namespace lucid::report
