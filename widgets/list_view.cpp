// Virtualization: slot k of the viewport always shows model row first + k,
// where first = floor(scroll / row height); the viewport's own scroll offset
// is only the remainder (less than one row). Scrolling within a row is
// paint-only; crossing a row boundary rebinds the slots' texts, each slot a
// relayout boundary (fixed width and height), so the work per step is a
// function of the slot count alone.
#include <lucid/widgets/list_view.hpp>

#include <algorithm>
#include <cmath>

namespace lucid::widgets {
namespace {

constexpr std::size_t npos = static_cast<std::size_t>(-1);
constexpr double wheel_rows = 3;  // rows per wheel step

constexpr const char* collapsed_glyph = "\u25B8";  // ▸
constexpr const char* expanded_glyph = "\u25BE";   // ▾

}  // namespace

ListView::ListView(Context& ctx, ui::NodeId parent, ListModel model)
    : Widget(ctx, parent), model_(std::move(model)), viewport_(add_node(node())), bar_(ctx, node(), Axis::vertical) {
    ui::NodeTree& t = tree();
    (void)t.set_cross_align(node(), ui::CrossAlign::stretch);
    (void)t.set_grow(viewport_, 1);
    (void)t.set_direction(viewport_, ui::Direction::column);
    (void)t.set_clip_children(viewport_, true);
    (void)bar_.set_visible(false);
    bar_.on_scroll = [this](double y) { apply_scroll(y); };
    count_ = model_.count ? model_.count() : 0;
    ctx.observe_layout(this);
    apply_style();
}

void ListView::set_model(ListModel model) {
    model_ = std::move(model);
    refresh();
}

float ListView::row_height() const { return row_height_ > 0 ? row_height_ : theme().control_height; }

Status ListView::set_row_height(float px) {
    if (!std::isfinite(px) || px <= 0) {
        return make_error(ErrorCode::invalid_argument, "ListView::set_row_height: the height must be finite and positive");
    }
    row_height_ = px;
    apply_style();  // slot heights: the next layout re-counts the slots
    return Ok{};
}

void ListView::show_disclosure(bool show) {
    disclosure_ = show;
    for (const Slot& s : slots_) (void)tree().set_visible(s.disclosure, show);
}

float ListView::viewport_height() const {
    const ui::Node* vp = tree().get(viewport_);
    return vp ? vp->rect.height : 0;
}

double ListView::max_scroll() const {
    return std::max(0.0, static_cast<double>(count_) * row_height() - viewport_height());
}

std::size_t ListView::first_visible_row() const {
    return static_cast<std::size_t>(std::floor(scroll_ / row_height()));
}

std::size_t ListView::page_rows() const {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(viewport_height() / row_height())));
}

void ListView::refresh() {
    count_ = model_.count ? model_.count() : 0;
    if (selected_ && *selected_ >= count_) selected_.reset();
    if (hovered_row_ && *hovered_row_ >= count_) hovered_row_.reset();
    if (laid_out_) after_layout();  // slots and range for the new count, now
}

void ListView::after_layout() {
    const ui::Node* vp = tree().get(viewport_);
    if (!vp) return;
    laid_out_ = true;
    const float h = vp->rect.height, rh = row_height();
    const auto fit = static_cast<std::size_t>(std::ceil(h / rh)) + 1;  // a partly shown row at each end
    ensure_slots(std::min(fit, count_), vp->rect.width);
    const double content = static_cast<double>(count_) * rh;
    (void)bar_.set_visible(content > h + 0.5);
    (void)bar_.set_range(content, h);
    apply_scroll(scroll_);
}

void ListView::ensure_slots(std::size_t count, float width) {
    ui::NodeTree& t = tree();
    const std::size_t had = slots_.size();
    while (slots_.size() < count) {
        Slot s;
        s.row = add_node(viewport_);
        s.disclosure = add_node(s.row);
        s.text = add_node(s.row);
        (void)t.set_cross_align(s.row, ui::CrossAlign::center);
        (void)t.set_shrink(s.row, 0);  // the slots overflow the viewport by design
        (void)t.set_visible(s.disclosure, disclosure_);
        ui::TextOptions centered;
        centered.wrap = false;
        centered.align = TextAlign::center;
        (void)t.set_text_options(s.disclosure, centered);
        ui::TextOptions one_line;
        one_line.wrap = false;
        one_line.max_lines = 1;
        one_line.ellipsis = true;
        (void)t.set_text_options(s.text, one_line);
        (void)t.set_grow(s.text, 1);
        slots_.push_back(s);
        bound_.push_back(npos);
    }
    if (slots_.size() > had) apply_style();  // sizes, fonts and colours of the new slots
    // Extra slots (the viewport got shorter) are hidden, not destroyed.
    for (std::size_t k = 0; k < slots_.size(); ++k) (void)t.set_visible(slots_[k].row, k < count);
    for (const Slot& s : slots_) (void)t.set_width(s.row, ui::Size::px(width));  // fixed: a relayout boundary
}

void ListView::apply_scroll(double px) {
    if (laid_out_) px = std::clamp(px, 0.0, max_scroll());
    scroll_ = snap_to_device_pixels(px, context().content_scale());
    bind();
    (void)bar_.set_position(scroll_);
}

void ListView::bind() {
    const float rh = row_height();
    const std::size_t first = first_visible_row();
    (void)tree().set_scroll(viewport_, 0, static_cast<float>(scroll_ - static_cast<double>(first) * rh));
    const float indent_step = theme().font(ui::FontRoleName::body).size_px + theme().gap;
    for (std::size_t k = 0; k < slots_.size(); ++k) {
        const Slot& s = slots_[k];
        const ui::Node* n = tree().get(s.row);
        if (!n || !n->layout.visible) continue;
        const std::size_t row = first + k;
        scratch_.text.clear();
        scratch_.indent = 0;
        scratch_.disclosure = Disclosure::none;
        if (row < count_ && model_.row) model_.row(row, scratch_);
        bound_[k] = row < count_ ? row : npos;
        (void)tree().set_text(s.text, scratch_.text);
        const char* glyph = scratch_.disclosure == Disclosure::collapsed  ? collapsed_glyph
                            : scratch_.disclosure == Disclosure::expanded ? expanded_glyph
                                                                          : "";
        (void)tree().set_text(s.disclosure, glyph);
        const float left = theme().padding + static_cast<float>(scratch_.indent) * indent_step;
        (void)tree().set_padding(s.row, {left, 0, theme().padding, 0});
        style_slot(k);
    }
}

void ListView::style_slot(std::size_t k) {
    using R = ui::ColorRole;
    const Slot& s = slots_[k];
    const std::size_t row = bound_[k];
    Rgba8 fill{0, 0, 0, 0};
    if (row != npos && selected_ == row) fill = color(R::selection);
    else if (row != npos && hovered_row_ == row && enabled()) fill = color(R::control_hover);
    (void)tree().set_fill(s.row, fill);
    (void)tree().set_text_color(s.text, color(enabled() ? R::text : R::text_disabled));
    (void)tree().set_text_color(s.disclosure, color(R::text_muted));
}

void ListView::apply_style() {
    using R = ui::ColorRole;
    ui::NodeTree& t = tree();
    const ui::Theme& th = theme();
    const bool ring = focused() && enabled();
    (void)t.set_fill(node(), color(R::field));
    (void)t.set_border(node(), ring ? th.focus_ring_width : th.border_width,
                       color(ring ? R::focus_ring : R::control_border));
    (void)t.set_radii(node(), CornerRadii::all(th.control_radius));
    (void)t.set_padding(node(), ui::Edges::all(th.border_width));
    (void)t.set_radii(viewport_, CornerRadii::all(std::max(0.0f, th.control_radius - th.border_width)));
    bar_.set_enabled(enabled());
    const float disclosure_width = th.font(ui::FontRoleName::body).size_px;
    for (std::size_t k = 0; k < slots_.size(); ++k) {
        const Slot& s = slots_[k];
        (void)t.set_height(s.row, ui::Size::px(row_height()));
        (void)t.set_gap(s.row, th.gap);
        (void)t.set_width(s.disclosure, ui::Size::px(disclosure_width));
        set_font_role(s.disclosure, ui::FontRoleName::body);
        set_font_role(s.text, ui::FontRoleName::body);
        style_slot(k);
    }
}

Status ListView::select(std::optional<std::size_t> row, bool reveal) {
    if (row && *row >= count_) {
        return make_error(ErrorCode::invalid_argument, "ListView::select: row " + std::to_string(*row) +
                                                           " is past the last row (" + std::to_string(count_) +
                                                           " rows)");
    }
    selected_ = row;
    for (std::size_t k = 0; k < slots_.size(); ++k) style_slot(k);
    if (row && reveal) return scroll_to_row(*row);
    return Ok{};
}

Status ListView::scroll_to_row(std::size_t row) {
    if (row >= count_) {
        return make_error(ErrorCode::invalid_argument, "ListView::scroll_to_row: the row is past the last row");
    }
    const double rh = row_height(), top = static_cast<double>(row) * rh;
    double offset = scroll_;
    if (top + rh > offset + viewport_height()) offset = top + rh - viewport_height();
    if (top < offset) offset = top;
    apply_scroll(offset);
    return Ok{};
}

Status ListView::set_scroll(double px) {
    if (!std::isfinite(px)) return make_error(ErrorCode::invalid_argument, "ListView::set_scroll: the offset must be finite");
    apply_scroll(px);
    return Ok{};
}

std::optional<std::size_t> ListView::row_at(float y) const {
    const ui::Node* vp = tree().get(viewport_);
    if (!vp) return std::nullopt;
    const double rel = y - vp->abs_y;
    if (rel < 0 || rel >= vp->rect.height) return std::nullopt;
    const auto row = static_cast<std::size_t>(std::floor((rel + scroll_) / row_height()));
    return row < count_ ? std::optional<std::size_t>(row) : std::nullopt;
}

void ListView::user_select(std::size_t row, bool reveal) {
    if (selected_ == row) return;
    (void)select(row, reveal);
    if (on_select) on_select(row);
}

bool ListView::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (e.button != ui::PointerButton::left || !enabled()) return false;
    if (!e.pressed) return true;
    const std::optional<std::size_t> row = row_at(e.y);
    if (!row) return true;
    const std::size_t k = *row - first_visible_row();
    if (disclosure_ && k < slots_.size()) {
        const ui::Node* d = tree().get(slots_[k].disclosure);
        const bool has = d && !d->text.empty();
        if (has && e.x >= d->abs_x && e.x < d->abs_x + d->rect.width) {
            if (on_toggle) on_toggle(*row);
            return true;
        }
    }
    user_select(*row);
    if (on_click) on_click(*row);
    return true;
}

void ListView::on_pointer_move(const ui::PointerMove& e) {
    const std::optional<std::size_t> row = row_at(e.y);
    if (row && select_on_hover_ && enabled()) user_select(*row, false);  // the view holds still under the pointer
    hover_row(row);
}

void ListView::hover_row(std::optional<std::size_t> row) {
    if (row == hovered_row_) return;
    hovered_row_ = row;
    for (std::size_t k = 0; k < slots_.size(); ++k) style_slot(k);
}

void ListView::on_hover(bool hovered) {
    if (!hovered) hovered_row_.reset();
    Widget::on_hover(hovered);
}

bool ListView::on_scroll(const ui::Scroll& e) {
    if (!enabled()) return false;
    const double before = scroll_;
    apply_scroll(scroll_ - e.dy * wheel_rows * row_height());
    if (scroll_ == before) return false;
    // The rows moved under a pointer that did not: the highlight follows the
    // row now under it (a wheel sends no pointer move).
    if (hovered()) hover_row(row_at(e.y));
    return true;
}

bool ListView::on_key(const ui::KeyEvent& e) {
    if (!e.pressed || !enabled() || count_ == 0) return false;
    const std::size_t last = count_ - 1, page = page_rows();
    const bool none = !selected_;
    const std::size_t at = none ? 0 : *selected_;
    std::size_t target;
    switch (e.key) {
        case ui::Key::up: target = none || at == 0 ? 0 : at - 1; break;
        case ui::Key::down: target = none ? 0 : std::min(at + 1, last); break;
        case ui::Key::home: target = 0; break;
        case ui::Key::end: target = last; break;
        case ui::Key::page_up: target = none || at < page ? 0 : at - page; break;
        case ui::Key::page_down: target = none ? 0 : std::min(at + page, last); break;
        case ui::Key::enter:
            if (none) return false;
            if (on_activate) on_activate(at);
            return true;
        default: return false;
    }
    user_select(target);
    (void)scroll_to_row(target);  // also when it was selected already but scrolled away
    return true;
}

}  // namespace lucid::widgets
