// ScrollArea: a clipped viewport over a content node that may be larger,
// with wheel scrolling (Scroll events bubble to it from anything inside)
// and scrollbars that appear when the content overflows: drag a thumb
// (pointer capture) or press the track to page.
//
// Put children under content(). Give the area a size (fixed, percent, or
// grow in its parent): its fit size is its content's. Along an axis it
// scrolls, the content keeps its natural size (at least the viewport's);
// along one it does not, the content is fitted to the viewport (a vertical
// area wraps its text at the viewport's width).
//
// Ranges come from layout: until a frame has laid the area out, scroll_to()
// keeps the requested offset and applies (clamps) it after that layout. The
// offset is the viewport node's scroll (ui::NodeTree::set_scroll): scrolling
// repaints the content but lays nothing out.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <functional>

#include <lucid/widgets/scrollbar.hpp>
#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

enum class ScrollAxes : std::uint8_t { vertical, horizontal, both };

class LUCID_API ScrollArea : public Widget {
public:
    ScrollArea(Context& ctx, ui::NodeId parent, ScrollAxes axes = ScrollAxes::vertical);

    ui::NodeId content() const { return content_; }    // a column that stretches its children; add them here
    ui::NodeId viewport() const { return viewport_; }  // the clipping box
    ScrollAxes axes() const { return axes_; }

    // Offsets in px from the content's top-left; finite. Clamped to the
    // range once it is known (before the first layout it is kept as asked).
    Status scroll_to(float x, float y);
    Status scroll_by(float dx, float dy);
    // Scrolls as little as possible so that `node` (inside content()) is
    // fully visible (its top-left wins when it is larger than the viewport).
    // Deferred to the next layout when one is pending.
    Status scroll_into_view(ui::NodeId node);

    float scroll_x() const { return x_; }
    float scroll_y() const { return y_; }
    float max_scroll_x() const { return max_x_; }  // 0 until laid out
    float max_scroll_y() const { return max_y_; }
    bool ranges_known() const { return laid_out_; }

    Scrollbar& vertical_bar() { return vbar_; }
    Scrollbar& horizontal_bar() { return hbar_; }

    // Px per wheel step (a Scroll event's dy or dx of 1); finite, > 0.
    Status set_wheel_step(float px);
    float wheel_step() const;

    std::function<void(float x, float y)> on_scroll_change;  // any change of the offset

    void apply_style() override;
    void after_layout() override;
    bool on_scroll(const ui::Scroll& e) override;

private:
    bool scrolls_x() const { return axes_ != ScrollAxes::vertical; }
    bool scrolls_y() const { return axes_ != ScrollAxes::horizontal; }
    void apply_offset(float x, float y);  // clamps (when known), moves the viewport, syncs the bars
    bool reveal(ui::NodeId node);         // false when `node` is not inside content()

    ScrollAxes axes_;
    ui::NodeId body_, viewport_, holder_, content_;
    ui::NodeId bottom_row_, corner_;
    Scrollbar vbar_;
    Scrollbar hbar_;
    float x_ = 0, y_ = 0;
    float max_x_ = 0, max_y_ = 0;
    float wheel_step_ = 0;                // 0: from the theme
    bool laid_out_ = false;
    ui::NodeId pending_reveal_{};
};

}  // namespace lucid::widgets
