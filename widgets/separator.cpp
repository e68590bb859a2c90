#include <lucid/widgets/separator.hpp>

namespace lucid::widgets {

Separator::Separator(Context& ctx, ui::NodeId parent, Orientation orientation)
    : Widget(ctx, parent), orientation_(orientation) {
    (void)tree().set_hit_testable(node(), false);  // decoration: clicks reach what is under it
    apply_style();
}

Status Separator::set_length(ui::Size length) {
    const bool horizontal = orientation_ == Orientation::horizontal;
    if (auto ok = horizontal ? tree().set_width(node(), length) : tree().set_height(node(), length); !ok) return ok;
    length_ = length;
    return Ok{};
}

void Separator::apply_style() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    const bool horizontal = orientation_ == Orientation::horizontal;
    const ui::Size thickness = ui::Size::px(th.border_width);
    (void)t.set_width(node(), horizontal ? length_ : thickness);
    (void)t.set_height(node(), horizontal ? thickness : length_);
    const float space = th.gap / 2;
    (void)t.set_margin(node(), horizontal ? ui::Edges{0, space, 0, space} : ui::Edges{space, 0, space, 0});
    (void)t.set_fill(node(), color(ui::ColorRole::separator));
}

}  // namespace lucid::widgets
