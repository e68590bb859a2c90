// Popup: the box that combo box lists and menus open. It is a child of the
// context's root on the popup layer, so no ancestor clips or sizes it and it
// draws (and is hit) above everything else. While open it is registered with
// the InputRouter: a press outside it or an unhandled Escape dismisses it
// (dismissed() tells the subclass). It opens below an anchor node, flipping
// above it (and shifting left) when the viewport has no room, and takes focus
// while open so that keys reach it; closing gives focus back to whoever had
// it before. Subclasses build their content under node() and handle its
// events.
#pragma once

#include <lucid/export.hpp>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API Popup : public Widget {
public:
    explicit Popup(Context& ctx);

    // Shows the popup under `anchor`'s box as drawn in the last frame.
    void open_below(ui::NodeId anchor);
    void close();  // hides it; no dismissed()
    bool is_open() const { return open_; }

    bool focusable() const override { return open_ && enabled(); }
    void on_dismiss() override;
    void after_layout() override;
    void apply_style() override;

protected:
    virtual void dismissed() {}  // closed by the router (a press outside, Escape)

private:
    void hide();
    void place();  // below the anchor, or above it, inside the viewport

    ui::NodeId return_focus_{};
    float anchor_x_ = 0, anchor_top_ = 0, anchor_bottom_ = 0;  // relative to the root
    bool open_ = false;
};

}  // namespace lucid::widgets
