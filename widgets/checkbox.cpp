#include <lucid/widgets/checkbox.hpp>

#include <cmath>

namespace lucid::widgets {
namespace {

// The check mark's strokes in units of the box side: a short one down to the
// bottom vertex, a long one up to the right. The dots are spaced less than
// their diameter apart, so they merge into a solid stroke.
constexpr float mark_start_x = 0.26f, mark_start_y = 0.50f;
constexpr float mark_vertex_x = 0.43f, mark_vertex_y = 0.68f;
constexpr float mark_end_x = 0.76f, mark_end_y = 0.32f;
constexpr float mark_stroke = 0.14f;
constexpr std::size_t short_stroke_dots = 4;  // of Checkbox::mark_dots, the vertex included

// The box is two thirds of a control's height (16 px at the default 24).
float box_side(const ui::Theme& th) { return std::round(th.control_height * 2 / 3); }

}  // namespace

Checkbox::Checkbox(Context& ctx, ui::NodeId parent, std::string_view text, bool checked)
    : LabeledControl(ctx, parent), checked_(checked) {
    for (ui::NodeId& dot : mark_) dot = add_node(indicator());
    set_text(text);
    apply_style();
}

void Checkbox::set_checked(bool checked) {
    if (checked_ == checked) return;
    checked_ = checked;
    apply_style();
}

void Checkbox::activate() {
    set_checked(!checked_);
    if (on_change) on_change(checked_);
}

void Checkbox::apply_style() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    using R = ui::ColorRole;
    style_row_and_label();

    const float side = box_side(th);
    (void)t.set_width(indicator(), ui::Size::px(side));
    (void)t.set_height(indicator(), ui::Size::px(side));
    style_control_box(indicator(), checked_ && enabled());

    const float dot = side * mark_stroke;
    const Rgba8 mark = !checked_ ? Rgba8{0, 0, 0, 0} : enabled() ? color(R::text_on_accent) : color(R::text_disabled);
    for (std::size_t i = 0; i < mark_dots; ++i) {
        // Dot centres: evenly along the short stroke, then along the long one.
        float x, y;
        if (i < short_stroke_dots) {
            const float f = static_cast<float>(i) / (short_stroke_dots - 1);
            x = mark_start_x + (mark_vertex_x - mark_start_x) * f;
            y = mark_start_y + (mark_vertex_y - mark_start_y) * f;
        } else {
            const float f = static_cast<float>(i - short_stroke_dots + 1) / (mark_dots - short_stroke_dots);
            x = mark_vertex_x + (mark_end_x - mark_vertex_x) * f;
            y = mark_vertex_y + (mark_end_y - mark_vertex_y) * f;
        }
        const ui::NodeId d = mark_[i];
        (void)t.set_width(d, ui::Size::px(dot));
        (void)t.set_height(d, ui::Size::px(dot));
        (void)t.set_anchor(d, ui::Anchor::top_left, x * side - dot / 2, y * side - dot / 2);
        (void)t.set_radii(d, CornerRadii::all(dot / 2));
        (void)t.set_fill(d, mark);
    }
}

}  // namespace lucid::widgets
