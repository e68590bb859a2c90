#include <lucid/widgets/toggle.hpp>

#include <cmath>

namespace lucid::widgets {

Toggle::Toggle(Context& ctx, ui::NodeId parent, std::string_view text, bool on)
    : LabeledControl(ctx, parent), on_(on) {
    knob_ = add_node(indicator());
    set_text(text);
    apply_style();
}

void Toggle::set_on(bool on) {
    if (on_ == on) return;
    on_ = on;
    apply_style();
}

void Toggle::activate() {
    set_on(!on_);
    if (on_change) on_change(on_);
}

void Toggle::apply_style() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    using R = ui::ColorRole;
    style_row_and_label();

    // Track: three quarters of a control's height, twice as long; the knob
    // fills it but for a two-border inset. Moving the knob relays out the
    // track only (its size is fixed: a relayout boundary).
    const float height = std::round(th.control_height * 3 / 4), width = 2 * height;
    const float inset = 2 * th.border_width, knob = height - 2 * inset;
    const ui::NodeId track = indicator();
    (void)t.set_width(track, ui::Size::px(width));
    (void)t.set_height(track, ui::Size::px(height));
    style_control_box(track, on_ && enabled(), height / 2);
    (void)t.set_width(knob_, ui::Size::px(knob));
    (void)t.set_height(knob_, ui::Size::px(knob));
    (void)t.set_anchor(knob_, ui::Anchor::top_left, on_ ? width - inset - knob : inset, inset);
    (void)t.set_radii(knob_, CornerRadii::all(knob / 2));
    (void)t.set_fill(knob_, color(!enabled() ? R::text_disabled : on_ ? R::text_on_accent : R::text_muted));
}

}  // namespace lucid::widgets
