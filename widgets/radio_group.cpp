#include <lucid/widgets/radio_group.hpp>

#include <cmath>
#include <string>

namespace lucid::widgets {

RadioOption::RadioOption(Context& ctx, RadioGroup& group, std::size_t index, std::string_view text)
    : LabeledControl(ctx, group.node()), group_(group), index_(index) {
    dot_ = add_node(indicator());
    set_text(text);
    apply_style();
}

bool RadioOption::selected() const { return group_.selected() == index_; }

// One Tab stop per group: the selected option.
bool RadioOption::focusable() const { return enabled() && selected(); }

void RadioOption::activate() { group_.select_from_user(index_); }

void RadioOption::apply_style() {
    const ui::Theme& th = theme();
    ui::NodeTree& t = tree();
    using R = ui::ColorRole;
    style_row_and_label();

    // The ring matches the checkbox's box (two thirds of a control), the dot
    // is two fifths of the ring.
    const float side = std::round(th.control_height * 2 / 3), dot = std::round(side * 2 / 5);
    const bool on = selected();
    const ui::NodeId ring = indicator();
    (void)t.set_width(ring, ui::Size::px(side));
    (void)t.set_height(ring, ui::Size::px(side));
    style_control_box(ring, on && enabled(), side / 2);
    (void)t.set_width(dot_, ui::Size::px(dot));
    (void)t.set_height(dot_, ui::Size::px(dot));
    (void)t.set_anchor(dot_, ui::Anchor::center);
    (void)t.set_radii(dot_, CornerRadii::all(dot / 2));
    (void)t.set_fill(dot_, !on ? Rgba8{0, 0, 0, 0} : color(enabled() ? R::text_on_accent : R::text_disabled));
}

RadioGroup::RadioGroup(Context& ctx, ui::NodeId parent, const std::vector<std::string>& options)
    : Widget(ctx, parent) {
    (void)tree().set_direction(node(), ui::Direction::column);
    if (!options.empty()) selected_ = 0;
    options_.reserve(options.size());
    for (std::size_t i = 0; i < options.size(); ++i) {
        options_.push_back(std::make_unique<RadioOption>(ctx, *this, i, options[i]));
    }
    apply_style();
}

// The options go first: their nodes hang under ours.
RadioGroup::~RadioGroup() { options_.clear(); }

Status RadioGroup::set_selected(std::size_t index) {
    if (index >= options_.size()) {
        return make_error(ErrorCode::invalid_argument, "RadioGroup::set_selected: option " + std::to_string(index) +
                                                           " does not exist (the group has " +
                                                           std::to_string(options_.size()) + ")");
    }
    if (index == selected_) return Ok{};
    const std::size_t was = selected_;
    selected_ = index;
    // Only the two options whose look changes restyle.
    options_[was]->apply_style();
    options_[index]->apply_style();
    return Ok{};
}

Status RadioGroup::set_option_text(std::size_t index, std::string_view text) {
    if (index >= options_.size()) {
        return make_error(ErrorCode::invalid_argument, "RadioGroup::set_option_text: option " +
                                                           std::to_string(index) + " does not exist");
    }
    options_[index]->set_text(text);
    return Ok{};
}

void RadioGroup::set_direction(ui::Direction direction) { (void)tree().set_direction(node(), direction); }

void RadioGroup::select_from_user(std::size_t index) {
    const bool changed = index != selected_;
    (void)set_selected(index);
    // The chosen option is the group's Tab stop now; a click gives it focus too.
    (void)context().input().focus(options_[index]->node());
    if (changed && on_change) on_change(index);
}

bool RadioGroup::on_key(const ui::KeyEvent& e) {
    const bool back = e.key == ui::Key::up || e.key == ui::Key::left;
    const bool forward = e.key == ui::Key::down || e.key == ui::Key::right;
    if (!enabled() || options_.empty() || (!back && !forward)) return false;
    if (e.pressed) {
        const std::size_t n = options_.size();
        select_from_user(back ? (selected_ + n - 1) % n : (selected_ + 1) % n);
    }
    return true;
}

void RadioGroup::apply_style() {
    (void)tree().set_gap(node(), theme().gap);  // spaced as a column of checkboxes
    // Enabling or disabling the group does the same to every option.
    for (auto& o : options_) o->set_enabled(enabled());
}

}  // namespace lucid::widgets
