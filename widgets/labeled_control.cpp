#include <lucid/widgets/labeled_control.hpp>

namespace lucid::widgets {

LabeledControl::LabeledControl(Context& ctx, ui::NodeId parent) : Clickable(ctx, parent) {
    ui::NodeTree& t = tree();
    (void)t.set_cross_align(node(), ui::CrossAlign::center);
    indicator_ = add_node(node());
    label_ = add_node(node());
    ui::TextOptions options;
    options.wrap = false;
    (void)t.set_text_options(label_, options);
}

void LabeledControl::set_text(std::string_view text) { (void)tree().set_text(label_, text); }

void LabeledControl::style_row_and_label() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    (void)t.set_gap(node(), th.gap);
    (void)t.set_min_size(node(), 0, th.control_height);
    set_font_role(label_, ui::FontRoleName::body);
    (void)t.set_text_color(label_, color(enabled() ? ui::ColorRole::text : ui::ColorRole::text_disabled));
}

}  // namespace lucid::widgets
