// One lucid-hud frame over the harbour, with the HUD and without it (the
// scene alone): wall time per frame to glFinish, the GPU timer queries of
// the scene and of Lucid's one draw call, and the HUD's bytes uploaded
// (anchors moved; bars, compass and counters changed).
//
//   build/bench/bench_hud_frame --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// On machines without a GPU this measures Mesa llvmpipe: both GPU times are
// software rasterization on the CPU.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include <epoxy/gl.h>

#include "examples/hud/hud_app.hpp"
#include "examples/scene_host/scene_target.hpp"
#include <lucid/gfx/gl_context.hpp>

using namespace lucid;

namespace {

void BM_HudFrame(benchmark::State& state) {
    auto context = HeadlessGlContext::create();
    if (!context) return state.SkipWithError(context.error().message.c_str());
    hud::HudOptions options;
    options.width = static_cast<int>(state.range(0));
    options.height = options.width * 9 / 16;
    auto target = scene::SceneTarget::create(options.width, options.height);
    if (!target) return state.SkipWithError(target.error().message.c_str());
    auto app = hud::HudApp::create(options, nullptr);
    if (!app) return state.SkipWithError(app.error().message.c_str());
    (*app)->set_hud_shown(state.range(1) != 0);
    target->bind();
    double time = 0, scene_ns = 0, hud_ns = 0, bytes = 0;
    for (int warm = 0; warm < 3; ++warm) (void)(*app)->frame(time += 1.0 / 60, 16.7, *target);
    for (auto _ : state) {
        if (auto ok = (*app)->frame(time += 1.0 / 60, 16.7, *target); !ok) {
            return state.SkipWithError(ok.error().message.c_str());
        }
        glFinish();
        const auto [s, h] = (*app)->wait_for_gpu_times();
        scene_ns += static_cast<double>(s);
        hud_ns += static_cast<double>(h);
        bytes += static_cast<double>((*app)->last_frame().hud.bytes_uploaded());
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["scene_gpu_ms"] = scene_ns / n / 1e6;
    state.counters["hud_gpu_ms"] = hud_ns / n / 1e6;
    state.counters["hud_bytes_uploaded"] = bytes / n;
    state.counters["hud_draw_calls"] = (*app)->last_frame().hud.draw_calls;
    state.counters["scene_draw_calls"] = (*app)->last_frame().scene_draw_calls;
}

}  // namespace

// Args: width (16:9), HUD shown.
BENCHMARK(BM_HudFrame)->Args({1280, 0})->Args({1280, 1})->Args({1920, 0})->Args({1920, 1})
    ->ArgNames({"width", "hud"})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
