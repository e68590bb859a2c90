#include <lucid/widgets/button.hpp>

namespace lucid::widgets {

Button::Button(Context& ctx, ui::NodeId parent, std::string_view text, bool accent)
    : Clickable(ctx, parent), accent_(accent) {
    ui::NodeTree& t = tree();
    (void)t.set_main_align(node(), ui::MainAlign::center);
    (void)t.set_cross_align(node(), ui::CrossAlign::center);
    label_ = add_node(node());
    ui::TextOptions options;
    options.wrap = false;  // a button grows with its text; it never breaks it
    (void)t.set_text_options(label_, options);
    set_text(text);
    apply_style();
}

void Button::set_text(std::string_view text) { (void)tree().set_text(label_, text); }

void Button::set_accent(bool accent) {
    if (accent_ == accent) return;
    accent_ = accent;
    apply_style();
}

void Button::activate() {
    if (on_click) on_click();
}

void Button::apply_style() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    (void)t.set_padding(node(), {2 * th.padding, 0, 2 * th.padding, 0});
    (void)t.set_min_size(node(), th.control_height, th.control_height);
    // A disabled accent button looks like any disabled button.
    const bool accent = accent_ && enabled();
    style_control_box(node(), accent);
    set_font_role(label_, ui::FontRoleName::body);
    using R = ui::ColorRole;
    (void)t.set_text_color(label_, color(!enabled() ? R::text_disabled : accent ? R::text_on_accent : R::text));
}

}  // namespace lucid::widgets
