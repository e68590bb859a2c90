// Selection geometry comes from the text node's own layout (the one that is
// drawn), read after a frame: pointer events always follow a frame, and
// after_layout() redraws the highlight when the text is laid out again
// (a rewrap at a new width moves the selected glyphs).
#include <lucid/widgets/label.hpp>

#include <lucid/text/text_hit_test.hpp>
#include <lucid/text/utf8.hpp>

namespace lucid::widgets {

Label::Label(Context& ctx, ui::NodeId parent, std::string_view text, ui::FontRoleName font, ui::ColorRole color)
    : Widget(ctx, parent), font_(font), color_(color), highlight_(ctx.tree(), node()) {
    // A column, so the text node is bounded by the width the label is given
    // and wraps there.
    (void)tree().set_direction(node(), ui::Direction::column);
    text_node_ = add_node(node());
    // Only a selectable label takes the pointer (on node(), the handler's
    // node); otherwise presses and hover pass to what it sits on (a button,
    // a list row).
    (void)tree().set_hit_testable(node(), false);
    (void)tree().set_hit_testable(text_node_, false);
    set_text(text);
    apply_style();
}

void Label::set_text(std::string_view utf8) {
    std::string repaired = repair_utf8(utf8);
    if (repaired == selection_.text()) return;  // a label refreshed with its own text keeps its selection
    (void)selection_.set_text(repaired);  // valid after repair: cannot fail
    (void)tree().set_text(text_node_, selection_.text());
    dragging_ = false;
    highlight_.hide();
}

ui::TextOptions Label::options() const {
    const ui::Node* n = tree().get(text_node_);
    return n ? n->layout.text : ui::TextOptions{};
}

void Label::set_options(const ui::TextOptions& o) { (void)tree().set_text_options(text_node_, o); }

void Label::set_font(ui::FontRoleName font) {
    font_ = font;
    apply_style();
}

void Label::set_color(ui::ColorRole color) {
    color_ = color;
    apply_style();
}

void Label::set_wrap(bool wrap) {
    ui::TextOptions o = options();
    o.wrap = wrap;
    set_options(o);
}

void Label::set_max_lines(std::uint32_t lines) {
    ui::TextOptions o = options();
    o.max_lines = lines;
    set_options(o);
}

void Label::set_ellipsis(bool ellipsis) {
    ui::TextOptions o = options();
    o.ellipsis = ellipsis;
    set_options(o);
}

void Label::set_align(TextAlign align) {
    ui::TextOptions o = options();
    o.align = align;
    set_options(o);
}

void Label::set_selectable(bool selectable) {
    if (selectable_ == selectable) return;
    selectable_ = selectable;
    (void)tree().set_hit_testable(node(), selectable);
    if (selectable) context().observe_layout(this);
    else clear_selection();
    if (!focusable() && focused()) context().input().clear_focus();
}

Status Label::select(std::size_t anchor, std::size_t caret) {
    if (auto ok = selection_.select(anchor, caret); !ok) return ok;
    show_selection();
    return Ok{};
}

void Label::select_all() {
    selection_.select_all();
    show_selection();
}

void Label::clear_selection() {
    selection_.move_to(selection_.caret(), false);
    show_selection();
}

void Label::show_selection() {
    const ui::Node* n = tree().get(text_node_);
    if (!n || !selection_.has_selection() || n->text.empty()) {
        highlight_.hide();
        return;
    }
    selection_rects(n->text_layout, selection_.anchor(), selection_.caret(), rects_);
    highlighted_layout_ = n->layout_count;
    const float dx = n->rect.x, dy = n->rect.y;
    // show() may create nodes, which moves every node in memory: `n` is stale after it.
    highlight_.show(rects_, dx, dy, color(ui::ColorRole::selection));
}

void Label::after_layout() {
    if (!selection_.has_selection()) return;
    const ui::Node* n = tree().get(text_node_);
    if (n && n->layout_count != highlighted_layout_) show_selection();
}

void Label::apply_style() {
    set_font_role(text_node_, font_);
    (void)tree().set_text_color(text_node_, color(enabled() ? color_ : ui::ColorRole::text_disabled));
    if (selection_.has_selection()) show_selection();  // the selection colour may have changed
}

std::optional<std::size_t> Label::offset_at(float x, float y, bool cluster) const {
    const ui::Node* n = tree().get(text_node_);
    if (!n || n->text.empty()) return 0;
    const double lx = x - n->abs_x, ly = y - n->abs_y;
    if (cluster) return cluster_under(n->text_layout, lx, ly);
    const auto hit = hit_test(n->text_layout, lx, ly);
    if (!hit) return std::nullopt;
    return hit->index;
}

bool Label::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (!focusable() || e.button != ui::PointerButton::left) return false;
    if (!e.pressed) {
        dragging_ = false;
        return true;
    }
    const auto at = offset_at(e.x, e.y, e.clicks == 2);
    if (!at) return true;  // a point that is not finite: nothing to select
    if (e.clicks >= 3) {
        selection_.select_all();
    } else if (e.clicks == 2) {
        selection_.select_word_at(*at);
    } else {
        selection_.move_to(*at, (e.mods & ui::mod_shift) != 0);
    }
    dragging_ = e.clicks == 1;  // a drag after a double click keeps the word
    show_selection();
    return true;
}

void Label::on_pointer_move(const ui::PointerMove& e) {
    if (!dragging_) return;
    const auto at = offset_at(e.x, e.y, false);
    if (!at) return;
    selection_.move_to(*at, true);
    show_selection();
}

bool Label::on_key(const ui::KeyEvent& e) {
    if (!e.pressed || !focusable() || !(e.mods & ui::mod_control)) return false;
    if (e.key == ui::Key::a) {
        select_all();
        return true;
    }
    if (e.key == ui::Key::c || e.key == ui::Key::insert) {
        selection_.copy(context().platform());
        return true;
    }
    return false;
}

void Label::on_focus(bool focused) {
    Widget::on_focus(focused);
    if (!focused) clear_selection();
}

}  // namespace lucid::widgets
