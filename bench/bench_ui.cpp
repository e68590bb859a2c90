// The retained UI's frame cost on a tool-sized UI: 1,000 widgets (labels,
// buttons, checkboxes, sliders and text fields, in 40 panels) with about
// 20,000 glyphs, through widgets::Context::frame (layout + paint into the
// DrawList), then drawn by the renderer to count the bytes it uploads.
//
//   BM_UiFullBuild        the first frame of a freshly built UI (every node
//                         laid out and painted, the list built from nothing);
//   BM_UiNothingChanged   a frame in which nothing changed;
//   BM_UiOneLabelChanged  one label's text changed (same glyph count);
//   BM_UiResize           the window resized (everything relaid out).
//
// Time is the toolkit's CPU time for Context::frame only: the timed loops
// do not draw, and the glyph cache is warm (rasterization is measured in
// bench_glyph_cache). Counters: bytes_uploaded (what the renderer uploads
// for one such frame, drawn after the loop), widgets, glyphs, nodes, and
// the layout and paint calls of that frame (Ui::stats).
// Targets (issue #5): nothing changed < 1 us and 0 bytes; one changed
// label < 2 % of a full build.
//
//   build/bench/bench_ui --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <functional>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/checkbox.hpp>
#include <lucid/widgets/context.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/slider.hpp>
#include <lucid/widgets/text_field.hpp>

using namespace lucid;
using namespace lucid::widgets;

namespace {

constexpr int viewport_w = 1920, viewport_h = 1080;
// The renderer draws into a small target: the bytes it uploads do not depend
// on the target's size, and llvmpipe rasterizing 1920x1080 per iteration
// would make the benchmarks minutes long for nothing.
constexpr int target_w = 320, target_h = 180;
constexpr int panel_count = 40;
// Per panel: a title label, 10 labels, 4 buttons, 4 checkboxes, 3 sliders
// and 3 text fields: 25 widgets, 1,000 in all.
constexpr int labels_per_panel = 10, buttons_per_panel = 4, checks_per_panel = 4, sliders_per_panel = 3,
              fields_per_panel = 3;

const char* const label_texts[] = {
    "Ambient occlusion radius in world units",  "Shadow cascade split distribution",
    "Maximum number of dynamic lights",         "Texture streaming pool size (MB)",
    "Anisotropic filtering for distant ground", "Screen-space reflections quality",
    "Depth of field focus distance (m)",        "Motion blur shutter angle in degrees",
    "Subsurface scattering profile of skin",    "Volumetric fog density near the water",
};
const char* const button_texts[] = {"Apply", "Revert", "Bake", "Export"};
const char* const check_texts[] = {"Cast shadows", "Receive decals", "Use occlusion", "Static batching"};
const char* const field_texts[] = {"harbour_lantern_01", "materials/brass_aged", "Lantern, warm light"};

int fail(const std::string& message) {
    std::fprintf(stderr, "bench_ui: %s\n", message.c_str());
    std::exit(1);
}

// GL, fonts and the target are made once; each benchmark builds its own UI.
struct Shared {
    std::unique_ptr<HeadlessSession> gl;
    std::optional<RenderTarget> target;
    std::unique_ptr<Font> sans, mono;
    std::optional<FontFallback> ui_fonts, code_fonts;
};

Shared& shared() {
    static std::unique_ptr<Shared> s = [] {
        auto out = std::make_unique<Shared>();
        auto session = HeadlessSession::create();
        if (!session) fail(session.error().message);
        out->gl = std::move(session).value();
        auto target = RenderTarget::create(target_w, target_h, BlendSpace::perceptual);
        if (!target) fail(target.error().message);
        out->target.emplace(std::move(target).value());
        auto sans = Font::load_file(std::string(LUCID_DEJAVU_DIR) + "/DejaVuSans.ttf");
        auto mono = Font::load_file(std::string(LUCID_DEJAVU_DIR) + "/DejaVuSansMono.ttf");
        if (!sans) fail(sans.error().message);
        if (!mono) fail(mono.error().message);
        out->sans = std::make_unique<Font>(std::move(sans).value());
        out->mono = std::make_unique<Font>(std::move(mono).value());
        out->ui_fonts.emplace(FontFallback::create({out->sans.get()}).value());
        out->code_fonts.emplace(FontFallback::create({out->mono.get(), out->sans.get()}).value());
        return out;
    }();
    return *s;
}

// The 1,000-widget UI in its own Context and DrawList.
struct BenchUi {
    ui::MemoryPlatform platform;
    Context ctx;
    DrawList list;
    std::vector<Label*> labels;
    int widgets = 0;

    BenchUi()
        : ctx({ui::Theme::dark(), {&*shared().ui_fonts, &*shared().code_fonts}, &platform}) {
        ctx.handle(ui::Resize{viewport_w, viewport_h});
        ui::NodeTree& t = ctx.tree();
        const ui::Theme& th = ctx.theme();
        (void)t.set_wrap(ctx.root(), true);
        (void)t.set_gap(ctx.root(), th.gap);
        (void)t.set_padding(ctx.root(), ui::Edges::all(th.gap));
        for (int p = 0; p < panel_count; ++p) {
            // A panel: a column in the panel colour, with a title.
            const ui::NodeId box = *t.create();
            (void)t.append_child(ctx.root(), box);
            (void)t.set_direction(box, ui::Direction::column);
            (void)t.set_width(box, ui::Size::px(300));
            (void)t.set_gap(box, th.gap);
            (void)t.set_padding(box, ui::Edges::all(th.padding * 2));
            (void)t.set_fill(box, th.color(ui::ColorRole::panel));
            (void)t.set_border(box, th.border_width, th.color(ui::ColorRole::panel_border));
            (void)t.set_radii(box, CornerRadii::all(th.panel_radius));
            ctx.make<Label>(box, "Panel " + std::to_string(p + 1) + " settings", ui::FontRoleName::heading);
            for (int i = 0; i < labels_per_panel; ++i) {
                labels.push_back(&ctx.make<Label>(box, label_texts[i]));
            }
            const ui::NodeId buttons = *t.create();
            (void)t.append_child(box, buttons);
            (void)t.set_gap(buttons, th.gap);
            for (int i = 0; i < buttons_per_panel; ++i) ctx.make<Button>(buttons, button_texts[i], i == 0);
            for (int i = 0; i < checks_per_panel; ++i) ctx.make<Checkbox>(box, check_texts[i], i % 2 == 0);
            for (int i = 0; i < sliders_per_panel; ++i) {
                auto& s = ctx.make<Slider>(box);
                (void)s.set_value(0.25 * (i + 1));
                (void)s.set_value_label(true, 2);
            }
            for (int i = 0; i < fields_per_panel; ++i) ctx.make<TextField>(box, field_texts[i]);
            widgets += 1 + labels_per_panel + buttons_per_panel + checks_per_panel + sliders_per_panel + fields_per_panel;
        }
    }

    Result<bool> frame() {
        shared().gl->cache.begin_frame();
        return ctx.frame(list, shared().gl->cache);
    }

    // Draws the list as the application would after the frame; the bytes
    // the renderer uploaded for it.
    std::size_t render() {
        Shared& s = shared();
        s.target->bind();
        s.target->clear({0, 0, 0, 255});
        if (auto ok = s.gl->renderer.render(list, s.gl->glyphs, {target_w, target_h}); !ok) fail(ok.error().message);
        const std::size_t bytes = s.gl->renderer.last_frame().bytes_uploaded();
        // llvmpipe rasterizes on CPU threads after render() returns: let it
        // finish, or it competes with the next frame being timed.
        (void)s.gl->renderer.wait_for_gpu_time_ns();
        return bytes;
    }

    std::size_t nodes() {
        std::size_t n = 0;
        for (const ui::Node& node : ctx.tree().nodes()) n += node.alive;
        return n;
    }

    std::size_t glyphs() const {
        std::size_t n = 0;
        for (Layer layer : {Layer::content, Layer::overlay, Layer::popup, Layer::tooltip}) {
            for (const Instance& i : list.layer_instances(layer)) n += i.kind == static_cast<std::uint8_t>(InstanceKind::glyph);
        }
        return n;
    }
};

void must(const Result<bool>& r) {
    if (!r) fail(r.error().message);
}

// The counters every benchmark reports; layout and paint calls are those of
// the last frame (Ui::stats).
void set_counters(benchmark::State& state, BenchUi& ui, double bytes_per_frame) {
    state.counters["bytes_uploaded"] = bytes_per_frame;
    state.counters["widgets"] = ui.widgets;
    state.counters["glyphs"] = static_cast<double>(ui.glyphs());
    state.counters["nodes"] = static_cast<double>(ui.nodes());
    state.counters["layout_calls"] = ui.ctx.ui().stats().layout_calls;
    state.counters["paint_calls"] = ui.ctx.ui().stats().paint_calls;
}

// A UI built and drawn once, so the glyph cache and the renderer are warm.
std::unique_ptr<BenchUi> ready_ui() {
    auto ui = std::make_unique<BenchUi>();
    must(ui->frame());
    ui->render();
    return ui;
}

// The bytes the renderer uploads for the frame that `change` makes, once it
// has caught up with what the timed loop left to upload (the loops do not
// draw: they time the toolkit alone).
double bytes_of_one_frame(BenchUi& ui, const std::function<void()>& change) {
    ui.render();
    change();
    must(ui.frame());
    return static_cast<double>(ui.render());
}

void BM_UiFullBuild(benchmark::State& state) {
    ready_ui();  // warms the glyph cache with every glyph the UI uses
    std::unique_ptr<BenchUi> ui;
    for (auto _ : state) {
        state.PauseTiming();
        ui = std::make_unique<BenchUi>();  // the widgets are made (and the last UI freed) untimed
        state.ResumeTiming();
        must(ui->frame());
    }
    // A new list: the renderer uploads all of it.
    set_counters(state, *ui, static_cast<double>(ui->render()));
}

void BM_UiNothingChanged(benchmark::State& state) {
    auto ui = ready_ui();
    for (auto _ : state) {
        auto changed = ui->frame();
        benchmark::DoNotOptimize(changed);
    }
    // An application would not even call the renderer: frame() said nothing changed.
    set_counters(state, *ui, bytes_of_one_frame(*ui, [] {}));
}

void BM_UiOneLabelChanged(benchmark::State& state) {
    auto ui = ready_ui();
    Label& label = *ui->labels[ui->labels.size() / 2];
    // Same length, different glyphs: a value label ticking over.
    const std::string texts[2] = {"Frame time 16.6 ms, 1 draw call", "Frame time 17.3 ms, 1 draw call"};
    std::size_t k = 0;
    const auto change = [&] { label.set_text(texts[k++ & 1]); };
    for (auto _ : state) {
        change();
        must(ui->frame());
    }
    set_counters(state, *ui, bytes_of_one_frame(*ui, change));
}

void BM_UiResize(benchmark::State& state) {
    auto ui = ready_ui();
    std::size_t k = 0;
    // Narrower by more than a panel: the panels wrap into other rows.
    const auto change = [&] {
        const bool narrow = (k++ & 1) == 0;
        ui->ctx.handle(ui::Resize{narrow ? viewport_w - 320.0f : float(viewport_w), narrow ? viewport_h - 40.0f : float(viewport_h)});
    };
    for (auto _ : state) {
        change();
        must(ui->frame());
    }
    set_counters(state, *ui, bytes_of_one_frame(*ui, change));
}

}  // namespace

BENCHMARK(BM_UiFullBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UiNothingChanged)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_UiOneLabelChanged)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UiResize)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
