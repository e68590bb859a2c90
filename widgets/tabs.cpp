// Each tab is a column: a fixed-height label box (text centred in it) over
// an accent underline that only the selected tab fills. Switching tabs
// repaints labels and underlines and swaps which page is visible.
#include <lucid/widgets/tabs.hpp>

namespace lucid::widgets {
namespace {

constexpr float underline_height = 2;

}  // namespace

// The strip: a widget of its own so that it alone takes focus.
class Tabs::Strip final : public Widget {
public:
    Strip(Context& ctx, Tabs& owner) : Widget(ctx, owner.node()), owner_(owner) {}

    bool focusable() const override { return enabled() && owner_.enabled() && !owner_.tabs_.empty(); }
    void apply_style() override { owner_.style_tabs(); }

    bool on_pointer_button(const ui::PointerButtonEvent& e) override {
        if (e.button != ui::PointerButton::left || !owner_.enabled()) return false;
        if (e.pressed) {
            if (auto i = owner_.tab_at(e.x, e.y)) owner_.user_select(*i);
        }
        return true;
    }
    void on_pointer_move(const ui::PointerMove& e) override {
        const auto i = owner_.tab_at(e.x, e.y);
        if (i == owner_.hovered_) return;
        owner_.hovered_ = i;
        owner_.style_tabs();
    }
    void on_hover(bool hovered) override {
        if (!hovered) owner_.hovered_.reset();
        Widget::on_hover(hovered);
    }
    bool on_key(const ui::KeyEvent& e) override {
        const std::size_t n = owner_.tabs_.size();
        if (!e.pressed || n == 0 || !owner_.enabled()) return false;
        const std::size_t at = owner_.selected_.value_or(0);
        switch (e.key) {
            case ui::Key::left: owner_.user_select((at + n - 1) % n); return true;
            case ui::Key::right: owner_.user_select((at + 1) % n); return true;
            case ui::Key::home: owner_.user_select(0); return true;
            case ui::Key::end: owner_.user_select(n - 1); return true;
            default: return false;
        }
    }

private:
    Tabs& owner_;
};

Tabs::Tabs(Context& ctx, ui::NodeId parent) : Widget(ctx, parent) {
    ui::NodeTree& t = tree();
    (void)t.set_direction(node(), ui::Direction::column);
    (void)t.set_cross_align(node(), ui::CrossAlign::stretch);
    strip_ = std::make_unique<Strip>(ctx, *this);
    rule_ = add_node(node());
    pages_ = add_node(node());
    // When the pages overflow, they give way (and scroll); the strip and its
    // rule keep their height, or the tab titles would be squeezed.
    (void)t.set_shrink(strip_->node(), 0);
    (void)t.set_shrink(rule_, 0);
    (void)t.set_direction(pages_, ui::Direction::column);
    (void)t.set_cross_align(pages_, ui::CrossAlign::stretch);
    (void)t.set_grow(pages_, 1);
    apply_style();
}

Tabs::~Tabs() = default;

ui::NodeId Tabs::add_tab(std::string_view title) {
    ui::NodeTree& t = tree();
    Tab tab;
    tab.box = add_node(strip_->node());
    tab.label = add_node(tab.box);
    tab.text = add_node(tab.label);
    tab.underline = add_node(tab.box);
    tab.page = add_node(pages_);
    (void)t.set_direction(tab.box, ui::Direction::column);
    (void)t.set_cross_align(tab.box, ui::CrossAlign::stretch);
    (void)t.set_cross_align(tab.label, ui::CrossAlign::center);
    ui::TextOptions one_line;
    one_line.wrap = false;
    one_line.max_lines = 1;
    (void)t.set_text_options(tab.text, one_line);
    (void)t.set_text(tab.text, title);
    (void)t.set_height(tab.underline, ui::Size::px(underline_height));
    (void)t.set_direction(tab.page, ui::Direction::column);
    (void)t.set_grow(tab.page, 1);
    (void)t.set_cross_align(tab.page, ui::CrossAlign::stretch);  // children span the width
    tabs_.push_back(tab);
    if (!selected_) selected_ = 0;
    (void)t.set_visible(tab.page, selected_ == tabs_.size() - 1);
    apply_style();
    return tab.page;
}

Status Tabs::set_title(std::size_t index, std::string_view title) {
    if (index >= tabs_.size()) return make_error(ErrorCode::invalid_argument, "Tabs::set_title: no such tab");
    return tree().set_text(tabs_[index].text, title);
}

Status Tabs::select(std::size_t index) {
    if (index >= tabs_.size()) {
        return make_error(ErrorCode::invalid_argument, "Tabs::select: tab " + std::to_string(index) +
                                                           " does not exist (" + std::to_string(tabs_.size()) +
                                                           " tabs)");
    }
    if (selected_ == index) return Ok{};
    if (selected_) (void)tree().set_visible(tabs_[*selected_].page, false);
    selected_ = index;
    (void)tree().set_visible(tabs_[index].page, true);
    style_tabs();
    return Ok{};
}

void Tabs::user_select(std::size_t index) {
    if (selected_ == index) return;
    (void)select(index);
    if (on_change) on_change(index);
}

ui::NodeId Tabs::page(std::size_t index) const { return index < tabs_.size() ? tabs_[index].page : ui::NodeId{}; }
ui::NodeId Tabs::tab_node(std::size_t index) const { return index < tabs_.size() ? tabs_[index].box : ui::NodeId{}; }
ui::NodeId Tabs::strip() const { return strip_->node(); }

std::optional<std::size_t> Tabs::tab_at(float x, float y) const {
    for (std::size_t i = 0; i < tabs_.size(); ++i) {
        const ui::Node* n = tree().get(tabs_[i].box);
        if (n && x >= n->abs_x && x < n->abs_x + n->rect.width && y >= n->abs_y && y < n->abs_y + n->rect.height) {
            return i;
        }
    }
    return std::nullopt;
}

void Tabs::style_tabs() {
    using R = ui::ColorRole;
    ui::NodeTree& t = tree();
    const ui::Theme& th = theme();
    const bool ring = strip_ && strip_->focused() && enabled();
    for (std::size_t i = 0; i < tabs_.size(); ++i) {
        const Tab& tab = tabs_[i];
        const bool on = selected_ == i, lit = hovered_ == i && enabled();
        (void)t.set_height(tab.label, ui::Size::px(th.control_height));
        (void)t.set_padding(tab.label, {th.padding * 2, 0, th.padding * 2, 0});
        (void)t.set_radii(tab.label, CornerRadii::all(th.control_radius));
        (void)t.set_fill(tab.label, lit && !on ? color(R::control_hover) : Rgba8{0, 0, 0, 0});
        (void)t.set_border(tab.label, on && ring ? th.focus_ring_width : 0, color(R::focus_ring));
        set_font_role(tab.text, ui::FontRoleName::body);
        R text = on || lit ? R::text : R::text_muted;
        if (!enabled()) text = R::text_disabled;
        (void)t.set_text_color(tab.text, color(text));
        (void)t.set_fill(tab.underline, on ? color(R::accent) : Rgba8{0, 0, 0, 0});
        (void)t.set_padding(tab.page, ui::Edges::all(th.padding * 1.5f));
        (void)t.set_gap(tab.page, th.gap);
    }
}

void Tabs::apply_style() {
    ui::NodeTree& t = tree();
    const ui::Theme& th = theme();
    if (strip_) {
        (void)t.set_gap(strip_->node(), th.gap / 2);
        (void)t.set_padding(strip_->node(), {th.padding, 0, th.padding, 0});
    }
    (void)t.set_height(rule_, ui::Size::px(th.border_width));
    (void)t.set_fill(rule_, color(ui::ColorRole::separator));
    style_tabs();
}

}  // namespace lucid::widgets
