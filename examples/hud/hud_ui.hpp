// The game HUD lucid-hud draws over its 3D frame, all Lucid widgets in one
// Context (the overlay theme): health and stamina bars, a compass strip,
// objective text and subtitles with an outline and a soft shadow, a kill
// feed, frame-time and FPS counters that change every frame, nameplates
// anchored to the scene's named nodes, and a translucent pause/inventory
// panel (Esc or the gamepad's Start) navigable by keyboard and gamepad.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <lucid/ui/event.hpp>
#include <lucid/widgets/context.hpp>
#include <lucid/widgets/world_anchor.hpp>

namespace lucid::scene {
struct SceneDescription;
}

namespace lucid::hud {

// What one frame of the game tells its HUD.
struct HudFrame {
    double time = 0;           // game time, seconds
    double frame_ms = 0;       // the previous frame's CPU time
    double heading = 0;        // camera yaw, radians (0 = north)
    glm::dmat4 view_projection{1.0};
    double width = 0, height = 0;  // the 3D view, logical px
};

class HudUi {
public:
    // Builds the HUD in `ctx`, with a nameplate for each named node of `scene`.
    static Result<std::unique_ptr<HudUi>> create(widgets::Context& ctx, const scene::SceneDescription& scene);
    ~HudUi();

    // The gamepad's Start toggles the pause panel (no widget takes Start);
    // true: it was that. Esc toggles it too, as a Context shortcut.
    bool handle(const ui::Event& event);
    void toggle_pause();
    Status update(const HudFrame& frame);  // before Context::frame

    bool paused() const;
    bool quit_requested() const;
    std::size_t nameplate_count() const;
    widgets::WorldAnchors& anchors();

private:
    explicit HudUi(widgets::Context& ctx);
    Status build(const scene::SceneDescription& scene);
    void set_paused(bool paused);
    struct Parts;
    widgets::Context& ctx_;
    std::unique_ptr<Parts> parts_;
};

// The compass strip's text for a heading: the eight winds and the degrees
// between them, centred on `heading` (radians, 0 = N, clockwise).
std::string compass_text(double heading);

}  // namespace lucid::hud
