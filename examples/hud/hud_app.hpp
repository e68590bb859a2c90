// One running lucid-hud, whatever it draws into: the scene (loaded by the
// glTF scene host and drawn by the game's own renderer), the camera flight,
// Lucid's fonts, widget Context and HUD. The headless and window runners
// (main.cpp) own one each and call frame() once per frame.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "examples/common/example_fonts.hpp"
#include "examples/hud/hud_options.hpp"
#include "examples/hud/hud_ui.hpp"
#include "examples/scene_host/scene.hpp"
#include "examples/scene_host/scene_renderer.hpp"
#include "examples/scene_host/scene_target.hpp"
#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/renderer.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/platform.hpp>

namespace lucid::hud {

// What the last frame cost and drew, for --stats.
struct HudFrameStats {
    FrameStats hud;              // Lucid's renderer
    int scene_draw_calls = 0;
};

class HudApp {
public:
    ~HudApp();
    // Loads the scene (options.scene, else the project's harbour) and uploads
    // it into the current GL 4.5 context. `platform`: the window's; null: in memory.
    static Result<std::unique_ptr<HudApp>> create(const HudOptions& options, ui::Platform* platform);

    // Input first reaches the HUD's own keys (pause), then the widgets.
    // true: the UI consumed it (the game does not act on it).
    bool handle(const ui::Event& event);

    // Draws the scene at game time `time` into `target` (colour and depth),
    // then the HUD over it in one Lucid draw call, its nameplates occluded
    // by the scene's depth. Headless, the HUD draws into the target's overlay
    // framebuffer; with `to_window` the scene's colour is first copied to the
    // window's framebuffer (0, of the target's size) and the HUD drawn there.
    Status frame(double time, double frame_ms, const scene::SceneTarget& target, bool to_window = false);

    widgets::Context& context() { return ctx_; }
    HudUi& ui() { return *ui_; }
    const scene::SceneDescription& scene() const { return scene_; }
    const HudFrameStats& last_frame() const { return stats_; }
    const GlyphAtlas& glyph_atlas() const { return glyphs_; }
    const GlyphCache& glyph_cache() const { return cache_; }
    // GPU time of the last frame's scene and HUD, ns (timer queries; waits
    // for the GPU, so for --stats and benchmarks, not every frame).
    std::pair<std::uint64_t, std::uint64_t> wait_for_gpu_times();
    // A game may hide its HUD (a photo mode); frame() then draws the scene alone.
    void set_hud_shown(bool shown) { hud_shown_ = shown; }
    // The camera's yaw offset the game adds to the flight (mouse orbit).
    void orbit(double dyaw) { yaw_offset_ += dyaw; }

private:
    HudApp(std::unique_ptr<examples::ExampleFonts> fonts, scene::SceneDescription scene,
           scene::SceneRenderer scene_renderer, Renderer renderer, ui::Platform* platform);

    std::unique_ptr<examples::ExampleFonts> fonts_;
    scene::SceneDescription scene_;
    scene::SceneRenderer scene_renderer_;
    Renderer renderer_;
    GlyphAtlas glyphs_;
    GlyphCache cache_{glyphs_};
    widgets::Context ctx_;
    std::unique_ptr<HudUi> ui_;
    DrawList list_;
    double yaw_offset_ = 0;
    bool hud_shown_ = true;
    std::uint32_t scene_query_ = 0;  // GL_TIME_ELAPSED around the scene's draw
    HudFrameStats stats_;
};

}  // namespace lucid::hud
