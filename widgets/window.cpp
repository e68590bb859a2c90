// The title bar, the close button and the grip are widgets of their own, so
// the router tracks hover and capture for each part and asks the grip for
// its cursor; they act on the Window that owns them.
#include <lucid/widgets/window.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <lucid/ui/hit_test.hpp>

namespace lucid::widgets {
namespace {

// The grip: a triangle of dots in the corner, 2 px dots 4 px apart.
constexpr float grip_size = 12, dot_size = 2, dot_pitch = 4;
constexpr std::array<std::pair<int, int>, 6> grip_dots{{{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {0, 2}}};

bool inside(const ui::Node* n, float x, float y) {
    return n && x >= n->abs_x && x < n->abs_x + n->rect.width && y >= n->abs_y && y < n->abs_y + n->rect.height;
}

}  // namespace

class Window::TitleBar final : public Widget {
public:
    TitleBar(Context& ctx, Window& owner, std::string_view title) : Widget(ctx, owner.node()), owner_(owner) {
        label_ = add_node(node());
        ui::TextOptions one_line;
        one_line.wrap = false;
        one_line.max_lines = 1;
        one_line.ellipsis = true;
        (void)tree().set_text_options(label_, one_line);
        (void)tree().set_text(label_, title);
        (void)tree().set_grow(label_, 1);
        (void)tree().set_cross_align(node(), ui::CrossAlign::center);
    }
    ui::NodeId label() const { return label_; }

    void apply_style() override {
        using R = ui::ColorRole;
        const ui::Theme& th = theme();
        (void)tree().set_height(node(), ui::Size::px(th.control_height + th.padding));
        (void)tree().set_padding(node(), {th.padding * 1.5f, 0, th.padding / 2, 0});
        (void)tree().set_gap(node(), th.gap);
        (void)tree().set_fill(node(), owner_.color(R::title_bar));
        set_font_role(label_, ui::FontRoleName::body);
        (void)tree().set_text_color(label_, owner_.color(R::text));
    }

    bool on_pointer_button(const ui::PointerButtonEvent& e) override {
        if (e.button != ui::PointerButton::left) return false;
        if (e.pressed) {
            owner_.raise();
            dragging_ = true;
            from_x_ = e.x - owner_.x();
            from_y_ = e.y - owner_.y();
        } else {
            dragging_ = false;
        }
        return true;
    }
    void on_pointer_move(const ui::PointerMove& e) override {
        if (dragging_) (void)owner_.move_to(e.x - from_x_, e.y - from_y_);
    }

private:
    Window& owner_;
    ui::NodeId label_;
    bool dragging_ = false;
    float from_x_ = 0, from_y_ = 0;  // the pointer's offset from the window's corner
};

class Window::CloseButton final : public Widget {
public:
    CloseButton(Context& ctx, Window& owner, ui::NodeId title_bar) : Widget(ctx, title_bar), owner_(owner) {
        glyph_ = add_node(node());
        (void)tree().set_text(glyph_, "\u00D7");  // ×
        ui::TextOptions o;
        o.wrap = false;
        (void)tree().set_text_options(glyph_, o);
        (void)tree().set_main_align(node(), ui::MainAlign::center);
        (void)tree().set_cross_align(node(), ui::CrossAlign::center);
        (void)tree().set_shrink(node(), 0);
    }

    void apply_style() override {
        using R = ui::ColorRole;
        const ui::Theme& th = theme();
        const float side = th.control_height - th.padding / 2;
        (void)tree().set_width(node(), ui::Size::px(side));
        (void)tree().set_height(node(), ui::Size::px(side));
        (void)tree().set_radii(node(), CornerRadii::all(th.control_radius));
        Rgba8 fill{0, 0, 0, 0};
        if (pressed()) fill = owner_.color(R::control_pressed);
        else if (hovered()) fill = owner_.color(R::control_hover);
        (void)tree().set_fill(node(), fill);
        set_font_role(glyph_, ui::FontRoleName::heading);
        (void)tree().set_text_color(glyph_, owner_.color(hovered() ? R::text : R::text_muted));
    }

    bool on_pointer_button(const ui::PointerButtonEvent& e) override {
        if (e.button != ui::PointerButton::left) return false;
        if (!e.pressed && inside(tree().get(node()), e.x, e.y)) owner_.close();  // released over it
        return true;
    }

private:
    Window& owner_;
    ui::NodeId glyph_;
};

class Window::Grip final : public Widget {
public:
    Grip(Context& ctx, Window& owner) : Widget(ctx, owner.node()), owner_(owner) {
        (void)tree().set_width(node(), ui::Size::px(grip_size));
        (void)tree().set_height(node(), ui::Size::px(grip_size));
        (void)tree().set_anchor(node(), ui::Anchor::bottom_right, 2, 2);
        for (std::size_t i = 0; i < grip_dots.size(); ++i) {
            dots_[i] = add_node(node());
            (void)tree().set_width(dots_[i], ui::Size::px(dot_size));
            (void)tree().set_height(dots_[i], ui::Size::px(dot_size));
            (void)tree().set_anchor(dots_[i], ui::Anchor::bottom_right, 1 + dot_pitch * grip_dots[i].first,
                                    1 + dot_pitch * grip_dots[i].second);
        }
    }

    void apply_style() override {
        const Rgba8 c = owner_.color(hovered() || pressed() ? ui::ColorRole::text : ui::ColorRole::text_muted);
        for (ui::NodeId d : dots_) (void)tree().set_fill(d, c);
    }
    ui::Cursor cursor() const override { return ui::Cursor::resize_all; }

    bool on_pointer_button(const ui::PointerButtonEvent& e) override {
        if (e.button != ui::PointerButton::left) return false;
        if (e.pressed) {
            owner_.raise();
            resizing_ = true;
            from_x_ = e.x - owner_.width();
            from_y_ = e.y - owner_.height();
        } else {
            resizing_ = false;
        }
        return true;
    }
    void on_pointer_move(const ui::PointerMove& e) override {
        if (resizing_) (void)owner_.resize(e.x - from_x_, e.y - from_y_);
    }

private:
    Window& owner_;
    std::array<ui::NodeId, grip_dots.size()> dots_{};
    bool resizing_ = false;
    float from_x_ = 0, from_y_ = 0;  // the pointer minus the size at the press
};

Window::Window(Context& ctx, ui::NodeId parent, std::string_view title, float x, float y, float width, float height)
    : Widget(ctx, parent), x_(0), y_(0), width_(0), height_(0) {
    ui::NodeTree& t = tree();
    (void)t.set_direction(node(), ui::Direction::column);
    (void)t.set_cross_align(node(), ui::CrossAlign::stretch);
    (void)t.set_clip_children(node(), true);  // to its rounded corners
    (void)t.set_layer(node(), Layer::overlay);
    title_ = std::make_unique<TitleBar>(ctx, *this, title);
    close_ = std::make_unique<CloseButton>(ctx, *this, title_->node());
    body_ = add_node(node());
    (void)t.set_direction(body_, ui::Direction::column);
    (void)t.set_grow(body_, 1);
    grip_ = std::make_unique<Grip>(ctx, *this);  // after the body: drawn over it
    // Bad numbers fall back to the defaults (a constructor cannot report them).
    if (!move_to(x, y)) (void)move_to(0, 0);
    if (!resize(width, height)) (void)resize(320, 240);
    apply_style();
}

Window::~Window() = default;

float Window::min_width() const { return 6 * theme().control_height; }
float Window::min_height() const { return 3 * theme().control_height; }

Status Window::set_title(std::string_view title) { return tree().set_text(title_->label(), title); }

Status Window::move_to(float x, float y) {
    if (!std::isfinite(x) || !std::isfinite(y)) {
        return make_error(ErrorCode::invalid_argument, "Window::move_to: the position must be finite");
    }
    x_ = x;
    y_ = y;
    return tree().set_anchor(node(), ui::Anchor::top_left, x, y);
}

Status Window::resize(float width, float height) {
    if (!std::isfinite(width) || !std::isfinite(height)) {
        return make_error(ErrorCode::invalid_argument, "Window::resize: the size must be finite");
    }
    width_ = std::max(width, min_width());
    height_ = std::max(height, min_height());
    (void)tree().set_width(node(), ui::Size::px(width_));
    return tree().set_height(node(), ui::Size::px(height_));
}

void Window::close() {
    if (!is_open()) return;
    ui::InputRouter& input = context().input();
    if (ui::is_in_subtree(tree(), input.focused(), node())) input.clear_focus();
    (void)set_visible(false);
    if (on_close) on_close();
}

void Window::show() { (void)set_visible(true); }

bool Window::is_open() const {
    const ui::Node* n = tree().get(node());
    return n && n->layout.visible;
}

void Window::raise() {
    const ui::Node* n = tree().get(node());
    if (!n || n->next == ui::Node::no_node) return;  // already the last
    auto parent = tree().parent(node());
    if (!parent || !tree().valid(*parent)) return;
    (void)tree().remove_child(*parent, node());
    (void)tree().append_child(*parent, node());
}

ui::NodeId Window::title_bar() const { return title_->node(); }
ui::NodeId Window::close_button() const { return close_->node(); }
ui::NodeId Window::resize_grip() const { return grip_->node(); }

void Window::apply_style() {
    using R = ui::ColorRole;
    ui::NodeTree& t = tree();
    const ui::Theme& th = theme();
    (void)t.set_fill(node(), color(R::panel));
    (void)t.set_border(node(), th.border_width, color(R::panel_border));
    (void)t.set_radii(node(), CornerRadii::all(th.panel_radius));
    (void)t.set_padding(node(), ui::Edges::all(th.border_width));  // the parts stay inside the border
    ShadowStyle shadow;
    shadow.blur = 2 * th.padding;
    shadow.offset_y = th.padding;
    (void)t.set_shadow(node(), &shadow);
    (void)t.set_padding(body_, ui::Edges::all(th.padding * 1.5f));
    (void)t.set_gap(body_, th.gap);
    // The parts restyle themselves (they are widgets); they read our overrides.
    if (title_) title_->apply_style();
    if (close_) close_->apply_style();
    if (grip_) grip_->apply_style();
}

bool Window::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (e.button != ui::PointerButton::left) return false;
    if (e.pressed) raise();
    return true;  // the window is opaque to presses: nothing under it reacts
}

}  // namespace lucid::widgets
