// The node structure, and why:
//   node()         column: the body over the horizontal bar's row
//     body_        row: the viewport beside the vertical bar
//       viewport_  clips; its scroll offset moves everything below
//         holder_  row whose height is unbounded when scrolling vertically
//           content_  column whose width is unbounded when scrolling horizontally
//       vbar_
//     bottom_row_  hbar_ and the corner square beside it
// Layout bounds a child's cross size by its parent's, so one nesting level
// frees one axis: the viewport (a column) lets holder_ keep its natural
// height, and holder_ (a row) lets content_ keep its natural width. Shrink 0
// keeps the natural size where that axis scrolls; grow 1 and stretch make
// small content fill the viewport.
#include <lucid/widgets/scroll_area.hpp>

#include <algorithm>
#include <cmath>

#include <lucid/ui/hit_test.hpp>

namespace lucid::widgets {
namespace {

// Overflow below half a pixel is rounding, not something to scroll to.
constexpr float overflow_tolerance = 0.5f;

}  // namespace

ScrollArea::ScrollArea(Context& ctx, ui::NodeId parent, ScrollAxes axes)
    : Widget(ctx, parent),
      axes_(axes),
      body_(add_node(node())),
      viewport_(add_node(body_)),
      holder_(add_node(viewport_)),
      content_(add_node(holder_)),
      bottom_row_(add_node(node())),
      vbar_(ctx, body_, Axis::vertical),
      hbar_(ctx, bottom_row_, Axis::horizontal) {
    corner_ = add_node(bottom_row_);
    ui::NodeTree& t = tree();
    (void)t.set_direction(node(), ui::Direction::column);
    (void)t.set_cross_align(node(), ui::CrossAlign::stretch);
    (void)t.set_grow(body_, 1);
    (void)t.set_cross_align(body_, ui::CrossAlign::stretch);
    (void)t.set_grow(viewport_, 1);
    (void)t.set_direction(viewport_, ui::Direction::column);
    (void)t.set_cross_align(viewport_, ui::CrossAlign::stretch);
    (void)t.set_clip_children(viewport_, true);
    (void)t.set_grow(holder_, 1);
    (void)t.set_shrink(holder_, scrolls_y() ? 0 : 1);
    (void)t.set_cross_align(holder_, ui::CrossAlign::stretch);
    (void)t.set_grow(content_, 1);
    (void)t.set_shrink(content_, scrolls_x() ? 0 : 1);
    (void)t.set_direction(content_, ui::Direction::column);
    (void)t.set_cross_align(content_, ui::CrossAlign::stretch);  // rows span the width
    (void)t.set_shrink(bottom_row_, 0);
    (void)t.set_cross_align(bottom_row_, ui::CrossAlign::stretch);
    (void)t.set_grow(hbar_.node(), 1);
    (void)t.set_shrink(corner_, 0);
    // Hidden until the content overflows.
    (void)vbar_.set_visible(false);
    (void)t.set_visible(bottom_row_, false);
    (void)t.set_visible(corner_, false);
    vbar_.on_scroll = [this](double y) { apply_offset(x_, static_cast<float>(y)); };
    hbar_.on_scroll = [this](double x) { apply_offset(static_cast<float>(x), y_); };
    ctx.observe_layout(this);
    apply_style();
}

void ScrollArea::apply_style() {
    vbar_.set_enabled(enabled());  // a disabled area scrolls by no means
    hbar_.set_enabled(enabled());
    const float w = theme().scrollbar_width;
    (void)tree().set_width(corner_, ui::Size::px(w));
    (void)tree().set_height(corner_, ui::Size::px(w));
    (void)tree().set_fill(corner_, color(ui::ColorRole::field));
}

Status ScrollArea::set_wheel_step(float px) {
    if (!std::isfinite(px) || px <= 0) {
        return make_error(ErrorCode::invalid_argument, "ScrollArea::set_wheel_step: the step must be finite and positive");
    }
    wheel_step_ = px;
    return Ok{};
}

float ScrollArea::wheel_step() const { return wheel_step_ > 0 ? wheel_step_ : 2 * theme().control_height; }

void ScrollArea::after_layout() {
    const ui::Node* vp = tree().get(viewport_);
    const ui::Node* ct = tree().get(content_);
    if (!vp || !ct) return;
    const float over_x = ct->rect.width - vp->rect.width, over_y = ct->rect.height - vp->rect.height;
    // Showing a bar narrows the viewport, which only makes the content
    // longer along the other axis: the choice below settles, never flips back.
    const bool need_y = scrolls_y() && over_y > overflow_tolerance;
    const bool need_x = scrolls_x() && over_x > overflow_tolerance;
    max_x_ = need_x ? over_x : 0;
    max_y_ = need_y ? over_y : 0;
    laid_out_ = true;
    (void)vbar_.set_visible(need_y);
    (void)tree().set_visible(bottom_row_, need_x);
    (void)tree().set_visible(corner_, need_x && need_y);
    (void)vbar_.set_range(ct->rect.height, vp->rect.height);
    (void)hbar_.set_range(ct->rect.width, vp->rect.width);
    const ui::NodeId pending = pending_reveal_;
    pending_reveal_ = {};
    if (!tree().valid(pending) || !reveal(pending)) apply_offset(x_, y_);
}

void ScrollArea::apply_offset(float x, float y) {
    if (laid_out_) {
        x = std::clamp(x, 0.0f, max_x_);
        y = std::clamp(y, 0.0f, max_y_);
    }
    x = static_cast<float>(snap_to_device_pixels(x, context().content_scale()));
    y = static_cast<float>(snap_to_device_pixels(y, context().content_scale()));
    const bool changed = x != x_ || y != y_;
    x_ = x;
    y_ = y;
    (void)tree().set_scroll(viewport_, scrolls_x() ? x : 0, scrolls_y() ? y : 0);
    (void)vbar_.set_position(y);
    (void)hbar_.set_position(x);
    if (changed && on_scroll_change) on_scroll_change(x_, y_);
}

Status ScrollArea::scroll_to(float x, float y) {
    if (!std::isfinite(x) || !std::isfinite(y)) {
        return make_error(ErrorCode::invalid_argument, "ScrollArea::scroll_to: offsets must be finite");
    }
    apply_offset(x, y);
    return Ok{};
}

Status ScrollArea::scroll_by(float dx, float dy) {
    if (!std::isfinite(dx) || !std::isfinite(dy)) {
        return make_error(ErrorCode::invalid_argument, "ScrollArea::scroll_by: offsets must be finite");
    }
    apply_offset(x_ + dx, y_ + dy);
    return Ok{};
}

Status ScrollArea::scroll_into_view(ui::NodeId node) {
    if (!tree().valid(node) || node == content_ || !ui::is_in_subtree(tree(), node, content_)) {
        return make_error(ErrorCode::invalid_argument,
                          "ScrollArea::scroll_into_view: the node is not inside the area's content");
    }
    if (!laid_out_ || tree().needs_layout()) {
        pending_reveal_ = node;  // its place is known after the next layout
        return Ok{};
    }
    reveal(node);
    return Ok{};
}

bool ScrollArea::reveal(ui::NodeId node) {
    if (!ui::is_in_subtree(tree(), node, content_)) return false;
    const ui::Node* n = tree().get(node);
    const ui::Node* vp = tree().get(viewport_);
    double left = 0, top = 0;
    for (ui::NodeId at = node; at != content_;) {
        const ui::Node* a = tree().get(at);
        left += a->rect.x;
        top += a->rect.y;
        at = *tree().parent(at);
    }
    auto fit = [](double offset, double start, double length, double view) {
        if (start + length > offset + view) offset = start + length - view;
        if (start < offset) offset = start;
        return offset;
    };
    apply_offset(static_cast<float>(fit(x_, left, n->rect.width, vp->rect.width)),
                 static_cast<float>(fit(y_, top, n->rect.height, vp->rect.height)));
    return true;
}

bool ScrollArea::on_scroll(const ui::Scroll& e) {
    if (!enabled()) return false;
    const float step = wheel_step();
    float dx = -e.dx * step, dy = -e.dy * step;
    if (!scrolls_y()) {  // a plain wheel scrolls the only axis there is
        dx += dy;
        dy = 0;
    }
    const float x = x_, y = y_;
    apply_offset(x_ + dx, y_ + dy);
    return x_ != x || y_ != y;  // at the end: let an outer area scroll
}

}  // namespace lucid::widgets
