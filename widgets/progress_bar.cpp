#include <lucid/widgets/progress_bar.hpp>

#include <lucid/widgets/fixed_text_box.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace lucid::widgets {
namespace {

// A third of a control's height (8 px at the default 24).
float bar_height(const ui::Theme& th) { return std::max(1.0f, std::round(th.control_height / 3)); }

std::string percent_text(double value) { return std::to_string(static_cast<int>(std::lround(value * 100))) + " %"; }

}  // namespace

ProgressBar::ProgressBar(Context& ctx, ui::NodeId parent, double value) : Widget(ctx, parent) {
    ui::NodeTree& t = tree();
    (void)t.set_cross_align(node(), ui::CrossAlign::center);
    track_ = add_node(node());
    fill_ = add_node(track_);
    label_ = add_node(node());
    ui::TextOptions options;
    options.wrap = false;
    options.align = TextAlign::right;
    (void)t.set_text_options(label_, options);
    (void)t.set_visible(label_, false);
    // The constructor cannot fail: an initial value past either end is taken
    // as that end, NaN as 0 (set_value refuses both).
    if (!std::isnan(value)) value_ = std::clamp(value, 0.0, 1.0);
    apply_style();
}

Status ProgressBar::set_value(double value) {
    if (!std::isfinite(value) || value < 0 || value > 1) {
        return make_error(ErrorCode::invalid_argument,
                          "ProgressBar: the value must be a finite number within [0, 1], not " + std::to_string(value));
    }
    value_ = value;
    place_value();
    return Ok{};
}

Status ProgressBar::set_length(float px) {
    if (!std::isfinite(px) || px < bar_height(theme())) {
        return make_error(ErrorCode::invalid_argument,
                          "ProgressBar: the length must be finite and at least its height");
    }
    length_ = px;
    apply_style();
    return Ok{};
}

void ProgressBar::set_label(bool shown) {
    (void)tree().set_visible(label_, shown);
    place_value();
}

float ProgressBar::track_length() const {
    const ui::Theme& th = theme();
    return std::max(length_ > 0 ? length_ : 8 * th.control_height, bar_height(th));
}

void ProgressBar::place_value() {
    (void)tree().set_width(fill_, ui::Size::px(static_cast<float>(value_) * track_length()));
    const ui::Node* label = tree().get(label_);
    if (label && label->layout.visible) (void)tree().set_text(label_, percent_text(value_));
}

void ProgressBar::apply_style() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    using R = ui::ColorRole;
    (void)t.set_gap(node(), th.gap);
    (void)t.set_min_size(node(), 0, th.control_height);
    const float height = bar_height(th);
    (void)t.set_width(track_, ui::Size::px(track_length()));
    (void)t.set_height(track_, ui::Size::px(height));
    (void)t.set_fill(track_, color(R::control_border));  // as a slider's rail
    (void)t.set_radii(track_, CornerRadii::all(height / 2));
    (void)t.set_height(fill_, ui::Size::px(height));
    (void)t.set_fill(fill_, color(enabled() ? R::accent : R::text_disabled));
    // The shader caps radii at half the box, so a thin fill stays a pill.
    (void)t.set_radii(fill_, CornerRadii::all(height / 2));

    set_font_role(label_, ui::FontRoleName::body);
    (void)t.set_text_color(label_, color(enabled() ? R::text : R::text_disabled));
    fix_text_box(context(), label_, ui::FontRoleName::body, {percent_text(1)});
    place_value();
}

}  // namespace lucid::widgets
