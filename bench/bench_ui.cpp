// The retained UI's frame cost on a tool-sized UI (bench/ui_scene.hpp: 1,000
// widgets in 40 panels, about 20,000 glyphs), through widgets::Context::frame
// (layout + paint into the DrawList), then drawn by the renderer to count the
// bytes it uploads.
//
//   BM_UiFullBuild        the first frame of a freshly built UI (every node
//                         laid out and painted, the list built from nothing);
//   BM_UiNothingChanged   a frame in which nothing changed;
//   BM_UiOneLabelChanged  one label's text changed (same glyph count);
//   BM_UiResize           the window resized (everything relaid out).
//   BM_UiColdText/Q       the first frame with an empty glyph cache and
//                         atlas, every text at quality Q (0 standard, 1
//                         exact; lucid/text/text_quality.hpp): what the
//                         exact mode costs a real UI in rasters and atlas
//                         (counters atlas_entries, atlas_kib, rasters: at
//                         standard quality one entry per glyph and size, in
//                         the exact mode one per pen phase it is drawn at).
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
#include <memory>

#include <lucid/widgets/label.hpp>

#include "bench/ui_scene.hpp"

using namespace lucid;
using namespace lucid::bench;
using lucid::widgets::Label;

namespace {

// The counters every benchmark reports; layout and paint calls are those of
// the last frame (Ui::stats).
void set_counters(benchmark::State& state, UiScene& ui, double bytes_per_frame) {
    state.counters["bytes_uploaded"] = bytes_per_frame;
    state.counters["widgets"] = ui.widgets;
    state.counters["glyphs"] = static_cast<double>(ui.glyphs());
    state.counters["nodes"] = static_cast<double>(ui.nodes());
    state.counters["layout_calls"] = ui.ctx.ui().stats().layout_calls;
    state.counters["paint_calls"] = ui.ctx.ui().stats().paint_calls;
}

// A UI built and drawn once, so the glyph cache and the renderer are warm.
std::unique_ptr<UiScene> ready_ui() {
    auto ui = std::make_unique<UiScene>();
    must(ui->frame());
    ui->render();
    return ui;
}

// The bytes the renderer uploads for the frame that `change` makes, once it
// has caught up with what the timed loop left to upload (the loops do not
// draw: they time the toolkit alone).
double bytes_of_one_frame(UiScene& ui, const std::function<void()>& change) {
    ui.render();
    change();
    must(ui.frame());
    return static_cast<double>(ui.render());
}

void BM_UiFullBuild(benchmark::State& state) {
    ready_ui();  // warms the glyph cache with every glyph the UI uses
    std::unique_ptr<UiScene> ui;
    for (auto _ : state) {
        state.PauseTiming();
        ui = std::make_unique<UiScene>();  // the widgets are made (and the last UI freed) untimed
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

ui::Theme theme_at(TextQuality quality) {
    ui::Theme theme = ui::Theme::dark();
    for (ui::FontRole& role : theme.fonts) role.quality = quality;
    return theme;
}

void BM_UiColdText(benchmark::State& state) {
    const TextQuality quality = state.range(0) == 0 ? TextQuality::standard : TextQuality::exact;
    std::unique_ptr<UiScene> ui;
    std::unique_ptr<GlyphAtlas> atlas;
    std::unique_ptr<GlyphCache> cache;
    for (auto _ : state) {
        state.PauseTiming();
        ui = std::make_unique<UiScene>(theme_at(quality));
        cache.reset();
        atlas = std::make_unique<GlyphAtlas>();
        cache = std::make_unique<GlyphCache>(*atlas);
        cache->set_raster_budget(no_raster_budget);  // the whole UI in this one frame
        cache->begin_frame();
        state.ResumeTiming();
        must(ui->ctx.frame(ui->list, *cache));
    }
    set_counters(state, *ui, 0);
    state.counters["atlas_entries"] = static_cast<double>(atlas->entry_count());
    state.counters["atlas_kib"] = atlas->occupancy() * atlas->width() * atlas->height() * 3 / 1024.0;
    state.counters["rasters"] = static_cast<double>(cache->stats().rasterizations);
}

}  // namespace

BENCHMARK(BM_UiFullBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UiNothingChanged)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_UiOneLabelChanged)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UiResize)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UiColdText)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
