// Checkbox: a box with a check mark and a label beside it. The mark is a
// row of round dots along two strokes (plain rounded rects, so it needs no
// glyph and stays crisp at any scale). A click or Enter/Space flips it.
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <functional>
#include <string_view>

#include <lucid/widgets/labeled_control.hpp>

namespace lucid::widgets {

class LUCID_API Checkbox : public LabeledControl {
public:
    Checkbox(Context& ctx, ui::NodeId parent, std::string_view text, bool checked = false);

    bool checked() const { return checked_; }
    // Programmatic: does not call on_change.
    void set_checked(bool checked);

    ui::NodeId box_node() const { return indicator(); }

    // The user flipped it (click, Enter, Space).
    std::function<void(bool checked)> on_change;

    void apply_style() override;

    static constexpr std::size_t mark_dots = 12;

protected:
    void activate() override;

private:
    std::array<ui::NodeId, mark_dots> mark_{};
    bool checked_;
};

}  // namespace lucid::widgets
