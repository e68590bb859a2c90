// Toggle: an on/off switch, a pill-shaped track with a round knob that sits
// left when off and right when on, and a label beside it. A click or
// Enter/Space flips it.
#pragma once

#include <functional>
#include <string_view>

#include "widgets/clickable.hpp"

namespace lucid::widgets {

class Toggle : public Clickable {
public:
    Toggle(Context& ctx, ui::NodeId parent, std::string_view text, bool on = false);

    bool on() const { return on_; }
    // Programmatic: does not call on_change.
    void set_on(bool on);
    void set_text(std::string_view text);  // invalid UTF-8 shows as U+FFFD

    ui::NodeId track_node() const { return track_; }
    ui::NodeId knob_node() const { return knob_; }
    ui::NodeId label_node() const { return label_; }

    // The user flipped it (click, Enter, Space).
    std::function<void(bool on)> on_change;

    void apply_style() override;

protected:
    void activate() override;

private:
    ui::NodeId track_, knob_, label_;
    bool on_;
};

}  // namespace lucid::widgets
