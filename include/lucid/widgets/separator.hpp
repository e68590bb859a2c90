// Separator: a thin line between groups of controls, horizontal (a rule
// across a column) or vertical (between items of a row), with half a gap of
// space on either side. It spans its parent's content box (100 %) where that
// box's size is known (a fixed or percent parent); in a parent that fits its
// content, set_length(Size::fit()) and CrossAlign::stretch on the parent.
#pragma once

#include <lucid/export.hpp>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

enum class Orientation : std::uint8_t { horizontal, vertical };

class LUCID_API Separator : public Widget {
public:
    Separator(Context& ctx, ui::NodeId parent, Orientation orientation = Orientation::horizontal);

    Orientation orientation() const { return orientation_; }
    Status set_length(ui::Size length);  // along the line; the tree validates it

    void apply_style() override;

private:
    Orientation orientation_;
    ui::Size length_ = ui::Size::percent(100);
};

}  // namespace lucid::widgets
