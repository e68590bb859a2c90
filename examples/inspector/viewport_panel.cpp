#include "examples/inspector/viewport_panel.hpp"

#include <algorithm>
#include <cmath>

namespace lucid::inspector {
namespace {

constexpr double radians_per_unit = 0.01;     // orbit per logical unit dragged
constexpr double key_orbit = 0.1;             // radians per arrow press
constexpr double zoom_per_step = 0.85;        // distance factor per wheel step
constexpr float click_slop = 3;               // logical units a click may wander
constexpr double max_pitch = 1.5690;          // just inside the camera's +-89.9 degrees

}  // namespace

ViewportPanel::ViewportPanel(widgets::Context& ctx, ui::NodeId parent, ViewportInput& input)
    : Widget(ctx, parent), input_(input) {}

void ViewportPanel::orbit(double dyaw, double dpitch) {
    input_.camera.yaw += dyaw;
    input_.camera.pitch = std::clamp(input_.camera.pitch + dpitch, -max_pitch, max_pitch);
    input_.changed = true;
}

void ViewportPanel::pan(double dx, double dy) {
    const glm::dmat4 view = input_.camera.view();
    const glm::dvec3 right(view[0][0], view[1][0], view[2][0]);
    const glm::dvec3 up(view[0][1], view[1][1], view[2][1]);
    // One viewport height covers 2 * distance * tan(fov / 2) at the target.
    const double span = 2.0 * input_.camera.distance * std::tan(input_.camera.fov_y * 0.5);
    input_.camera.target += (-dx * right + dy * up) * span;
    input_.changed = true;
}

void ViewportPanel::zoom(double steps) {
    input_.camera.distance = std::max(1e-6, input_.camera.distance * std::pow(zoom_per_step, steps));
    input_.changed = true;
}

bool ViewportPanel::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (e.pressed) {
        if (e.button == ui::PointerButton::middle || (e.button == ui::PointerButton::left && (e.mods & ui::mod_shift)))
            drag_ = Drag::pan;
        else if (e.button == ui::PointerButton::left)
            drag_ = Drag::orbit;
        else
            return false;
        last_x_ = press_x_ = e.x;
        last_y_ = press_y_ = e.y;
        moved_ = false;
        return true;
    }
    if (drag_ == Drag::orbit && !moved_ && e.button == ui::PointerButton::left) input_.pick = {{e.x, e.y}};
    drag_ = Drag::none;
    return true;
}

void ViewportPanel::on_pointer_move(const ui::PointerMove& e) {
    if (drag_ == Drag::none) return;
    if (std::abs(e.x - press_x_) > click_slop || std::abs(e.y - press_y_) > click_slop) moved_ = true;
    if (!moved_) return;
    const double dx = e.x - last_x_, dy = e.y - last_y_;
    last_x_ = e.x;
    last_y_ = e.y;
    if (drag_ == Drag::orbit) {
        orbit(-dx * radians_per_unit, dy * radians_per_unit);
    } else {
        const auto r = tree().rect(node());
        const double h = r ? std::max(1.0f, r->height) : 1.0;
        pan(dx / h, dy / h);
    }
}

bool ViewportPanel::on_scroll(const ui::Scroll& e) {
    if (e.dy == 0) return false;
    zoom(e.dy);
    return true;
}

bool ViewportPanel::on_key(const ui::KeyEvent& e) {
    if (!e.pressed) return false;
    const bool shift = e.mods & ui::mod_shift;
    switch (e.key) {
        case ui::Key::left: shift ? pan(-0.1, 0) : orbit(key_orbit, 0); return true;
        case ui::Key::right: shift ? pan(0.1, 0) : orbit(-key_orbit, 0); return true;
        case ui::Key::up: shift ? pan(0, -0.1) : orbit(0, key_orbit); return true;
        case ui::Key::down: shift ? pan(0, 0.1) : orbit(0, -key_orbit); return true;
        case ui::Key::page_up: zoom(1); return true;
        case ui::Key::page_down: zoom(-1); return true;
        case ui::Key::f:
            if (on_frame_selected) on_frame_selected();
            return true;
        default: return false;
    }
}

}  // namespace lucid::inspector
