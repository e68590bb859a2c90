// Toggle: an on/off switch, a pill-shaped track with a round knob that sits
// left when off and right when on, and a label beside it. A click or
// Enter/Space flips it.
#pragma once

#include <lucid/export.hpp>

#include <functional>
#include <string_view>

#include <lucid/widgets/labeled_control.hpp>

namespace lucid::widgets {

class LUCID_API Toggle : public LabeledControl {
public:
    Toggle(Context& ctx, ui::NodeId parent, std::string_view text, bool on = false);

    bool on() const { return on_; }
    // Programmatic: does not call on_change.
    void set_on(bool on);

    ui::NodeId track_node() const { return indicator(); }
    ui::NodeId knob_node() const { return knob_; }

    // The user flipped it (click, Enter, Space).
    std::function<void(bool on)> on_change;

    void apply_style() override;

protected:
    void activate() override;

private:
    ui::NodeId knob_;
    bool on_;
};

}  // namespace lucid::widgets
