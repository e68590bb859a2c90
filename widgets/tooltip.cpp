#include <lucid/widgets/tooltip.hpp>

#include <algorithm>

namespace lucid::widgets {
namespace {

// Wrap width of the text, in control heights.
constexpr float max_width_controls = 12;

}  // namespace

Tooltip::Tooltip(Context& ctx, std::string_view text) : Widget(ctx, ctx.root()) {
    ui::NodeTree& t = tree();
    (void)t.set_layer(node(), Layer::tooltip);
    (void)t.set_direction(node(), ui::Direction::column);  // the text wraps at the box's max width
    (void)t.set_anchor(node(), ui::Anchor::top_left);
    (void)t.set_visible(node(), false);
    // Never under the pointer as far as input goes: the target stays hovered.
    (void)t.set_hit_testable(node(), false);
    label_ = add_node(node());
    (void)t.set_hit_testable(label_, false);
    set_text(text);
    apply_style();
}

Tooltip::~Tooltip() { detach(); }

Status Tooltip::attach(ui::NodeId target) {
    ui::InputRouter& input = context().input();
    if (!tree().valid(target)) return make_error(ErrorCode::invalid_argument, "Tooltip::attach: the node is stale");
    ui::EventHandler* current = input.handler(target);
    if (current == &hook_) return Ok{};
    if (dynamic_cast<Hook*>(current)) {
        return make_error(ErrorCode::invalid_argument, "Tooltip::attach: the node already has a tooltip");
    }
    detach();
    if (auto ok = input.attach(target, &hook_); !ok) return ok;
    hook_.inner = current;
    target_ = target;
    suppressed_ = false;
    return Ok{};
}

void Tooltip::detach() {
    hide();
    ui::InputRouter& input = context().input();
    // A destroyed target took its slot (and our hook) with it.
    if (tree().valid(target_) && input.handler(target_) == &hook_) {
        if (hook_.inner) (void)input.attach(target_, hook_.inner);
        else input.detach(target_);
    }
    hook_.inner = nullptr;
    target_ = {};
}

void Tooltip::set_text(std::string_view text) {
    (void)tree().set_text(label_, text);
    if (shown()) show();  // a new size may need a new place
}

bool Tooltip::shown() const {
    const ui::Node* n = tree().get(node());
    return n && n->layout.visible;
}

void Tooltip::show() {
    const ui::NodeTree& t = tree();
    const ui::Node* target = t.get(target_);
    const ui::Node* root = t.get(t.root());
    if (!target || !root) return;
    const ui::Theme& th = theme();
    // Never wider than the viewport: the text wraps sooner in a small window.
    const float max_width = std::min(max_width_controls * th.control_height, root->rect.width);
    (void)tree().set_max_size(node(), max_width, ui::unbounded);
    // The box's size, as layout will make it, to keep it inside the viewport.
    float width = 0, height = 0;
    const ui::FontRole& role = th.font(ui::FontRoleName::small);
    const ui::Node* label = t.get(label_);
    if (FontFallback* fonts = context().font_chain(role.font); fonts && label) {
        TextLayoutOptions options;
        options.max_width = std::max(0.0f, max_width - 2 * th.padding);
        if (auto size = measure_text(*fonts, label->text, role.size_px, options)) {
            width = static_cast<float>(size->width) + 2 * th.padding;
            height = static_cast<float>(size->height) + th.padding;
        }
    }
    const float gap = th.gap / 2;
    const float below = static_cast<float>(target->abs_y - root->abs_y) + target->rect.height + gap;
    const float above = static_cast<float>(target->abs_y - root->abs_y) - gap - height;
    float x = context().input().pointer_x() - static_cast<float>(root->abs_x);
    x = std::max(0.0f, std::min(x, root->rect.width - width));
    // Below if it fits, else above if that fits, else as low as it stays visible.
    const float y = below + height <= root->rect.height ? below
                    : above >= 0                        ? above
                                                        : std::max(0.0f, root->rect.height - height);
    (void)tree().set_anchor(node(), ui::Anchor::top_left, x, y);
    (void)tree().set_visible(node(), true);
}

void Tooltip::hide() { (void)tree().set_visible(node(), false); }

void Tooltip::apply_style() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    (void)t.set_padding(node(), {th.padding, th.padding / 2, th.padding, th.padding / 2});
    (void)t.set_fill(node(), color(ui::ColorRole::tooltip));
    (void)t.set_radii(node(), CornerRadii::all(th.control_radius));
    set_font_role(label_, ui::FontRoleName::small);
    (void)t.set_text_color(label_, color(ui::ColorRole::tooltip_text));
}

// The hook: tooltip bookkeeping first, then the target's own handler.

bool Tooltip::Hook::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (e.pressed) {
        tip_.suppressed_ = true;
        tip_.hide();
    }
    return inner && inner->on_pointer_button(e);
}

void Tooltip::Hook::on_pointer_move(const ui::PointerMove& e) {
    if (inner) inner->on_pointer_move(e);
}

bool Tooltip::Hook::on_scroll(const ui::Scroll& e) {
    tip_.suppressed_ = true;
    tip_.hide();
    return inner && inner->on_scroll(e);
}

bool Tooltip::Hook::on_key(const ui::KeyEvent& e) { return inner && inner->on_key(e); }

bool Tooltip::Hook::on_text(const ui::TextInput& e) { return inner && inner->on_text(e); }

void Tooltip::Hook::on_hover(bool hovered) {
    if (hovered && !tip_.suppressed_) tip_.show();
    if (!hovered) {
        tip_.suppressed_ = false;
        tip_.hide();
    }
    if (inner) inner->on_hover(hovered);
}

void Tooltip::Hook::on_press(bool pressed) {
    if (inner) inner->on_press(pressed);
}

void Tooltip::Hook::on_focus(bool focused) {
    if (inner) inner->on_focus(focused);
}

void Tooltip::Hook::on_dismiss() {
    if (inner) inner->on_dismiss();
}

bool Tooltip::Hook::focusable() const { return inner && inner->focusable(); }

ui::Cursor Tooltip::Hook::cursor() const { return inner ? inner->cursor() : ui::Cursor::arrow; }

}  // namespace lucid::widgets
