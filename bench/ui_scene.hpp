// The tool-sized UI that bench_ui and bench_vs_imgui both build: 1,000
// widgets (labels, buttons, checkboxes, sliders and text fields) in 40
// panels 300 px wide, wrapped in rows over a 1920x1080 viewport, about
// 20,000 glyphs. The texts and counts live here so that Lucid's UI and the
// Dear ImGui one of bench_vs_imgui are the same UI.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/widgets/context.hpp>

namespace lucid::widgets {
class Label;
class Slider;
}  // namespace lucid::widgets

namespace lucid::bench {

inline constexpr int viewport_w = 1920, viewport_h = 1080;
inline constexpr int panel_count = 40;
inline constexpr float panel_width = 300;
// Per panel: a title label, 10 labels, 4 buttons, 4 checkboxes, 3 sliders
// and 3 text fields: 25 widgets, 1,000 in all.
inline constexpr int labels_per_panel = 10, buttons_per_panel = 4, checks_per_panel = 4, sliders_per_panel = 3,
                     fields_per_panel = 3;
inline constexpr int widgets_per_panel =
    1 + labels_per_panel + buttons_per_panel + checks_per_panel + sliders_per_panel + fields_per_panel;

extern const char* const label_texts[labels_per_panel];
extern const char* const button_texts[buttons_per_panel];
extern const char* const check_texts[checks_per_panel];
extern const char* const field_texts[fields_per_panel];
std::string panel_title(int panel);                    // "Panel 7 settings"
double initial_slider_value(int slider_in_panel);      // 0.25, 0.5, 0.75
inline constexpr int slider_decimals = 2;

// Setup failures end the benchmark with the message (exit status 1).
[[noreturn]] void fail(const std::string& message);

// GL, fonts and a small render target, made once per process.
struct Shared {
    std::unique_ptr<HeadlessSession> gl;
    std::optional<RenderTarget> target;
    std::unique_ptr<Font> sans, mono;
    std::optional<FontFallback> ui_fonts, code_fonts;
    std::string sans_path;
};
// The target is small: the bytes the renderer uploads do not depend on its
// size, and llvmpipe rasterizing 1920x1080 per iteration would make the
// benchmarks minutes long for nothing.
inline constexpr int target_w = 320, target_h = 180;
Shared& shared();

// The 1,000-widget UI in its own Context and DrawList.
struct UiScene {
    ui::MemoryPlatform platform;
    widgets::Context ctx;
    DrawList list;
    std::vector<ui::NodeId> panels;
    std::vector<widgets::Label*> labels;
    std::vector<widgets::Slider*> sliders;
    int widgets = 0;

    // Theme::dark(), or another theme (the exact mode's measurement sets its font roles' quality).
    explicit UiScene(const ui::Theme& theme = ui::Theme::dark());
    Result<bool> frame();       // Context::frame with the glyph cache's frame begun
    std::size_t render();       // draws the list into the shared target; the bytes uploaded
    std::size_t nodes();
    std::size_t glyphs() const;
};

void must(const Result<bool>& r);

}  // namespace lucid::bench
