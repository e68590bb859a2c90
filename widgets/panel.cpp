#include <lucid/widgets/panel.hpp>

namespace lucid::widgets {

Panel::Panel(Context& ctx, ui::NodeId parent, ui::Direction direction) : Widget(ctx, parent) {
    (void)tree().set_direction(node(), direction);
    apply_style();
}

void Panel::apply_style() {
    using R = ui::ColorRole;
    ui::NodeTree& t = tree();
    const ui::Theme& th = theme();
    (void)t.set_fill(node(), color(R::panel));
    (void)t.set_border(node(), th.border_width, color(R::panel_border));
    (void)t.set_radii(node(), CornerRadii::all(th.panel_radius));
    (void)t.set_padding(node(), ui::Edges::all(th.padding * 1.5f));
    (void)t.set_gap(node(), th.gap);
}

}  // namespace lucid::widgets
