// lucid-inspector: a glTF inspector and light editor (docs/INSPECTOR.md). In a window when a display exists, otherwise (or with
// --headless) rendered offscreen; `--help` lists the options.
#include <cstdio>
#include <filesystem>

#include "examples/inspector/headless_run.hpp"
#include "examples/inspector/inspector_options.hpp"
#include "examples/inspector/window_run.hpp"

using namespace lucid;
using namespace lucid::inspector;

namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "lucid-inspector: %s\n", message.c_str());
    return 1;
}

// Next to the executable, as lucid-showcase does.
std::string default_png_path() {
    std::error_code ec;
    const auto exe = std::filesystem::canonical("/proc/self/exe", ec);
    return ((ec ? std::filesystem::current_path() : exe.parent_path()) / "inspector.png").string();
}

void report(const RunSummary& s) {
    std::printf("frames: %llu, drawn: %llu, scene drawn: %llu\n", static_cast<unsigned long long>(s.frames),
                static_cast<unsigned long long>(s.frames_drawn), static_cast<unsigned long long>(s.scene_frames_drawn));
    std::printf("last drawn frame: %dx%d px, %zu instances, %u draw call%s, %zu bytes uploaded\n", s.width_px,
                s.height_px, s.last_drawn.instances, s.last_drawn.draw_calls, s.last_drawn.draw_calls == 1 ? "" : "s",
                s.last_drawn.bytes_uploaded());
}

}  // namespace

int main(int argc, char** argv) {
    auto options = parse_inspector_options(std::vector<std::string>(argv + 1, argv + argc));
    if (!options) return fail(options.error().message);
    if (options->help) {
        std::fputs(inspector_usage, stdout);
        return 0;
    }
    if (!options->headless) {
        if (auto windowed = run_window(*options)) {
            if (!*windowed) return fail(windowed->error().message);
            report(windowed->value());
            return 0;
        }
        std::printf("no display: rendering headlessly\n");
        if (options->screenshot.empty()) options->screenshot = default_png_path();
    }
    auto summary = run_headless(*options);
    if (!summary) return fail(summary.error().message);
    report(*summary);
    if (!summary->soak.empty()) std::printf("%s\n", summary->soak.c_str());
    return 0;
}
