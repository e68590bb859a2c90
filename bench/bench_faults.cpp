// Issue #17's scale faults, timed (tests/test_fault_scale.cpp and
// tests/test_fault_text_area.cpp check their correctness):
//
//   BM_HundredThousandNodes/first   the first frame of a UI of 100,000
//                                   coloured cells (layout + paint into the
//                                   DrawList) and its one draw call;
//   BM_HundredThousandNodes/idle    a frame in which nothing changed;
//   BM_HundredThousandNodes/one     one cell's colour changed, then drawn;
//   (args 3 and 4: the idle and the one-change frame without the draw,
//   Ui::frame alone; llvmpipe rasterizing 100,000 quads on its own threads
//   is most of a drawn frame's wall time).
// first_idle_one 0 to 2 include Renderer::render and waiting for llvmpipe.
//   BM_TextAreaKeystroke/BYTES      one typed character in the middle of a
//                                   TextArea holding BYTES of text, and the
//                                   frame that shows it (Context::frame);
//   BM_TextAreaBackspace/BYTES      the same for one Backspace;
//   BM_TextAreaSelectAllUndo/BYTES  Ctrl+A, a frame, Ctrl+Z (of one typed
//                                   character), a frame;
//   BM_TextAreaWheel/BYTES          one wheel step (3 lines) down, or up at
//                                   the end, and its frame;
//   BM_TextAreaLoad/BYTES           a TextArea made with BYTES of text and
//                                   its first frame.
//
// CPU time of the toolkit; the glyph cache is warm. The text is generated
// prose in lines of about 70 characters (a log, a document).
//
//   build/bench/bench_faults --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/ui/ui.hpp>
#include <lucid/widgets/context.hpp>
#include <lucid/widgets/text_area.hpp>

#include "tests/support/prose.hpp"

using namespace lucid;

namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "bench_faults: %s\n", message.c_str());
    std::exit(1);
}

Font load(const char* file) {
    auto font = Font::load_file(std::string(LUCID_DEJAVU_DIR) + "/" + file);
    if (!font) fail(font.error().message);
    return std::move(font).value();
}

// ---- 100,000 nodes ------------------------------------------------------------

constexpr int rows = 250, columns = 400, cell = 2;

struct Grid {
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    ui::Ui ui;
    std::vector<ui::NodeId> cells;
    Grid() {
        ui::NodeTree& t = ui.tree();
        (void)ui.set_viewport(columns * cell, rows * cell);
        (void)t.set_direction(t.root(), ui::Direction::column);
        for (int r = 0; r < rows; ++r) {
            const ui::NodeId row = t.create().value();
            (void)t.append_child(t.root(), row);
            for (int c = 0; c < columns; ++c) {
                const ui::NodeId n = t.create().value();
                (void)t.append_child(row, n);
                (void)t.set_width(n, ui::Size::px(cell));
                (void)t.set_height(n, ui::Size::px(cell));
                (void)t.set_fill(n, Rgba8{static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(c), 90, 255});
                cells.push_back(n);
            }
        }
    }
    void frame() {
        cache.begin_frame();
        if (auto ok = ui.frame(list, cache); !ok) fail(ok.error().message);
    }
};

HeadlessSession& session() {
    static std::unique_ptr<HeadlessSession> s = [] {
        auto made = HeadlessSession::create();
        if (!made) fail(made.error().message);
        return std::move(made).value();
    }();
    return *s;
}

void draw(Grid& g, RenderTarget& target) {
    target.bind();
    if (auto ok = session().renderer.render(g.list, g.atlas, {columns * cell, rows * cell}); !ok) {
        fail(ok.error().message);
    }
    (void)session().renderer.wait_for_gpu_time_ns();  // llvmpipe's draw is part of the frame
}

void BM_HundredThousandNodes(benchmark::State& state) {
    const int mode = static_cast<int>(state.range(0));  // 0 first, 1 idle, 2 one change (3, 4: undrawn)
    (void)session();  // the GL context first
    auto target = RenderTarget::create(columns * cell, rows * cell, BlendSpace::perceptual);
    if (!target) fail(target.error().message);
    std::optional<Grid> grid;
    if (mode != 0) {
        grid.emplace();
        grid->frame();
        draw(*grid, *target);
    }
    std::uint32_t step = 0;
    for (auto _ : state) {
        if (mode == 0) {
            state.PauseTiming();
            grid.reset();
            grid.emplace();
            state.ResumeTiming();
            grid->frame();
            draw(*grid, *target);
        } else if (mode == 1 || mode == 3) {
            grid->frame();
            if (mode == 1) draw(*grid, *target);
        } else {
            ++step;
            (void)grid->ui.tree().set_fill(grid->cells[(step * 7919) % grid->cells.size()],
                                           Rgba8{255, static_cast<std::uint8_t>(step), 0, 255});
            grid->frame();
            if (mode == 2) draw(*grid, *target);
        }
    }
    state.counters["instances"] = static_cast<double>(session().renderer.last_frame().instances);
    state.counters["bytes_uploaded"] = static_cast<double>(session().renderer.last_frame().bytes_uploaded());
    state.counters["draw_calls"] = static_cast<double>(session().renderer.last_frame().draw_calls);
}
BENCHMARK(BM_HundredThousandNodes)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->ArgName("first_idle_one")->Unit(benchmark::kMillisecond);

// ---- a large text area ---------------------------------------------------------

using lucid::test::prose;  // tests/support/prose.hpp

struct Area {
    Font sans = load("DejaVuSans.ttf");
    FontFallback fonts = FontFallback::create({&sans}).value();
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    ui::MemoryPlatform platform;
    widgets::Context ctx{{ui::Theme::dark(), {&fonts, &fonts}, &platform}};
    widgets::TextArea* area = nullptr;

    explicit Area(std::size_t bytes) {
        ctx.handle(ui::Resize{800, 600});
        area = &ctx.make<widgets::TextArea>(ctx.root(), prose(bytes));
        (void)area->set_size(ui::Size::px(700), ui::Size::px(500));
        frame();
        const ui::Node* n = ctx.tree().get(area->node());
        const float x = static_cast<float>(n->abs_x) + 20, y = static_cast<float>(n->abs_y) + 20;
        ctx.handle(ui::PointerMove{x, y});
        ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::left, true});
        ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::left, false});
        (void)area->select(bytes / 2, bytes / 2);  // the middle: everything after it moves
        frame();
    }
    void frame() {
        cache.begin_frame();
        if (auto ok = ctx.frame(list, cache); !ok) fail(ok.error().message);
    }
    void key(ui::Key k, ui::Modifiers mods = ui::mod_none) {
        ctx.handle(ui::KeyEvent{k, true, false, mods});
        ctx.handle(ui::KeyEvent{k, false, false, mods});
    }
};

void BM_TextAreaKeystroke(benchmark::State& state) {
    Area a(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        a.ctx.handle(ui::TextInput{U'x'});
        a.frame();
    }
    state.counters["bytes"] = static_cast<double>(a.area->text().size());
}

void BM_TextAreaBackspace(benchmark::State& state) {
    Area a(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        a.key(ui::Key::backspace);
        a.frame();
    }
    state.counters["bytes"] = static_cast<double>(a.area->text().size());
}

void BM_TextAreaSelectAllUndo(benchmark::State& state) {
    Area a(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        state.PauseTiming();
        a.ctx.handle(ui::TextInput{U'x'});
        a.frame();
        state.ResumeTiming();
        a.key(ui::Key::a, ui::mod_control);
        a.frame();
        a.key(ui::Key::z, ui::mod_control);
        a.frame();
    }
}

void BM_TextAreaWheel(benchmark::State& state) {
    Area a(static_cast<std::size_t>(state.range(0)));
    const ui::Node* v = a.ctx.tree().get(a.area->viewport());
    const float x = static_cast<float>(v->abs_x) + 50, y = static_cast<float>(v->abs_y) + 50;
    float step = -1;  // down
    for (auto _ : state) {
        const float before = a.area->scroll_y();
        a.ctx.handle(ui::Scroll{x, y, 0, step});
        a.frame();
        if (a.area->scroll_y() == before) step = -step;  // an end: turn round
    }
}

void BM_TextAreaLoad(benchmark::State& state) {
    const std::string text = prose(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        state.PauseTiming();  // neither the fonts and context nor the teardown
        auto a = std::make_unique<Area>(0);
        state.ResumeTiming();
        auto& area = a->ctx.make<widgets::TextArea>(a->ctx.root(), text);
        (void)area.set_size(ui::Size::px(700), ui::Size::px(500));
        a->frame();
        benchmark::DoNotOptimize(area.lines().size());
        state.PauseTiming();
        a.reset();
        state.ResumeTiming();
    }
}

#define TEXT_SIZES ->Arg(10 << 10)->Arg(100 << 10)->Arg(1 << 20)->Arg(10 << 20)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_TextAreaKeystroke) TEXT_SIZES;
BENCHMARK(BM_TextAreaBackspace) TEXT_SIZES;
BENCHMARK(BM_TextAreaSelectAllUndo) TEXT_SIZES;
BENCHMARK(BM_TextAreaWheel) TEXT_SIZES;
BENCHMARK(BM_TextAreaLoad) TEXT_SIZES;

}  // namespace

BENCHMARK_MAIN();
