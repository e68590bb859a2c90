// [SECTION] Construction and style
// [SECTION] The view: own layout, caret, selection, scroll
// [SECTION] Keys and text
// [SECTION] Pointer
#include <lucid/widgets/editable_text.hpp>

#include <algorithm>
#include <cmath>

namespace lucid::widgets {

// [SECTION] Construction and style

EditableText::EditableText(Context& ctx, ui::NodeId parent, bool multiline)
    : Widget(ctx, parent), edit_(multiline), viewport_(add_node(node())), highlight_(ctx.tree(), viewport_) {
    ui::NodeTree& t = tree();
    (void)t.set_clip_children(viewport_, true);
    (void)t.set_grow(viewport_, 1);
    // A column bounds the text node by the viewport's width, where a
    // TextArea wraps; a row leaves a TextField's line its natural width.
    (void)t.set_direction(viewport_, multiline ? ui::Direction::column : ui::Direction::row);
    placeholder_ = add_node(viewport_);
    text_node_ = add_node(viewport_);
    caret_ = add_node(viewport_);
    ui::TextOptions text_options;
    text_options.wrap = multiline;
    (void)t.set_text_options(text_node_, text_options);
    ui::TextOptions placeholder_options = text_options;
    placeholder_options.ellipsis = !multiline;  // a long hint is cut, not scrolled
    (void)t.set_text_options(placeholder_, placeholder_options);
    (void)t.set_anchor(placeholder_, ui::Anchor::top_left);
    if (!multiline) (void)t.set_shrink(text_node_, 0);  // wider than the viewport: it scrolls
    (void)t.set_anchor(caret_, ui::Anchor::top_left);
    (void)t.set_visible(caret_, false);
    for (ui::NodeId n : {viewport_, placeholder_, text_node_, caret_}) (void)t.set_hit_testable(n, false);
    ctx.observe_layout(this);
}

void EditableText::apply_style() {
    using R = ui::ColorRole;
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    const bool active = focused() && enabled();
    (void)t.set_fill(node(), color(R::field));
    (void)t.set_radii(node(), CornerRadii::all(th.control_radius));
    const float border = rejection_ || active ? th.focus_ring_width : th.border_width;
    (void)t.set_border(node(), border, color(rejection_ ? R::error : active ? R::focus_ring : R::control_border));
    set_font_role(text_node_, font_);
    set_font_role(placeholder_, font_);
    (void)t.set_text_color(text_node_, color(enabled() ? R::text : R::text_disabled));
    (void)t.set_text_color(placeholder_, color(enabled() ? R::text_muted : R::text_disabled));
    (void)t.set_fill(caret_, color(R::caret));
    (void)t.set_width(caret_, ui::Size::px(caret_width()));

    // A new font or size: new line height, new layout.
    const ui::FontRole& role = th.font(font_);
    if (role.font != chain_ || role.size_px != size_px_) {
        chain_ = role.font;
        size_px_ = role.size_px;
        line_height_ = role.size_px;  // without fonts; nothing is drawn then anyway
        if (FontFallback* chain = context().font_chain(role.font)) {
            if (auto empty_line = measure_text(*chain, {}, role.size_px)) {
                line_height_ = static_cast<float>(empty_line->height);
            }
        }
        index_stale_ = true;
        (void)t.set_height(caret_, ui::Size::px(line_height_));
        if (!edit_.multiline()) (void)t.set_height(viewport_, ui::Size::px(line_height_));
    }
    refresh(false);
}

float EditableText::caret_width() const {
    // As thick as a border: 1 px in the built-in themes, never thinner.
    return std::max(1.0f, theme().border_width);
}

Status EditableText::set_text(std::string_view utf8) {
    if (utf8 == edit_.text()) return Ok{};  // keeps caret, selection and undo history
    if (auto ok = edit_.set_text(utf8); !ok) return ok;
    affinity_ = CaretAffinity::downstream;
    goal_x_.reset();
    if (rejection_) {
        rejection_.reset();
        apply_style();
    }
    refresh(false);
    return Ok{};
}

void EditableText::set_placeholder(std::string_view utf8) { (void)tree().set_text(placeholder_, utf8); }

void EditableText::set_font(ui::FontRoleName font) {
    font_ = font;
    apply_style();
}

void EditableText::set_validator(std::function<Status(std::string_view)> validate) {
    edit_.validate = std::move(validate);
}

Status EditableText::select(std::size_t anchor, std::size_t caret) {
    if (auto ok = edit_.select(anchor, caret); !ok) return ok;
    finish_move();
    return Ok{};
}

void EditableText::select_all() {
    edit_.select_all();
    finish_move();
}

// [SECTION] The view: own layout, caret, selection, scroll

void EditableText::index_text_now() {
    const TextEdit::Change& change = edit_.last_change();
    const bool one_edit = !index_stale_ && !lines_.empty() && edit_.revision() == indexed_revision_ + 1;
    indexed_revision_ = edit_.revision();
    index_stale_ = false;
    view_.valid = probe_.valid = false;
    const ui::FontRole& role = theme().font(font_);
    fonts_ = context().font_chain(role.font);
    if (!fonts_ || (edit_.multiline() && !laid_out_)) {
        // A TextArea has no wrap width before its first layout: it has no
        // lines until then (Home and End go to the ends of the text).
        lines_ = {};
        index_stale_ = fonts_ != nullptr;
        return;
    }
    if (one_edit && lines_.update(*fonts_, edit_.text(), change.at, change.removed, change.inserted)) return;
    // Exactly what ui/layout.cpp asks for the text node: no width bound on a
    // TextField's line, the viewport's width for a TextArea.
    TextLayoutOptions options;
    options.wrap = edit_.multiline();
    if (options.wrap) options.max_width = view_w_;
    if (!lines_.reset(*fonts_, edit_.text(), role.size_px, options)) lines_ = {};
}

bool EditableText::build_window(LineWindow& w, std::size_t first, std::size_t count) const {
    w.valid = fonts_ && !lines_.empty() && layout_lines(w.layout, *fonts_, edit_.text(), lines_, first, count);
    if (!w.valid) {
        w = {};
        return false;
    }
    w.first = std::min(first, lines_.size() - 1);
    w.count = w.layout.lines.size();
    w.begin = lines_.line(w.first).begin;
    return true;
}

bool EditableText::covers(const LineWindow& w, std::size_t lo, std::size_t hi) const {
    const std::size_t last = lines_.empty() ? 0 : lines_.size() - 1;
    return w.valid && (lo > w.first || w.first == 0) && (hi + 1 < w.first + w.count || w.first + w.count > last);
}

double EditableText::row_middle(const LineWindow& w, std::size_t line) {
    return (static_cast<double>(line - w.first) + 0.5) * w.layout.line_height;
}

const EditableText::LineWindow& EditableText::window_around(std::size_t lo, std::size_t hi) const {
    const std::size_t last = lines_.empty() ? 0 : lines_.size() - 1;
    if (covers(view_, lo, hi)) return view_;
    if (!covers(probe_, lo, hi)) {
        const std::size_t first = lo > 0 ? lo - 1 : 0;
        (void)build_window(probe_, first, std::min(hi + 1, last) - first + 1);
    }
    return probe_;
}

void EditableText::place_view() {
    ui::NodeTree& t = tree();
    if (lines_.empty()) {
        view_ = {};
        (void)t.set_text(text_node_, {});
        return;
    }
    // The lines in view, and view_margin_lines above and below them:
    // scrolling by fewer lines lays nothing out again, and every edit lays
    // the window out again (bench_faults: a window of a page on each side
    // made a keystroke 2.9 ms, one of 8 lines 1.7 ms, in a 500 px area).
    const bool multi = edit_.multiline();
    const std::size_t top = multi ? lines_.line_at_y(scroll_y_) : 0;
    const std::size_t bottom = multi && laid_out_ ? lines_.line_at_y(scroll_y_ + view_h_) : top;
    const std::size_t last = lines_.size() - 1;
    if (!covers(view_, top, bottom)) {
        const std::size_t first = top > view_margin_lines ? top - view_margin_lines : 0;
        (void)build_window(view_, first, std::min(last, bottom + view_margin_lines) - first + 1);
    }
    if (!view_.valid) {
        (void)t.set_text(text_node_, {});
        return;
    }
    const std::size_t end = lines_.line(view_.first + view_.count - 1).end;
    (void)t.set_text(text_node_, std::string_view(edit_.text()).substr(view_.begin, end - view_.begin));
    if (multi) {
        // Where the window's first line is, and the rest of the text below
        // it, so the viewport's content is as tall as the whole text.
        const double above = static_cast<double>(view_.first) * lines_.line_height();
        (void)t.set_margin(text_node_, ui::Edges{0, static_cast<float>(above), 0, 0});
        (void)t.set_height(text_node_, ui::Size::px(static_cast<float>(lines_.height() - above)));
    }
}

CaretRect EditableText::caret_rect_of(Caret caret) const {
    if (lines_.empty()) return {};
    const std::size_t line = lines_.line_of(caret);
    const LineWindow& w = window_around(line, line);
    if (!w.valid) return {};
    CaretRect r = caret_rect(w.layout, Caret{caret.index > w.begin ? caret.index - w.begin : 0, caret.affinity});
    r.line += w.first;
    r.top = static_cast<double>(r.line) * lines_.line_height();
    return r;
}

std::optional<Caret> EditableText::hit(double x, double y) const {
    if (!std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
    if (lines_.empty()) return Caret{};
    const std::size_t line = lines_.line_at_y(y);
    const LineWindow& w = window_around(line, line);
    if (!w.valid) return Caret{};
    // The middle of the line's row in the window: the same line whatever y
    // was within it.
    const auto at = hit_test(w.layout, x, row_middle(w, line));
    if (!at) return std::nullopt;
    return Caret{at->index + w.begin, at->affinity};
}

void EditableText::refresh(bool reveal) {
    ui::NodeTree& t = tree();
    if (edit_.revision() != indexed_revision_ || index_stale_) {
        (void)t.set_visible(placeholder_, edit_.text().empty());
        index_text_now();
    }
    const CaretRect at = caret_rect_of(Caret{edit_.caret(), affinity_});
    if (reveal && laid_out_) {
        const auto [x, y] = revealing(at);
        apply_scroll(x, y);
    } else {
        apply_scroll(scroll_x_, scroll_y_);  // the text may have become shorter
    }
    place_view();
    const bool active = focused() && enabled();
    (void)t.set_anchor(caret_, ui::Anchor::top_left, static_cast<float>(at.x), static_cast<float>(at.top));
    (void)t.set_visible(caret_, active);
    if (active && edit_.has_selection() && view_.valid) {
        // Only the lines of the view window: the highlight shows no others.
        const std::size_t end = lines_.line(view_.first + view_.count - 1).end;
        const auto clip = [&](std::size_t i) { return std::clamp(i, view_.begin, end) - view_.begin; };
        selection_rects(view_.layout, clip(edit_.anchor()), clip(edit_.caret()), rects_);
        const double above = static_cast<double>(view_.first) * lines_.line_height();
        for (TextRect& r : rects_) r.y += above;
        const double bottom = laid_out_ ? scroll_y_ + view_h_ : ui::unbounded;
        highlight_.show(rects_, 0, 0, color(ui::ColorRole::selection), scroll_y_, bottom);
    } else {
        highlight_.hide();
    }
}

std::pair<float, float> EditableText::revealing(const CaretRect& at) const {
    float x = scroll_x_, y = scroll_y_;
    if (edit_.multiline()) {
        const float top = static_cast<float>(at.top), bottom = static_cast<float>(at.top + at.height);
        if (top < y) y = top;
        else if (bottom > y + view_h_) y = bottom - view_h_;
    } else {
        const float left = static_cast<float>(at.x), right = left + caret_width();
        if (left < x) x = left;
        else if (right > x + view_w_) x = right - view_w_;
    }
    return {x, y};
}

void EditableText::apply_scroll(float x, float y) {
    float max_x = 0, max_y = 0;
    if (laid_out_ && !lines_.empty()) {
        if (edit_.multiline()) {
            max_y = std::max(0.0f, static_cast<float>(lines_.height()) - view_h_);
        } else {
            const double end = caret_rect_of(Caret{edit_.text().size()}).x;
            max_x = std::max(0.0f, static_cast<float>(end) + caret_width() - view_w_);
        }
    }
    scroll_x_ = std::clamp(x, 0.0f, max_x);
    scroll_y_ = std::clamp(y, 0.0f, max_y);
    (void)tree().set_scroll(viewport_, scroll_x_, scroll_y_);
    on_scrolled();
}

void EditableText::scroll_to(float x, float y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    apply_scroll(x, y);
    refresh(false);  // the view window and the highlight follow the lines in view
}

void EditableText::after_layout() {
    const ui::Node* v = tree().get(viewport_);
    if (!v || (laid_out_ && v->rect.width == view_w_ && v->rect.height == view_h_)) return;
    // The text node wraps at the viewport's width: the index must too.
    if (edit_.multiline() && (!laid_out_ || v->rect.width != view_w_)) index_stale_ = true;
    laid_out_ = true;
    view_w_ = v->rect.width;
    view_h_ = v->rect.height;
    view_.valid = false;  // a new height: other lines in view
    refresh(focused());
}

void EditableText::finish_move() {
    goal_x_.reset();
    refresh(true);
}

void EditableText::finish_edit(const Result<bool>& outcome) {
    if (!outcome) {
        rejection_ = outcome.error();
        apply_style();  // the error border
        if (on_reject) on_reject(*rejection_);
        return;
    }
    if (!*outcome) return;
    affinity_ = CaretAffinity::downstream;
    goal_x_.reset();
    if (rejection_) {
        rejection_.reset();
        apply_style();
    }
    refresh(true);
    if (on_change) on_change(edit_.text());  // last: it may change this widget
}

// [SECTION] Keys and text

void EditableText::move_vertically(std::ptrdiff_t lines, bool extend) {
    if (lines_.empty()) return;
    const Caret caret{edit_.caret(), affinity_};
    if (!goal_x_) goal_x_ = caret_rect_of(caret).x;
    // caret_move_lines()'s rules on the whole text: past the first line to
    // the start, past the last to the end, else the caret nearest the goal.
    const auto from = static_cast<std::ptrdiff_t>(lines_.line_of(caret));
    const auto last = static_cast<std::ptrdiff_t>(lines_.size()) - 1;
    Caret to;
    if (lines < -from) {
        to = Caret{0};
    } else if (lines > last - from) {
        to = Caret{edit_.text().size()};
    } else {
        const auto line = static_cast<std::size_t>(from + lines);
        const auto landed = hit(*goal_x_, (static_cast<double>(line) + 0.5) * lines_.line_height());
        if (!landed) return;
        to = *landed;
    }
    edit_.move_to(to.index, extend);
    affinity_ = to.affinity;
    refresh(true);  // the goal column stays for the next vertical move
}

std::optional<Caret> EditableText::visual_step(bool left, bool extend) const {
    if (lines_.empty()) return std::nullopt;
    const std::size_t line = lines_.line_of(Caret{edit_.caret(), affinity_});
    const LineWindow& w = window_around(line, line);
    if (!w.valid) return std::nullopt;
    const Caret caret{edit_.caret() > w.begin ? edit_.caret() - w.begin : 0, affinity_};
    const TextLine& on = w.layout.lines[caret_line(w.layout, caret)];
    if (!on.bidi && !on.rtl) return std::nullopt;
    if (edit_.has_selection() && !extend) {
        // Collapses to the side moved towards, as the paragraph runs.
        return Caret{left != on.rtl ? edit_.selection_start() : edit_.selection_end()};
    }
    // The window holds the lines on each side, where a move past the line's
    // end goes (or the text ends there).
    const Caret to = left ? caret_visual_left(w.layout, caret) : caret_visual_right(w.layout, caret);
    return Caret{to.index + w.begin, to.affinity};
}

bool EditableText::on_key(const ui::KeyEvent& e) {
    if (!e.pressed || !enabled()) return false;
    using K = ui::Key;
    const bool shift = (e.mods & ui::mod_shift) != 0;
    const bool ctrl = (e.mods & (ui::mod_control | ui::mod_super)) != 0;
    const bool multi = edit_.multiline();
    const Caret caret{edit_.caret(), affinity_};
    ui::Platform& platform = context().platform();
    switch (e.key) {
        case K::left:
        case K::right: {
            const bool left = e.key == K::left;
            std::optional<Caret> to;
            if (!ctrl) to = visual_step(left, shift);  // words stay in text order
            if (to) {
                edit_.move_to(to->index, shift);
                affinity_ = to->affinity;
            } else {
                if (left) edit_.move_left(ctrl, shift);
                else edit_.move_right(ctrl, shift);
                affinity_ = CaretAffinity::downstream;
            }
            finish_move();
            return true;
        }
        case K::home:
        case K::end: {
            Caret to;
            const IndexedLine line = lines_.empty() ? IndexedLine{0, edit_.text().size(), false}
                                                    : lines_.line(lines_.line_of(caret));
            if (e.key == K::home) to = ctrl && multi ? Caret{0} : Caret{line.begin};  // caret_home()
            else if (ctrl && multi) to = Caret{edit_.text().size()};
            else to = Caret{line.end, line.wrapped ? CaretAffinity::upstream : CaretAffinity::downstream};  // caret_end()
            edit_.move_to(to.index, shift);
            affinity_ = to.affinity;
            finish_move();
            return true;
        }
        case K::up:
        case K::down:
            if (!multi) return false;
            move_vertically(e.key == K::up ? -1 : 1, shift);
            return true;
        case K::page_up:
        case K::page_down: {
            if (!multi) return false;
            const auto page = static_cast<std::ptrdiff_t>(
                std::max(1.0f, line_height_ > 0 ? std::floor(view_h_ / line_height_) : 1.0f));
            move_vertically(e.key == K::page_up ? -page : page, shift);
            return true;
        }
        case K::backspace: finish_edit(edit_.backspace(ctrl)); return true;
        case K::delete_key:
            finish_edit(shift && !ctrl ? edit_.cut(platform) : edit_.delete_forward(ctrl));
            return true;
        case K::enter: return on_enter();
        case K::insert:
            if (ctrl) edit_.copy(platform);
            else if (shift) finish_edit(edit_.paste(platform));
            return ctrl || shift;
        default: return ctrl && on_shortcut(e.key, shift);
    }
}

bool EditableText::on_shortcut(ui::Key key, bool shift) {
    ui::Platform& platform = context().platform();
    switch (key) {
        case ui::Key::a: select_all(); return true;
        case ui::Key::c: edit_.copy(platform); return true;
        case ui::Key::x: finish_edit(edit_.cut(platform)); return true;
        case ui::Key::v: finish_edit(edit_.paste(platform)); return true;
        // With nothing of its own to undo or redo, the key is left to the
        // application's shortcuts (a document's Edit > Undo).
        case ui::Key::z:
            if (!(shift ? edit_.can_redo() : edit_.can_undo())) return false;
            finish_edit(shift ? edit_.redo() : edit_.undo());
            return true;
        case ui::Key::y:
            if (!edit_.can_redo()) return false;
            finish_edit(edit_.redo());
            return true;
        default: return false;
    }
}

bool EditableText::on_text(const ui::TextInput& e) {
    // Control characters are keys (Enter, Tab), not text: leave them.
    if (!enabled() || !TextEdit::is_typeable(e.code_point)) return false;
    finish_edit(edit_.type(e.code_point));
    return true;
}

void EditableText::on_focus(bool focused) {
    if (!focused) dragging_ = false;
    Widget::on_focus(focused);  // restyles, which shows or hides caret and selection
}

// [SECTION] Pointer

std::pair<double, double> EditableText::local(float x, float y) const {
    const ui::Node* v = tree().get(viewport_);
    const ui::Node* t = tree().get(text_node_);
    if (!v || !t) return {0, 0};
    // The text node's margin moves it down to its window's first line; the
    // text's own origin is above it by that much.
    const double origin_y = t->rect.y - t->layout.margin.top;
    return {x - v->abs_x + scroll_x_ - t->rect.x, y - v->abs_y + scroll_y_ - origin_y};
}

bool EditableText::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (!enabled() || e.button != ui::PointerButton::left) return false;
    if (!e.pressed) {
        dragging_ = false;
        return true;
    }
    const auto [x, y] = local(e.x, e.y);
    const auto hit = this->hit(x, y);
    if (!hit) return true;  // a point that is not finite: nothing to place
    if (e.clicks >= 3 && edit_.multiline() && !lines_.empty()) {
        // The line under the point, as caret_home() and caret_end() have it.
        const IndexedLine& line = lines_.line(lines_.line_of(*hit));
        (void)edit_.select(line.begin, line.end);  // caret stops: always boundaries
        affinity_ = line.wrapped ? CaretAffinity::upstream : CaretAffinity::downstream;
    } else if (e.clicks >= 3) {
        edit_.select_all();
        affinity_ = CaretAffinity::downstream;
    } else if (e.clicks == 2) {
        const std::size_t line = lines_.line_at_y(y);
        const LineWindow& w = window_around(line, line);
        const auto cluster = w.valid ? cluster_under(w.layout, x, row_middle(w, line)) : std::nullopt;
        edit_.select_word_at(cluster ? *cluster + w.begin : hit->index);
        affinity_ = CaretAffinity::downstream;
    } else {
        edit_.move_to(hit->index, (e.mods & ui::mod_shift) != 0);
        affinity_ = hit->affinity;
    }
    dragging_ = e.clicks == 1;  // a drag after a double click keeps the word
    finish_move();
    return true;
}

void EditableText::on_pointer_move(const ui::PointerMove& e) {
    if (!dragging_) return;
    const auto [x, y] = local(e.x, e.y);
    const auto hit = this->hit(x, y);
    if (!hit) return;
    edit_.move_to(hit->index, true);
    affinity_ = hit->affinity;
    finish_move();  // past the viewport's edge the view follows the caret
}

}  // namespace lucid::widgets
