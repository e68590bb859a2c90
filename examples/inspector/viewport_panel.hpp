// The 3D viewport's box in the UI: transparent (the inspector draws the
// scene into its rectangle before Lucid's one draw call), and the handler of
// the camera input over it. Left drag orbits, Shift+left or middle drag
// pans, the wheel zooms; with focus, arrows orbit, Shift+arrows pan,
// PageUp/PageDown zoom and F frames the selection. A left click that did not drag asks for
// a pick at that point. Every change sets `changed`: the inspector redraws
// the scene only then.
#pragma once

#include <functional>
#include <optional>

#include "examples/scene_host/orbit_camera.hpp"
#include <lucid/widgets/widget.hpp>

namespace lucid::inspector {

struct ViewportInput {
    scene::OrbitCamera camera;
    bool changed = true;                       // redraw the scene at the next frame
    std::optional<std::pair<float, float>> pick;  // a click, absolute logical coordinates
};

class ViewportPanel : public widgets::Widget {
public:
    ViewportPanel(widgets::Context& ctx, ui::NodeId parent, ViewportInput& input);

    std::function<void()> on_frame_selected;  // F

    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    void on_pointer_move(const ui::PointerMove& e) override;
    bool on_scroll(const ui::Scroll& e) override;
    bool on_key(const ui::KeyEvent& e) override;
    bool focusable() const override { return true; }

private:
    void orbit(double dyaw, double dpitch);
    void pan(double dx, double dy);  // in viewport heights
    void zoom(double steps);

    ViewportInput& input_;
    enum class Drag : std::uint8_t { none, orbit, pan } drag_ = Drag::none;
    float last_x_ = 0, last_y_ = 0, press_x_ = 0, press_y_ = 0;
    bool moved_ = false;
};

}  // namespace lucid::inspector
