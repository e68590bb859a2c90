#include <lucid/widgets/slider.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <lucid/ui/hit_test.hpp>
#include <lucid/widgets/fixed_text_box.hpp>

namespace lucid::widgets {
namespace {

Status bad(const std::string& what) { return make_error(ErrorCode::invalid_argument, "Slider: " + what); }

// Sizes from the theme: the thumb as the checkbox's box, the rail a sixth of
// a control, the default length six controls.
float thumb_side(const ui::Theme& th) { return std::round(th.control_height * 2 / 3); }
float rail_height(const ui::Theme& th) { return std::max(1.0f, std::round(th.control_height / 6)); }

std::string format_value(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v == 0 ? 0.0 : v);  // never "-0"
    return buf;
}

}  // namespace

Slider::Slider(Context& ctx, ui::NodeId parent) : Widget(ctx, parent) {
    ui::NodeTree& t = tree();
    (void)t.set_cross_align(node(), ui::CrossAlign::center);
    track_ = add_node(node());
    rail_ = add_node(track_);
    fill_ = add_node(track_);
    thumb_ = add_node(track_);
    label_ = add_node(node());
    ui::TextOptions options;
    options.wrap = false;
    options.align = TextAlign::right;
    (void)t.set_text_options(label_, options);
    (void)t.set_visible(label_, false);
    apply_style();
}

double Slider::snap(double v) const {
    v = std::clamp(v, min_, max_);
    if (step_ <= 0) return v;
    const double grid = std::min(min_ + std::round((v - min_) / step_) * step_, max_);
    // A range that is not a whole number of steps keeps max reachable.
    return max_ - v < std::fabs(v - grid) ? max_ : grid;
}

float Slider::track_length() const {
    const float height = theme().control_height;
    // At least one control long: a length set earlier may be shorter than a new theme's controls.
    return std::max(length_ > 0 ? length_ : 6 * height, height);
}

double Slider::keyboard_step() const { return step_ > 0 ? step_ : (max_ - min_) / 100; }

Status Slider::set_range(double min, double max) {
    // Its width too: positions along the track divide by it.
    if (!std::isfinite(min) || !std::isfinite(max) || !std::isfinite(max - min)) return bad("the range must be finite");
    if (!(min < max)) return bad("the range's min must be less than its max");
    if (step_ > max - min) return bad("the step is larger than the range");
    min_ = min;
    max_ = max;
    value_ = snap(value_);
    update_label_box();
    place_value();
    return Ok{};
}

Status Slider::set_value(double value) {
    if (!std::isfinite(value)) return bad("the value must be finite");
    if (value < min_ || value > max_) {
        return bad("the value " + std::to_string(value) + " lies outside [" + std::to_string(min_) + ", " +
                   std::to_string(max_) + "]");
    }
    value_ = snap(value);
    place_value();
    return Ok{};
}

Status Slider::set_step(double step) {
    if (!std::isfinite(step) || step < 0) return bad("the step must be finite and not negative");
    if (step > max_ - min_) return bad("the step is larger than the range");
    step_ = step;
    value_ = snap(value_);
    place_value();
    return Ok{};
}

Status Slider::set_length(float px) {
    if (!std::isfinite(px) || px < theme().control_height) {
        return bad("the length must be finite and at least a control's height");
    }
    length_ = px;
    apply_style();
    return Ok{};
}

Status Slider::set_value_label(bool shown, int decimals) {
    if (decimals < 0 || decimals > 9) return bad("the label's decimals must be within [0, 9]");
    show_label_ = shown;
    decimals_ = decimals;
    (void)tree().set_visible(label_, shown);
    update_label_box();
    place_value();
    return Ok{};
}

void Slider::update_label_box() {
    // The ends of the range have the most digits (UI fonts give digits one width).
    fix_text_box(context(), label_, ui::FontRoleName::body,
                 {format_value(min_, decimals_), format_value(max_, decimals_)});
}

void Slider::place_value() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    const float length = track_length(), side = thumb_side(th);
    const double f = (value_ - min_) / (max_ - min_);
    const float centre = side / 2 + static_cast<float>(f) * (length - side);
    // The fill runs from the rail's start to the thumb's centre.
    (void)t.set_width(fill_, ui::Size::px(centre));
    (void)t.set_anchor(thumb_, ui::Anchor::top_left, centre - side / 2, (th.control_height - side) / 2);
    if (show_label_) (void)t.set_text(label_, format_value(value_, decimals_));
}

double Slider::value_at(float pointer_x) const {
    const ui::Node* track = tree().get(track_);
    if (!track) return value_;
    const float side = thumb_side(theme());
    const double travel = track->rect.width - side;
    if (travel <= 0) return value_;
    const double f = (pointer_x - grab_dx_ - track->abs_x - side / 2) / travel;
    return snap(min_ + std::clamp(f, 0.0, 1.0) * (max_ - min_));
}

void Slider::set_from_user(double v) {
    v = snap(v);
    if (v == value_) return;
    value_ = v;
    place_value();
    if (on_change) on_change(value_);
}

bool Slider::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (!enabled() || e.button != ui::PointerButton::left) return false;
    if (!e.pressed) return true;  // the end of a drag we captured
    const ui::NodeId hit = ui::hit_test(tree(), e.x, e.y);
    if (!ui::is_in_subtree(tree(), hit, track_)) return false;  // the value label is not a target
    grab_dx_ = 0;
    if (ui::is_in_subtree(tree(), hit, thumb_)) {
        const ui::Node* thumb = tree().get(thumb_);
        grab_dx_ = static_cast<float>(e.x - (thumb->abs_x + thumb->rect.width / 2));
    }
    set_from_user(value_at(e.x));
    return true;
}

void Slider::on_pointer_move(const ui::PointerMove& e) {
    if (pressed()) set_from_user(value_at(e.x));
}

bool Slider::on_key(const ui::KeyEvent& e) {
    if (!enabled()) return false;
    const double k = keyboard_step();
    double target;
    switch (e.key) {
        case ui::Key::left:
        case ui::Key::down: target = value_ - k; break;
        case ui::Key::right:
        case ui::Key::up: target = value_ + k; break;
        case ui::Key::page_down: target = value_ - 10 * k; break;
        case ui::Key::page_up: target = value_ + 10 * k; break;
        case ui::Key::home: target = min_; break;
        case ui::Key::end: target = max_; break;
        default: return false;
    }
    if (e.pressed) set_from_user(target);
    return true;
}

void Slider::apply_style() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    using R = ui::ColorRole;
    (void)t.set_gap(node(), th.gap);
    const float length = track_length(), side = thumb_side(th), rail = rail_height(th);
    (void)t.set_width(track_, ui::Size::px(length));
    (void)t.set_height(track_, ui::Size::px(th.control_height));
    for (ui::NodeId bar : {rail_, fill_}) {
        (void)t.set_height(bar, ui::Size::px(rail));
        (void)t.set_anchor(bar, ui::Anchor::top_left, 0, (th.control_height - rail) / 2);
        (void)t.set_radii(bar, CornerRadii::all(rail / 2));
    }
    (void)t.set_width(rail_, ui::Size::px(length));
    // The border colour: a plain control fill vanishes on the light theme's window.
    (void)t.set_fill(rail_, color(R::control_border));
    (void)t.set_fill(fill_, color(enabled() ? R::accent : R::text_disabled));
    (void)t.set_width(thumb_, ui::Size::px(side));
    (void)t.set_height(thumb_, ui::Size::px(side));
    style_control_box(thumb_, enabled(), side / 2);

    set_font_role(label_, ui::FontRoleName::body);
    (void)t.set_text_color(label_, color(enabled() ? R::text : R::text_disabled));
    update_label_box();
    place_value();
}

}  // namespace lucid::widgets
