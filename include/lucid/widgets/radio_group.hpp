// RadioGroup: a set of options of which exactly one is selected, each a
// round ring with a dot and a label. The group is one Tab stop: only the
// selected option takes focus; arrow keys (and the gamepad's left/right)
// move the selection and the focus to the previous or next option, wrapping
// around. A click on an option (ring or label) selects it.
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/widgets/labeled_control.hpp>

namespace lucid::widgets {

class RadioGroup;

// One option of a RadioGroup; the group creates and owns them.
class LUCID_API RadioOption : public LabeledControl {
public:
    RadioOption(Context& ctx, RadioGroup& group, std::size_t index, std::string_view text);

    bool selected() const;
    bool focusable() const override;
    ui::NodeId ring_node() const { return indicator(); }

    void apply_style() override;

protected:
    void activate() override;

private:
    RadioGroup& group_;
    std::size_t index_;
    ui::NodeId dot_;
};

class LUCID_API RadioGroup : public Widget {
public:
    static constexpr std::size_t none = static_cast<std::size_t>(-1);

    // The first option starts selected.
    RadioGroup(Context& ctx, ui::NodeId parent, const std::vector<std::string>& options);
    ~RadioGroup() override;

    std::size_t option_count() const { return options_.size(); }
    std::size_t selected() const { return selected_; }  // none only when there are no options
    // Programmatic: does not call on_change. invalid_argument past the last option.
    Status set_selected(std::size_t index);
    Status set_option_text(std::size_t index, std::string_view text);
    // index < option_count(): a bad index is a programming error and throws
    // std::out_of_range, as std::vector::at does.
    RadioOption& option(std::size_t index) { return *options_.at(index); }
    void set_direction(ui::Direction direction);  // column by default

    // The user selected another option (click, arrow keys).
    std::function<void(std::size_t index)> on_change;

    bool on_key(const ui::KeyEvent& e) override;
    void apply_style() override;

private:
    friend class RadioOption;
    void select_from_user(std::size_t index);

    std::vector<std::unique_ptr<RadioOption>> options_;
    std::size_t selected_ = none;
};

}  // namespace lucid::widgets
