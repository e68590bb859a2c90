// Renderer frame cost at 10k, 100k and 1M instances: CPU build of the
// DrawList, upload, and GPU time from the timer query, for both instance
// upload strategies; and the bytes sent when one instance in 100k changes.
//
//   build/bench/bench_renderer --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// On machines without a GPU this measures Mesa llvmpipe (the GPU time is
// then CPU rasterization time).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <optional>

#include <epoxy/gl.h>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/render_target.hpp>
#include <lucid/gfx/renderer.hpp>

using namespace lucid;

namespace {

constexpr int target_w = 1920, target_h = 1080;

struct Gl {
    HeadlessGlContext context;
    RenderTarget target;
};

Gl& gl() {
    static std::unique_ptr<Gl> instance = [] {
        auto ctx = HeadlessGlContext::create();
        if (!ctx) {
            std::fprintf(stderr, "%s\n", ctx.error().message.c_str());
            std::exit(1);
        }
        auto target = RenderTarget::create(target_w, target_h, BlendSpace::perceptual);
        return std::make_unique<Gl>(Gl{std::move(ctx).value(), std::move(target).value()});
    }();
    return *instance;
}

// A UI-like mix: small rounded rects and glyph-sized quads (the glyph atlas
// is empty, so glyphs shade as blank; their cost is the same).
void build(DrawList& list, std::int64_t count) {
    list.clear();
    for (std::int64_t i = 0; i < count; ++i) {
        const double x = static_cast<double>((i * 7) % (target_w - 10));
        const double y = static_cast<double>((i * 13) % (target_h - 14));
        if (i % 4 == 0) {
            (void)list.add_rect(x, y, 9, 13, RectStyle{{40, 60, 80, 255}, CornerRadii::all(2), 1, {0, 0, 0, 255}});
        } else {
            (void)list.add_rect(x, y, 7, 11, Rgba8{200, 200, 210, 255});
        }
    }
}

void BM_BuildDrawList(benchmark::State& state) {
    DrawList list;
    for (auto _ : state) {
        build(list, state.range(0));
        benchmark::DoNotOptimize(list.size());
    }
    state.counters["ns_per_instance"] = benchmark::Counter(
        static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void frame(benchmark::State& state, InstanceUpload mode, bool one_changed) {
    Gl& g = gl();
    auto renderer = Renderer::create({mode});
    if (!renderer) {
        state.SkipWithError(renderer.error().message.c_str());
        return;
    }
    GlyphAtlas atlas;
    DrawList list;
    build(list, state.range(0));
    g.target.bind();
    (void)renderer->render(list, atlas, {target_w, target_h});
    glFinish();
    double gpu_ns = 0, bytes = 0;
    std::size_t i = 0;
    for (auto _ : state) {
        if (one_changed) {
            Instance changed = list.layer_instances(Layer::content)[i % list.size()];
            changed.color ^= 0x00FF00u;
            list.set_instance(Layer::content, i % list.size(), changed);
            ++i;
        } else {
            build(list, state.range(0));
        }
        (void)renderer->render(list, atlas, {target_w, target_h});
        glFinish();
        gpu_ns += static_cast<double>(renderer->wait_for_gpu_time_ns());
        bytes += static_cast<double>(renderer->last_frame().instance_bytes_uploaded);
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["gpu_ms"] = gpu_ns / n / 1e6;
    state.counters["bytes_uploaded"] = bytes / n;
    state.counters["bytes_per_instance"] = static_cast<double>(sizeof(Instance));
}

void BM_FrameRebuilt_SubData(benchmark::State& s) { frame(s, InstanceUpload::sub_data, false); }
void BM_FrameRebuilt_Persistent(benchmark::State& s) { frame(s, InstanceUpload::persistent_map, false); }
void BM_FrameOneChanged_SubData(benchmark::State& s) { frame(s, InstanceUpload::sub_data, true); }
void BM_FrameOneChanged_Persistent(benchmark::State& s) { frame(s, InstanceUpload::persistent_map, true); }

}  // namespace

BENCHMARK(BM_BuildDrawList)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrameRebuilt_SubData)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameRebuilt_Persistent)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameOneChanged_SubData)->Arg(100'000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameOneChanged_Persistent)->Arg(100'000)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
