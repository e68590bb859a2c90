// Lucid against Dear ImGui 1.86 (Debian's libimgui-dev) on the same UI
// (issue #13): the 1,000 widgets of bench/ui_scene.hpp, as Lucid widgets and
// as ImGui windows with the same labels, buttons, checkboxes, sliders and
// text fields, the same strings, the same font file and sizes (DejaVu Sans,
// 14 px, titles 17 px). Both run in this process, their repetitions
// interleaved at random, with the glyphs warm in both (ImGui's atlas is
// built once and shared by its contexts).
//
// Workloads, one frame each:
//   idle           Lucid: nothing changed; ImGui: a frame of the same UI
//   one_label      one label's text changes
//   animate_10pct  a tenth of the sliders change value (and value text)
//   animate_all    every slider and its value text changes
//   resize         the viewport's width changes (1920 <-> 1600)
//   full_build     the first frame of a freshly created UI
// Time: CPU per frame of the UI (Lucid: Context::frame; ImGui: NewFrame,
// the widgets, Render). Bytes: what each uploads for such a frame (Lucid:
// the renderer's bytes after the frame; ImGui: its vertex and index bytes,
// uploaded every frame). Draws: GL draw calls of such a frame. GPU: one
// animate_all frame drawn into a 1920x1080 target by each one's GL
// renderer (ImGui's OpenGL3 backend), from the draw until glFinish returns;
// on llvmpipe that is software rasterization on the CPU.
//
// Where they differ: ImGui lays out and clips against its display, so its
// display is as tall as Lucid's laid-out panels (everything is drawn by
// both, as it is by Lucid at any size); its windows take the places and
// sizes Lucid's layout gives the panels. For the GPU frame both draw a 1920x1080
// screen: ImGui culls the panels below it, Lucid's instances there are
// clipped by GL.
//
// The last lines (medians of the repetitions):
//   vs-imgui <workload> lucid_us=.. imgui_us=.. cpu_ratio=.. lucid_bytes=.. imgui_bytes=..
//            bytes_ratio=.. lucid_draws=.. imgui_draws=..
//   vs-imgui gpu animate_all lucid_us=.. imgui_us=.. gpu_ratio=..
//
//   build/bench/bench_vs_imgui             (5 repetitions, interleaved)
#include <benchmark/benchmark.h>

#include <epoxy/gl.h>

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <lucid/gfx/render_target.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/slider.hpp>

#include "bench/ui_scene.hpp"

using namespace lucid;
using namespace lucid::bench;

namespace {

constexpr int slider_count = panel_count * sliders_per_panel;
constexpr int narrow_w = viewport_w - 320, narrow_h = viewport_h - 40;  // as bench_ui's resize
// Same length, different glyphs: a value label ticking over (as bench_ui).
const char* const ticking_label[2] = {"Frame time 16.6 ms, 1 draw call", "Frame time 17.3 ms, 1 draw call"};
constexpr int ticking_label_index = panel_count * labels_per_panel / 2;

// Slider i's value at frame f: a step of at least 0.01 every frame, so its
// two-decimal value text changes every frame too.
double slider_value(int i, long frame) { return static_cast<double>((frame * 7 + i * 13) % 100) / 100.0; }

// Which sliders a workload moves: every one, or every tenth.
bool moves(int slider, int every) { return slider % every == 0; }

// ---- Lucid ------------------------------------------------------------------

struct LucidSide {
    std::unique_ptr<UiScene> ui = std::make_unique<UiScene>();
    long frame_no = 0;
    bool narrow = false;

    LucidSide() {
        must(ui->frame());
        ui->render();
    }
    void set_label(long k) { ui->labels[ticking_label_index]->set_text(ticking_label[k & 1]); }
    void move_sliders(int every) {
        ++frame_no;
        for (int i = 0; i < slider_count; ++i) {
            if (moves(i, every)) (void)ui->sliders[static_cast<std::size_t>(i)]->set_value(slider_value(i, frame_no));
        }
    }
    void toggle_width() {
        narrow = !narrow;
        ui->ctx.handle(ui::Resize{narrow ? float(narrow_w) : float(viewport_w), narrow ? float(narrow_h) : float(viewport_h)});
    }
};

// Where Lucid's layout puts the panels at a viewport width, and their
// sizes, for ImGui's windows. (An auto-fitting ImGui window is hidden in its
// first frame, which would leave full_build nothing to draw.)
struct PanelPlacement {
    std::vector<ImVec2> positions, sizes;
    float content_height = 0;  // the lowest panel's bottom, plus the root's padding
};

PanelPlacement placement_at(int width, int height) {
    UiScene ui;
    ui.ctx.handle(ui::Resize{float(width), float(height)});
    must(ui.frame());
    PanelPlacement out;
    for (ui::NodeId panel : ui.panels) {
        const ui::NodeRect r = *ui.ctx.tree().rect(panel);
        out.positions.push_back({r.x, r.y});
        out.sizes.push_back({r.width, r.height});
        out.content_height = std::max(out.content_height, r.y + r.height + ui.ctx.theme().gap);
    }
    return out;
}

const PanelPlacement& placement(bool narrow) {
    static const PanelPlacement wide = placement_at(viewport_w, viewport_h), slim = placement_at(narrow_w, narrow_h);
    return narrow ? slim : wide;
}

// ---- Dear ImGui -------------------------------------------------------------

// The fonts, built once: every context shares this atlas (warm glyphs).
struct ImGuiFonts {
    ImFontAtlas atlas;
    ImFont* body = nullptr;
    ImFont* heading = nullptr;
    ImGuiFonts() {
        const ui::Theme theme = ui::Theme::dark();
        const std::string& path = shared().sans_path;
        body = atlas.AddFontFromFileTTF(path.c_str(), theme.font(ui::FontRoleName::body).size_px);
        heading = atlas.AddFontFromFileTTF(path.c_str(), theme.font(ui::FontRoleName::heading).size_px);
        if (!body || !heading) fail("Dear ImGui could not load " + path);
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        atlas.GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas
    }
};

ImGuiFonts& imgui_fonts() {
    static ImGuiFonts fonts;
    return fonts;
}

struct ImGuiSide {
    ImGuiContext* context = nullptr;
    std::array<std::string, panel_count * labels_per_panel> labels;
    std::array<bool, panel_count * checks_per_panel> checks{};
    std::array<float, slider_count> sliders{};
    std::array<std::array<char, 64>, panel_count * fields_per_panel> fields{};
    long frame_no = 0;
    bool narrow = false;
    bool full_screen = false;  // the GPU frame: a 1920x1080 display

    ImGuiSide() {
        context = ImGui::CreateContext(&imgui_fonts().atlas);
        ImGui::SetCurrentContext(context);
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.LogFilename = nullptr;
        io.DeltaTime = 1.0f / 60.0f;
        for (int p = 0; p < panel_count; ++p) {
            for (int i = 0; i < labels_per_panel; ++i) labels[p * labels_per_panel + i] = label_texts[i];
            for (int i = 0; i < checks_per_panel; ++i) checks[p * checks_per_panel + i] = i % 2 == 0;
            for (int i = 0; i < sliders_per_panel; ++i) {
                sliders[p * sliders_per_panel + i] = static_cast<float>(initial_slider_value(i));
            }
            for (int i = 0; i < fields_per_panel; ++i) {
                std::snprintf(fields[p * fields_per_panel + i].data(), 64, "%s", field_texts[i]);
            }
        }
    }
    ~ImGuiSide() {
        if (ImGui::GetCurrentContext() == context) ImGui::SetCurrentContext(nullptr);
        ImGui::DestroyContext(context);
    }
    ImGuiSide(const ImGuiSide&) = delete;
    ImGuiSide& operator=(const ImGuiSide&) = delete;

    void set_label(long k) { labels[ticking_label_index] = ticking_label[k & 1]; }
    void move_sliders(int every) {
        ++frame_no;
        for (int i = 0; i < slider_count; ++i) {
            if (moves(i, every)) sliders[static_cast<std::size_t>(i)] = static_cast<float>(slider_value(i, frame_no));
        }
    }
    void toggle_width() { narrow = !narrow; }

    // One whole frame: NewFrame, every window and widget, Render.
    void frame() {
        ImGui::SetCurrentContext(context);
        const PanelPlacement& place = placement(narrow);
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = full_screen ? ImVec2(viewport_w, viewport_h)
                                     : ImVec2(narrow ? narrow_w : viewport_w, std::max(place.content_height, float(viewport_h)));
        ImGui::NewFrame();
        constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                           ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                           ImGuiWindowFlags_NoScrollbar;
        for (int p = 0; p < panel_count; ++p) {
            ImGui::SetNextWindowPos(place.positions[static_cast<std::size_t>(p)], ImGuiCond_Always);
            ImGui::SetNextWindowSize(place.sizes[static_cast<std::size_t>(p)], ImGuiCond_Always);
            const std::string title = panel_title(p);
            ImGui::Begin(title.c_str(), nullptr, flags);
            ImGui::PushFont(imgui_fonts().heading);
            ImGui::TextUnformatted(title.c_str());
            ImGui::PopFont();
            for (int i = 0; i < labels_per_panel; ++i) ImGui::TextUnformatted(labels[p * labels_per_panel + i].c_str());
            for (int i = 0; i < buttons_per_panel; ++i) {
                if (i > 0) ImGui::SameLine();
                ImGui::Button(button_texts[i]);
            }
            for (int i = 0; i < checks_per_panel; ++i) ImGui::Checkbox(check_texts[i], &checks[p * checks_per_panel + i]);
            for (int i = 0; i < sliders_per_panel; ++i) {
                ImGui::PushID(i);
                ImGui::SliderFloat("##slider", &sliders[p * sliders_per_panel + i], 0.0f, 1.0f, "%.2f");
                ImGui::PopID();
            }
            for (int i = 0; i < fields_per_panel; ++i) {
                ImGui::PushID(100 + i);
                auto& field = fields[p * fields_per_panel + i];
                ImGui::InputText("##field", field.data(), field.size());
                ImGui::PopID();
            }
            ImGui::End();
        }
        ImGui::Render();
    }

    // What the GL3 backend uploads for the last frame, and its draw calls.
    std::size_t bytes() const {
        const ImDrawData* d = ImGui::GetDrawData();
        return static_cast<std::size_t>(d->TotalVtxCount) * sizeof(ImDrawVert) +
               static_cast<std::size_t>(d->TotalIdxCount) * sizeof(ImDrawIdx);
    }
    std::size_t draws() const {
        const ImDrawData* d = ImGui::GetDrawData();
        std::size_t n = 0;
        for (int i = 0; i < d->CmdListsCount; ++i) n += static_cast<std::size_t>(d->CmdLists[i]->CmdBuffer.Size);
        return n;
    }
};

// ---- the benchmarks -----------------------------------------------------------

enum class Workload { idle, one_label, animate_10pct, animate_all, resize, full_build };
const char* const workload_names[] = {"idle", "one_label", "animate_10pct", "animate_all", "resize", "full_build"};

// The change a workload makes before each frame, on either side.
template <typename Side>
void change(Side& side, Workload w, long k) {
    switch (w) {
        case Workload::idle: break;
        case Workload::one_label: side.set_label(k); break;
        case Workload::animate_10pct: side.move_sliders(10); break;
        case Workload::animate_all: side.move_sliders(1); break;
        case Workload::resize: side.toggle_width(); break;
        case Workload::full_build: break;
    }
}

void lucid_frame(benchmark::State& state, Workload w) {
    LucidSide side;
    long k = 0;
    if (w == Workload::full_build) {
        for (auto _ : state) {
            state.PauseTiming();
            side.ui = std::make_unique<UiScene>();  // the widgets are made (and the last UI freed) untimed
            state.ResumeTiming();
            must(side.ui->frame());
        }
    } else {
        for (auto _ : state) {
            change(side, w, k++);
            must(side.ui->frame());
        }
        side.ui->render();  // catch up with what the loop left to upload
        change(side, w, k++);
        must(side.ui->frame());
    }
    // The bytes of one such frame; idle draws nothing at all (frame() said
    // nothing changed, so an application would not call the renderer).
    // What the last frame did: the work behind its time.
    const ui::FrameStats& done = side.ui->ctx.ui().stats();
    state.counters["layouts"] = static_cast<double>(done.layout_calls);
    state.counters["text_layouts"] = static_cast<double>(done.text_layouts);
    state.counters["paints"] = static_cast<double>(done.paint_calls);
    state.counters["translated"] = static_cast<double>(done.translated);
    const bool drew = w != Workload::idle;
    state.counters["bytes"] = drew ? static_cast<double>(side.ui->render()) : 0.0;
    state.counters["draws"] = drew ? static_cast<double>(shared().gl->renderer.last_frame().draw_calls) : 0.0;
}

void imgui_frame(benchmark::State& state, Workload w) {
    auto side = std::make_unique<ImGuiSide>();
    side->frame();
    long k = 0;
    if (w == Workload::full_build) {
        for (auto _ : state) {
            state.PauseTiming();
            side = std::make_unique<ImGuiSide>();
            state.ResumeTiming();
            side->frame();
        }
    } else {
        for (auto _ : state) {
            change(*side, w, k++);
            side->frame();
        }
    }
    state.counters["bytes"] = static_cast<double>(side->bytes());
    state.counters["draws"] = static_cast<double>(side->draws());
}

// ---- GPU: one animate_all frame into a 1920x1080 target ------------------------

RenderTarget& screen() {
    static RenderTarget target = [] {
        auto t = RenderTarget::create(viewport_w, viewport_h, BlendSpace::perceptual);
        if (!t) fail(t.error().message);
        return std::move(t).value();
    }();
    return target;
}

// Seconds from the start of draw() until the GL has finished it, after
// finishing everything before it. On llvmpipe this is the software
// rasterizer's work; its GL_TIME_ELAPSED queries are not reliable (they
// gave ImGui's frame 0.6 ms, a hundredth of its rasterization).
template <typename Draw>
double gpu_seconds(Draw&& draw) {
    screen().bind();
    screen().clear({20, 24, 30, 255});
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    draw();
    glFinish();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void lucid_gpu(benchmark::State& state) {
    LucidSide side;
    for (auto _ : state) {
        change(side, Workload::animate_all, 0);
        must(side.ui->frame());
        state.SetIterationTime(gpu_seconds([&] {
            if (auto ok = shared().gl->renderer.render(side.ui->list, shared().gl->glyphs, {viewport_w, viewport_h}); !ok) {
                fail(ok.error().message);
            }
        }));
    }
}

void imgui_gpu(benchmark::State& state) {
    ImGuiSide side;
    side.full_screen = true;
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) fail("ImGui's OpenGL3 backend did not initialize");
    for (auto _ : state) {
        change(side, Workload::animate_all, 0);
        ImGui_ImplOpenGL3_NewFrame();
        side.frame();
        state.SetIterationTime(gpu_seconds([&] { ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData()); }));
    }
    ImGui_ImplOpenGL3_Shutdown();
}

// ---- the summary lines --------------------------------------------------------

// Keeps the medians of every benchmark for the vs-imgui lines, and shows the
// usual console report.
class MedianCollector : public benchmark::ConsoleReporter {
public:
    struct Median {
        double us = 0;  // CPU time, or the manual (GPU) time
        std::map<std::string, double> counters;
    };
    std::map<std::string, Median> medians;  // by benchmark name without the aggregate

    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.aggregate_name != "median") continue;
            Median m;
            const bool manual = run.run_name.str().find("gpu") != std::string::npos;
            const double t = manual ? run.GetAdjustedRealTime() : run.GetAdjustedCPUTime();
            m.us = t * to_us(run.time_unit);
            for (const auto& [name, counter] : run.counters) m.counters[name] = counter.value;
            medians[run.run_name.str()] = m;
        }
        ConsoleReporter::ReportRuns(runs);
    }

private:
    static double to_us(benchmark::TimeUnit unit) {
        switch (unit) {
            case benchmark::kNanosecond: return 1e-3;
            case benchmark::kMicrosecond: return 1.0;
            case benchmark::kMillisecond: return 1e3;
            case benchmark::kSecond: return 1e6;
        }
        return 1.0;
    }
};

double ratio(double a, double b) { return b > 0 ? a / b : (a > 0 ? INFINITY : 0.0); }

void print_summary(const MedianCollector& c) {
    std::printf("\n");
    for (const char* w : workload_names) {
        const auto lucid = c.medians.find(std::string("lucid/") + w), imgui = c.medians.find(std::string("imgui/") + w);
        if (lucid == c.medians.end() || imgui == c.medians.end()) continue;
        auto counter = [](const MedianCollector::Median& m, const char* name) {
            auto it = m.counters.find(name);
            return it == m.counters.end() ? 0.0 : it->second;
        };
        const double lb = counter(lucid->second, "bytes"), ib = counter(imgui->second, "bytes");
        std::printf("vs-imgui %s lucid_us=%.3f imgui_us=%.3f cpu_ratio=%.4f lucid_bytes=%.0f imgui_bytes=%.0f "
                    "bytes_ratio=%.4f lucid_draws=%.0f imgui_draws=%.0f\n",
                    w, lucid->second.us, imgui->second.us, ratio(lucid->second.us, imgui->second.us), lb, ib, ratio(lb, ib),
                    counter(lucid->second, "draws"), counter(imgui->second, "draws"));
    }
    // Their names carry the iteration count: "lucid/gpu/animate_all/iterations:5/manual_time".
    auto gpu = [&](const std::string& side) -> const MedianCollector::Median* {
        auto it = c.medians.lower_bound(side + "/gpu/animate_all");
        return it != c.medians.end() && it->first.rfind(side + "/gpu/animate_all", 0) == 0 ? &it->second : nullptr;
    };
    if (const auto *lg = gpu("lucid"), *ig = gpu("imgui"); lg && ig) {
        std::printf("vs-imgui gpu animate_all lucid_us=%.1f imgui_us=%.1f gpu_ratio=%.4f\n", lg->us, ig->us, ratio(lg->us, ig->us));
    }
}

}  // namespace

int main(int argc, char** argv) {
    // Defaults a plain run needs; flags given on the command line come later and win.
    std::vector<char*> args{argv[0]};
    std::string reps = "--benchmark_repetitions=5", interleave = "--benchmark_enable_random_interleaving=true",
                aggregates = "--benchmark_report_aggregates_only=true";
    args.push_back(reps.data());
    args.push_back(interleave.data());
    args.push_back(aggregates.data());
    for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
    int count = static_cast<int>(args.size());

    shared();  // GL and fonts before anything is registered
    for (int i = 0; i < 6; ++i) {
        const auto w = static_cast<Workload>(i);
        const auto unit = w == Workload::idle ? benchmark::kNanosecond : benchmark::kMicrosecond;
        benchmark::RegisterBenchmark((std::string("lucid/") + workload_names[i]).c_str(),
                                     [w](benchmark::State& s) { lucid_frame(s, w); })
            ->Unit(unit);
        benchmark::RegisterBenchmark((std::string("imgui/") + workload_names[i]).c_str(),
                                     [w](benchmark::State& s) { imgui_frame(s, w); })
            ->Unit(benchmark::kMicrosecond);
    }
    benchmark::RegisterBenchmark("lucid/gpu/animate_all", lucid_gpu)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
    benchmark::RegisterBenchmark("imgui/gpu/animate_all", imgui_gpu)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

    benchmark::Initialize(&count, args.data());
    if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
    MedianCollector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    print_summary(collector);
    benchmark::Shutdown();
    return 0;
}
