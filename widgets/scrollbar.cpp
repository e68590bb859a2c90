#include <lucid/widgets/scrollbar.hpp>

#include <algorithm>
#include <cmath>

namespace lucid::widgets {
namespace {

// The thumb sits this far inside the track on every side.
float thumb_inset(const ui::Theme& t) { return std::min(t.border_width * 2, t.scrollbar_width / 4); }

}  // namespace

double snap_to_device_pixels(double offset, float scale) {
    return scale > 0 ? std::round(offset * scale) / scale : offset;
}

Scrollbar::Scrollbar(Context& ctx, ui::NodeId parent, Axis axis) : Widget(ctx, parent), axis_(axis) {
    (void)tree().set_shrink(node(), 0);  // its thickness is fixed
    thumb_ = add_node(node());
    ctx.observe_layout(this);
    apply_style();
}

double Scrollbar::max_position() const { return std::max(0.0, content_ - viewport_); }

Status Scrollbar::set_range(double content, double viewport) {
    if (!std::isfinite(content) || !std::isfinite(viewport) || content < 0 || viewport < 0) {
        return make_error(ErrorCode::invalid_argument,
                          "Scrollbar::set_range: content and viewport must be finite and not negative");
    }
    content_ = content;
    viewport_ = viewport;
    position_ = std::clamp(position_, 0.0, max_position());
    place_thumb();
    return Ok{};
}

Status Scrollbar::set_position(double position) {
    if (!std::isfinite(position)) {
        return make_error(ErrorCode::invalid_argument, "Scrollbar::set_position: the position must be finite");
    }
    position_ = std::clamp(position, 0.0, max_position());
    place_thumb();
    return Ok{};
}

float Scrollbar::track_length() const {
    const ui::Node* n = tree().get(node());
    if (!n) return 0;
    return axis_ == Axis::vertical ? n->rect.height : n->rect.width;
}

float Scrollbar::thumb_length() const {
    const float track = track_length();
    if (content_ <= viewport_ || content_ <= 0) return track;
    const float shortest = std::min(track, 2 * theme().scrollbar_width);  // stays grabbable
    return std::clamp(static_cast<float>(track * viewport_ / content_), shortest, track);
}

float Scrollbar::thumb_offset() const {
    const double max = max_position();
    if (max <= 0) return 0;
    return static_cast<float>((track_length() - thumb_length()) * position_ / max);
}

void Scrollbar::place_thumb() {
    const float length = std::max(0.0f, thumb_length() - 2 * thumb_inset(theme()));
    const float offset = thumb_offset();
    if (axis_ == Axis::vertical) {
        (void)tree().set_height(thumb_, ui::Size::px(length));
        (void)tree().set_scroll(node(), 0, -offset);
    } else {
        (void)tree().set_width(thumb_, ui::Size::px(length));
        (void)tree().set_scroll(node(), -offset, 0);
    }
}

void Scrollbar::after_layout() { place_thumb(); }

void Scrollbar::apply_style() {
    using R = ui::ColorRole;
    const ui::Theme& t = theme();
    const float inset = thumb_inset(t);
    const float thumb_thickness = std::max(0.0f, t.scrollbar_width - 2 * inset);
    if (axis_ == Axis::vertical) {
        (void)tree().set_width(node(), ui::Size::px(t.scrollbar_width));
        (void)tree().set_width(thumb_, ui::Size::px(thumb_thickness));
    } else {
        (void)tree().set_height(node(), ui::Size::px(t.scrollbar_width));
        (void)tree().set_height(thumb_, ui::Size::px(thumb_thickness));
    }
    (void)tree().set_anchor(thumb_, ui::Anchor::top_left, inset, inset);
    (void)tree().set_fill(node(), color(R::field));
    (void)tree().set_radii(node(), CornerRadii::all(t.scrollbar_width / 2));
    const bool lit = enabled() && (hovered() || dragging_);
    (void)tree().set_fill(thumb_, color(lit ? R::scrollbar_hover : R::scrollbar));
    (void)tree().set_radii(thumb_, CornerRadii::all(thumb_thickness / 2));
    place_thumb();
}

void Scrollbar::user_scroll(double position) {
    position = std::clamp(position, 0.0, max_position());
    if (position == position_) return;
    position_ = position;
    place_thumb();
    if (on_scroll) on_scroll(position_);
}

bool Scrollbar::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (e.button != ui::PointerButton::left) return false;
    if (!e.pressed) {
        if (dragging_) {
            dragging_ = false;
            apply_style();
        }
        return true;
    }
    if (!enabled()) return false;
    const ui::Node* n = tree().get(node());
    if (!n) return false;
    const double p = along(e.x, e.y) - (axis_ == Axis::vertical ? n->abs_y : n->abs_x);
    const double offset = thumb_offset(), length = thumb_length();
    if (p >= offset && p < offset + length) {
        dragging_ = true;
        drag_pointer_ = along(e.x, e.y);
        drag_position_ = position_;
        apply_style();
    } else {
        user_scroll(position_ + (p < offset ? -viewport_ : viewport_));  // page toward the press
    }
    return true;
}

void Scrollbar::on_pointer_move(const ui::PointerMove& e) {
    if (!dragging_) return;
    const double free = track_length() - thumb_length();
    if (free <= 0) return;
    user_scroll(drag_position_ + (along(e.x, e.y) - drag_pointer_) * max_position() / free);
}

}  // namespace lucid::widgets
