#include <lucid/widgets/collapsing_section.hpp>

namespace lucid::widgets {
namespace {

constexpr const char* open_glyph = "\u25BE";    // ▾
constexpr const char* closed_glyph = "\u25B8";  // ▸

bool inside(const ui::Node* n, float x, float y) {
    return n && x >= n->abs_x && x < n->abs_x + n->rect.width && y >= n->abs_y && y < n->abs_y + n->rect.height;
}

}  // namespace

// The header: a widget of its own so that it alone takes focus and shows hover.
class CollapsingSection::Header final : public Widget {
public:
    Header(Context& ctx, CollapsingSection& owner, std::string_view title) : Widget(ctx, owner.node()), owner_(owner) {
        triangle_ = add_node(node());
        title_ = add_node(node());
        ui::TextOptions one_line;
        one_line.wrap = false;
        one_line.max_lines = 1;
        one_line.ellipsis = true;
        ui::TextOptions centred = one_line;
        centred.align = TextAlign::center;
        (void)tree().set_text_options(triangle_, centred);
        (void)tree().set_text_options(title_, one_line);
        (void)tree().set_text(title_, title);
        (void)tree().set_grow(title_, 1);
        (void)tree().set_cross_align(node(), ui::CrossAlign::center);
    }
    ui::NodeId title() const { return title_; }

    bool focusable() const override { return enabled() && owner_.enabled(); }

    void apply_style() override {
        using R = ui::ColorRole;
        ui::NodeTree& t = tree();
        const ui::Theme& th = theme();
        const bool active = owner_.enabled();
        (void)t.set_text(triangle_, owner_.open_ ? open_glyph : closed_glyph);
        (void)t.set_width(triangle_, ui::Size::px(th.font(ui::FontRoleName::body).size_px));  // the title never shifts
        (void)t.set_height(node(), ui::Size::px(th.control_height));
        (void)t.set_padding(node(), {th.padding, 0, th.padding, 0});
        (void)t.set_gap(node(), th.gap);
        (void)t.set_radii(node(), CornerRadii::all(th.control_radius));
        Rgba8 fill{0, 0, 0, 0};
        if (active && pressed()) fill = owner_.color(R::control_pressed);
        else if (active && hovered()) fill = owner_.color(R::control_hover);
        (void)t.set_fill(node(), fill);
        const bool ring = focused() && active;
        (void)t.set_border(node(), ring ? th.focus_ring_width : 0, owner_.color(R::focus_ring));
        set_font_role(triangle_, ui::FontRoleName::body);
        set_font_role(title_, ui::FontRoleName::body);
        (void)t.set_text_color(triangle_, owner_.color(active ? R::text_muted : R::text_disabled));
        (void)t.set_text_color(title_, owner_.color(active ? R::text : R::text_disabled));
    }

    bool on_pointer_button(const ui::PointerButtonEvent& e) override {
        if (e.button != ui::PointerButton::left || !owner_.enabled()) return false;
        if (!e.pressed && inside(tree().get(node()), e.x, e.y)) owner_.user_set_open(!owner_.open_);
        return true;
    }
    bool on_key(const ui::KeyEvent& e) override {
        if (!e.pressed || !owner_.enabled()) return false;
        switch (e.key) {
            case ui::Key::enter:
            case ui::Key::space: owner_.user_set_open(!owner_.open_); return true;
            case ui::Key::right: owner_.user_set_open(true); return true;
            case ui::Key::left: owner_.user_set_open(false); return true;
            default: return false;
        }
    }

private:
    CollapsingSection& owner_;
    ui::NodeId triangle_, title_;
};

CollapsingSection::CollapsingSection(Context& ctx, ui::NodeId parent, std::string_view title, bool open)
    : Widget(ctx, parent), open_(open) {
    ui::NodeTree& t = tree();
    (void)t.set_direction(node(), ui::Direction::column);
    (void)t.set_cross_align(node(), ui::CrossAlign::stretch);
    header_ = std::make_unique<Header>(ctx, *this, title);
    body_ = add_node(node());
    (void)t.set_direction(body_, ui::Direction::column);
    (void)t.set_cross_align(body_, ui::CrossAlign::stretch);  // children span the width
    (void)t.set_visible(body_, open_);
    apply_style();
}

CollapsingSection::~CollapsingSection() = default;

ui::NodeId CollapsingSection::header() const { return header_->node(); }

Status CollapsingSection::set_title(std::string_view title) { return tree().set_text(header_->title(), title); }

void CollapsingSection::set_open(bool open) {
    if (open_ == open) return;
    open_ = open;
    (void)tree().set_visible(body_, open);
    header_->apply_style();  // the triangle
}

void CollapsingSection::user_set_open(bool open) {
    if (open_ == open) return;
    set_open(open);
    if (on_toggle) on_toggle(open);
}

void CollapsingSection::apply_style() {
    const ui::Theme& th = theme();
    // The body lines up with the title, right of the triangle.
    const float indent = th.padding + th.font(ui::FontRoleName::body).size_px + th.gap;
    (void)tree().set_padding(body_, {indent, th.gap / 2, 0, th.gap});
    (void)tree().set_gap(body_, th.gap);
    if (header_) header_->apply_style();
}

}  // namespace lucid::widgets
