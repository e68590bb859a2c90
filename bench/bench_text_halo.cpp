// What an outline or a soft shadow under text costs (TextStyle::outline,
// TextStyle::shadow): a HUD page of 16 px text, 2,000 glyphs, drawn plain,
// with a 1.5 px outline, with a 2 px soft shadow, and with both. Reports the
// GPU time per glyph (the timer query) and the CPU time to build the list.
//
//   build/bench/bench_text_halo --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// On machines without a GPU this measures Mesa llvmpipe: the GPU time is
// software rasterization on the CPU, far slower per fragment than a GPU.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/render_target.hpp>
#include <lucid/gfx/renderer.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>

using namespace lucid;

namespace {

constexpr int target_w = 1280, target_h = 720;
constexpr double size_px = 16.0;
constexpr int lines = 40;

struct Page {
    HeadlessGlContext context;
    RenderTarget target;
    Font font;
    std::vector<LineLayout> text;
    std::size_t glyphs = 0;
};

Page& page() {
    static std::unique_ptr<Page> instance = [] {
        auto ctx = HeadlessGlContext::create();
        auto target = ctx ? RenderTarget::create(target_w, target_h, BlendSpace::perceptual)
                          : Result<RenderTarget>(ctx.error());
        auto font = Font::load_file(LUCID_DEJAVU_DIR "/DejaVuSans.ttf");
        if (!ctx || !target || !font) {
            std::fprintf(stderr, "bench_text_halo: no GL context, target or font\n");
            std::exit(1);
        }
        auto p = std::make_unique<Page>(Page{std::move(ctx).value(), std::move(target).value(), std::move(font).value(), {}, 0});
        for (int i = 0; i < lines; ++i) {
            const std::string s = "Objective " + std::to_string(i) + ": reach the lighthouse before dusk";
            auto line = layout_line(p->font, size_px, decode_utf8(s));
            if (!line) std::exit(1);
            p->glyphs += line->glyphs.size();
            p->text.push_back(std::move(line).value());
        }
        return p;
    }();
    return *instance;
}

Status build(DrawList& list, GlyphCache& cache, Page& p, const TextStyle& style) {
    list.clear();
    for (int i = 0; i < lines; ++i) {
        if (auto ok = list.add_text(cache, p.font, size_px, p.text[i], 12.3, 20.0 + i * 17.0, style); !ok) return ok;
    }
    return Ok{};
}

void halo_frame(benchmark::State& state, bool outline, bool shadow) {
    Page& p = page();
    auto renderer = Renderer::create();
    if (!renderer) return state.SkipWithError(renderer.error().message.c_str());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    TextStyle style;
    style.color = {255, 255, 255, 255};
    if (outline) style.outline = {{0, 0, 0, 255}, 1.5f};
    if (shadow) style.shadow = {{0, 0, 0, 180}, 2.0f, 1.0f, 2.0f};
    DrawList list;
    p.target.bind();
    if (auto ok = build(list, cache, p, style); !ok) return state.SkipWithError(ok.error().message.c_str());
    (void)renderer->render(list, atlas, {target_w, target_h});
    (void)renderer->wait_for_gpu_time_ns();
    double gpu_ns = 0, build_ns = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        (void)build(list, cache, p, style);
        build_ns += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
        (void)renderer->render(list, atlas, {target_w, target_h});
        gpu_ns += static_cast<double>(renderer->wait_for_gpu_time_ns());
    }
    const double n = static_cast<double>(state.iterations()) * static_cast<double>(p.glyphs);
    state.counters["glyphs"] = static_cast<double>(p.glyphs);
    state.counters["gpu_ns_per_glyph"] = gpu_ns / n;
    state.counters["build_ns_per_glyph"] = build_ns / n;
    state.counters["instances_per_glyph"] = static_cast<double>(list.size()) / static_cast<double>(p.glyphs);
}

void BM_TextPlain(benchmark::State& s) { halo_frame(s, false, false); }
void BM_TextOutline(benchmark::State& s) { halo_frame(s, true, false); }
void BM_TextShadow(benchmark::State& s) { halo_frame(s, false, true); }
void BM_TextOutlineAndShadow(benchmark::State& s) { halo_frame(s, true, true); }

}  // namespace

BENCHMARK(BM_TextPlain)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TextOutline)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TextShadow)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TextOutlineAndShadow)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
