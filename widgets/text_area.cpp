#include <lucid/widgets/text_area.hpp>

#include <cmath>

namespace lucid::widgets {

TextArea::TextArea(Context& ctx, ui::NodeId parent, std::string_view text)
    : EditableText(ctx, parent, true), bar_(ctx, node(), Axis::vertical) {
    (void)tree().set_cross_align(node(), ui::CrossAlign::stretch);  // viewport and bar as tall as the area
    bar_.on_scroll = [this](double y) { scroll_to(scroll_x(), static_cast<float>(y)); };
    (void)set_text(text);
    apply_style();
}

Status TextArea::set_size(ui::Size width, ui::Size height) {
    const ui::Size old_width = width_;
    if (auto ok = tree().set_width(node(), width); !ok) return ok;  // validates
    if (auto ok = tree().set_height(node(), height); !ok) {
        (void)tree().set_width(node(), old_width);
        return ok;
    }
    width_ = width;
    height_ = height;
    apply_style();
    return Ok{};
}

void TextArea::apply_style() {
    EditableText::apply_style();
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    const float gap = th.padding / 2;
    (void)t.set_padding(node(), ui::Edges::all(th.padding));
    (void)t.set_gap(node(), gap);
    (void)t.set_width(node(), width_);
    (void)t.set_height(node(), height_);
    // A fixed viewport is a relayout boundary; else it grows into the area.
    const bool fixed = width_.mode == ui::SizeMode::fixed && height_.mode == ui::SizeMode::fixed;
    const float inner_w = width_.value - 2 * th.padding - gap - th.scrollbar_width;
    const float inner_h = height_.value - 2 * th.padding;
    (void)t.set_width(viewport(), fixed ? ui::Size::px(std::max(0.0f, inner_w)) : ui::Size{});
    (void)t.set_height(viewport(), fixed ? ui::Size::px(std::max(0.0f, inner_h)) : ui::Size{});
    (void)t.set_grow(viewport(), fixed ? 0 : 1);
}

bool TextArea::on_enter() {
    finish_edit(insert("\n"));
    return true;
}

void TextArea::on_scrolled() {
    // Always shown: a bar that came and went would change the wrap width,
    // which could make it go and come again.
    (void)bar_.set_range(content_height(), view_height());
    (void)bar_.set_position(scroll_y());
}

bool TextArea::on_scroll(const ui::Scroll& e) {
    if (!enabled() || !std::isfinite(e.dy) || content_height() <= view_height()) return false;  // let a parent scroll
    scroll_to(scroll_x(), scroll_y() - e.dy * wheel_lines * line_height());
    return true;
}

}  // namespace lucid::widgets
