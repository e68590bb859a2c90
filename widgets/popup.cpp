#include <lucid/widgets/popup.hpp>

#include <algorithm>

#include <lucid/ui/hit_test.hpp>
#include <lucid/widgets/scrollbar.hpp>

namespace lucid::widgets {

Popup::Popup(Context& ctx) : Widget(ctx, ctx.root()) {
    ui::NodeTree& t = tree();
    (void)t.set_direction(node(), ui::Direction::column);
    (void)t.set_cross_align(node(), ui::CrossAlign::stretch);
    (void)t.set_anchor(node(), ui::Anchor::top_left, 0, 0);  // out of the root's flow
    (void)t.set_layer(node(), Layer::popup);
    (void)t.set_visible(node(), false);
    ctx.observe_layout(this);
    apply_style();
}

void Popup::apply_style() {
    using R = ui::ColorRole;
    ui::NodeTree& t = tree();
    const ui::Theme& th = theme();
    (void)t.set_fill(node(), color(R::popup));
    (void)t.set_border(node(), th.border_width, color(R::panel_border));
    (void)t.set_radii(node(), CornerRadii::all(th.control_radius));
    (void)t.set_padding(node(), ui::Edges::all(th.padding / 2));
    ShadowStyle shadow;
    shadow.blur = th.padding;
    shadow.offset_y = th.padding / 2;
    (void)t.set_shadow(node(), &shadow);
}

void Popup::open_below(ui::NodeId anchor) {
    const ui::Node* a = tree().get(anchor);
    if (a) {
        anchor_x_ = static_cast<float>(a->abs_x - tree().origin_x());
        anchor_top_ = static_cast<float>(a->abs_y - tree().origin_y());
        anchor_bottom_ = anchor_top_ + a->rect.height;
    }
    if (!open_) {
        const ui::NodeId focused = context().input().focused();
        return_focus_ = ui::is_in_subtree(tree(), focused, node()) ? ui::NodeId{} : focused;
    }
    open_ = true;
    (void)tree().set_visible(node(), true);
    place();
    context().input().open_popup(node(), this);
    (void)context().input().focus(node());
}

void Popup::place() {
    const ui::Node* n = tree().get(node());
    const ui::Node* root = tree().get(tree().root());
    if (!n || !root) return;
    float x = anchor_x_, y = anchor_bottom_;
    const float w = n->rect.width, h = n->rect.height;
    if (n->has_constraints) {  // its size is known: keep it on screen
        if (y + h > root->rect.height && anchor_top_ - h >= 0) y = anchor_top_ - h;
        x = std::max(0.0f, std::min(x, root->rect.width - w));
    }
    const float scale = context().content_scale();
    (void)tree().set_anchor(node(), ui::Anchor::top_left, static_cast<float>(snap_to_device_pixels(x, scale)),
                            static_cast<float>(snap_to_device_pixels(y, scale)));
}

void Popup::after_layout() {
    if (open_) place();
}

void Popup::hide() {
    open_ = false;
    (void)tree().set_visible(node(), false);
    ui::InputRouter& input = context().input();
    const bool focus_inside = !tree().valid(input.focused()) || ui::is_in_subtree(tree(), input.focused(), node());
    if (focus_inside && tree().valid(return_focus_)) (void)input.focus(return_focus_);
    else if (focus_inside) input.clear_focus();
    return_focus_ = {};
}

void Popup::close() {
    if (!open_) return;
    context().input().close_popup(node());
    hide();
}

void Popup::on_dismiss() {
    if (!open_) return;
    hide();
    dismissed();
}

}  // namespace lucid::widgets
