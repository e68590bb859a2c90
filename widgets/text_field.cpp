#include <lucid/widgets/text_field.hpp>

#include <algorithm>

namespace lucid::widgets {

TextField::TextField(Context& ctx, ui::NodeId parent, std::string_view text, std::string_view placeholder)
    : EditableText(ctx, parent, false) {
    (void)tree().set_cross_align(node(), ui::CrossAlign::center);  // the line sits mid-height
    (void)set_text(text);
    set_placeholder(placeholder);
    apply_style();
}

void TextField::apply_style() {
    EditableText::apply_style();
    const ui::Theme& th = theme();
    (void)tree().set_padding(node(), {th.padding, 0, th.padding, 0});
    // As tall as other controls, or taller when the font is large.
    const float height = std::max(th.control_height, line_height() + 2 * (th.focus_ring_width + 1));
    (void)tree().set_height(node(), ui::Size::px(height));
    (void)tree().set_width(node(), width_);
    // A fixed viewport (the height is the line's) is a relayout boundary; else it grows into the field.
    const bool fixed = width_.mode == ui::SizeMode::fixed;
    (void)tree().set_width(viewport(), fixed ? ui::Size::px(std::max(0.0f, width_.value - 2 * th.padding)) : ui::Size{});
    (void)tree().set_grow(viewport(), fixed ? 0 : 1);
}

Status TextField::set_width(ui::Size width) {
    if (auto ok = tree().set_width(node(), width); !ok) return ok;  // validates
    width_ = width;
    apply_style();
    return Ok{};
}

bool TextField::on_enter() {
    if (!on_submit) return false;
    on_submit(text());
    return true;
}

}  // namespace lucid::widgets
