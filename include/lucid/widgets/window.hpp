// Window: a floating panel with a title bar, for tool palettes and HUD
// overlays. It is anchored at (x, y) inside its parent (give it the context's
// root, or any box that spans the area it may move in) and draws on the
// overlay layer, above the content and unclipped by it. Dragging the title
// bar moves it by exactly the pointer's motion (pointer capture); the grip at
// the bottom-right resizes it (not below min_width() x min_height()); the
// close button hides it and calls on_close. The background is the theme's
// panel colour, translucent in the overlay theme, over a soft shadow.
// Pressing anywhere on a window raises it above its sibling windows.
#pragma once

#include <lucid/export.hpp>

#include <functional>
#include <memory>
#include <string_view>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API Window : public Widget {
public:
    Window(Context& ctx, ui::NodeId parent, std::string_view title, float x, float y, float width = 320,
           float height = 240);
    ~Window() override;

    ui::NodeId content() const { return body_; }  // a padded column; add children here

    Status set_title(std::string_view title);
    Status move_to(float x, float y);            // finite
    Status resize(float width, float height);    // finite; clamped to the minimum size
    float x() const { return x_; }
    float y() const { return y_; }
    float width() const { return width_; }
    float height() const { return height_; }
    float min_width() const;
    float min_height() const;

    void close();  // hides it; calls on_close
    void show();
    bool is_open() const;
    void raise();  // last among its siblings: drawn and hit above them

    ui::NodeId title_bar() const;
    ui::NodeId close_button() const;
    ui::NodeId resize_grip() const;

    std::function<void()> on_close;

    void apply_style() override;
    bool on_pointer_button(const ui::PointerButtonEvent& e) override;

private:
    class TitleBar;
    class CloseButton;
    class Grip;

    std::unique_ptr<TitleBar> title_;
    std::unique_ptr<CloseButton> close_;
    ui::NodeId body_;
    std::unique_ptr<Grip> grip_;
    float x_, y_, width_, height_;
};

}  // namespace lucid::widgets
