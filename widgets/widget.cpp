#include <lucid/widgets/widget.hpp>

#include <cstdio>
#include <cstdlib>

namespace lucid::widgets {

ui::NodeId Widget::add_node(ui::NodeId parent) {
    auto node = tree().create();
    // Only 4 billion live nodes make create() fail: not a condition to recover from.
    if (!node) {
        std::fprintf(stderr, "lucid: %s\n", node.error().message.c_str());
        std::abort();
    }
    if (tree().valid(parent)) (void)tree().append_child(parent, *node);
    return *node;
}

Widget::Widget(Context& ctx, ui::NodeId parent) : ctx_(ctx) {
    node_ = add_node(parent);
    (void)ctx_.input().attach(node_, this);
    ctx_.register_widget(this);
}

Widget::~Widget() {
    ctx_.unregister_widget(this);
    ctx_.input().detach(node_);
    (void)ctx_.tree().destroy(node_);  // stale when a parent widget went first: nothing to do
}

void Widget::override_color(ui::ColorRole role, Rgba8 c) {
    overrides_[static_cast<std::size_t>(role)] = c;
    apply_style();
}

void Widget::clear_overrides() {
    overrides_.fill(std::nullopt);
    apply_style();
}

Rgba8 Widget::color(ui::ColorRole role) const {
    const auto& o = overrides_[static_cast<std::size_t>(role)];
    return o ? *o : theme().color(role);
}

void Widget::set_enabled(bool enabled) {
    if (enabled_ == enabled) return;
    enabled_ = enabled;
    if (!enabled && focused_) ctx_.input().clear_focus();
    apply_style();
}

void Widget::on_hover(bool h) {
    hovered_ = h;
    apply_style();
}
void Widget::on_press(bool p) {
    pressed_ = p;
    apply_style();
}
void Widget::on_focus(bool f) {
    focused_ = f;
    apply_style();
}

void Widget::set_font_role(ui::NodeId text_node, ui::FontRoleName role) {
    const ui::FontRole& f = theme().font(role);
    ui::TextOptions options = tree().get(text_node) ? tree().get(text_node)->layout.text : ui::TextOptions{};
    options.font = f.font;
    (void)tree().set_text_options(text_node, options);
    (void)tree().set_font_size(text_node, f.size_px);
    (void)tree().set_coverage_adjust(text_node, f.coverage_adjust);
    (void)tree().set_text_quality(text_node, f.quality);
}

void Widget::style_control_box(ui::NodeId box, bool accent, std::optional<float> radius) {
    using R = ui::ColorRole;
    Rgba8 fill = color(accent ? R::accent : R::control);
    if (enabled_ && pressed_) fill = color(accent ? R::accent : R::control_pressed);
    else if (enabled_ && hovered_) fill = color(accent ? R::accent_hover : R::control_hover);
    (void)tree().set_fill(box, fill);
    (void)tree().set_radii(box, CornerRadii::all(radius ? *radius : theme().control_radius));
    const bool ring = focused_ && enabled_;
    (void)tree().set_border(box, ring ? theme().focus_ring_width : theme().border_width,
                            ring ? color(R::focus_ring) : color(R::control_border));
    // On an accent fill a border in the ring's colour cannot be seen (the ring
    // is an accent tint): such a box shows focus as a halo around it instead,
    // a sharp shadow spread beyond its edge.
    if (accent && ring) {
        const float spread = theme().focus_ring_width + 1;
        const ShadowStyle halo{color(R::focus_ring), 0, spread, 0, 0, {}};  // paint rounds it like the box
        (void)tree().set_shadow(box, &halo);
    } else {
        (void)tree().set_shadow(box, nullptr);
    }
}

}  // namespace lucid::widgets
