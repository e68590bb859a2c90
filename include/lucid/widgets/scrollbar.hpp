// Scrollbar: a track with a draggable thumb, for ScrollArea and ListView.
// The owner says how long the content and the visible part are
// (set_range) and where the view is (set_position); the user drags the
// thumb (pointer capture) or presses the track to page by one viewport, and
// on_scroll reports the new position. The thumb's length is the visible
// share of the track; its place along the track is the track node's own
// scroll offset, so moving it is paint-only (no layout).
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <functional>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

enum class Axis : std::uint8_t { vertical, horizontal };

// A position rounded to whole device pixels (content scale `scale`): content
// scrolled or placed by whole pixels keeps its text and edges crisp.
LUCID_API double snap_to_device_pixels(double offset, float scale);

class LUCID_API Scrollbar : public Widget {
public:
    // The bar is theme().scrollbar_width thick; its parent decides its length
    // (stretch it along the side it scrolls).
    Scrollbar(Context& ctx, ui::NodeId parent, Axis axis);

    // content and viewport: finite and not negative (px). The position is
    // clamped into the new range.
    Status set_range(double content, double viewport);
    // Finite; clamped to [0, max_position()]. Does not call on_scroll.
    Status set_position(double position);

    double position() const { return position_; }
    double max_position() const;
    double content() const { return content_; }
    double viewport() const { return viewport_; }
    Axis axis() const { return axis_; }
    ui::NodeId thumb() const { return thumb_; }
    bool dragging() const { return dragging_; }

    std::function<void(double position)> on_scroll;  // the user moved it (drag, page)

    void apply_style() override;
    void after_layout() override;
    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    void on_pointer_move(const ui::PointerMove& e) override;

private:
    float track_length() const;    // along the axis, from the last layout
    float thumb_length() const;
    float thumb_offset() const;    // from the track's start
    void place_thumb();            // size (layout) and offset (paint only)
    double along(float x, float y) const { return axis_ == Axis::vertical ? y : x; }
    void user_scroll(double position);

    Axis axis_;
    ui::NodeId thumb_;
    double content_ = 0, viewport_ = 0, position_ = 0;
    bool dragging_ = false;
    double drag_pointer_ = 0, drag_position_ = 0;  // where the drag began
};

}  // namespace lucid::widgets
